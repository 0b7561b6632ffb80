# Simulated (or real) robot state.
std_msgs/Header header        # frame_id = world frame
uint32 robot_id
geometry_msgs/Pose pose       # base_link in world
float64 distance_flown        # metres since start
bool moving                   # following a path
uint64 captures               # captures taken so far
uint64 collisions             # flight segments that crossed geometry (simulator only)
