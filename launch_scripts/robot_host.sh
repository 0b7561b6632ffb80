#!/usr/bin/env bash
# One robot's nodes on this host (its nodelet manager with depth segmentation, fusion,
# prediction and the MAP-NBV planner), in a process group of their own, talking to the team's
# ROS master over the network as a separate machine does. Usage:
#   ROS_MASTER_URI=http://10.0.0.1:11311 ROS_IP=10.0.0.11 robot_host.sh [--real] ID [launch args...]
# e.g. robot_host.sh 1 object_size:=20 state_dir:=/var/lib/mapnbv
# --real: a real robot (real_robot.launch: the robot interface between MAP-NBV, the flight stack
# and the depth camera; see the README's topic API), else a simulated one (robot.launch).
# ROS_IP must be this host's address that the master and the other robots reach (ROS_HOSTNAME
# instead if names resolve everywhere). The base station (simulation: simulator and relay, plus
# the mission monitor) runs elsewhere with robots:=false:
#   roslaunch mapnbv_ros main_job.launch robots:=false num_robots:=2 results_dir:=/tmp/out
# Stop the robot with SIGINT or SIGTERM to this script's process group.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/usage.sh"
mapnbv_help "$0" "$@"
launch=robot.launch
if [ "${1:-}" = "--real" ]; then launch=real_robot.launch; shift; fi
[ "$#" -ge 1 ] || mapnbv_reject "$0" "missing the robot ID"
id="$1"
shift
case "$id" in (*[!0-9]*|'') mapnbv_reject "$0" "ID must be a robot id (0, 1, ...), got '$id'";; esac
for a in "$@"; do
  case "$a" in *:=*) ;; *) mapnbv_reject "$0" "unexpected argument '$a' (expected roslaunch arguments name:=value)" ;; esac
done
if [ -z "${ROS_MASTER_URI:-}" ]; then
  echo "robot_host.sh: ROS_MASTER_URI is not set (expected http://MASTER_HOST:PORT)" >&2; exit 2
fi
if [ -z "${ROS_IP:-}" ] && [ -z "${ROS_HOSTNAME:-}" ]; then
  echo "robot_host.sh: set ROS_IP (this host's address as the others reach it) or ROS_HOSTNAME" >&2; exit 2
fi
. "$here/env.sh"
# roslaunch --wait: the base station may come up later; it sets /use_sim_time in simulation.
# Line-buffered output (stdbuf reaches the nodes through the environment): the robot's log is
# live and complete even when a crash or SIGKILL ends it.
exec stdbuf -oL -eL roslaunch --wait mapnbv_ros "$launch" id:="$id" "$@"
