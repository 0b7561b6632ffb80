# A binary (free/occupied) OctoMap, as octomap_msgs/Octomap (not packaged in Debian) carries it:
# data holds octomap::OcTree::writeBinaryData(); unknown space is absent from the tree.
std_msgs/Header header
string id            # octree class, "OcTree"
float64 resolution   # metres
uint32 num_occupied  # occupied leaves, for monitoring
int8[] data
