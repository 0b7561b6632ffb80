# as run by mapnbv_evaluate (objects resolved)
title: "MAP-NBV: the completion network against the ground truth as the prediction"
scene: default_scene.yaml
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_prediction
jobs: 2
motion_mode: fly
comm_range: 0.0
objects:
  - manifest: ../data/procedural/manifest.yaml
    source: procedural
    per_class: 2
    size: 20.0
  - manifest: ../data/flightgear/manifest.yaml
    source: flightgear
    per_class: 2
    size: 20.0
strategies:
  - type: map_nbv
  - type: map_nbv
    name: map_nbv_no_continuation
    continuation_of_height: 0.0
  - type: oracle
team_sizes: [2, 4, 6]
seeds: [1, 2, 3]
objects_resolved:
  - id: airplane_000
    class: airplane
    source: procedural
    mesh: /work/main/data/procedural/airplane_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: airplane_001
    class: airplane
    source: procedural
    mesh: /work/main/data/procedural/airplane_001.obj
    up_axis: z
    size: 20
    scale: 1
  - id: rocket_000
    class: rocket
    source: procedural
    mesh: /work/main/data/procedural/rocket_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: rocket_001
    class: rocket
    source: procedural
    mesh: /work/main/data/procedural/rocket_001.obj
    up_axis: z
    size: 20
    scale: 1
  - id: tower_000
    class: tower
    source: procedural
    mesh: /work/main/data/procedural/tower_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: tower_001
    class: tower
    source: procedural
    mesh: /work/main/data/procedural/tower_001.obj
    up_axis: z
    size: 20
    scale: 1
  - id: train_000
    class: train
    source: procedural
    mesh: /work/main/data/procedural/train_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: train_001
    class: train
    source: procedural
    mesh: /work/main/data/procedural/train_001.obj
    up_axis: z
    size: 20
    scale: 1
  - id: watercraft_000
    class: watercraft
    source: procedural
    mesh: /work/main/data/procedural/watercraft_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: watercraft_001
    class: watercraft
    source: procedural
    mesh: /work/main/data/procedural/watercraft_001.obj
    up_axis: z
    size: 20
    scale: 1
  - id: fg_airplane_a320
    class: airplane
    source: flightgear
    mesh: /work/main/data/flightgear/airplane/fg_airplane_a320.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_airplane_b744
    class: airplane
    source: flightgear
    mesh: /work/main/data/flightgear/airplane/fg_airplane_b744.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_rocket_rocket
    class: rocket
    source: flightgear
    mesh: /work/main/data/flightgear/rocket/fg_rocket_rocket.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_rocket_spaceshuttle
    class: rocket
    source: flightgear
    mesh: /work/main/data/flightgear/rocket/fg_rocket_spaceshuttle.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_tower_coolingtower
    class: tower
    source: flightgear
    mesh: /work/main/data/flightgear/tower/fg_tower_coolingtower.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_tower_watertower
    class: tower
    source: flightgear
    mesh: /work/main/data/flightgear/tower/fg_tower_watertower.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_train_locomotive_a4
    class: train
    source: flightgear
    mesh: /work/main/data/flightgear/train/fg_train_locomotive_a4.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_train_tender_a4
    class: train
    source: flightgear
    mesh: /work/main/data/flightgear/train/fg_train_tender_a4.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_watercraft_trawler
    class: watercraft
    source: flightgear
    mesh: /work/main/data/flightgear/watercraft/fg_watercraft_trawler.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_watercraft_freighter
    class: watercraft
    source: flightgear
    mesh: /work/main/data/flightgear/watercraft/fg_watercraft_freighter.ac
    up_axis: y
    size: 20
    scale: 1
commit: 71f9e91f6c7f
