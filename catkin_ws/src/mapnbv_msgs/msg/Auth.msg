# Signature of a team message (mapnbv/security/team_auth.h): HMAC-SHA256 under the team key
# `key_id` over the channel name and the whole message serialized with an empty `mac`, which
# covers the sender's robot_id and `counter`. An empty `mac`: unsigned.
uint32 key_id
uint64 counter               # rises with every message a robot sends (also across restarts)
uint8[] mac                  # 32 bytes
