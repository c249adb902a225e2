#!/usr/bin/env bash
# A simulated platoon over ROS 1 in real time: installs missing dependencies (ROS included), builds
# (Release, with the ROS nodes), then launches the simulator node and one platoon_follower per
# vehicle (ros/launch/platoon_sim.launch). roslaunch starts a master on localhost:11311 unless one
# is running there. In another terminal, watch a follower's commands:
#   rostopic hz /robot1/cmd_vel
#   scripts/ros_demo.sh [roslaunch args]   e.g. followers:=5 duration:=60 lockstep:=true scene:=room
# Results (log.csv, summary.json, as platoon-sim writes them) go to results/ros-platoon/.
set -euo pipefail
source "$(dirname "$0")/common.sh"
"$root/scripts/install-deps.sh"
build "$root/build" -DCMAKE_BUILD_TYPE=Release -DPLATOON_ROS=ON
export ROS_PACKAGE_PATH="$root/build/ros${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
echo "ros_demo: launching; in another terminal: rostopic hz /robot1/cmd_vel"
exec roslaunch "$root/ros/launch/platoon_sim.launch" output:="$root/results/ros-platoon" "$@"
