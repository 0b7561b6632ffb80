#pragma once
// Predicts the full object from the fused observed cloud (paper Algorithm 1, line 6). Chosen by
// `type:` from a registry (common/registry.h):
//   none                identity: the prediction is the observation (baselines without prediction)
//   principal_symmetry  the observation plus its reflections about the footprint's principal
//                       vertical planes: a shape prior without learning, the planner's
//                       stand-in until the completion network is configured
//   network             the completion network (ONNX, OpenCV dnn; completion/network_predictor.h)
#include <memory>
#include <string>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"

namespace mapnbv {

struct PredictorConfig {
  std::string type = "none";
  std::string model_path;   // network predictors: the ONNX file
  int input_points = 2048;  // the network's N
  int threads = 2;

  static PredictorConfig fromConfig(ConfigReader& reader);  // does not reject unknown keys
};

class Predictor {
 public:
  using Config = PredictorConfig;
  virtual ~Predictor() = default;
  // Predicted complete cloud, world frame. Throws InputError on an empty observation.
  virtual PointCloud predict(const PointCloud& observed) const = 0;
  static std::unique_ptr<Predictor> create(const PredictorConfig& config);
};

}  // namespace mapnbv
