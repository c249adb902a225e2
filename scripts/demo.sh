#!/usr/bin/env bash
# Installs missing dependencies, builds (Release) and runs the paper's closed-loop scenario.
#   scripts/demo.sh [extra platoon-sim options]     e.g. scripts/demo.sh --followers 3
set -euo pipefail
source "$(dirname "$0")/common.sh"
"$root/scripts/install-deps.sh"
build "$root/build" -DCMAKE_BUILD_TYPE=Release
out="$root/results/paper"
"$root/build/app/platoon-sim" "$root/data/scenarios/paper.yaml" -o "$out" --force "$@"
echo
echo "Results in $out/"
for f in log.csv summary.json scenario.yaml fig_distance_errors.png fig_heading_errors.png fig_distances.png fig_trajectories.png; do
  [ -e "$out/$f" ] && echo "  $out/$f"
done
