# The default profile (config/planner.yaml: pitched_cap, tau 0.95) against the frontier baseline
# on its pitched view sphere with upper rings, at 4 and 6 robots (issue 15 item 6; 2 robots are
# config/benchmark_stop.yaml's pc_tau95 and frontier_pitched_cap). Development objects only.
#   mapnbv_evaluate --experiment config/benchmark_default.yaml [--team-sizes 2,4,6] [--seeds 1,2,3]
title: "The default profile against frontier at 4 and 6 robots"
scene: default_scene.yaml
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_default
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
  - type: map_nbv             # the default profile
  - type: frontier
    name: frontier_pitched_cap
    frontier: {pitch_to_centre: true, elevations_deg: [-15.0, 0.0, 15.0, 45.0, 70.0]}
team_sizes: [4, 6]
seeds: [1]
