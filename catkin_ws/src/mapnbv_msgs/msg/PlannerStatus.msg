# One planning round of one robot, for monitoring and evaluation.
std_msgs/Header header
uint32 robot_id
uint32 round
string status                # chosen | no_gain | no_feasible_candidate | stopped
uint32[] subgraph            # robot ids in this robot's communication subgraph this round
uint32[] claims_used         # lower-ID robots whose claims were used
uint32[] claims_missed       # lower-ID robots whose claim did not arrive in time
uint32 points_seen           # |S_t| of the fused object cloud
float64 novelty              # |S_{t-1}| / |S_t|
uint32 gain
uint32 max_gain
int32 view_index                # chosen candidate view (-1: none)
geometry_msgs/Point view     # its position, world frame
float64 path_length          # metres to the chosen view
float64 planning_ms          # wall milliseconds of the decision
float64 prepare_ms           # of planning_ms: candidate views and what each would see (before the claims)
float64 select_ms            # of planning_ms: the claims removed, paths planned, a view selected
float64 claim_wait_ms        # wall milliseconds spent waiting for the lower IDs' claims (after preparing)
uint32 candidates
uint32 paths_planned
string fallback              # non-empty: decided on the fallback prediction, and why (nbv_planner.h)
# Wall-clock waits that ran out, counted over the mission so far: on a loaded machine these can
# change a mission, so they are reported, never silent.
uint32 timeouts_observation            # own capture not fused within observation_timeout
uint32 timeouts_neighbour_observations # subgraph captures not all in within neighbour_observation_timeout
uint32 timeouts_prediction             # no prediction of the fused cloud within prediction_timeout
uint32 timeouts_claims                 # lower-ID claims skipped after claim_timeout
uint32 timeouts_barrier                # higher-ID decisions not heard within claim_timeout before moving
uint32 timeouts_path                   # RRT-Connect queries cut by path_planner.max_time
uint32 timeouts_recapture              # own capture taken but not fused within recapture_timeout: taken again
InboxCounts inbox                      # signed team messages (beacons, claims): accepted and dropped, by reason
uint32[] absent                        # members that beacon but missed a claim or the barrier: not waited for until they claim again
