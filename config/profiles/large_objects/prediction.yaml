# Profile `large_objects`: the prediction as by default (merged over config/prediction.yaml;
# the launch files load a profile's prediction.yaml with its planner.yaml).
type: network
