#!/usr/bin/env bash
# Installs missing dependencies, builds (with tests) and runs the whole suite with ctest.
#   scripts/test.sh                       Release build in build/
#   PLATOON_SANITIZE=ON scripts/test.sh   clang AddressSanitizer + UBSan build in build-asan/, which
#                                         also builds the fuzz targets and replays their corpora
# It prints how long the build and the tests took.
set -euo pipefail
source "$(dirname "$0")/common.sh"
"$root/scripts/install-deps.sh"

# The accuracy targets on the POV-Ray set are not all met (docs/perception.md "Independent
# validation"): they run with `ctest -L targets`, and the suite's guard holds the measured level.
exclude=targets
start=$SECONDS
if [ "${PLATOON_SANITIZE:-OFF}" = "ON" ]; then
  # The closed loops through images (label image_loop) take some 15 minutes each there, and the
  # platoon over ROS (label ros, five processes) several: they run in the Release build; their parts
  # (renderer, trackers, simulation, message conversions) run here in their own tests. So do the
  # tests that run again, over many frames, code that shorter tests run here (label long). The
  # installed package (label install) is the Release build's: its consumers are not sanitized.
  exclude="targets|image_loop|ros|install|long"
  dir="$sanitized_dir"
  build "$dir" "${sanitized_options[@]}"
else
  dir="$root/build"
  # PLATOON_ROS=ON: install-deps.sh installed ROS, so a ROS that is not found is an error, not
  # a suite without its ROS tests.
  build "$dir" -DCMAKE_BUILD_TYPE=Release -DPLATOON_BUILD_TESTS=ON -DPLATOON_BUILD_BENCHMARKS=ON -DPLATOON_ROS=ON
fi
built=$SECONDS
cd "$dir"
status=0
ctest --output-on-failure -j "$jobs" -LE "$exclude" || status=$?
echo "test.sh: $(basename "$dir"): build $((built - start)) s, tests $((SECONDS - built)) s"
exit "$status"
