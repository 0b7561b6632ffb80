# When MAP-NBV plans on the fallback prediction (issue 15 item 6: distance at 4 and 6 robots):
# every variant names its keys, so the comparison does not move with config/planner.yaml. The
# development objects at 2, 4 and 6 robots; the default is chosen from these (development objects
# only). Results: results/benchmark/ANALYSIS.md ("When the fallback flies").
#   mapnbv_evaluate --experiment config/benchmark_fallback.yaml [--team-sizes 4] [--seeds 1,2,3]
title: "Fallback: after the claims, for negligible gains, or only where the prediction fails"
scene: default_scene.yaml
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_fallback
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
  - type: map_nbv             # the default before 2026-12-20: negligible gains and claims too
    name: fb_negligible_and_claims
    fallback: far_side
    fallback_min_gain: 0.01
    fallback_after_claims: true
  - type: map_nbv             # negligible gains, not the claims
    name: fb_negligible
    fallback: far_side
    fallback_min_gain: 0.01
    fallback_after_claims: false
  - type: map_nbv             # the default: only where the prediction fails before the claims
    name: fb_prediction_fails
    fallback: far_side
    fallback_min_gain: 0.0
    fallback_after_claims: false
  - type: map_nbv             # no fallback
    name: fb_none
    fallback: none
  - type: centralized_optimal # the reference for distance
    assignment_time_budget: 60.0
  - type: frontier            # the baseline (as config/benchmark.yaml)
    frontier:
      region_margin: 2.0
      sphere_radius_factor: 1.5
      azimuth_step_deg: 30.0
      elevations_deg: [-15.0, 0.0, 15.0]
      ray_subsample: 16
team_sizes: [2, 4, 6]
seeds: [1]
