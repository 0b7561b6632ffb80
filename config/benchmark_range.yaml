# Decentralized vs central coordination when range limits communication (issue 5, claim (e)):
# MAP-NBV robots share observations and claims only inside their communication subgraph; the
# central greedy's server reaches everyone. 10 objects x 2 strategies x 4 and 6 robots.
#   mapnbv_evaluate --experiment config/benchmark_range.yaml   (about 5 minutes on 2 cores)
title: "MAP-NBV vs central greedy with a 20 m communication range"
scene: default_scene.yaml     # camera, ground, team start, motion, ground truth; target per object
config_dir: .                 # the nodes' YAML (segmentation, fusion, prediction, planner)
model: ../models_onnx/completion.onnx
output: ../results/benchmark_range
jobs: 2                       # missions at a time (each a process)
motion_mode: fly              # the AirSim setup: path lengths through the OctoMap
comm_range: 20.0              # metres: robots on opposite sides of the object lose each other
objects:
  # One object of each class from each source (10 objects).
  - manifest: ../data/procedural/manifest.yaml   # generate_objects.py --per-class 40 --seed 1
    source: procedural
    per_class: 1
    size: 20.0                # longest side scaled to 20 m
  - manifest: ../data/flightgear/manifest.yaml   # fetch_flightgear.py
    source: flightgear
    per_class: 1
    size: 20.0
strategies:
  - type: map_nbv             # CO(d)-CP(d)-Greedy: subgraphs by range
  - type: centralized_greedy  # CO(c)-CP(c)-Greedy: a server reaches everyone
team_sizes: [4, 6]
seeds: [1]
