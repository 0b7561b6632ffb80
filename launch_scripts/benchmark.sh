#!/usr/bin/env bash
# The standard benchmark (issue 5): every team strategy on the developer object set at 2, 4 and 6
# robots, then REPORT.md with plots. Installs what is missing, builds, makes the object data if
# it is not there, and resumes an interrupted run (finished missions are skipped).
# About an hour on 2 cores (540 missions: 59 min, plus 3 for screenshots and ceilings). Usage:
#   benchmark.sh [mapnbv_evaluate args, e.g. --team-sizes 2 --strategies map_nbv,frontier --force]
#   MAPNBV_BENCHMARK_OUT=/tmp/b benchmark.sh --objects ~/meshes --up-axis y --size 30
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/usage.sh"
mapnbv_help "$0" "$@"  # the rest goes to mapnbv_evaluate, which rejects what it does not take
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
# Screenshots of a few missions: rerun with a trace (deterministic: same numbers) and render
# offline (OSMesa) into figures/screens/, which the report embeds. The reruns go to traces/, so
# the benchmark's own run files (and their timings and commit) stay as measured.
if [ "$#" -eq 0 ]; then
  "$bin" --experiment config/benchmark.yaml --out "$out/traces" --only airplane_000,fg_airplane_a320 \
    --strategies map_nbv,frontier --team-sizes 2,6 --trace --no-merge
  for trace in "$out"/traces/runs/*/*.trace; do
    [ -f "$trace/trace.yaml" ] || continue
    run="$(basename "$trace" .trace)"                       # map_nbv_n2_s1
    name="$(basename "$(dirname "$trace")")__${run%_n*}__$(echo "$run" | sed 's/.*_n\([0-9]*\)_s.*/\1/')_robots"
    "$REPO_ROOT/catkin_ws/devel/lib/mapnbv_viz/mapnbv_render_trace" "$trace" --out "$trace.shots" \
      --views iso,top --rounds 0,1,last > /dev/null
    mkdir -p "$out/figures/screens/$name"   # the report embeds these two (the rest stay in traces/runs/)
    cp "$trace.shots/strip_iso.png" "$trace.shots/paths_top.png" "$out/figures/screens/$name/"
  done
fi
# Oracle ceilings of the view spaces on these objects (about 6 s an object), which the report
# sets each strategy's coverage against; recomputed when the object set changed.
if [ ! -f "$out/ceilings.csv" ] || [ "$out/experiment.yaml" -nt "$out/ceilings.csv" ]; then
  "$here/view_space_ceilings.sh" "$out"
fi
notes=()
[ -f "$out/ANALYSIS.md" ] && notes=(--notes "$out/ANALYSIS.md")
/usr/bin/python3 catkin_ws/src/mapnbv_evaluation/scripts/make_report.py "$out" "${notes[@]}" \
  --command "bash launch_scripts/benchmark.sh $*"
echo "benchmark: report in $out/REPORT.md"
exit "$status"
