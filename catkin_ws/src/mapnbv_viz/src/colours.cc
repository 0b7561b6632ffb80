#include "mapnbv_viz/colours.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace mapnbv {
namespace viz {

Rgb Rgb::fromHex(std::uint32_t c) {
  return fromBytes(static_cast<int>((c >> 16) & 0xff), static_cast<int>((c >> 8) & 0xff), static_cast<int>(c & 0xff));
}

Rgb Rgb::fromBytes(int r, int g, int b) {
  return Rgb{static_cast<float>(r) / 255.f, static_cast<float>(g) / 255.f, static_cast<float>(b) / 255.f};
}

Rgb Rgb::mix(const Rgb& o, double t) const {
  const float u = static_cast<float>(std::clamp(t, 0.0, 1.0));
  return Rgb{r + (o.r - r) * u, g + (o.g - g) * u, b + (o.b - b) * u};
}

Rgb Rgb::lighter(double t) const { return mix(colours::kWhite, t); }

namespace {
int toByte(float v) { return static_cast<int>(std::lround(std::clamp(v, 0.f, 1.f) * 255.f)); }
}  // namespace

cv::Scalar Rgb::bgrScalar() const { return cv::Scalar(toByte(b), toByte(g), toByte(r)); }
cv::Vec3b Rgb::bgrBytes() const {
  return cv::Vec3b(static_cast<uchar>(toByte(b)), static_cast<uchar>(toByte(g)), static_cast<uchar>(toByte(r)));
}

namespace colours {
const Rgb kWhite{1.f, 1.f, 1.f};
const Rgb kBlack{0.f, 0.f, 0.f};
const Rgb kDarkGrey = Rgb::fromHex(0x404040);
const Rgb kInfeasible = Rgb::fromHex(0x8c8c8c);
const Rgb kPrediction = Rgb::fromHex(0xb4b4b4);
const Rgb kGroundTruth = Rgb::fromHex(0xe4e4e4);
const Rgb kGrid = Rgb::fromHex(0xd8d8d8);
}  // namespace colours

namespace {
// Okabe & Ito (2008), "Color Universal Design"; black left out (text and outlines use it).
const std::array<std::uint32_t, 7> kOkabeIto = {0x0072B2, 0xD55E00, 0x009E73, 0xCC79A7, 0xE69F00, 0x56B4E9, 0xF0E442};
// matplotlib viridis sampled at t = 0, 0.1, ..., 1.
const std::array<std::uint32_t, 11> kViridis = {0x440154, 0x482475, 0x414487, 0x355F8D, 0x2A788E, 0x21918C,
                                                0x22A884, 0x44BF70, 0x7AD151, 0xBDDF26, 0xFDE725};
}  // namespace

Rgb robotColour(int robot_id) {
  if (robot_id < 0) return colours::kDarkGrey;
  return Rgb::fromHex(kOkabeIto[static_cast<std::size_t>(robot_id) % kOkabeIto.size()]);
}

int robotPaletteSize() { return static_cast<int>(kOkabeIto.size()); }

Rgb viridis(double t) {
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), kViridis.size() - 2);
  return Rgb::fromHex(kViridis[i]).mix(Rgb::fromHex(kViridis[i + 1]), t - static_cast<double>(i));
}

Rgb gainColour(double gain, double max_gain, int feasible) {
  if (feasible == 0) return colours::kInfeasible;
  return viridis(max_gain > 0.0 ? gain / max_gain : 0.0);
}

}  // namespace viz
}  // namespace mapnbv
