// Benchmark (prints figures, asserts nothing): completion-network inference in C++ through
// OpenCV dnn, the raw network call and the full prediction (normalise + farthest-point sampling
// + network + denormalise) from a fused cloud of `--observed` points.
//   mapnbv_benchmark_completion [--model models_onnx/completion.onnx] [--threads 2] [--runs 30]
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "mapnbv/common/command_line.h"
#include "mapnbv/completion/network_predictor.h"

using namespace mapnbv;

namespace {
const char* kUsage =
    "usage: mapnbv_benchmark_completion [--model models_onnx/completion.onnx] [--threads 2] [--runs 30]\n"
    "  [--observed 6000 (points of the fused cloud)] [--input-points 1024 (the network's N, as prediction.yaml)]\n"
    "Completion-network inference in C++ through OpenCV dnn (prints figures).\n";
}  // namespace
using Clock = std::chrono::steady_clock;

int main(int argc, char** argv) {
  std::string model = MAPNBV_DEFAULT_MODEL;
  int threads = 2, runs = 30, observed_points = 6000, input_points = 1024;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    if (p.flag() == "--model") model = p.value();
    else if (p.flag() == "--threads") threads = p.intIn(1, 256);
    else if (p.flag() == "--runs") runs = p.intIn(1, 100000);
    else if (p.flag() == "--observed") observed_points = p.intIn(1, 10000000);
    else if (p.flag() == "--input-points") input_points = p.intIn(1, 1000000);
    else p.unknown();
  }
  try {
    const auto t_load = Clock::now();
    CompletionNetwork net(model, input_points, threads);
    const double load_ms = std::chrono::duration<double, std::milli>(Clock::now() - t_load).count();
    // A one-sided fused cloud: half of a 20 m ellipsoid.
    PointCloud observed;
    for (int i = 0; i < observed_points; ++i) {
      const double z = 1.0 - 2.0 * (i + 0.5) / observed_points, r = std::sqrt(1.0 - z * z), a = 2.399963 * i;
      const Eigen::Vector3f p(static_cast<float>(10 * r * std::cos(a)), static_cast<float>(3 * r * std::sin(a)),
                              static_cast<float>(2 * z + 5));
      if (p.y() < 0.5f) observed.push_back(p);
    }
    std::vector<double> t_net, t_full;
    const PointCloud sampled(observed.begin(), observed.begin() + std::min<size_t>(observed.size(), input_points));
    PointCloud input = sampled;
    input.resize(input_points, sampled.back());
    for (int r = 0; r < runs; ++r) {
      auto t0 = Clock::now();
      net.run(input);
      auto t1 = Clock::now();
      net.complete(observed);
      auto t2 = Clock::now();
      t_net.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
      t_full.push_back(std::chrono::duration<double, std::milli>(t2 - t1).count());
    }
    std::sort(t_net.begin(), t_net.end());
    std::sort(t_full.begin(), t_full.end());
    std::printf("model %s: %d -> %d points, loaded and shape-checked in %.0f ms, %d threads, %d runs\n", model.c_str(),
                net.inputPoints(), net.outputPoints(), load_ms, threads, runs);
    std::printf("network call            median %6.1f ms   (target <= 80 ms)\n", t_net[t_net.size() / 2]);
    std::printf("full prediction         median %6.1f ms   (normalise + FPS of %zu points + network + denormalise)\n",
                t_full[t_full.size() / 2], observed.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  }
  return 0;
}
