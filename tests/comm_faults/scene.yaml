# The default airplane (20 m) with a small camera, so a mission runs in seconds.
seed: 3
scene:
  target:
    mesh: ../../catkin_ws/src/mapnbv_objects/meshes/default_airplane.obj
    size: 20.0
    position: [0.0, 0.0, 2.0]
  ground_plane:
    enabled: true
ground_truth:
  samples: 4096
camera:
  width: 160
  height: 120
  hfov_deg: 90.0
  min_range: 0.2
  max_range: 80.0
robots:
  start_spacing: 2.0
motion:
  mode: fly
  speed: 8.0
  time_step: 0.05
