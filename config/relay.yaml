# Communication relay (simulation only): delivers messages inside communication subgraphs.
range: 0.0          # metres; 0 = unlimited (everyone in one subgraph)
loss: 0.0           # probability that one delivery is lost
latency: 0.0        # wall seconds
seed: 1
channels: [observations, claims, beacons]
stats_period: 1.0
