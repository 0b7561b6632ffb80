#!/usr/bin/env bash
# The test command: installs what is missing, builds, runs every test (gtests, Python unit
# tests, rostest integration tests) and fails when any test fails.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
"$here/install_deps.sh"
"$here/build.sh"
. "$here/env.sh"
cd "$REPO_ROOT/catkin_ws"
rm -rf build/test_results
jobs="${MAPNBV_JOBS:-$(nproc)}"
# run_tests exits 0 even when tests fail: catkin_test_results is the gate.
catkin_make run_tests -j"$jobs" -DPYTHON_EXECUTABLE=/usr/bin/python3 > "$REPO_ROOT/.ros_home/run_tests.log" 2>&1 || {
  tail -50 "$REPO_ROOT/.ros_home/run_tests.log"; echo "run_tests: build of tests failed"; exit 1; }
grep -E "^\[ *(RUN|  OK|  FAILED|  PASSED) |^\[ROSTEST\]|^SUMMARY|^ \* RESULT|^ \* TESTS|^ \* ERRORS|^ \* FAILURES" \
  "$REPO_ROOT/.ros_home/run_tests.log" | grep -vE "^\[ RUN" | tail -200 || true
python3 "$here/summarize_tests.py" build/test_results
