#!/usr/bin/env bash
# Runs every rostest and command-line scenario (tests/<name>/) N times, one at a time, and prints
# pass counts per scenario; a run that leaves any process behind fails. Usage:
#   stress_tests.sh N [--load [--load-command CMD]] [--timeout S] [scenario...]   (--list: the names)
# --load keeps every core busy with a background load meanwhile: one busy loop per core, or CMD. Builds first (with the tests);
# one log per run in .ros_home/stress/. Exit status 1 if any run failed.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/usage.sh"
mapnbv_help "$0" "$@"
"$here/install_deps.sh" > /dev/null
"$here/build.sh" > /dev/null
. "$here/env.sh"
(cd "$REPO_ROOT/catkin_ws" && catkin_make tests -DPYTHON_EXECUTABLE=/usr/bin/python3 > "$ROS_HOME/stress_build.log" 2>&1) || {
  tail -30 "$ROS_HOME/stress_build.log"; echo "stress_tests: building the tests failed"; exit 1; }
exec /usr/bin/python3 "$here/stress_tests.py" "$@"
