# Mission monitor (evaluation only): scores the team after every planning round. The batch
# runners (mapnbv_run_mission, mapnbv_evaluate) take the thresholds from here too.
voxel_size_ratio: 0.01          # team cloud voxel = ratio * object size (as fusion)
coverage_threshold_ratio: 0.02  # a ground-truth point is covered within ratio * object size
strict_threshold_ratio: 0.01    # the strict metrics (coverage, precision, F-score) at ratio * object size
mission_timeout: 900.0          # wall seconds before giving up and writing what was gathered
title: "Main job: MAP-NBV mission"
lost_timeout: 0.0               # wall s of silence (no beacon) before a robot counts as lost (0: the planners' neighbour_timeout)
