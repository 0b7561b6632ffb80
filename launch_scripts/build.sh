#!/usr/bin/env bash
# Builds the catkin workspace (Release). Usage: build.sh [extra catkin_make args]
set -euo pipefail
. "$(cd "$(dirname "$0")" && pwd)/env.sh"
cd "$REPO_ROOT/catkin_ws"
# Without this folder catkin caches an empty PYTHONPATH and Python tests cannot import messages.
mkdir -p devel/lib/python3/dist-packages
jobs="${MAPNBV_JOBS:-$(nproc)}"
catkin_make -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 -j"$jobs" "$@"
