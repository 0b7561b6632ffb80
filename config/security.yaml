# Signed team messages (mapnbv/security/team_auth.h; README "Threat model"), loaded as the
# `security` parameters of every robot's fusion and planner. robot.launch sets key_file,
# create_key and roster from its team_key, create_team_key and roster args.
require_signatures: true    # drop unsigned team messages (false: let them through, counted)
key_file: ""                # the team key file, mode 0600 (mapnbv_team_key create PATH)
create_key: false           # simulation: create key_file with a random key if it is missing
roster: []                  # the team's robot IDs; messages from other IDs are dropped (empty: anyone)
max_messages_per_s: 20.0    # per peer and nodelet, after verification (a robot sends a few per second)
max_bytes_per_s: 20000000.0 # per peer and nodelet
burst_seconds: 5.0          # a peer may burst this many seconds' worth of its rate
max_observations_per_peer: 200  # new observations fused per peer; the first ones are kept, later ones dropped
                                # (the fused map cannot forget; a mission takes max_iterations + 1 per robot)
