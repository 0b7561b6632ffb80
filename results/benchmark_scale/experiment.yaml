# as run by mapnbv_evaluate (objects resolved)
title: "MAP-NBV at scale: 250-300 m objects, teams of 8-32, 40 m range"
scene: large_scene.yaml
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_scale
jobs: 1
motion_mode: fly
comm_range: 40.0
objects:
  - manifest: ../data/procedural/manifest.yaml
    source: procedural
    class: watercraft
    per_class: 1
    size: 300.0
  - manifest: ../data/procedural/manifest.yaml
    source: procedural
    class: tower
    per_class: 1
    size: 250.0
strategies:
  - type: map_nbv
    name: map_nbv_standoff
    profile: large_objects
    view_space: {type: standoff, standoff_of_d_max: 0.6, standoff_of_range: 0.5, overlap: 0.3, extent_percentile: 0.98, min_height: -1.0e9, safety_distance: 0.0, obstacle_clearance: 0.0}
  - type: map_nbv
    name: map_nbv_contour
    profile: large_objects
    view_space: {type: standoff_contour, standoff_of_d_max: 0.6, standoff_of_range: 0.5, overlap: 0.3, extent_percentile: 0.98, min_height: -1.0e9, safety_distance: 0.0, obstacle_clearance: 0.0}
team_sizes: [8, 16, 32]
seeds: [1, 2, 3]
objects_resolved:
  - id: watercraft_000
    class: watercraft
    source: procedural
    mesh: /tmp/cc1/data/procedural/watercraft_000.obj
    up_axis: z
    size: 300
    scale: 1
  - id: tower_000
    class: tower
    source: procedural
    mesh: /tmp/cc1/data/procedural/tower_000.obj
    up_axis: z
    size: 250
    scale: 1
commit: 5faa6a6034d0
