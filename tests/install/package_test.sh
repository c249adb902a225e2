#!/usr/bin/env bash
# The installed package, as a user gets it: `cmake --install` into a fresh prefix, then
#   - a project that links only platoon::control (tests/install/consumer) configures without
#     ViSP/OpenCV, builds, and its program keeps both errors inside their funnels;
#   - the examples (examples/) build against the prefix and run on shipped footage;
#   - the installed platoon-sim says its version and, run from another directory, finds its
#     default scenario and data in the prefix.
# Usage: package_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
prefix=$work/prefix
rm -rf "$work" && mkdir -p "$work/elsewhere"
fail() { echo "package_test: FAILED: $*"; exit 1; }
run() {  # quiet unless it fails
  "$@" > "$work/step.log" 2>&1 || { cat "$work/step.log"; fail "$*"; }
}

run cmake --install "$build" --prefix "$prefix"
[ -f "$prefix/lib/cmake/platoon/platoonConfig.cmake" ] || fail "no platoonConfig.cmake in $prefix/lib/cmake/platoon"
[ -f "$prefix/include/platoon/version.hpp" ] || fail "no generated version header"

# The control component's installed headers reach nothing but the standard library and each other.
for h in "$prefix"/include/platoon/{core,control,kinematics}/*.hpp; do
  deps=$(g++ -std=c++17 -M -I"$prefix/include" -x c++ "$h") || fail "$h does not compile on its own"
  if echo "$deps" | tr ' ' '\n' | grep -Eiq 'visp|opencv|apriltag|yaml|nlohmann'; then
    fail "$h includes $(echo "$deps" | tr ' ' '\n' | grep -Ei 'visp|opencv|apriltag|yaml|nlohmann' | head -1)"
  fi
done
echo "control headers: $(ls "$prefix"/include/platoon/{core,control,kinematics}/*.hpp | wc -l) reach no ViSP, OpenCV, AprilTag, yaml-cpp or JSON header"

run cmake -S "$src/tests/install/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release
grep -q "platoon::control's interface" "$work/step.log" || fail "the consumer did not check platoon::control's interface"
run cmake --build "$work/consumer"
"$work/consumer/ppc_two_unicycles" > "$work/ppc.log" || { cat "$work/ppc.log"; fail "ppc_two_unicycles"; }
grep -q "both errors stayed inside their funnels" "$work/ppc.log" || fail "ppc_two_unicycles printed no verdict"
echo "control-only consumer: built and ran; $(tail -2 "$work/ppc.log" | head -1)"

run cmake -S "$src/examples" -B "$work/examples" -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_COMPILE_WARNING_AS_ERROR=ON
run cmake --build "$work/examples" -j 2
footage=$prefix/share/platoon/data/sequences/apriltag
"$work/examples/follow_tag_video" "$footage/follower-1/image-%06d.jpg" "$footage/camera.xml" 0.16 15 > "$work/tag.log" ||
  { cat "$work/tag.log"; fail "follow_tag_video"; }
frames=$(grep -c "^frame" "$work/tag.log" || true)
tracked=$(grep -c "^frame.* ok " "$work/tag.log" || true)
[ "$frames" -eq "$(ls "$footage/follower-1"/image-*.jpg | wc -l)" ] || fail "follow_tag_video read $frames frames"
visible=$(awk -F, 'NR > 1 && $5 == 1' "$footage/follower-1/ground_truth.csv" | wc -l)
[ "$tracked" -ge "$visible" ] || fail "follow_tag_video tracked $tracked of $frames frames, $visible with the tag in full view"
echo "follow_tag_video: tracked $tracked of $frames frames ($visible with the tag in full view)"
pov=$src/data/validation/povray/sphere
# frame_0001 of the POV-Ray set: d = 1.2230 m, beta = -7.433 deg (its ground_truth.csv), camera
# 0.12 m ahead of and 0.30 m above the reference point, sphere (R = 0.05 m) 0.45 m above its own.
"$work/examples/sphere_on_image" "$pov/frame_0001.png" "$pov/camera.xml" "$work/overlay.png" 0.05 0.12 0.30 0.45 \
  > "$work/sphere.log" || { cat "$work/sphere.log"; fail "sphere_on_image found no sphere"; }
[ -s "$work/overlay.png" ] || fail "sphere_on_image wrote no overlay"
cat "$work/sphere.log"
awk '{ for (k = 1; k <= NF; ++k) { if ($k == "d") d = $(k + 2); if ($k == "beta") b = $(k + 2) } }
     END { e = d / 1.222997447 - 1; if (e < 0) e = -e; f = b + 7.43271; if (f < 0) f = -f;
           if (e > 0.03 || f > 0.2) { print "sphere_on_image is off the ground truth"; exit 1 } }' "$work/sphere.log" ||
  fail "sphere_on_image's measurement"

version=$(sed -n 's/.*kVersion = "\(.*\)";/\1/p' "$prefix/include/platoon/version.hpp")
for app in platoon-sim platoon-track platoon-calibrate platoon-accuracy; do
  [ "$("$prefix/bin/$app" --version)" = "$app $version" ] || fail "$app --version printed '$("$prefix/bin/$app" --version)'"
done
sim=$prefix/bin/platoon-sim
(cd "$work/elsewhere" && env -u PLATOON_DATA_DIR "$sim" --duration 1 --no-plots -o out > "$work/sim.log" 2>&1) ||
  { cat "$work/sim.log"; fail "the installed platoon-sim, run from another directory"; }
grep -q "\"scenario_file\": \"$prefix/share/platoon/data/scenarios/paper.yaml\"" "$work/elsewhere/out/summary.json" ||
  fail "the installed platoon-sim did not run the installed paper scenario"
grep -q '"platoon_version"' "$work/elsewhere/out/summary.json" || fail "summary.json has no platoon_version"
# Through images of the room: the textures the scenario names come from the installed data too.
(cd "$work/elsewhere" && env -u PLATOON_DATA_DIR "$sim" --sensor image --duration 0.2 --no-plots -o out-image > "$work/sim.log" 2>&1) ||
  { cat "$work/sim.log"; fail "the installed platoon-sim through images, run from another directory"; }
grep -q '"frames_marker_lost": 0' "$work/elsewhere/out-image/summary.json" || fail "the installed image loop lost its marker"
echo "installed apps: --version $version; platoon-sim ran $prefix/share/platoon/data/scenarios/paper.yaml from another directory, ideal and through images"
