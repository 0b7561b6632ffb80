# Simulator configuration for the main job: the shipped default object (a procedural airliner)
# on a ground plane, seen by a team of depth cameras. Relative paths resolve against this file.
seed: 1
scene:
  target:
    mesh: ../catkin_ws/src/mapnbv_objects/meshes/default_airplane.obj
    up_axis: z          # which axis of the file points up (FlightGear AC3D models: y)
    size: 20.0          # longest side scaled to 20 m
    anchor: bottom_center
    position: [0.0, 0.0, 2.0]   # on its landing gear, 2 m above the ground
    yaw_deg: 0.0
  obstacles: []
  ground_plane:
    enabled: true
    height: 0.0
    half_extent: 200.0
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
  start_distance_factor: 1.5
  start_height_factor: 0.5
  start_spacing: 2.0
motion:
  mode: fly             # teleport (ShapeNet setup) | fly (AirSim setup)
  speed: 4.0            # m/s
  time_step: 0.05       # s of simulated time per step
