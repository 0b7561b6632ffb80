# MAP-NBV planner nodelet (private parameters; robot_id, motion_mode and object_size come from
# the launch file).
world_frame: world
tau: 0.95                 # stop when |S_{t-1}| / |S_t| > tau (paper)
tau_follows_view_share: true  # tau' = 1 - (1 - tau) min(1, (camera range / cloud extent)^2): on an object much
                          # larger than the camera's reach a round adds a few % and is not the end (a 60 m
                          # airliner, a 150 m hull at 25 m: results/benchmark_hard); with 80 m round 20 m, tau as given
max_iterations: 12        # hard cap on planning rounds
claim_timeout: 5.0        # wall s to wait for each lower-ID neighbour's claim, then skip it
neighbour_timeout: 3.0    # wall s: a robot whose beacon is older is out of the subgraph
observation_timeout: 30.0 # wall s to wait for the own capture to be fused
neighbour_observation_timeout: 5.0  # wall s to wait for the subgraph's newest captures
prediction_timeout: 10.0  # wall s to wait for the prediction of the fused cloud
beacon_period: 0.5        # wall s between presence beacons
resend_claims: true       # the latest claim again with every beacon (lossy links)
recapture_timeout: 10.0   # wall s: a capture taken but not fused, or not taken while the robot stands still, is taken again
voxel_size_ratio: 0.01    # gain voxels = ratio * object size (as fusion)
planner:
  lambda: 0.9             # gain threshold: candidates with >= lambda * max gain (authors' code)
  distance: path          # path: RRT-Connect through the OctoMap | euclidean (free-floating cameras)
  discard_free_space_predictions: true  # predicted points in known-free space are refuted: no gain
  fallback: far_side      # no gain / nothing reachable / negligible gain on the prediction, or a prediction
                          # that adds nothing but the continuation's points: plan again on
                          # far_side (the observation's reflection behind itself) | principal_symmetry | mirror | none
  # The fallback only where the prediction itself fails (no gain or nothing reachable before the
  # claims), not for small gains nor where the lower IDs' claims took it all: the team covers that
  # prediction this round. On the development objects (config/benchmark_fallback.yaml, seed 1,
  # results/benchmark/ANALYSIS.md) against 0.01 and true: coverage at 1% 0.916 / 0.936 / 0.938
  # against 0.903 / 0.923 / 0.930 at 2 / 4 / 6 robots, distance 125 / 186 / 246 m against
  # 148 / 280 / 390 m. The sky-outlier rescue (test_mission_runner) holds either way.
  fallback_min_gain: 0.0  # x observed voxels: a best gain below this counts as none
  fallback_after_claims: false  # true: also when only the claims leave no gain (nbv_planner.h)
  min_gain_ratio: 0.0     # x predicted surface voxels: a view that would see less new surface is not worth a
                          # flight: hold (the novelty stop follows); 0: any gain (paper)
  refute_unseen: false    # predicted voxels a view taken was to see and did not are dropped (nbv_planner.h)
  continuation_of_height: 1.0  # past an observed top/bottom the images cut off, the object goes on this x the
                          # observed height (planning/continuation.h; 0: off, profile paper)
  candidates:
    # pitched_cap: the paper's three rings pitched to face the predicted centre, plus a cap (a ring
    # above the object looking down, and one view straight above), which sees roofs and decks the
    # rings never do. Chosen on the development objects (results/benchmark_stop, pc_tau95: coverage
    # at 1% 0.903 against 0.874 for frontier's pitched view sphere at 2 robots, no more distance;
    # results/benchmark_view_spaces: 0.938 against 0.911 for the paper's rings). Profile paper:
    # the paper's yaw-only rings. pitched_cap_or_contour: pitched_cap, but standoff_contour where
    # its innermost ring would stand more than contour_beyond_range x the camera's range off the
    # footprint's sides (a 150 m hull seen by a 25 m camera: results/benchmark_hard); with the
    # standard scene's 80 m camera round 20 m objects it is pitched_cap, view for view.
    type: pitched_cap_or_contour  # paper (yaw-only rings) | pitched | pitched_cap | ellipse_cap | standoff | standoff_contour |
                          # pitched_cap_or_contour (candidate_views.h)
    contour_beyond_range: 1.0
    standoff_of_d_max: 0.6  # the contour's stand-off: 0.6 d_max, at most standoff_of_range x the camera's range,
    standoff_of_range: 0.5  # views sharing `overlap` of their image
    overlap: 0.3
    step_deg: 30.0
    rings: [[0.0, 1.5], [0.25, 1.2], [-0.25, 1.2]]   # [height offset / z-range, radius / d_max]
    cap_height_of_d_max: 0.6  # the cap ring this x d_max above the predicted top, radius 0.6 d_max
    cap_radius_of_d_max: 0.6
    cap_step_deg: 60.0
    within_range_of_range: 0.6  # rings at most the footprint's radius + this x the camera's range out (0: the paper)
    extent_percentile: 1.0    # centre, d_max and z range from this quantile of the prediction (1: the max, as measured)
    min_views_per_robot: 3    # at least this many ring views per team member (teams above 12: a finer azimuth step)
    ground_height: 0.0        # views lower than ground_height + min_height are dropped (the scene's ground)
    min_height: 0.5
    safety_distance: 1.0      # m: views closer to a predicted point are dropped
    obstacle_clearance: 1.0   # m: views closer to an occupied OctoMap cell are dropped
  visibility:
    type: hpr             # hpr (Katz et al. 2007) | zbuffer | surfels | voxel_surfels (rays against discs, README "Visibility")
    hpr_radius_exponent: 1.5
    zbuffer_scale: 0.25
    surfel_radius_scale: 0.9          # surfels: disc radius / distance to the 6th nearest neighbour
    surfel_neighbours: 6
    surfel_own_surface_distance: 0.0  # > 0: discs this close (x voxel) in the target's plane do not hide it
    voxel_surfel_radius: 1.0          # voxel_surfels: disc radius / voxel (one disc, one ray per voxel)
  path_planner:
    robot_radius: 0.5
    unknown_margin: 0.5   # unknown cells within the predicted box + margin count as occupied
    bounds_margin: 15.0
    min_height: 0.5
    ground_height: 0.0
    max_iterations: 4000
    max_time: 0.5         # CPU s of the planning thread per query (a cap; load elsewhere does not count)
    max_total_time: 0.0   # CPU s for all searches of one decision, then the rest count unreachable (0: no cap)
    check_resolution: 0.25      # metres between collision checks along an edge, at least
    check_resolution_of_map: 0.5  # ... and at least this x the OctoMap's cells (0.25 m on a 20 m object's
                                # 0.5 m cells; 3.75 m on a 300 m ship's 7.5 m: the same cells, 15x fewer lookups)
    simplify_iterations: 50
  camera:                 # the robots' depth camera (as in the simulator YAML)
    width: 640
    height: 480
    hfov_deg: 90.0
    min_range: 0.2
    max_range: 80.0
