#!/usr/bin/env bash
# The demo of docs/ros.md as roslaunch runs it: ros/launch/platoon_sim.launch (the self-including
# followers.launch, the nodes found through the build tree's package.xml), free running in real
# time, 2 followers for 4 s, on a master of its own on a free port. Checks the simulator's results:
# every step logged, no funnel violation, collision, connectivity break or NaN command.
#   launch_smoke_test.sh BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
build=$1 src=$2 work=$3
rm -rf "$work"
mkdir -p "$work"
port=$(/usr/bin/python3 -c 'import socket; s = socket.socket(); s.bind(("localhost", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://localhost:$port" ROS_HOSTNAME=localhost ROS_HOME="$work/home" ROS_LOG_DIR="$work/log"
export ROS_PACKAGE_PATH="$build/ros"
status=0
roslaunch -p "$port" "$src/ros/launch/platoon_sim.launch" followers:=2 duration:=4 output:="$work/results" \
  > "$work/launch.log" 2>&1 || status=$?
summary="$work/results/summary.json"
if [ ! -f "$summary" ]; then
  echo "launch_smoke_test: no $summary (roslaunch exit $status); the launch log's end:" >&2
  tail -n 30 "$work/launch.log" >&2
  exit 1
fi
/usr/bin/python3 - "$summary" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(f"roslaunch: {s['followers']} followers, {s['duration_s']} s free running, real-time factor "
      f"{s['real_time_factor']:.3f}; {s['steps']} steps, frames lost {s['frames_marker_lost']} of {s['follower_steps']}; "
      f"funnel violations {s['funnel_violations']}, collisions {s['collisions']}, "
      f"connectivity breaks {s['connectivity_breaks']}, nan commands {s['nan_commands']}")
bad = [k for k in ("funnel_violations", "collisions", "connectivity_breaks", "nan_commands") if s[k] != 0]
if s["steps"] != 120 or s["follower_steps"] != 240:
    bad.append(f"{s['steps']} steps and {s['follower_steps']} follower steps, expected 120 and 240")
for b in bad:
    print("FAILED: " + b, file=sys.stderr)
sys.exit(1 if bad else 0)
PY
