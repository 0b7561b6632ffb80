# One capture of one robot after depth segmentation, in the world frame. This is what robots
# share with the members of their communication subgraph.
std_msgs/Header header              # frame_id = world frame; stamp = capture time
uint32 robot_id                     # the robot that captured it
uint64 sequence                     # per-robot capture number (deduplicates relayed copies)
geometry_msgs/Point sensor_origin   # camera centre, world frame (OctoMap rays start here)
sensor_msgs/PointCloud2 object_cloud   # object-only points (x, y, z float32)
sensor_msgs/PointCloud2 scene_cloud    # decimated hits of any label: occupied ends of OctoMap rays
sensor_msgs/PointCloud2 free_ray_ends  # ends of no-return rays: free space only
Auth auth                    # signature (last: it covers everything above)
