# Fixed-ring mission of the main job (first version; the planner issue replaces the ring).
views: 12                     # ring views shared by the team
radius_factor: 1.5            # ring radius = radius_factor * half the target's horizontal diagonal
height_factor: 0.5            # ring height = bottom + height_factor * target height
voxel_size_ratio: 0.01        # team cloud voxel = ratio * object size (as fusion)
coverage_threshold_ratio: 0.02  # a ground-truth point is covered within ratio * object size
wait_timeout: 120.0           # wall seconds to wait for captures before giving up
