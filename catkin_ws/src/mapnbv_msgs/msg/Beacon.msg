# Periodic presence message: the robots whose beacons arrive (through the relay, or real radios)
# are this robot's communication subgraph.
std_msgs/Header header
uint32 robot_id
uint32 round                 # planning round the robot is in
uint32 captures              # captures taken so far (neighbours wait for their observations)
bool active                  # false once it has stopped (novelty reached)
geometry_msgs/Pose pose
Auth auth                    # signature (last: it covers everything above)
