#!/usr/bin/env bash
# platoon-track as a user runs it on the shipped footage: outputs, exit codes and messages.
# Usage: platoon_track_cli_test.sh PLATOON_TRACK DATA_DIR
set -u
track=$1
data=$2
seq="$data/sequences/apriltag"
source "$(dirname "$0")/common.sh"

"$track" --help > "$tmp/help" 2>&1
check "help exits 0" test $? -eq 0

# A full run: pattern input, ViSP camera, controller, ground truth, overlay, plots.
"$track" -i "$seq/follower-1/image-%06d.jpg" --camera "$seq/camera.xml" --marker apriltag --tag-id 0 --fps 15 \
  --controller "$data/scenarios/paper.yaml" --ground-truth "$seq/follower-1/ground_truth.csv" --overlay \
  -o "$tmp/run" -q > "$tmp/run.out" 2>&1
check "run exits 0" test $? -eq 0
check "track.csv header" test "$(head -n 1 "$tmp/run/track.csv" | cut -d, -f1-12)" = "frame,t,file,status,detected,range_m,bearing_rad,quality,e_d,e_beta,v,omega"
check "one row per frame" test "$(wc -l < "$tmp/run/track.csv")" -eq 121
check "summary frames" grep -q '"frames": 120' "$tmp/run/summary.json"
check "summary fps" grep -q '"frames_per_second": [0-9]' "$tmp/run/summary.json"
check "summary ground truth" grep -q '"range_error_median_pct"' "$tmp/run/summary.json"
check "overlay frames" test "$(ls "$tmp/run/overlay" | wc -l)" -eq 120
check "plots" test -s "$tmp/run/fig_range_bearing.png" -a -s "$tmp/run/fig_funnels.png"
check "prints throughput" grep -q "frames/s" "$tmp/run.out"

# Directory input gives the same rows.
"$track" -i "$seq/follower-1" --camera "$seq/camera.xml" --marker apriltag --fps 15 --no-plots -q -o "$tmp/dir" > /dev/null 2>&1
check "directory input exits 0" test $? -eq 0
check "directory input: 120 frames" grep -q '"frames": 120' "$tmp/dir/summary.json"

# Never overwrite silently.
"$track" -i "$seq/follower-1" --camera "$seq/camera.xml" --marker apriltag -q --no-plots -o "$tmp/dir" > /dev/null 2> "$tmp/again.err"
check "existing output: exit 2" test $? -eq 2
check "existing output: says --force" grep -q -- "--force" "$tmp/again.err"

expect_error nomatch "$tmp/none-%04d.png: no file matches the pattern" "$tmp/out-nomatch" "$track" -i "$tmp/none-%04d.png" --camera "$seq/camera.xml"
expect_error nocam "$tmp/missing.xml: cannot open camera file" "$tmp/out-nocam" "$track" -i "$seq/follower-1" --camera "$tmp/missing.xml"
expect_error camname "camera 'front': not found" "$tmp/out-camname" "$track" -i "$seq/follower-1" --camera "$seq/camera.xml" --camera-name front
printf 'frame,t\n0,abc\n' > "$tmp/stamps.csv"
expect_error stamps "$tmp/stamps.csv: line 2, t: not a number" "$tmp/out-stamps" "$track" -i "$seq/follower-1" --camera "$seq/camera.xml" --timestamps "$tmp/stamps.csv"
printf '%%YAML:1.0\nimage_width: 640\n' > "$tmp/cam.yml"
expect_error yaml "$tmp/cam.yml: image_height: missing" "$tmp/out-yaml" "$track" -i "$seq/follower-1" --camera "$tmp/cam.yml"

finish
