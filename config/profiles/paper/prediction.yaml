# Profile `paper`: the completion network's output as the planner's prediction, as the paper uses
# PoinTr-C's (no filter: nothing of the observation kept, no point dropped). Merged over
# config/prediction.yaml.
filter:
  enabled: false
