# Prediction nodelet. type: principal_symmetry (observation + reflections about its footprint's
# principal vertical planes: the stand-in until the completion network is trained) | none
# (prediction = observation, baselines without prediction).
type: principal_symmetry
threads: 2
