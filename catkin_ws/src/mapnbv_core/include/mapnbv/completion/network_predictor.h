#pragma once
// The point-cloud completion network (models_onnx/, PCN-style) run with OpenCV's dnn module:
// fused cloud -> normalise (completion/normalization.h, exactly as the training data) ->
// farthest-point sample to the network's N -> [1,1,N,3] -> network -> [1,1,M,C] -> denormalise.
// C = 3: points; C = 4: points plus the network's estimate of each point's error, as the log of
// its distance to the surface in normalised units (the filter drops the uncertain ones).
// Registered as predictor type "network".
#include <memory>
#include <string>
#include <vector>

#include "mapnbv/completion/predictor.h"

namespace mapnbv {

class CompletionNetwork {
 public:
  // Loads the ONNX file and checks its shapes with one forward pass. Throws InputError naming
  // the file when it is missing, corrupt, or does not map [1,1,input_points,3] to [1,1,M,3|4].
  CompletionNetwork(const std::string& onnx_path, int input_points, int threads);
  ~CompletionNetwork();

  int inputPoints() const { return input_points_; }
  int outputPoints() const { return output_points_; }
  bool estimatesErrors() const { return output_channels_ == 4; }
  // Raw network call on normalised points (exactly input_points of them); `errors` (optional)
  // gets each point's estimated error (normalised units; empty without an error channel).
  PointCloud run(const PointCloud& normalized_input, std::vector<float>* errors = nullptr) const;
  // Full prediction in the world frame from any non-empty observed cloud; errors as in run().
  PointCloud complete(const PointCloud& observed, std::vector<float>* errors = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string path_;
  int input_points_ = 1024;
  int output_points_ = 0;
  int output_channels_ = 3;
};

}  // namespace mapnbv
