#!/usr/bin/env bash
# The test command: installs what is missing, builds, runs every test (gtests, Python unit
# tests, rostest integration tests) and fails when any test fails.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/usage.sh"
mapnbv_no_args "$0" "$@"
"$here/install_deps.sh"
# Would a fresh machine have every package the code uses? (the shared checker, when present)
deps_check="$here/../../shared/tools/check_debian_deps.py"
if [ -f "$deps_check" ]; then
  (cd "$here/.." && /usr/bin/python3 "$deps_check") || { echo "run_tests: launch_scripts/debian_packages.txt misses packages (above)"; exit 1; }
fi
"$here/build.sh"
. "$here/env.sh"
# Everything the tests start carries this tag: whatever still carries it afterwards was left behind.
export MAPNBV_RUN_TAG="run_tests_$$_$(date +%s)"
cd "$REPO_ROOT/catkin_ws"
rm -rf build/test_results
jobs="${MAPNBV_JOBS:-$(nproc)}"
log="$REPO_ROOT/.ros_home/run_tests.log"
# Build the test binaries in parallel, then run the tests one at a time: missions running side
# by side would compete for the 2 cores and make timing-dependent results (timeouts) flaky.
catkin_make tests -j"$jobs" -DPYTHON_EXECUTABLE=/usr/bin/python3 > "$log" 2>&1 || {
  tail -50 "$log"; echo "run_tests: build of tests failed"; exit 1; }
# run_tests exits 0 even when tests fail: the JUnit results are the gate (summarize_tests.py).
catkin_make run_tests -j1 -DPYTHON_EXECUTABLE=/usr/bin/python3 >> "$log" 2>&1 || {
  tail -50 "$log"; echo "run_tests: running the tests failed"; exit 1; }
# The fuzz test again, under AddressSanitizer (its own build; results under test_results/asan).
asan_status=0
ROS_TEST_RESULTS_DIR="$PWD/build/test_results/asan" bash "$here/asan_fuzz.sh" >> "$log" 2>&1 || asan_status=$?
grep -E "^\[ *(RUN|  OK|  FAILED|  PASSED) |^\[ROSTEST\]|^SUMMARY|^ \* RESULT|^ \* TESTS|^ \* ERRORS|^ \* FAILURES" \
  "$log" | grep -vE "^\[ RUN" | tail -200 || true
if [ "$asan_status" -ne 0 ] && ! ls build/test_results/asan/*/*.xml > /dev/null 2>&1; then
  echo "run_tests: the AddressSanitizer fuzz run produced no results (build failed?): see $log"
  /usr/bin/python3 "$here/process_tags.py" "$MAPNBV_RUN_TAG" --kill || true
  python3 "$here/summarize_tests.py" build/test_results || true
  exit 1
fi
leftovers=0
/usr/bin/python3 "$here/process_tags.py" "$MAPNBV_RUN_TAG" --kill || leftovers=1
python3 "$here/summarize_tests.py" build/test_results
if [ "$leftovers" -ne 0 ]; then
  echo "run_tests: tests left the processes above running (killed now)"
  exit 1
fi
