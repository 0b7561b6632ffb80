# What a robot broadcasts to its communication subgraph after deciding (paper Algorithm 1, line 11):
# the view it chose this round and the predicted voxels that view is expected to observe, so
# higher-ID members do not count them again.
std_msgs/Header header
uint32 robot_id
uint32 round
bool holding                 # no reachable view with gain: stays where it is
geometry_msgs/Pose view      # chosen view (base_link in world)
float64 voxel_size           # metres; keys below are floor(p / voxel_size)
int64[] voxels               # claimed voxel keys, packed 21 bits per axis (see mapnbv_ros/claims.h)
uint32 gain
Auth auth                    # signature (last: it covers everything above)
