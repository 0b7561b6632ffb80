# What a robot's fusion has integrated so far.
std_msgs/Header header
uint32 robot_id
uint32 own_observations          # own captures fused
uint32 neighbour_observations    # observations received from neighbours and fused
uint32[] observations_per_robot  # index = robot id: captures of that robot fused here
int64[] latest_sequence_per_robot  # index = robot id: newest capture sequence fused (-1: none)
uint32 points_seen               # voxels of the fused object cloud (|S|)
uint32 rejected_inputs           # malformed or non-finite inputs dropped
uint32 observations_resent      # own observations re-sent to neighbours whose digest lacked them
InboxCounts inbox                # signed team messages: accepted and dropped, by reason
