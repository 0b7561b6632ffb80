# Teams and objects that grow (issue 16): a 300 m ship and a 250 m tower (procedural, the
# development set's first of each class) with teams of 8, 16 and 32 and a 40 m communication
# range, views tiled within the cameras' range (profile large_objects; its view space on an
# ellipse outside the footprint, `standoff`, and on the contour, `standoff_contour`). Each mission's round
# time is in rounds.csv (decision_ms per robot; the round's is the slowest preparation plus the
# selections in ID order, as the ROS planners run it).
#   mapnbv_evaluate --experiment config/benchmark_scale.yaml
#   /usr/bin/python3 catkin_ws/src/mapnbv_evaluation/scripts/plot_scale.py results/benchmark_scale
title: "MAP-NBV at scale: 250-300 m objects, teams of 8-32, 40 m range"
scene: large_scene.yaml       # camera, ground, team start within range, motion; target per object
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_scale
jobs: 1                       # one mission at a time: both cores for its robots' decisions
motion_mode: fly
comm_range: 40.0
objects:
  - manifest: ../data/procedural/manifest.yaml   # generate_objects.py --per-class 40 --seed 1
    source: procedural
    class: watercraft
    per_class: 1
    size: 300.0
  - manifest: ../data/procedural/manifest.yaml
    source: procedural
    class: tower
    per_class: 1
    size: 250.0
strategies:                       # both view spaces named, whichever the profile has
  - type: map_nbv                 # views on an ellipse at the stand-off outside the footprint
    name: map_nbv_standoff
    profile: large_objects
    view_space: {type: standoff, standoff_of_d_max: 0.6, standoff_of_range: 0.5, overlap: 0.3,
                 extent_percentile: 0.98, min_height: -1.0e9, safety_distance: 0.0, obstacle_clearance: 0.0}
  - type: map_nbv                 # each band's views on its contour at the stand-off (benchmark_hard.yaml)
    name: map_nbv_contour
    profile: large_objects
    view_space: {type: standoff_contour, standoff_of_d_max: 0.6, standoff_of_range: 0.5, overlap: 0.3,
                 extent_percentile: 0.98, min_height: -1.0e9, safety_distance: 0.0, obstacle_clearance: 0.0}
team_sizes: [8, 16, 32]
seeds: [1, 2, 3]
