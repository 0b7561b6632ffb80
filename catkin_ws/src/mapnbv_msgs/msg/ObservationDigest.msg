# Which observations a robot's fusion holds, sent periodically to the neighbours (anti-entropy
# over lossy links): entry k says that observation (origins[k], sequences[k]) is fused here. A
# neighbour re-sends those of its own observations that are missing.
std_msgs/Header header
uint32 robot_id
uint32[] origins
uint64[] sequences
Auth auth                    # signature (last: it covers everything above)
