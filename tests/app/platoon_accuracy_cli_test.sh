#!/usr/bin/env bash
# platoon-accuracy --dataset as a user runs it: the table, the per-frame file, exit codes. Its bad
# inputs are entries of the catalogue (bad_inputs.sh).
# Usage: platoon_accuracy_cli_test.sh PLATOON_ACCURACY DATA_DIR PART
#   PART sets:  the shipped POV-Ray sets, both detectors on the AprilTag one (about a minute under
#               the sanitizers)
#   PART small: a one-frame set, and the options that belong to one mode
set -u
accuracy=$1
data=$2
part=$3
source "$(dirname "$0")/common.sh"
check "part is sets or small" test "$part" = sets -o "$part" = small

if [ "$part" = sets ]; then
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
fi

if [ "$part" = small ]; then
# Nothing detected: "-" rather than made-up error statistics. A sphere frame labelled as a tag.
mkdir "$tmp/none"
cp "$data/validation/povray/sphere/camera.xml" "$data/validation/povray/sphere/frame_0000.png" "$tmp/none/"
printf 'file,marker,range_m,bearing_rad,camera_forward_m,camera_height_m,marker_forward_m,marker_height_m,sphere_radius_m,tag_family,tag_size_m,tag_id,marker_yaw_rad,fully_in_view\nframe_0000.png,apriltag,1,0,0.12,0.3,-0.262,0.26,0.05,36h11,0.16,0,0,1\n' > "$tmp/none/ground_truth.csv"
"$accuracy" --dataset "$tmp/none" --per-frame "$tmp/none.csv" > "$tmp/none.out" 2>&1
check "nothing detected: exit 0" test $? -eq 0
check "nothing detected: dashes" grep -q "^| platoon | 1 | 1 | 0.0 | - | - | 0 | 0 |" "$tmp/none.out"
check "nothing detected: a row per detector" test "$(grep -c "^[a-z_]*,.*/frame_0000.png,1,1,0,not_found,,$" "$tmp/none.csv")" -eq 2
check "nothing detected: no partial file left" test ! -e "$tmp/none.csv.part"

# Options that belong to one mode only.
"$accuracy" --seed 3 > /dev/null 2>&1
check "--seed without --dataset: exit 2" test $? -eq 2
"$accuracy" --dataset "$data/validation/povray/sphere" --marker sphere > /dev/null 2>&1
check "--marker with --dataset: exit 2" test $? -eq 2
fi

finish
