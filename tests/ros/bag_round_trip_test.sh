#!/usr/bin/env bash
# The rosbag round trip: platoon-sim --record-bag with the image sensor, then platoon-track on the
# bag's /robot2/camera/image_raw, with its CameraInfo, stamps and ground truth (no camera file, no
# timestamps, no ground-truth file).
# Usage: bag_round_trip_test.sh PLATOON_SIM PLATOON_TRACK DATA_DIR
set -u
sim=$1
track=$2
data=$3
here=$(cd "$(dirname "$0")/../app" && pwd)
source "$here/common.sh"
cd "$tmp" || exit 1

"$sim" --sensor image --followers 2 --duration 3 --no-plots --record-bag run.bag -o sim -q > sim.out 2> sim.err
check "record: exit 0" test $? -eq 0
check "record: the bag" test -s run.bag
check "record: no temporary left" test ! -e run.bag.part
check "record: says the bag" grep -q "run.bag" sim.out

"$track" -i run.bag --topic /robot2/camera/image_raw --marker sphere --camera-forward 0.15 --camera-height 0.2 \
  --marker-height 0.40 --no-plots -o track -q > track.out 2> track.err
check "replay: exit 0" test $? -eq 0
cat track.out
summary=track/summary.json
field() { python3 -c "import json, sys; print(json.load(open('$summary'))['$1'])"; }
# 3 s at 30 Hz: 90 control steps, one frame each.
check "replay: every frame read" test "$(field frames)" = 90
check "replay: every frame detected" test "$(field detected)" = 90
check "replay: camera from the bag" test "$(field camera_source)" = rosbag
check "replay: the CameraInfo topic" test "$(field camera_name)" = /robot2/camera/camera_info
check "replay: time from the bag" test "$(field time_source)" = bag
check "replay: truth for every frame" test "$(field ground_truth_compared)" = 90

# Frame k's time is the simulator's step time t_k (to 1 us), and its truth the simulator's own d, beta.
awk -F, 'NR > 1 && $2 == 2 { print $1, $6, $7 }' sim/log.csv > sim.rows
awk -F, 'NR > 1 { print $2, $13, $14 }' track/track.csv > track.rows
check "replay: one row per step" test "$(wc -l < track.rows)" -eq "$(wc -l < sim.rows)"
check "replay: t = the step times" awk 'NR == FNR { t[FNR] = $1; next } { d = $1 - t[FNR]; if (d < 0) d = -d; if (d > 1e-6) bad = 1 }
  END { exit bad }' sim.rows track.rows
check "replay: truth = the simulator's" awk 'NR == FNR { d[FNR] = $2; b[FNR] = $3; next }
  { e = $2 - d[FNR]; f = $3 - b[FNR]; if (e < 0) e = -e; if (f < 0) f = -f; if (e > 1e-6 || f > 1e-6) bad = 1 } END { exit bad }' \
  sim.rows track.rows
# The same frames through the same tracker: the replay measures what the simulator's tracker did
# (log.csv prints 9 digits), so the images and the camera came through the bag unchanged.
awk -F, 'NR > 1 && $2 == 2 { print $8, $9 }' sim/log.csv > sim.measured
awk -F, 'NR > 1 { print $6, $7 }' track/track.csv > track.measured
check "replay: measured as in the simulator" awk 'NR == FNR { d[FNR] = $1; b[FNR] = $2; next }
  { e = $1 - d[FNR]; f = $2 - b[FNR]; if (e < 0) e = -e; if (f < 0) f = -f; if (e > 1e-8 || f > 1e-8) bad = 1 } END { exit bad }' \
  sim.measured track.measured
# Measured: range error median 0.143 %, bearing error median 0.0036 deg (90 frames at 0.88-0.92 m):
# within 2x of that.
check "replay: range error median" python3 -c "import json; assert json.load(open('$summary'))['range_error_median_pct'] < 0.29"
check "replay: bearing error median" python3 -c "import json; assert json.load(open('$summary'))['bearing_error_median_deg'] < 0.0073"

# The follower's controller on the replay (its guard's period from the stamps) commands what the
# simulator's follower 2 applied.
"$track" -i run.bag --topic /robot2/camera/image_raw --marker sphere --camera-forward 0.15 --camera-height 0.2 \
  --marker-height 0.40 --controller "$data/scenarios/paper.yaml" --no-plots -o control -q > /dev/null 2>&1
check "controller: exit 0" test $? -eq 0
awk -F, 'NR > 1 && $2 == 2 { print $16, $17 }' sim/log.csv > sim.commands
awk -F, 'NR > 1 { print $11, $12 }' control/track.csv > track.commands
check "controller: one command per step" test "$(wc -l < track.commands)" -eq "$(wc -l < sim.commands)"
check "controller: the simulator's commands" awk 'NR == FNR { v[FNR] = $1; w[FNR] = $2; next }
  { e = $1 - v[FNR]; f = $2 - w[FNR]; if (e < 0) e = -e; if (f < 0) f = -f; if (e > 1e-8 || f > 1e-8) bad = 1 } END { exit bad }' \
  sim.commands track.commands

# --record-bag refuses an existing bag without --force, and with --force replaces it.
before=$(stat -c %Y run.bag)
"$sim" --sensor image --followers 2 --duration 0.2 --no-plots --record-bag run.bag -o sim2 -q > /dev/null 2> again.err
check "record again: exit 2" test $? -eq 2
check "record again: says why" grep -q -- "--record-bag: exists (use --force to replace it)" again.err
check "record again: nothing written" test ! -e sim2
check "record again: bag untouched" test "$(stat -c %Y run.bag)" = "$before"
"$sim" --sensor image --followers 1 --duration 0.2 --no-plots --record-bag run.bag -o sim2 -q --force > /dev/null 2>&1
check "record --force: exit 0" test $? -eq 0
"$track" -i run.bag --topic /robot2/camera/image_raw -o track2 -q > /dev/null 2> replaced.err
check "record --force: the new bag" grep -q "its image topics: /robot1/camera/image_raw$" replaced.err
finish
