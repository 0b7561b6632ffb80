#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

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

PointCloud toCloud(const std::vector<float>& f) {
  PointCloud c;
  for (size_t i = 0; i + 2 < f.size(); i += 3) c.emplace_back(f[i], f[i + 1], f[i + 2]);
  return c;
}
}  // namespace

TEST(CompletionNetwork, MatchesTorchOnTheCommittedReferencePair) {
  // models_onnx/reference_io holds an input and torch's output for the committed ONNX model.
  const PointCloud input = toCloud(readFloats(kModels + "/reference_io/input.bin"));
  const PointCloud expected = toCloud(readFloats(kModels + "/reference_io/output.bin"));
  ASSERT_EQ(input.size(), 2048u);
  ASSERT_FALSE(expected.empty());
  CompletionNetwork net(kModels + "/completion.onnx", static_cast<int>(input.size()), 2);
  ASSERT_EQ(net.outputPoints(), static_cast<int>(expected.size()));
  const PointCloud out = net.run(input);
  float max_diff = 0.f;
  for (size_t i = 0; i < out.size(); ++i) max_diff = std::max(max_diff, (out[i] - expected[i]).cwiseAbs().maxCoeff());
  EXPECT_LT(max_diff, 1e-4f);
}

TEST(CompletionNetwork, PredictionIsInTheWorldFrameOfTheObservation) {
  // The reference partial moved to a world position 100 m away and scaled by 7: the completion
  // comes back there (normalise -> network -> denormalise).
  const PointCloud input = toCloud(readFloats(kModels + "/reference_io/input.bin"));
  PointCloud world;
  for (const auto& p : input) world.push_back(p * 7.f + Point(100.f, -50.f, 3.f));
  PredictorConfig c;
  c.type = "network";
  c.model_path = kModels + "/completion.onnx";
  c.filter.enabled = false;  // the network's output alone
  const PointCloud pred = Predictor::create(c)->predict(world);
  ASSERT_EQ(pred.size(), 2048u);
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
