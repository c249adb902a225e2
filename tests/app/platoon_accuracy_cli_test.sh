#!/usr/bin/env bash
# platoon-accuracy --dataset as a user runs it on the shipped POV-Ray set: the table, the per-frame
# file, exit codes and messages.
# Usage: platoon_accuracy_cli_test.sh PLATOON_ACCURACY DATA_DIR
set -u
accuracy=$1
data=$2
source "$(dirname "$0")/common.sh"

"$accuracy" --dataset "$data/validation/povray/sphere" --per-frame "$tmp/frames.csv" > "$tmp/out" 2>&1
check "dataset run exits 0" test $? -eq 0
check "table header" grep -q "^| detector | frames | fully in view | detected" "$tmp/out"
check "row: 50 frames, 44 in view" grep -q "^| platoon | 50 | 44 |" "$tmp/out"
check "sphere set: no ViSP baseline row" test "$(grep -c "vpDetectorAprilTag" "$tmp/out")" -eq 0
check "per-frame header" test "$(head -n 1 "$tmp/frames.csv")" = "detector,file,fully_in_view,range_m,bearing_rad,status,range_meas_m,bearing_meas_rad"
check "one row per frame" test "$(wc -l < "$tmp/frames.csv")" -eq 51

"$accuracy" --dataset "$tmp/nowhere" > /dev/null 2> "$tmp/missing.err"
check "missing dataset: exit 2" test $? -eq 2
check "missing dataset: message" grep -q "nowhere/camera.xml: cannot open camera file" "$tmp/missing.err"
check "missing dataset: one line" test "$(wc -l < "$tmp/missing.err")" -eq 1

"$accuracy" --dataset "$data/validation/povray/sphere" --camera-name nope > /dev/null 2> "$tmp/name.err"
check "unknown camera: exit 2" test $? -eq 2
check "unknown camera: message" grep -q "camera 'nope'" "$tmp/name.err"

finish
