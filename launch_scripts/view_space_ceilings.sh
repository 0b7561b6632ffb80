#!/usr/bin/env bash
# Oracle ceilings of every view space (mapnbv_view_space_ceiling) for the objects of a finished
# benchmark (read from RESULTS_DIR/experiment.yaml), into RESULTS_DIR/ceilings.csv: the coverage
# each view space can reach at all, and its greedy cover curve, in the experiment's scene (its
# camera and obstacles; `scene:` of experiment.yaml, relative to config/). Usage:
#   view_space_ceilings.sh RESULTS_DIR [VIEW_SPACES]   (default: the tool's list)
#   view_space_ceilings.sh results/benchmark_hard paper,standoff,frontier_sphere
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
. "$here/usage.sh"
mapnbv_help "$0" "$@"
for a in "$@"; do case "$a" in -*) mapnbv_reject "$0" "unknown option '$a'" ;; esac; done
[ "$#" -ge 1 ] && [ "$#" -le 2 ] || mapnbv_reject "$0" "expected RESULTS_DIR [VIEW_SPACES]"
. "$here/env.sh"
out="${1:?usage: view_space_ceilings.sh RESULTS_DIR [VIEW_SPACES]}"
spaces=()
[ "$#" -eq 2 ] && spaces=(--view-spaces "$2")
[ -f "$out/experiment.yaml" ] || mapnbv_reject "$0" "$out/experiment.yaml not found (RESULTS_DIR: a finished benchmark's folder)"
bin="$REPO_ROOT/catkin_ws/devel/lib/mapnbv_core/mapnbv_view_space_ceiling"
objects="$(mktemp)"
one="$(mktemp)"
trap 'rm -f "$objects" "$one"' EXIT
scene="$(/usr/bin/python3 - "$out/experiment.yaml" "$REPO_ROOT/config" <<'PY'
import os, sys, yaml
s = yaml.safe_load(open(sys.argv[1])).get("scene", "default_scene.yaml")
print(s if os.path.isabs(s) else os.path.join(sys.argv[2], s))
PY
)"
[ -f "$scene" ] || { echo "view_space_ceilings: scene $scene (experiment.yaml's scene:) not found" >&2; exit 1; }
/usr/bin/python3 - "$out/experiment.yaml" > "$objects" <<'PY'
import sys, yaml
for o in yaml.safe_load(open(sys.argv[1]))["objects_resolved"]:
    print(o["mesh"], o["up_axis"], o["size"])
PY
first=1
while read -r mesh up size; do
  echo "ceiling: $mesh" >&2
  "$bin" --scene "$scene" --mesh "$mesh" --up-axis "$up" --size "$size" "${spaces[@]}" --csv "$one" > /dev/null
  if [ "$first" -eq 1 ]; then cat "$one"; first=0; else tail -n +2 "$one"; fi
done < "$objects" > "$out/ceilings.csv"
echo "wrote $out/ceilings.csv"
