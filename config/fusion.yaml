# Fusion nodelet (private parameters; robot_id and object_size are set by the launch file).
world_frame: world
voxel_size: 0.0               # 0: voxel_size_ratio * object_size
voxel_size_ratio: 0.01
octomap_resolution: 0.0       # 0: octomap_resolution_ratio * object_size
octomap_resolution_ratio: 0.025
octomap_max_range: 0.0        # 0: 3 * object_size
octomap_every: 1              # publish the OctoMap every N updates
