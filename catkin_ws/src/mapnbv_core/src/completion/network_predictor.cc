#include "mapnbv/completion/network_predictor.h"

#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

#include <cmath>
#include <filesystem>
#include <mutex>

#include "mapnbv/common/registry.h"
#include "mapnbv/completion/normalization.h"
#include "mapnbv/completion/point_sampling.h"

namespace mapnbv {

struct CompletionNetwork::Impl {
  mutable cv::dnn::Net net;
  mutable std::mutex mutex;  // cv::dnn::Net::forward is not re-entrant
};

CompletionNetwork::CompletionNetwork(const std::string& path, int input_points, int threads)
    : impl_(new Impl), path_(path), input_points_(input_points) {
  if (path.empty()) throw InputError("model_path", "no completion model given (expected an ONNX file)");
  if (!std::filesystem::exists(path)) throw InputError(path, "completion model file does not exist");
  if (input_points <= 0) throw InputError("input_points", "expected a positive number of input points");
  try {
    impl_->net = cv::dnn::readNetFromONNX(path);
  } catch (const cv::Exception& e) {
    throw InputError(path, std::string("cannot load the ONNX model (corrupt or unsupported): ") + e.what());
  }
  if (impl_->net.empty()) throw InputError(path, "cannot load the ONNX model (empty network)");
  impl_->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  impl_->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
  cv::setNumThreads(threads);
  // Shape check: one forward pass on a small sphere of points.
  PointCloud probe;
  for (int i = 0; i < input_points; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / input_points, r = std::sqrt(1.0 - z * z), a = 2.399963 * i;
    probe.emplace_back(static_cast<float>(r * std::cos(a)), static_cast<float>(r * std::sin(a)), static_cast<float>(z));
  }
  const int sizes[4] = {1, 1, input_points, 3};
  cv::Mat blob(4, sizes, CV_32F, probe.data());
  cv::Mat out;
  try {
    impl_->net.setInput(blob);
    out = impl_->net.forward();
  } catch (const cv::Exception& e) {
    throw InputError(path, "model does not accept input [1,1," + std::to_string(input_points) + ",3]: " + e.what());
  }
  if (out.dims != 4 || out.size[0] != 1 || out.size[1] != 1 || (out.size[3] != 3 && out.size[3] != 4) ||
      out.type() != CV_32F) {
    std::string shape;
    for (int d = 0; d < out.dims; ++d) shape += (d ? "," : "") + std::to_string(out.size[d]);
    throw InputError(path, "model output has shape [" + shape + "], expected [1,1,M,3] or [1,1,M,4] float32");
  }
  output_points_ = out.size[2];
  output_channels_ = out.size[3];
}

CompletionNetwork::~CompletionNetwork() = default;

PointCloud CompletionNetwork::run(const PointCloud& input, std::vector<float>* errors) const {
  if (static_cast<int>(input.size()) != input_points_)
    throw InputError("network input", "expected " + std::to_string(input_points_) + " points, got " + std::to_string(input.size()));
  const int sizes[4] = {1, 1, input_points_, 3};
  PointCloud copy = input;  // cv::Mat wraps the data without copying
  cv::Mat blob(4, sizes, CV_32F, copy.data());
  cv::Mat out;
  {
    std::lock_guard<std::mutex> l(impl_->mutex);
    impl_->net.setInput(blob);
    out = impl_->net.forward().clone();
  }
  PointCloud result(output_points_);
  const float* p = out.ptr<float>();
  const int c = output_channels_;
  for (int i = 0; i < output_points_; ++i) result[i] = Point(p[c * i], p[c * i + 1], p[c * i + 2]);
  if (errors) {
    errors->clear();
    if (c == 4)
      for (int i = 0; i < output_points_; ++i) errors->push_back(std::exp(std::min(p[c * i + 3], 10.f)));
  }
  return result;
}

PointCloud CompletionNetwork::complete(const PointCloud& observed, std::vector<float>* errors) const {
  const Normalization n = computeNormalization(observed);
  const PointCloud sampled = farthestPointSample(normalize(observed, n), input_points_, 0);
  return denormalize(run(sampled, errors), n);
}

namespace {

class NetworkPredictor : public Predictor {
 public:
  explicit NetworkPredictor(const PredictorConfig& c) : Predictor(c), net_(c.model_path, c.input_points, c.threads) {}
  RawPrediction predictRaw(const PointCloud& observed) const override {
    RawPrediction r;
    r.points = net_.complete(observed, &r.errors);
    return r;
  }

 private:
  CompletionNetwork net_;
};
MAPNBV_REGISTER(Predictor, NetworkPredictor, "network");

}  // namespace

}  // namespace mapnbv
