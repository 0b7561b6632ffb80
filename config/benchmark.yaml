# Standard benchmark (issues 5, 15): the developer object set, every team strategy, teams of 2, 4
# and 6, one seed (--seeds 1,2,3 for three). MAP-NBV in both profiles: map_nbv is the default
# (config/planner.yaml), map_nbv_paper the paper's (config/profiles/paper); the other team
# strategies plan on the default's view space; frontier is the issue-5 baseline (+-15 deg
# sphere), frontier_pitched_cap the same with the upper rings that the default's cap matches.
# Run it with launch_scripts/benchmark.sh; results and REPORT.md go to results/benchmark.
# Relative paths resolve against this file.
#   mapnbv_evaluate --experiment config/benchmark.yaml [--jobs 2] [--strategies map_nbv,frontier]
#       [--team-sizes 2] [--objects ~/my_meshes --up-axis y --size 30]
title: "MAP-NBV benchmark: developer object set (procedural + FlightGear)"
scene: default_scene.yaml     # camera, ground, team start, motion, ground truth; target per object
config_dir: .                 # the nodes' YAML (segmentation, fusion, prediction, planner)
model: ../models_onnx/completion.onnx
output: ../results/benchmark
jobs: 2                       # missions at a time (each a process)
motion_mode: fly              # the AirSim setup: path lengths through the OctoMap
comm_range: 0.0               # metres; 0: everyone in range (the paper's Section V setup)
objects:
  # Two objects of each of the paper's five classes from each source: 20 objects, as Table I
  # (--per-class 1: 10 objects in half the time).
  - manifest: ../data/procedural/manifest.yaml   # generate_objects.py --per-class 40 --seed 1
    source: procedural
    per_class: 2
    size: 20.0                # longest side scaled to 20 m
  - manifest: ../data/flightgear/manifest.yaml   # fetch_flightgear.py
    source: flightgear
    per_class: 2
    size: 20.0
strategies:
  - type: map_nbv             # CO(d)-CP(d)-Greedy, the default profile
  - type: map_nbv             # the paper's profile: yaw-only rings, no ground/proximity checks
    name: map_nbv_paper
    profile: paper
  - type: io_ip               # IO-IP
  - type: centralized_greedy  # CO(c)-CP(c)-Greedy
  - type: centralized_optimal # CO(c)-CP(c)-Optimal
    assignment_time_budget: 60.0
  - type: frontier            # multi-agent frontier baseline
    frontier:
      region_margin: 2.0
      sphere_radius_factor: 1.5
      azimuth_step_deg: 30.0
      elevations_deg: [-15.0, 0.0, 15.0]
      ray_subsample: 16
  - type: frontier            # the baseline on a view sphere with the default's upper views
    name: frontier_pitched_cap
    frontier: {pitch_to_centre: true, elevations_deg: [-15.0, 0.0, 15.0, 45.0, 70.0]}
  - type: oracle              # ground truth as the prediction (upper bound)
  - type: random              # random reachable views (lower bound)
team_sizes: [2, 4, 6]
seeds: [1]
