# Which visibility method MAP-NBV plans with (issue 16: the planning step's time against mission
# quality): the default's view space and settings, visibility by hpr (the default, the paper's),
# surfels and voxel surfels, and the z-buffer; every variant names its keys, so the comparison
# does not move with config/planner.yaml. The development objects at 2, 4 and 6 robots.
#   mapnbv_evaluate --experiment config/benchmark_visibility.yaml [--team-sizes 2] [--seeds 1,2,3]
title: "Visibility: HPR, surfels, voxel surfels and the z-buffer in MAP-NBV missions"
scene: default_scene.yaml
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_visibility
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
    name: vis_hpr
    visibility: {type: hpr, hpr_radius_exponent: 1.5}
  - type: map_nbv
    name: vis_surfels
    visibility: {type: surfels, surfel_radius_scale: 0.9, surfel_neighbours: 6}
  - type: map_nbv
    name: vis_voxel_surfels
    visibility: {type: voxel_surfels, voxel_surfel_radius: 1.0}
  - type: map_nbv
    name: vis_zbuffer
    visibility: {type: zbuffer, zbuffer_scale: 0.25}
team_sizes: [2, 4, 6]
seeds: [1]
