#pragma once
// Predicts the full object from the fused observed cloud (paper Algorithm 1, line 6). Chosen by
// `type:` from a registry (common/registry.h):
//   none                identity: the prediction is the observation (baselines without prediction)
//   mirror              the observation plus its reflection about the vertical plane through its
//                       footprint's centre that best maps it onto itself (bilateral symmetry)
//   principal_symmetry  the observation plus its reflections about the footprint's principal
//                       vertical planes: a shape prior without learning
//   network             the completion network (ONNX, OpenCV dnn; completion/network_predictor.h)
// What every type returns goes through the prediction filter (completion/prediction_filter.h):
// the observation is kept, and predicted points that are redundant, uncertain, outliers or far
// outside the observed extent are dropped, so the planner sees observed + predicted-missing.
#include <memory>
#include <string>
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"
#include "mapnbv/completion/prediction_filter.h"

namespace mapnbv {

struct PredictorConfig {
  std::string type = "none";
  std::string model_path;   // network predictors: the ONNX file
  int input_points = 1024;  // the network's N
  int threads = 2;
  PredictionFilterConfig filter;  // voxel_size is set by the caller (the fusion's voxel)

  static PredictorConfig fromConfig(ConfigReader& reader);  // does not reject unknown keys
};

// A predictor's own output, before the filter.
struct RawPrediction {
  PointCloud points;
  std::vector<float> errors;  // empty, or per point: predicted RMS error in units of the observation's radius
};

class Predictor {
 public:
  using Config = PredictorConfig;
  explicit Predictor(const PredictorConfig& config) : config_(config) {}
  virtual ~Predictor() = default;
  // Predicted complete cloud (world frame) as the planner uses it: the raw prediction through the
  // filter. Throws InputError on an empty observation.
  PointCloud predict(const PointCloud& observed, FilterStats* stats = nullptr) const;
  virtual RawPrediction predictRaw(const PointCloud& observed) const = 0;
  const PredictorConfig& config() const { return config_; }
  static std::unique_ptr<Predictor> create(const PredictorConfig& config);

 protected:
  PredictorConfig config_;
};

}  // namespace mapnbv
