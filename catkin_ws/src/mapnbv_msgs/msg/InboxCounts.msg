# What a robot's inbox did with the team messages it got (all channels of one nodelet).
uint64 accepted
uint64 accepted_unsigned   # let through unsigned because security.require_signatures is false
uint64 dropped_unsigned
uint64 dropped_forged      # wrong key or changed bytes
uint64 dropped_replayed    # a counter already seen
uint64 dropped_not_in_roster
uint64 dropped_over_rate   # an authentic peer beyond security.max_messages_per_s / max_bytes_per_s
uint64 dropped_over_cap    # an authentic peer's observations beyond security.max_observations_per_peer
