# View spaces (issue 8): MAP-NBV and the frontier baseline on the paper's yaw-only rings against
# pitched rings with a cap above the object and shape-following (ellipse) rings with the cap.
# The standard benchmark's 20 objects x 5 strategy variants x 2, 4 and 6 robots (300 missions,
# about 30 minutes on 2 cores):  mapnbv_evaluate --experiment config/benchmark_view_spaces.yaml
# (--per-class 1: 10 objects in half the time).
# The ceiling of each view space (ground truth as the prediction): mapnbv_view_space_ceiling.
title: "View spaces: the paper's yaw-only rings against pitched, capped and shape-following ones"
scene: default_scene.yaml     # camera, ground, team start, motion, ground truth; target per object
config_dir: .                 # the nodes' YAML (segmentation, fusion, prediction, planner)
model: ../models_onnx/completion.onnx
output: ../results/benchmark_view_spaces
jobs: 2                       # missions at a time (each a process)
motion_mode: fly              # the AirSim setup: path lengths through the OctoMap
comm_range: 0.0
objects:
  # Two objects of each class from each source (20 objects), as config/benchmark.yaml.
  - manifest: ../data/procedural/manifest.yaml   # generate_objects.py --per-class 40 --seed 1
    source: procedural
    per_class: 2
    size: 20.0                # longest side scaled to 20 m
  - manifest: ../data/flightgear/manifest.yaml   # fetch_flightgear.py
    source: flightgear
    per_class: 2
    size: 20.0
strategies:
  - type: map_nbv
    name: map_nbv_paper
    view_space: {type: paper}        # the paper's rings (the default's view space is pitched_cap since 223045b)
  - type: map_nbv
    name: map_nbv_pitched_cap
    view_space: {type: pitched_cap, ground_height: 0.0, min_height: 0.5, safety_distance: 1.0, obstacle_clearance: 1.0}
  - type: map_nbv
    name: map_nbv_ellipse_cap
    view_space: {type: ellipse_cap, ground_height: 0.0, min_height: 0.5, safety_distance: 1.0, obstacle_clearance: 1.0}
  - type: frontier
    name: frontier_paper
  - type: frontier
    name: frontier_pitched_cap       # its view sphere with pitched views and two upper rings
    frontier: {pitch_to_centre: true, elevations_deg: [-15.0, 0.0, 15.0, 45.0, 70.0]}
team_sizes: [2, 4, 6]
seeds: [1]
