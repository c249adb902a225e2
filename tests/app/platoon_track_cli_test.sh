#!/usr/bin/env bash
# platoon-track as a user runs it on the shipped footage: outputs and exit codes. Its bad inputs are
# entries of the catalogue (bad_inputs.sh).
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

# The sampled-data guard holds over the footage's 1/15 s, not paper.yaml's 1/30 s: on every detected
# row |omega| <= 15 |beta|. With the range gate at 2.2 m the sphere at 2.0-2.15 m, 6.5 deg off the
# axis (frames 64-67), is a measurement: the funnel asks for more omega there and the cap is reached.
sph="$data/sequences/sphere"
"$track" -i "$sph/follower-1/image-%06d.jpg" --camera "$sph/camera.xml" --marker sphere --response linear --fps 15 \
  --range 2.2 --controller "$data/scenarios/paper.yaml" --no-plots -q -o "$tmp/guard" > /dev/null 2>&1
check "guard run exits 0" test $? -eq 0
guard() { awk -F, 'NR > 1 && $5 == 1 { w = $12 < 0 ? -$12 : $12; b = $7 < 0 ? -$7 : $7;
  if (w > 15 * b * (1 + 1e-8)) over++; if (w > 15 * b * (1 - 1e-8)) capped++ }
  END { print over + 0, capped + 0 }' "$tmp/guard/track.csv"; }
check "guard: no omega above |beta| / (1/15 s)" test "$(guard | cut -d' ' -f1)" -eq 0
check "guard: the cap is reached" test "$(guard | cut -d' ' -f2)" -ge 1

# Directory input gives the same rows.
"$track" -i "$seq/follower-1" --camera "$seq/camera.xml" --marker apriltag --fps 15 --no-plots -q -o "$tmp/dir" > /dev/null 2>&1
check "directory input exits 0" test $? -eq 0
check "directory input: 120 frames" grep -q '"frames": 120' "$tmp/dir/summary.json"


# A ViSP file with one camera is used whatever its name (here ViSP's default, Camera).
sed 's|<name>camera-90deg</name>|<name>Camera</name>|' "$seq/camera.xml" > "$tmp/one.xml"
"$track" -i "$seq/follower-1" --camera "$tmp/one.xml" --marker apriltag --no-plots -q -o "$tmp/one" > /dev/null 2>&1
check "only camera, any name: exit 0" test $? -eq 0
check "only camera, any name: used" grep -q '"camera_name": "Camera"' "$tmp/one/summary.json"
# With several, --camera-name picks one (without it, the error lists them: a catalogue entry).
sed -n '1,/<\/camera>/p' "$seq/camera.xml" | sed 's|<name>camera-90deg</name>|<name>left</name>|' > "$tmp/two.xml"
sed -n '/<camera>/,/<\/camera>/p' "$seq/camera.xml" | sed 's|<name>camera-90deg</name>|<name>right</name>|' >> "$tmp/two.xml"
echo '</root>' >> "$tmp/two.xml"
"$track" -i "$seq/follower-1" --camera "$tmp/two.xml" --camera-name right --marker apriltag --no-plots -q -o "$tmp/right" > /dev/null 2>&1
check "two cameras, named: exit 0" test $? -eq 0

# --range sets the gate: ViSP's benchmark frame (px = 700) has tag 1 (0.2 m black square) at 2.39 m.
# The frame is rendered with a linear response (taken as sRGB the tag reads 2 % short).
bench=/usr/share/visp-images-data/ViSP-images/AprilTag/benchmark/640x480
mkdir -p "$tmp/bench"
cp "$bench/tag36_11_640x480.png" "$tmp/bench/frame-0000.png"
sed 's|<px>320</px>|<px>700</px>|; s|<py>320</py>|<py>700</py>|' "$tmp/one.xml" > "$tmp/bench.xml"
for gate in 2 3; do
  "$track" -i "$tmp/bench" --camera "$tmp/bench.xml" --marker apriltag --tag-id 1 --tag-size 0.2 --range "$gate" \
    --response linear --no-plots -q -o "$tmp/gate$gate" > /dev/null 2>&1
  check "range $gate: exit 0" test $? -eq 0
done
check "range 2: beyond the gate" test "$(tail -n 1 "$tmp/gate2/track.csv" | cut -d, -f4,5)" = "out_of_range,0"
check "range 3: detected" test "$(tail -n 1 "$tmp/gate3/track.csv" | cut -d, -f4,5)" = "ok,1"
check "range 3: about 2.39 m" awk -F, 'NR == 2 { exit !($6 > 2.37 && $6 < 2.41) }' "$tmp/gate3/track.csv"
check "range 3: in summary" grep -q '"range_gate_m": 3' "$tmp/gate3/summary.json"

# Nothing detected (blank PGM frames) and one truncated PNG: all outputs, figures included, and
# nothing on stderr but our own per-frame reasons (no gnuplot warning, no decoder chatter).
mkdir -p "$tmp/blank"
for k in 0 1 2 3; do
  { printf 'P5\n640 480\n255\n'; head -c 307200 /dev/zero | tr '\0' '\200'; } > "$tmp/blank/frame-000$k.pgm"
done
head -c 3000 "$data/../calib/apriltag-36h11-id0-160mm.png" > "$tmp/blank/frame-0004.png"
"$track" -i "$tmp/blank" --camera "$seq/camera.xml" --marker apriltag --controller "$data/scenarios/paper.yaml" \
  -o "$tmp/blank-out" > /dev/null 2> "$tmp/blank.err"
check "blank: exit 0" test $? -eq 0
check "blank: figures" test -s "$tmp/blank-out/fig_range_bearing.png" -a -s "$tmp/blank-out/fig_funnels.png"
check "blank: summary" grep -q '"detected": 0' "$tmp/blank-out/summary.json"
check "blank: no warning" test -z "$(grep -i -e warning -e gnuplot "$tmp/blank.err")"
check "truncated: unreadable" test "$(tail -n 1 "$tmp/blank-out/track.csv" | cut -d, -f4)" = "unreadable"
check "truncated: no decoder chatter" test -z "$(grep -i -e libpng -e 'read error' "$tmp/blank.err")"
check "stderr: our lines only" test -z "$(grep -v '^platoon-track: ' "$tmp/blank.err")"


finish
