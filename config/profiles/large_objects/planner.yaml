# Profile `large_objects`: objects far larger than the cameras' range (a 250 m tower, a 300 m
# ship). Merged over config/planner.yaml (profile:=large_objects in the launch files, --profile
# large_objects in the batch tools, `profile: large_objects` for a strategy in an experiment).
# The paper's rings stand 1.2-1.5 d_max out, beyond an 80 m camera's range around such objects,
# and see nothing; the stand-off tiling keeps every view within half the range and covers the
# object's height and top with overlapping image footprints (planning/candidate_views.h). The
# z-buffer keeps a decision over ~100 candidates fast for teams of 8-32. A view sees a few percent
# of such an object, so the novelty stop waits for less than 1% new points (tau 0.99, not 0.95),
# and a mission may take more rounds (measured on the development ship: 8 robots end at coverage
# 0.657 with tau 0.95 and 12 rounds, 0.793 with these; config/benchmark_scale.yaml).
tau: 0.99
tau_follows_view_share: false  # as measured (results/benchmark_scale, benchmark_hard): tau 0.99 already
max_iterations: 24
planner:
  continuation_of_height: 0.0  # not measured on these objects yet (their views stand within range anyway)
  candidates:
    # Each band's views on its contour at the stand-off from the band's nearest predicted surface
    # (standoff_contour), not on an ellipse that far outside the whole footprint (standoff):
    # config/benchmark_scale.yaml, 3 seeds, coverage at 1% on the 300 m ship 0.868 / 0.893 /
    # 0.898 against 0.683 / 0.758 / 0.744 at 8 / 16 / 32 robots, the tower level (0.948-0.949
    # against 0.951-0.953), distance level; config/benchmark_hard.yaml likewise (0.766 / 0.813
    # against 0.664 / 0.775 at 4 / 8 robots).
    type: standoff_contour
    standoff_of_d_max: 0.6    # small objects: as ellipse_cap
    standoff_of_range: 0.5    # large ones: at most half the camera's range from the footprint
    overlap: 0.3
    extent_percentile: 0.98   # as config/benchmark_scale.yaml measured this profile: the 98th
    min_height: -1.0e9        # percentile of the prediction, and no ground, proximity or obstacle
    safety_distance: 0.0      # checks on the views (the default view space has them)
    obstacle_clearance: 0.0
  visibility:
    type: zbuffer
  path_planner:
    max_total_time: 2.0   # CPU s of searches per decision: a robot that can reach none of ~100
                          # views gives up in 2 s, not 100 x max_time (counted as path timeouts)
