# Fusion nodelet (private parameters; robot_id and object_size are set by the launch file).
world_frame: world
voxel_size: 0.0               # 0: voxel_size_ratio * object_size
voxel_size_ratio: 0.01
octomap_resolution: 0.0       # 0: octomap_resolution_ratio * object_size
octomap_resolution_ratio: 0.025
octomap_max_range: 0.0        # 0: 3 * object_size
octomap_every: 1              # publish the OctoMap every N updates
digest_period: 1.0            # wall s between digests of what is fused here (0: none, no repair)
resend_period: 2.0            # wall s before an own observation is re-sent to the same gap again
resend_batch: 4               # own observations re-sent per neighbour digest at most
