#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs a simulated 2-robot reconstruction of
# the shipped default object; writes results/main_job/ (report, metrics CSV, clouds).
# Usage: main_job.sh [roslaunch args, e.g. num_robots:=3 motion_mode:=teleport seed:=4]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
"$here/install_deps.sh"
"$here/build.sh" > /dev/null
. "$here/env.sh"
out="${MAPNBV_RESULTS:-$REPO_ROOT/results/main_job}"
rm -rf "$out"
mkdir -p "$out"
# Own ROS master on a free port, so the job never talks to another running ROS system.
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
export ROS_MASTER_URI="http://127.0.0.1:$port"
export ROS_IP=127.0.0.1
# roslaunch starts a master on that port and ends when the (required) mission node ends.
roslaunch -p "$port" mapnbv_ros main_job.launch results_dir:="$out" "$@" 2>&1 | tee "$out/log.txt"
[ -f "$out/summary.md" ] || { echo "main_job: mission did not finish (see $out/log.txt)"; exit 1; }
echo "main_job: report in $out/summary.md"
