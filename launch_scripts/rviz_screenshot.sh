#!/usr/bin/env bash
# Screenshots of rviz itself without a display: rviz on the team's configuration in a virtual X
# server (Xvfb, Mesa llvmpipe), grabbed to PNG at chosen moments of a mission running on the ROS
# master in ROS_MASTER_URI (it waits for the master). Usage:
#   rviz_screenshot.sh --robots N --out DIR [--at round:0,round:1,stopped | time:S] [--scene FILE]
#       [--size 1280x900] [--settle 3] [--timeout 900]
# Writes DIR/rviz_<moment>.png (rviz_round_1.png, rviz_stopped.png, ...). The main job takes
# rviz_stopped.png for its report; by hand, next to a running mission:
#   ROS_MASTER_URI=http://127.0.0.1:11311 launch_scripts/rviz_screenshot.sh --robots 3 --out /tmp/shots --at round:1,stopped
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/usage.sh"
mapnbv_help "$0" "$@"
. "$here/env.sh"
exec /usr/bin/python3 "$REPO_ROOT/catkin_ws/src/mapnbv_ros/scripts/rviz_screenshot.py" "$@"
