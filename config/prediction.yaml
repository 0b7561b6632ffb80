# Prediction nodelet (model_path and object_size are set by the launch file; the model is
# models_onnx/completion.onnx).
#   network             the completion network (ONNX through OpenCV dnn; see models_onnx/MODEL.md)
#   mirror              the observation plus its reflection about its best vertical symmetry plane
#   principal_symmetry  the observation plus its reflections about the footprint's two vertical
#                       axis planes (a shape prior without learning)
#   none                prediction = observation (baselines without prediction)
type: network
input_points: 1024
threads: 2
voxel_size_ratio: 0.01    # the filter's voxel = ratio * object size (as fusion)
# What the planner plans on (completion/prediction_filter.h): the observation plus the predicted
# points where nothing was observed, without the network's uncertain points, strays and points
# far outside the observed extent.
filter:
  enabled: true
  observed_radius: 1.5    # x voxel: predicted points this close to an observed one are dropped
  max_error: 0.0          # network error estimate (x observation radius) above which points are dropped; 0: keep
  outlier_neighbours: 8   # statistical outlier removal: k nearest predicted neighbours (0: off)
  outlier_factor: 3.0     # drop points whose mean neighbour distance exceeds this x the median
  extent_margin: 0.1      # x object_size: tolerance of the size bound (a point no object of that size
                          # containing the observation could reach is dropped; < 0: off)
  enclosed_max_open: -1   # >= 0: drop points with at most this many of 26 rays leaving the observation
                          # (inside it). 8: completion CD better at 3+ views, missions worse (off;
                          # models_onnx/MODEL.md "Points the observation encloses")
