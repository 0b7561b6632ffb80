#!/usr/bin/env bash
# Builds the catkin workspace (Release). Usage: build.sh [extra catkin_make args]
set -euo pipefail
. "$(cd "$(dirname "$0")" && pwd)/usage.sh"
mapnbv_help "$0" "$@"
for a in "$@"; do  # catkin_make's own: -D definitions, -j, make targets
  case "$a" in --*) mapnbv_reject "$0" "unknown option '$a' (extra arguments go to catkin_make: -DNAME=VALUE, targets)" ;; esac
done
. "$(cd "$(dirname "$0")" && pwd)/env.sh"
cd "$REPO_ROOT/catkin_ws"
# Without this folder catkin caches an empty PYTHONPATH and Python tests cannot import messages.
mkdir -p devel/lib/python3/dist-packages
jobs="${MAPNBV_JOBS:-$(nproc)}"
catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$jobs" "$@"
