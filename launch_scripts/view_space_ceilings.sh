#!/usr/bin/env bash
# Oracle ceilings of every view space (mapnbv_view_space_ceiling) for the objects of a finished
# benchmark (read from RESULTS_DIR/experiment.yaml), into RESULTS_DIR/ceilings.csv: the coverage
# each view space can reach at all, and its greedy cover curve. Usage:
#   view_space_ceilings.sh results/benchmark_view_spaces
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/usage.sh"
mapnbv_help "$0" "$@"
for a in "$@"; do case "$a" in -*) mapnbv_reject "$0" "unknown option '$a'" ;; esac; done
[ "$#" -eq 1 ] || mapnbv_reject "$0" "expected one RESULTS_DIR"
. "$here/env.sh"
out="${1:?usage: view_space_ceilings.sh RESULTS_DIR}"
bin="$REPO_ROOT/catkin_ws/devel/lib/mapnbv_core/mapnbv_view_space_ceiling"
objects="$(mktemp)"
one="$(mktemp)"
trap 'rm -f "$objects" "$one"' EXIT
/usr/bin/python3 - "$out/experiment.yaml" > "$objects" <<'PY'
import sys, yaml
for o in yaml.safe_load(open(sys.argv[1]))["objects_resolved"]:
    print(o["mesh"], o["up_axis"], o["size"])
PY
first=1
while read -r mesh up size; do
  echo "ceiling: $mesh" >&2
  "$bin" --mesh "$mesh" --up-axis "$up" --size "$size" --csv "$one" > /dev/null
  if [ "$first" -eq 1 ]; then cat "$one"; first=0; else tail -n +2 "$one"; fi
done < "$objects" > "$out/ceilings.csv"
echo "wrote $out/ceilings.csv"
