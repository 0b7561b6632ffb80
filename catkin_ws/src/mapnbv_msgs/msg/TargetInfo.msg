# Simulator only (evaluation and fixed-view baselines): the target's bounding box.
std_msgs/Header header
geometry_msgs/Point bbox_min
geometry_msgs/Point bbox_max
float64 size                  # longest bounding-box side, metres
string mesh                   # source file
