#!/usr/bin/env bash
# platoon-sim as a user runs it: exit codes, one-line errors, and what is (not) written.
# Usage: platoon_sim_cli_test.sh PLATOON_SIM DATA_DIR
set -u
sim=$1
data=$2
source "$(dirname "$0")/common.sh"

# --help works and exits 0
"$sim" --help > "$tmp/help.txt" 2>&1
check "help exits 0" test $? -eq 0
check "help lists --followers" grep -q -- "--followers" "$tmp/help.txt"

# unknown option -> usage error 2
"$sim" --frobnicate > /dev/null 2>&1
check "unknown option exits 2" test $? -eq 2

# bad scenarios -> exit 2, one line naming file and key, nothing written
bad_case() {  # bad_case NAME EXPECTED_TEXT YAML_LINE [ARGS...]
  local f="$tmp/$1.yaml" name=$1 expected=$2
  sed "s/^k_d: .*/$3/" "$data/scenarios/paper.yaml" > "$f"
  shift 3
  "$sim" "$f" -o "$tmp/out-$name" "$@" > "$tmp/$name.out" 2> "$tmp/$name.err"
  local rc=$?
  check "$name: exit 2" test $rc -eq 2
  check "$name: message" grep -q -- "$expected" "$tmp/$name.err"
  check "$name: one line" test "$(wc -l < "$tmp/$name.err")" -eq 1
  check "$name: nothing written" test ! -e "$tmp/out-$name"
}
bad_case negative_gain "$tmp/negative_gain.yaml: k_d: must be > 0" "k_d: -0.3"
bad_case unknown_key "unknown_key.yaml: kd: unknown key" "kd: 0.3"
bad_case d_des_outside "d_des_outside.yaml: d_con: must be > d_des" "k_d: 0.3" --set d_des=2.5
bad_case beta_con "beta_con.yaml: beta_con_deg: must be <= camera.aov_deg / 2" "k_d: 0.3" --set beta_con_deg=46
bad_case a1 "initial.d\[0\]: follower 1 starts at d = 2.1 m" "k_d: 0.3" --set initial.d=2.1
bad_case duplicate "duplicate.yaml: d_des: duplicate key" "k_d: 0.3\nd_des: 0.5"
bad_case syntax "syntax.yaml: YAML syntax error at line" "k_d: [0.3"

"$sim" "$tmp/missing.yaml" -o "$tmp/out-missing" > /dev/null 2> "$tmp/missing.err"
check "missing file: exit 2" test $? -eq 2
check "missing file: names it" grep -q "missing.yaml: cannot open scenario file" "$tmp/missing.err"

"$sim" --set k_beta=oops -o "$tmp/out-set" > /dev/null 2> "$tmp/set.err"
check "bad --set: exit 2" test $? -eq 2
check "bad --set: names key" grep -q "k_beta: expected a number" "$tmp/set.err"

# a good run writes everything; a second run into the same directory is refused
"$sim" --followers 2 --duration 5 --no-plots -q -o "$tmp/run" > "$tmp/run.out" 2> "$tmp/run.err"
check "good run exits 0" test $? -eq 0
for f in log.csv summary.json scenario.yaml; do check "good run wrote $f" test -s "$tmp/run/$f"; done
check "no figures with --no-plots" test ! -e "$tmp/run/fig_distances.png"
check "stdout says where results went" grep -q "results .*$tmp/run" "$tmp/run.out"
check "stdout clean of warnings" test ! -s "$tmp/run.err"
"$sim" --followers 2 --duration 5 --no-plots -q -o "$tmp/run" > /dev/null 2> "$tmp/again.err"
check "existing results: exit 2" test $? -eq 2
check "existing results: says --force" grep -q -- "--force" "$tmp/again.err"
"$sim" --followers 2 --duration 5 --no-plots -q -o "$tmp/run" --force > /dev/null 2>&1
check "--force replaces" test $? -eq 0

# --set before the scenario file does not swallow it
"$sim" --set followers=2 "$data/scenarios/paper-gains.yaml" --duration 1 --no-plots -q -o "$tmp/order" > "$tmp/order.out" 2>&1
check "--set then scenario: exit 0" test $? -eq 0
check "--set then scenario: file used" grep -q '"scenario": "paper-gains"' "$tmp/order/summary.json"
check "--set then scenario: override used" grep -q '"followers": 2' "$tmp/order/summary.json"

# the image sensor and the recorder
"$sim" --sensor image --marker apriltag --followers 2 --duration 1 --no-plots -q -o "$tmp/img" \
  --record "$tmp/frames" > "$tmp/img.out" 2>&1
check "image run: exit 0" test $? -eq 0
check "image run: summary names the marker" grep -q '"marker": "apriltag"' "$tmp/img/summary.json"
check "image run: render time" grep -q '"render_ms_median": [0-9]' "$tmp/img/summary.json"
check "image run: prints measurement error" grep -q "measurement error" "$tmp/img.out"
check "record: camera.xml" grep -q "<px>320</px>" "$tmp/frames/camera.xml"
check "record: marker.yaml" grep -q "type: apriltag" "$tmp/frames/marker.yaml"
check "record: 30 frames of follower 2" test "$(ls "$tmp/frames/follower-2" | grep -c '^image-.*\.png$')" -eq 30
check "record: ground truth header" test "$(head -n 1 "$tmp/frames/follower-1/ground_truth.csv")" = "frame,t,range_m,bearing_rad,visible"
check "record: ground truth rows" test "$(wc -l < "$tmp/frames/follower-1/ground_truth.csv")" -eq 31
check "record: camera.xml loads back" grep -q "image_width>640" "$tmp/frames/camera.xml"
"$sim" --record "$tmp/frames2" --duration 1 -q -o "$tmp/noimg" > /dev/null 2> "$tmp/rec.err"
check "record without image sensor: exit 2" test $? -eq 2
check "record without image sensor: says why" grep -q -- "--record: needs the image sensor" "$tmp/rec.err"
"$sim" --sensor image --set marker.tag_family=99h1 -o "$tmp/badfam" > /dev/null 2> "$tmp/fam.err"
check "bad tag family: exit 2" test $? -eq 2
check "bad tag family: names key" grep -q "marker.tag_family: unknown AprilTag family" "$tmp/fam.err"
expect_error missing_texture "paper.yaml: render.walls.texture: cannot read texture '.*/no-such-bricks.png'" "$tmp/notex" \
  "$sim" --sensor image --set render.walls.texture=no-such-bricks.png
expect_error negative_exposure "paper.yaml: render.exposure_s: must be in \[0, 1 / control_rate_hz\]" "$tmp/negexp" \
  "$sim" --set render.exposure_s=-0.01

# --strict: the paper's own gains break the guarantees -> exit 3 (and a gain warning)
"$sim" "$data/scenarios/paper-gains.yaml" --duration 30 --no-plots -q --strict -o "$tmp/pg" > /dev/null 2> "$tmp/pg.err"
check "--strict with paper gains exits 3" test $? -eq 3
check "paper gains warn about k_d" grep -q "raise k_d" "$tmp/pg.err"
"$sim" --duration 20 --no-plots -q --strict -o "$tmp/ok" > /dev/null 2>&1
check "--strict with shipped gains exits 0" test $? -eq 0

finish
