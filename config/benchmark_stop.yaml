# What ends a mission (issue 15 items 2-3): the novelty stop's tau, and what the prediction says is
# worth a flight (planner.min_gain_ratio, refute_unseen: nbv_planner.h), on the pitched_cap view
# space, against the frontier baseline on its pitched view sphere. The development objects at 2
# robots; the default profile is chosen from these (development objects only).
#   mapnbv_evaluate --experiment config/benchmark_stop.yaml [--team-sizes 2,4] [--seeds 1,2,3]
title: "Stop rules: novelty tau, refuted phantoms and views not worth a flight"
scene: default_scene.yaml
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_stop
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
  - type: map_nbv
    name: pc_tau95
    view_space: {type: pitched_cap, ground_height: 0.0, min_height: 0.5, safety_distance: 1.0, obstacle_clearance: 1.0}
  - type: map_nbv
    name: pc_tau99
    tau: 0.99
    view_space: {type: pitched_cap, ground_height: 0.0, min_height: 0.5, safety_distance: 1.0, obstacle_clearance: 1.0}
  - type: map_nbv
    name: pc_tau99_refute
    tau: 0.99
    refute_unseen: true
    view_space: {type: pitched_cap, ground_height: 0.0, min_height: 0.5, safety_distance: 1.0, obstacle_clearance: 1.0}
  - type: map_nbv
    name: pc_tau99_refute_min01
    tau: 0.99
    refute_unseen: true
    min_gain_ratio: 0.01
    view_space: {type: pitched_cap, ground_height: 0.0, min_height: 0.5, safety_distance: 1.0, obstacle_clearance: 1.0}
  - type: map_nbv
    name: pc_tau99_refute_min02
    tau: 0.99
    refute_unseen: true
    min_gain_ratio: 0.02
    view_space: {type: pitched_cap, ground_height: 0.0, min_height: 0.5, safety_distance: 1.0, obstacle_clearance: 1.0}
  - type: frontier
    name: frontier_pitched_cap
    frontier: {pitch_to_centre: true, elevations_deg: [-15.0, 0.0, 15.0, 45.0, 70.0]}
team_sizes: [2]
seeds: [1]
