# Harder standard scenarios (issue 15): a 25 m depth camera with noise, 60 m airliners and
# 150 m ships (FlightGear models: catkin_ws/src/mapnbv_objects/scripts/fetch_flightgear.py) and 40 m towers (procedural),
# walls and trees around each object (hard_scene.yaml), teams of 4 and 8 with a 30 m
# communication range. MAP-NBV as the paper places its views (rings at 1.2-1.5 d_max, beyond a
# 25 m camera for all but the smallest objects), with views tiled within the camera's range
# (profile large_objects) and on the contour at that stand-off from the surface (standoff_contour),
# frontier and random views.
#   mapnbv_evaluate --experiment config/benchmark_hard.yaml
#   /usr/bin/python3 catkin_ws/src/mapnbv_evaluation/scripts/make_report.py results/benchmark_hard
title: "Harder scenarios: 25 m camera, 40-150 m objects, walls and trees, 30 m range"
scene: hard_scene.yaml
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_hard
jobs: 2
motion_mode: fly
comm_range: 30.0
objects:
  - manifest: ../data/flightgear/manifest.yaml
    source: flightgear
    class: airplane
    per_class: 2
    size: 60.0
  - manifest: ../data/flightgear/manifest.yaml
    source: flightgear
    class: watercraft
    per_class: 2
    size: 150.0
  - manifest: ../data/procedural/manifest.yaml
    source: procedural
    class: tower
    per_class: 2
    size: 40.0
strategies:
  - type: map_nbv
    name: map_nbv_standoff
    profile: large_objects
    view_space: {type: standoff, standoff_of_d_max: 0.6, standoff_of_range: 0.5, overlap: 0.3,
                 extent_percentile: 0.98, min_height: -1.0e9, safety_distance: 0.0, obstacle_clearance: 0.0}
  - type: map_nbv                 # the same, each band's views at the stand-off from its nearest surface
    name: map_nbv_contour
    profile: large_objects
    view_space: {type: standoff_contour, standoff_of_d_max: 0.6, standoff_of_range: 0.5, overlap: 0.3,
                 extent_percentile: 0.98, min_height: -1.0e9, safety_distance: 0.0, obstacle_clearance: 0.0}
  - type: map_nbv
  - type: frontier
  - type: random
team_sizes: [4, 8]
seeds: [1, 2, 3]
