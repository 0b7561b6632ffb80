#pragma once
// Colours for mapnbv_viz: linear 0..1 RGB triples (what OpenGL takes), a fixed colour-blind-friendly
// palette per robot id (Okabe-Ito) and a viridis-like colour map for candidate-view gains.
#include <cstdint>

#include <opencv2/core.hpp>

namespace mapnbv {
namespace viz {

struct Rgb {
  float r = 0.f, g = 0.f, b = 0.f;  // each in [0, 1]

  static Rgb fromHex(std::uint32_t rrggbb);
  static Rgb fromBytes(int r, int g, int b);
  // Blend towards `other`: t = 0 gives *this, t = 1 gives other.
  Rgb mix(const Rgb& other, double t) const;
  // Blend towards white (t = 0: unchanged, t = 1: white).
  Rgb lighter(double t) const;
  // For OpenCV drawing on the BGR image of OffscreenRenderer::image().
  cv::Scalar bgrScalar() const;
  cv::Vec3b bgrBytes() const;
};
static_assert(sizeof(Rgb) == 3 * sizeof(float), "Rgb must be tightly packed (used as a GL colour array)");

namespace colours {
extern const Rgb kWhite, kBlack, kDarkGrey;
extern const Rgb kInfeasible;   // candidate views a robot could not reach (feasible = 0)
extern const Rgb kPrediction;   // predicted (completed) clouds
extern const Rgb kGroundTruth;  // faint ground-truth samples
extern const Rgb kGrid;         // ground grid lines
}  // namespace colours

// Okabe-Ito palette without black, in the order blue, vermillion, bluish green, reddish purple,
// orange, sky blue, yellow; robot ids beyond 6 wrap around. Negative ids give dark grey.
Rgb robotColour(int robot_id);
int robotPaletteSize();

// Viridis (matplotlib's, 11 stops, linear in between): t = 0 dark purple .. t = 1 yellow; t is clamped.
Rgb viridis(double t);
// Colour of a candidate view: feasible = 0 (unreachable) -> colours::kInfeasible (grey); otherwise
// (1 reachable, -1 no path planned: reachability unknown) viridis(gain / max_gain), max_gain <= 0
// giving viridis(0).
Rgb gainColour(double gain, double max_gain, int feasible);

}  // namespace viz
}  // namespace mapnbv
