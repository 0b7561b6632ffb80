#!/usr/bin/env bash
# The standard benchmark (issue 5): every team strategy on the developer object set at 2, 4 and 6
# robots, then REPORT.md with plots. Installs what is missing, builds, makes the object data if
# it is not there, and resumes an interrupted run (finished missions are skipped).
# About an hour on 2 cores. Usage:
#   benchmark.sh [mapnbv_evaluate args, e.g. --team-sizes 2 --strategies map_nbv,frontier --force]
#   MAPNBV_BENCHMARK_OUT=/tmp/b benchmark.sh --objects ~/meshes --up-axis y --size 30
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
"$here/install_deps.sh"
"$here/build.sh" > /dev/null
. "$here/env.sh"
cd "$REPO_ROOT"
if [ ! -f data/procedural/manifest.yaml ]; then
  /usr/bin/python3 catkin_ws/src/mapnbv_objects/scripts/generate_objects.py --out data/procedural --per-class 40 --seed 1
fi
if [ ! -f data/flightgear/manifest.yaml ]; then
  /usr/bin/python3 catkin_ws/src/mapnbv_objects/scripts/fetch_flightgear.py
fi
out="${MAPNBV_BENCHMARK_OUT:-$REPO_ROOT/results/benchmark}"
bin="$REPO_ROOT/catkin_ws/devel/lib/mapnbv_core/mapnbv_evaluate"
status=0
"$bin" --experiment config/benchmark.yaml --out "$out" "$@" || status=$?
# status 3: some missions failed (listed above); the report covers the others.
[ "$status" -eq 0 ] || [ "$status" -eq 3 ] || exit "$status"
notes=()
[ -f "$out/ANALYSIS.md" ] && notes=(--notes "$out/ANALYSIS.md")
/usr/bin/python3 catkin_ws/src/mapnbv_evaluation/scripts/make_report.py "$out" "${notes[@]}" \
  --command "bash launch_scripts/benchmark.sh $*"
echo "benchmark: report in $out/REPORT.md"
exit "$status"
