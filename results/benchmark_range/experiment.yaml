# as run by mapnbv_evaluate (objects resolved)
title: MAP-NBV vs central greedy with a 20 m communication range
scene: default_scene.yaml
config_dir: .
model: ../models_onnx/completion.onnx
output: ../results/benchmark_range
jobs: 2
motion_mode: fly
comm_range: 20.0
objects:
  - manifest: ../data/procedural/manifest.yaml
    source: procedural
    per_class: 1
    size: 20.0
  - manifest: ../data/flightgear/manifest.yaml
    source: flightgear
    per_class: 1
    size: 20.0
strategies:
  - type: map_nbv
  - type: centralized_greedy
team_sizes: [4, 6]
seeds: [1]
objects_resolved:
  - id: airplane_000
    class: airplane
    source: procedural
    mesh: /tmp/ccA/data/procedural/airplane_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: rocket_000
    class: rocket
    source: procedural
    mesh: /tmp/ccA/data/procedural/rocket_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: tower_000
    class: tower
    source: procedural
    mesh: /tmp/ccA/data/procedural/tower_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: train_000
    class: train
    source: procedural
    mesh: /tmp/ccA/data/procedural/train_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: watercraft_000
    class: watercraft
    source: procedural
    mesh: /tmp/ccA/data/procedural/watercraft_000.obj
    up_axis: z
    size: 20
    scale: 1
  - id: fg_airplane_a320
    class: airplane
    source: flightgear
    mesh: /tmp/ccA/data/flightgear/airplane/fg_airplane_a320.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_rocket_rocket
    class: rocket
    source: flightgear
    mesh: /tmp/ccA/data/flightgear/rocket/fg_rocket_rocket.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_tower_coolingtower
    class: tower
    source: flightgear
    mesh: /tmp/ccA/data/flightgear/tower/fg_tower_coolingtower.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_train_locomotive_a4
    class: train
    source: flightgear
    mesh: /tmp/ccA/data/flightgear/train/fg_train_locomotive_a4.ac
    up_axis: y
    size: 20
    scale: 1
  - id: fg_watercraft_trawler
    class: watercraft
    source: flightgear
    mesh: /tmp/ccA/data/flightgear/watercraft/fg_watercraft_trawler.ac
    up_axis: y
    size: 20
    scale: 1
commit: 8a2bfbff95de
