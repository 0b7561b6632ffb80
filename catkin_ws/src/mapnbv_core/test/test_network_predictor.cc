#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "mapnbv/common/errors.h"
#include "mapnbv/completion/network_predictor.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {
const std::string kModels = MAPNBV_MODELS_DIR;

std::vector<float> readFloats(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<float> out(bytes.size() / sizeof(float));
  std::memcpy(out.data(), bytes.data(), out.size() * sizeof(float));
  return out;
}

// Rows of `channels` floats: x, y, z (and the error head's log distance as a 4th).
PointCloud toCloud(const std::vector<float>& f, int channels = 3, std::vector<float>* extra = nullptr) {
  PointCloud c;
  for (size_t i = 0; i + channels - 1 < f.size(); i += channels) {
    c.emplace_back(f[i], f[i + 1], f[i + 2]);
    if (extra && channels == 4) extra->push_back(f[i + 3]);
  }
  return c;
}

// The reference pair's point counts and output channels, from reference.json.
struct Reference {
  int input_points = 0, output_channels = 3;
};
Reference readReference() {
  std::ifstream in(kModels + "/reference_io/reference.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto shape = [&](const std::string& key) {
    std::vector<int> v;
    const auto k = text.find("\"" + key + "\"");
    if (k == std::string::npos) return v;
    const auto open = text.find('[', k), close = text.find(']', open);
    std::string inner = text.substr(open + 1, close - open - 1);
    for (char& ch : inner)
      if (ch == ',') ch = ' ';
    std::istringstream ss(inner);
    for (int x; ss >> x;) v.push_back(x);
    return v;
  };
  Reference r;
  const auto in_shape = shape("input_shape"), out_shape = shape("output_shape");
  if (in_shape.size() == 4) r.input_points = in_shape[2];
  if (out_shape.size() == 4) r.output_channels = out_shape[3];
  return r;
}
}  // namespace

TEST(CompletionNetwork, MatchesTorchOnTheCommittedReferencePair) {
  // models_onnx/reference_io holds an input and torch's output for the committed ONNX model.
  const Reference ref = readReference();
  const PointCloud input = toCloud(readFloats(kModels + "/reference_io/input.bin"));
  std::vector<float> expected_log_error;
  const PointCloud expected = toCloud(readFloats(kModels + "/reference_io/output.bin"), ref.output_channels, &expected_log_error);
  ASSERT_EQ(static_cast<int>(input.size()), ref.input_points);
  ASSERT_FALSE(expected.empty());
  CompletionNetwork net(kModels + "/completion.onnx", static_cast<int>(input.size()), 2);
  ASSERT_EQ(net.outputPoints(), static_cast<int>(expected.size()));
  EXPECT_EQ(net.estimatesErrors(), ref.output_channels == 4);
  std::vector<float> errors;
  const PointCloud out = net.run(input, &errors);
  // The error head's estimate comes back as a distance: exp(log distance).
  ASSERT_EQ(errors.size(), expected_log_error.size());
  for (size_t i = 0; i < errors.size(); ++i) EXPECT_NEAR(std::log(errors[i]), expected_log_error[i], 1e-3) << i;
  float max_diff = 0.f;
  for (size_t i = 0; i < out.size(); ++i) max_diff = std::max(max_diff, (out[i] - expected[i]).cwiseAbs().maxCoeff());
  EXPECT_LT(max_diff, 1e-4f);
}

TEST(CompletionNetwork, PredictionIsInTheWorldFrameOfTheObservation) {
  // The reference partial moved to a world position 100 m away and scaled by 7: the completion
  // comes back there (normalise -> network -> denormalise).
  const Reference ref = readReference();
  const PointCloud input = toCloud(readFloats(kModels + "/reference_io/input.bin"));
  const std::size_t outputs = readFloats(kModels + "/reference_io/output.bin").size() / ref.output_channels;
  PointCloud world;
  for (const auto& p : input) world.push_back(p * 7.f + Point(100.f, -50.f, 3.f));
  PredictorConfig c;
  c.type = "network";
  c.model_path = kModels + "/completion.onnx";
  c.input_points = ref.input_points;
  c.filter.enabled = false;  // the network's output alone
  const PointCloud pred = Predictor::create(c)->predict(world);
  ASSERT_EQ(pred.size(), outputs);
  Eigen::Vector3f mean = Eigen::Vector3f::Zero();
  for (const auto& p : pred) mean += p;
  mean /= static_cast<float>(pred.size());
  EXPECT_LT((mean - Eigen::Vector3f(100.f, -50.f, 3.f)).norm(), 7.f * 1.5f);
}

TEST(CompletionNetwork, BadModelFilesAreClearErrors) {
  const std::string dir = test::tempDir("onnx");
  auto message = [](const std::string& path, int n) {
    try {
      CompletionNetwork net(path, n, 1);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(dir + "/missing.onnx", 2048).find("does not exist"), std::string::npos);
  const std::string corrupt = test::writeFile(dir, "corrupt.onnx", "this is not a protobuf");
  const std::string m = message(corrupt, 2048);
  EXPECT_NE(m.find("corrupt.onnx"), std::string::npos) << m;
  // The real model with the wrong number of input points: a shape mismatch, named.
  const std::string wrong = message(kModels + "/completion.onnx", 1000);
  EXPECT_NE(wrong.find("completion.onnx"), std::string::npos) << wrong;
  PredictorConfig c;
  c.type = "network";
  EXPECT_THROW(Predictor::create(c), InputError);  // no model_path
}
