# Scene of the harder scenarios (config/benchmark_hard.yaml): what users meet. A short-range
# depth camera (25 m, like real stereo and time-of-flight cameras, with noise), hangar-like walls
# beside the object and trees around it (sized by the object: scene.h, surroundings), and the
# team starting within camera range. The target is the default airliner at 60 m; an experiment
# gives its own per object.
#   mapnbv_run_mission --scene config/hard_scene.yaml --profile large_objects --robots 4 --comm-range 30
seed: 1
scene:
  target:
    mesh: ../catkin_ws/src/mapnbv_objects/meshes/default_airplane.obj
    up_axis: z
    size: 60.0
    anchor: bottom_center
    position: [0.0, 0.0, 0.0]
    yaw_deg: 0.0
  obstacles: []
  surroundings:
    walls: 2                  # along the object's long side, 0.35 x its size away, 0.4 x its size high
    wall_gap_of_size: 0.35
    wall_height_of_size: 0.4
    trees: 8                  # on a ring 0.9 x its size from the centre
    tree_ring_of_size: 0.9
    tree_height_of_size: 0.3
  ground_plane:
    enabled: true
    height: 0.0
    half_extent: 600.0
ground_truth:
  samples: 16384
  exterior_only: true
camera:
  width: 320
  height: 240
  hfov_deg: 90.0
  min_range: 0.3
  max_range: 25.0
  noise_stddev: 0.01
robots:
  count: 4
  start_standoff: 12.0        # m (horizontally) from the object's footprint (start_standoff_from): within the cameras' 25 m
  start_standoff_from: surface  # not from its box, whose corners are empty air around an airliner
  start_height_factor: 0.5
  start_spacing: 3.0
  start_clearance: 2.0        # no robot starts within 2 m of a wall or tree (the team turns to a clear azimuth)
motion:
  mode: fly
  speed: 5.0
  time_step: 0.05
