# Communication relay (simulation only): delivers messages inside communication subgraphs.
range: 0.0          # metres; 0 = unlimited (everyone in one subgraph)
loss: 0.0           # probability that one delivery is lost
latency: 0.0        # wall seconds
seed: 1
channels: [observations, claims, beacons, digests]
partitions: []      # scheduled faults: [{start: s, end: s, groups: [[0, 1], [2]]}] (a robot in no group is cut off)
partition_clock: wall  # wall: seconds since the relay started | ros: ROS (simulated) time
stats_period: 1.0
