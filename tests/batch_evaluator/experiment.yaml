# A tiny benchmark for tests/batch_evaluator: two buildings from a mesh folder, two strategies,
# teams of 2, the small-camera scene of mission_two_robots.
title: "batch evaluator test"
scene: ../mission_two_robots/scene.yaml
config_dir: ../../config
output: /tmp/mapnbv_batch_evaluator_default
jobs: 2
motion_mode: teleport
objects:
  - folder: meshes
    up_axis: z
    size: 12.0
strategies:
  - type: map_nbv
  - type: frontier
  - type: io_ip
    name: independent
team_sizes: [2]
seeds: [1]
max_iterations: 4
