# Depth segmentation nodelet (private parameters; robot_id is set by the launch file).
world_frame: world
use_labels: true        # false for a real camera without a mask: the range/box filter below
mask_is_target: false   # true: any non-zero pixel of the label image is the object
min_range: 0.2
max_range: 80.0
box_min: [-1.0e9, -1.0e9, 0.05]   # without labels: keep points inside this world box
box_max: [1.0e9, 1.0e9, 1.0e9]
scene_stride: 4         # every 4th pixel (u and v) becomes an OctoMap ray
free_stride: 16         # no-return pixels: every 16th becomes a free-space ray
tf_timeout: 2.0         # wall seconds to wait for the camera's tf
tf_cache_time: 120.0    # s of tf history kept (sim time runs faster than wall: tf2's 10 s drops late frames' poses)
