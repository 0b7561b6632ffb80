# Known scene: a 4 x 2 x 2 m box target, an obstacle box in robot 0's view, a ground plane.
# Robot 0 looks at the target's -x face, robot 1 at its +x face.
seed: 5
scene:
  target:
    mesh: target_box.obj
    anchor: origin        # keep file coordinates: x in [-2, 2], y in [-1, 1], z in [0, 2]
  obstacles:
    - mesh: obstacle_box.obj
      anchor: origin      # x in [-4, -3], y in [2.5, 3.5], z in [0, 2]
  ground_plane:
    enabled: true
    height: 0.0
ground_truth:
  samples: 4000
camera:
  width: 160
  height: 120
  hfov_deg: 90.0
  max_range: 30.0
robots:
  initial_poses: [[-8.0, 0.0, 1.0, 0.0], [8.0, 0.0, 1.0, 180.0]]
motion:
  mode: teleport
