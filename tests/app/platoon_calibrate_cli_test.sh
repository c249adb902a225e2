#!/usr/bin/env bash
# platoon-calibrate as a user runs it: patterns, synthetic views, calibration, --force. Its bad
# inputs are entries of the catalogue (bad_inputs.sh).
# Usage: platoon_calibrate_cli_test.sh PLATOON_CALIBRATE PLATOON_TRACK DATA_DIR
set -u
cal=$1
track=$2
data=$3
source "$(dirname "$0")/common.sh"

"$cal" --make-pattern chessboard --board 9x6 --square 0.025 --dpi 100 -o "$tmp/board.png" > "$tmp/p.out" 2>&1
check "pattern: exit 0" test $? -eq 0
check "pattern: states its size" grep -q "= 270.* x 195.* mm at 100 dpi" "$tmp/p.out"
"$cal" --make-pattern apriltag --tag-id 5 --tag-size 0.1 --dpi 100 -o "$tmp/tag.png" > /dev/null 2>&1
check "apriltag pattern: exit 0" test $? -eq 0 -a -s "$tmp/tag.png"

"$cal" --make-views "$tmp/views" --board 9x6 --square 0.03 -q
check "views: 15" test "$(ls "$tmp/views" | wc -l)" -eq 15
mkdir -p "$tmp/out"
"$cal" -i "$tmp/views" --board 9x6 --square 0.03 -o "$tmp/out/camera.xml" --yaml "$tmp/out/camera.yml" \
  --marker-size 0.16 --range 2 -q > "$tmp/cal.out" 2>&1
check "calibration: exit 0" test $? -eq 0
check "report: RMS" grep -q "RMS reprojection" "$tmp/cal.out"
check "report: marker size" grep -q "0.160 m at 2.00 m is" "$tmp/cal.out"
check "report json" grep -q '"aov_horizontal_deg"' "$tmp/out/calibration-report.json"
check "xml has both models" test "$(grep -c "<type>perspectiveProj" "$tmp/out/camera.xml")" -eq 2
check "yaml has the standard keys" grep -q "per_view_reprojection_errors" "$tmp/out/camera.yml"
# The files feed platoon-track.
"$track" -i "$data/sequences/apriltag/follower-1" --camera "$tmp/out/camera.yml" --marker apriltag -q --no-plots -o "$tmp/t1" > /dev/null 2>&1
check "platoon-track reads the yaml" test $? -eq 0
"$track" -i "$data/sequences/apriltag/follower-1" --camera "$tmp/out/camera.xml" --camera-name camera --marker apriltag -q --no-plots -o "$tmp/t2" > /dev/null 2>&1
check "platoon-track reads the xml" test $? -eq 0

finish
