# Prediction nodelet (model_path is set by the launch file: models_onnx/completion.onnx).
#   network             the completion network (ONNX through OpenCV dnn; see models_onnx/MODEL.md)
#   principal_symmetry  the observation plus its reflections about the footprint's two vertical
#                       axis planes (a shape prior without learning)
#   none                prediction = observation (baselines without prediction)
type: network
input_points: 2048
threads: 2
