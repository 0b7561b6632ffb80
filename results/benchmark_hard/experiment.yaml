# as run by mapnbv_evaluate (objects resolved)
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
    view_space: {type: standoff, standoff_of_d_max: 0.6, standoff_of_range: 0.5, overlap: 0.3, extent_percentile: 0.98, min_height: -1.0e9, safety_distance: 0.0, obstacle_clearance: 0.0}
  - type: map_nbv
    name: map_nbv_contour
    profile: large_objects
    view_space: {type: standoff_contour, standoff_of_d_max: 0.6, standoff_of_range: 0.5, overlap: 0.3, extent_percentile: 0.98, min_height: -1.0e9, safety_distance: 0.0, obstacle_clearance: 0.0}
  - type: map_nbv
  - type: frontier
  - type: random
team_sizes: [4, 8]
seeds: [1, 2, 3]
objects_resolved:
  - id: fg_airplane_a320
    class: airplane
    source: flightgear
    mesh: /tmp/ccA/data/flightgear/airplane/fg_airplane_a320.ac
    up_axis: y
    size: 60
    scale: 1
  - id: fg_airplane_b744
    class: airplane
    source: flightgear
    mesh: /tmp/ccA/data/flightgear/airplane/fg_airplane_b744.ac
    up_axis: y
    size: 60
    scale: 1
  - id: fg_watercraft_trawler
    class: watercraft
    source: flightgear
    mesh: /tmp/ccA/data/flightgear/watercraft/fg_watercraft_trawler.ac
    up_axis: y
    size: 150
    scale: 1
  - id: fg_watercraft_freighter
    class: watercraft
    source: flightgear
    mesh: /tmp/ccA/data/flightgear/watercraft/fg_watercraft_freighter.ac
    up_axis: y
    size: 150
    scale: 1
  - id: tower_000
    class: tower
    source: procedural
    mesh: /tmp/ccA/data/procedural/tower_000.obj
    up_axis: z
    size: 40
    scale: 1
  - id: tower_001
    class: tower
    source: procedural
    mesh: /tmp/ccA/data/procedural/tower_001.obj
    up_axis: z
    size: 40
    scale: 1
commit: dc30a350ce79
