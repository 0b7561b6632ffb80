# Scene for large objects (config/benchmark_scale.yaml): the default camera, ground and motion,
# with the team starting within its cameras' range of the object. The target here is the default
# airliner scaled to 250 m; an experiment gives its own per object.
#   mapnbv_run_mission --scene config/large_scene.yaml --profile large_objects --robots 8 --comm-range 40
seed: 1
scene:
  target:
    mesh: ../catkin_ws/src/mapnbv_objects/meshes/default_airplane.obj
    up_axis: z          # which axis of the file points up (FlightGear AC3D models: y)
    size: 250.0         # longest side scaled to 250 m
    anchor: bottom_center
    position: [0.0, 0.0, 0.0]   # on the ground
    yaw_deg: 0.0
  obstacles: []
  ground_plane:
    enabled: true
    height: 0.0
    half_extent: 1000.0
ground_truth:
  samples: 16384        # evaluation only: area-weighted surface samples
  exterior_only: true   # drop samples buried inside overlapping parts
camera:
  width: 640
  height: 480
  hfov_deg: 90.0
  min_range: 0.2
  max_range: 80.0
  noise_stddev: 0.0
robots:
  count: 2
  # No initial_poses: the team starts close together at a random azimuth facing the object.
  start_standoff: 30.0        # m outside the object's box (its cameras reach 80 m)
  start_height_factor: 0.5
  start_spacing: 4.0
motion:
  mode: fly             # teleport (ShapeNet setup) | fly (AirSim setup)
  speed: 10.0           # m/s
  time_step: 0.05       # s of simulated time per step
