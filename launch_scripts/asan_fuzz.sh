#!/usr/bin/env bash
# The fuzz test of the nodelets (mapnbv_ros test/test_fuzz_nodelets.cc) under AddressSanitizer:
# builds mapnbv_msgs, mapnbv_core and mapnbv_ros with -fsanitize=address into a separate build
# and devel space (catkin_ws/build_asan, catkin_ws/devel_asan; the Release build is untouched),
# then runs the rostest against that devel space. Any invalid memory access aborts the test.
# Called by run_tests.sh (results under $ROS_TEST_RESULTS_DIR when set); about 6 minutes on 2
# cores the first time.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/usage.sh"
mapnbv_no_args "$0" "$@"
REPO_ROOT="$(cd "$here/.." && pwd)"
export PATH="/usr/bin:/bin:$PATH"
export ROS_HOME="${ROS_HOME:-$REPO_ROOT/.ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"
mkdir -p "$ROS_HOME"
# Only Debian's ROS and the asan devel space: nothing of the Release devel space may be found.
unset CMAKE_PREFIX_PATH ROS_PACKAGE_PATH LD_LIBRARY_PATH PYTHONPATH PKG_CONFIG_PATH ROSLISP_PACKAGE_DIRECTORIES
set +u
for f in /etc/catkin/profile.d/*.sh; do [ -f "$f" ] && . "$f"; done
set -u
cd "$REPO_ROOT/catkin_ws"
mkdir -p devel_asan/lib/python3/dist-packages
jobs="${MAPNBV_JOBS:-$(nproc)}"
log="$ROS_HOME/asan_build.log"
flags="-fsanitize=address -fno-omit-frame-pointer"
catkin_make --build build_asan -DCATKIN_DEVEL_PREFIX="$PWD/devel_asan" \
  -DCATKIN_WHITELIST_PACKAGES="mapnbv_msgs;mapnbv_core;mapnbv_ros" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" \
  -DCMAKE_SHARED_LINKER_FLAGS="$flags" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCATKIN_ENABLE_TESTING=ON \
  -j"$jobs" mapnbv_ros_nodelets test_fuzz_nodelets > "$log" 2>&1 || { tail -40 "$log"; echo "asan_fuzz: build failed"; exit 1; }
set +u
. devel_asan/setup.bash
set -u
# Leaks are not the point here (ROS and OpenCV keep singletons alive at exit); memory errors are.
export ASAN_OPTIONS="detect_leaks=0:abort_on_error=1:halt_on_error=1"
exec rostest mapnbv_ros fuzz_nodelets.test
