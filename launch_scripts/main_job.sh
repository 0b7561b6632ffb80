#!/usr/bin/env bash
# The main job: installs what is missing, builds, and runs a simulated 2-robot reconstruction of
# the shipped default object; writes results/main_job/ (report, metrics CSV, clouds).
# Usage: main_job.sh [roslaunch args, e.g. num_robots:=3 motion_mode:=teleport seed:=4]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/usage.sh"
mapnbv_help "$0" "$@"
for a in "$@"; do  # roslaunch arguments only (name:=value)
  case "$a" in *:=*) ;; *) mapnbv_reject "$0" "unexpected argument '$a' (expected roslaunch arguments name:=value)" ;; esac
done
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
robots=2
scene="$REPO_ROOT/config/default_scene.yaml"
for a in "$@"; do
  case "$a" in
    num_robots:=*) robots="${a#*:=}" ;;
    scene:=*) scene="${a#*:=}" ;;
  esac
done
# rviz itself, offscreen, at the end of the mission (Xvfb; it waits for the master).
mkdir -p "$out/screens"
bash "$here/rviz_screenshot.sh" --robots "$robots" --scene "$scene" --out "$out/screens" --at stopped \
  > "$out/screens/rviz_screenshot_log.txt" 2>&1 &
shot=$!
# roslaunch starts a master on that port and ends when the (required) mission node ends.
roslaunch -p "$port" mapnbv_ros main_job.launch results_dir:="$out" "$@" 2>&1 | tee "$out/log.txt"
# The grab follows the mission's end within seconds; a mission that failed brings no moment.
for _ in $(seq 60); do kill -0 "$shot" 2> /dev/null || break; sleep 0.5; done
kill "$shot" 2> /dev/null || true
rviz_ok=1
wait "$shot" || { rviz_ok=0; echo "main_job: no rviz screenshot (see $out/screens/rviz_screenshot_log.txt)"; }
[ -f "$out/summary.md" ] || { echo "main_job: mission did not finish (see $out/log.txt)"; exit 1; }

# Screenshots: the same mission (same seed and settings) through the batch runner, which makes
# the same decisions as the ROS pipeline (tests/ros_batch_agreement), saving its trace; then
# rendered offline (OSMesa, no display) and added to the report.
args=(--out "$out/batch/metrics.csv" --trace "$out/trace")
for a in "$@"; do
  case "$a" in
    num_robots:=*) args+=(--robots "${a#*:=}") ;;
    seed:=*) args+=(--seed "${a#*:=}") ;;
    motion_mode:=*) args+=(--mode "${a#*:=}") ;;
    comm_range:=*) args+=(--comm-range "${a#*:=}") ;;
    scene:=*) args+=(--scene "${a#*:=}") ;;
  esac
done
bin="$REPO_ROOT/catkin_ws/devel/lib"
mkdir -p "$out/batch"
"$bin/mapnbv_core/mapnbv_run_mission" "${args[@]}" > "$out/batch/log.txt" 2>&1 || {
  echo "main_job: the batch trace run failed (see $out/batch/log.txt)"; exit 1; }
"$bin/mapnbv_viz/mapnbv_render_trace" "$out/trace" --out "$out/screens" --views iso,top --rounds 0,1,last \
  --title "main job" > "$out/screens/log.txt" 2>&1 || {
  echo "main_job: rendering failed (see $out/screens/log.txt)"; exit 1; }
{
  echo
  echo "## Screenshots"
  echo
  echo "Rendered offline from the trace of the same mission (batch runner, same seed: it makes the"
  echo "same decisions as the ROS pipeline). Observations coloured by robot, the prediction in grey,"
  echo "candidate views coloured by information gain (grey: unreachable), chosen views bold."
  echo
  echo "![iteration strip](screens/strip_iso.png)"
  echo
  echo "![flight paths from above](screens/paths_top.png)"
  if [ "$rviz_ok" -eq 1 ]; then
    echo
    echo "rviz itself at the end of the mission (launch_scripts/rviz_screenshot.sh: rviz on the team's"
    echo "configuration in a virtual X server): each robot's fused cloud in its colour, the prediction"
    echo "in grey, the last round's candidate views and chosen views, the flown paths."
    echo
    echo "![rviz at the end of the mission](screens/rviz_stopped.png)"
  fi
} >> "$out/summary.md"
echo "main_job: report in $out/summary.md"
