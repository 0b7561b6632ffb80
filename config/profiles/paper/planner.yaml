# Profile `paper`: the paper exactly (MAP-NBV Section IV, Algorithm 1), for the reproduction.
# Merged over config/planner.yaml (profile:=paper in the launch files, --profile paper in the batch
# tools): the yaw-only rings around the prediction's full extent (its maximum, not a percentile),
# lambda 0.9, the tau 0.95 novelty stop, hidden point removal, and no fallback: a round without
# gain ends the robot's mission as in Algorithm 1.
tau: 0.95
tau_follows_view_share: false  # the paper's novelty stop as it is
planner:
  lambda: 0.9
  fallback: none
  min_gain_ratio: 0.0
  refute_unseen: false
  continuation_of_height: 0.0   # the rings around the prediction as it is
  candidates:
    type: paper
    step_deg: 30.0
    rings: [[0.0, 1.5], [0.25, 1.2], [-0.25, 1.2]]
    extent_percentile: 1.0
    within_range_of_range: 0.0  # rings at 1.2-1.5 d_max whatever the camera's range
    min_height: -1.0e9        # no ground, proximity or obstacle checks on the views: the paper has none
    safety_distance: 0.0
    obstacle_clearance: 0.0
  visibility:
    type: hpr
