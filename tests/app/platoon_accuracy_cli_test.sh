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
# The truth is written exactly (%.17g), not rounded to 6 digits.
truth=$(sed -n 2p "$data/validation/povray/sphere/ground_truth.csv" | cut -d, -f3)
check "per-frame: exact range" test "$(sed -n 2p "$tmp/frames.csv" | cut -d, -f4)" = "$(awk -v x="$truth" 'BEGIN { printf "%.17g", x }')"
check "no partial file left" test ! -e "$tmp/frames.csv.part"

# The AprilTag set: both detectors, the baseline's row names its frames.
"$accuracy" --dataset "$data/validation/povray/apriltag" --per-frame "$tmp/tags.csv" > "$tmp/tags.out" 2>&1
check "apriltag set exits 0" test $? -eq 0
check "apriltag row: 104 frames, 93 in view" grep -q "^| platoon | 104 | 93 |" "$tmp/tags.out"
check "baseline row: 104 frames, 93 in view" grep -q "^| vpDetectorAprilTag defaults (AprilTag frames) | 104 | 93 |" "$tmp/tags.out"
check "per-frame: both detectors" test "$(grep -c "^visp_defaults," "$tmp/tags.csv")" -eq 104

# Nothing detected: "-" rather than made-up error statistics. A sphere frame labelled as a tag.
mkdir "$tmp/none"
cp "$data/validation/povray/sphere/camera.xml" "$data/validation/povray/sphere/frame_0000.png" "$tmp/none/"
printf 'file,marker,range_m,bearing_rad,camera_forward_m,camera_height_m,marker_forward_m,marker_height_m,sphere_radius_m,tag_family,tag_size_m,tag_id,marker_yaw_rad,fully_in_view\nframe_0000.png,apriltag,1,0,0.12,0.3,-0.262,0.26,0.05,36h11,0.16,0,0,1\n' > "$tmp/none/ground_truth.csv"
"$accuracy" --dataset "$tmp/none" > "$tmp/none.out" 2>&1
check "nothing detected: exit 0" test $? -eq 0
check "nothing detected: dashes" grep -q "^| platoon | 1 | 1 | 0.0 | - | - | 0 | 0 |" "$tmp/none.out"

# A missing image: one line, nothing on stdout, no per-frame file.
printf 'frame_9999.png,apriltag,1,0,0.12,0.3,-0.262,0.26,0.05,36h11,0.16,0,0,1\n' >> "$tmp/none/ground_truth.csv"
"$accuracy" --dataset "$tmp/none" --per-frame "$tmp/bad.csv" > "$tmp/bad.out" 2> "$tmp/bad.err"
check "missing image: exit 2" test $? -eq 2
check "missing image: message" grep -q "frame_9999.png: cannot read the image" "$tmp/bad.err"
check "missing image: one line" test "$(wc -l < "$tmp/bad.err")" -eq 1
check "missing image: no output" test ! -s "$tmp/bad.out"
check "missing image: no per-frame file" test ! -e "$tmp/bad.csv" -a ! -e "$tmp/bad.csv.part"

# An unwritable per-frame file: one line, nothing on stdout.
"$accuracy" --dataset "$data/validation/povray/sphere" --per-frame "$tmp/no/such/dir/f.csv" > "$tmp/pf.out" 2> "$tmp/pf.err"
check "unwritable per-frame: exit 2" test $? -eq 2
check "unwritable per-frame: one line" test "$(wc -l < "$tmp/pf.err")" -eq 1
check "unwritable per-frame: no output" test ! -s "$tmp/pf.out"

# Options that belong to one mode only.
"$accuracy" --seed 3 > /dev/null 2>&1
check "--seed without --dataset: exit 2" test $? -eq 2
"$accuracy" --dataset "$data/validation/povray/sphere" --marker sphere > /dev/null 2>&1
check "--marker with --dataset: exit 2" test $? -eq 2

"$accuracy" --dataset "$tmp/nowhere" > /dev/null 2> "$tmp/missing.err"
check "missing dataset: exit 2" test $? -eq 2
check "missing dataset: message" grep -q "nowhere/camera.xml: cannot open camera file" "$tmp/missing.err"
check "missing dataset: one line" test "$(wc -l < "$tmp/missing.err")" -eq 1

"$accuracy" --dataset "$data/validation/povray/sphere" --camera-name nope > /dev/null 2> "$tmp/name.err"
check "unknown camera: exit 2" test $? -eq 2
check "unknown camera: message" grep -q "camera 'nope'" "$tmp/name.err"

finish
