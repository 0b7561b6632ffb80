# Robot interface nodelet (real robots: robot_interface_nodelet.cc; robot_id comes from the launch file).
world_frame: world
base_frame: ""            # empty: robot_<id>/base_link
pose_source: odometry     # odometry (nav_msgs/Odometry on odometry) | tf (world_frame -> base_frame)
publish_tf: false         # odometry only: also broadcast it as tf world_frame -> base_frame
tf_rate: 20.0             # Hz, pose_source tf
arrival_tolerance: 0.3    # metres from the goal that count as arrived
settle_time: 0.5          # seconds within the tolerance before the capture
max_goal_distance: 10000.0  # metres: goals farther from the robot are rejected
use_mask: false           # forward a mono8 target mask with each depth frame (segmentation use_labels)
