# The prediction in missions (issue 14): MAP-NBV's default with the completion network, the same
# without the cut-off continuation (planning/continuation.h), and the oracle (the ground truth as
# the prediction), on the standard benchmark's 20 objects and scene, 3 seeds. Issue 14's mission
# targets: round-0 coverage at 2 robots within 0.03 of the oracle's, no mission below 0.6 where
# the oracle passes 0.8. results/benchmark_prediction holds the run and its REPORT.md.
#   mapnbv_evaluate --experiment config/benchmark_prediction.yaml [--team-sizes 2]
title: "MAP-NBV: the completion network against the ground truth as the prediction"
scene: default_scene.yaml
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_prediction
jobs: 2
motion_mode: fly
comm_range: 0.0
objects:
  - manifest: ../data/procedural/manifest.yaml   # generate_objects.py --per-class 40 --seed 1
    source: procedural
    per_class: 2
    size: 20.0
  - manifest: ../data/flightgear/manifest.yaml   # fetch_flightgear.py
    source: flightgear
    per_class: 2
    size: 20.0
strategies:
  - type: map_nbv                 # the default (config/planner.yaml): network, cut-off continuation
  - type: map_nbv                 # the same, planning on the prediction's own extent
    name: map_nbv_no_continuation
    continuation_of_height: 0.0
  - type: oracle                  # ground truth as the prediction (upper bound)
team_sizes: [2, 4, 6]
seeds: [1, 2, 3]
