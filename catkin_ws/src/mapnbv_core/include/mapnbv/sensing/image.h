#pragma once
// Minimal row-major image container, so the core does not depend on OpenCV or ROS.
#include <cstdint>
#include <vector>

namespace mapnbv {

template <typename T>
struct Image {
  int width = 0;
  int height = 0;
  std::vector<T> data;

  Image() = default;
  Image(int w, int h, T fill = T()) : width(w), height(h), data(static_cast<std::size_t>(w) * h, fill) {}
  void resize(int w, int h, T fill = T()) {
    width = w;
    height = h;
    data.assign(static_cast<std::size_t>(w) * h, fill);
  }
  T& at(int u, int v) { return data[static_cast<std::size_t>(v) * width + u]; }
  const T& at(int u, int v) const { return data[static_cast<std::size_t>(v) * width + u]; }
  bool empty() const { return data.empty(); }
};

using DepthImage = Image<float>;        // metres, REP-118 (32FC1)
using LabelImage = Image<std::uint8_t>; // mapnbv::Label values

}  // namespace mapnbv
