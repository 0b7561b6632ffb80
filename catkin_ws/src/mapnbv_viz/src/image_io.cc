#include "mapnbv_viz/image_io.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace mapnbv {
namespace viz {

void writePng(const std::string& path, const cv::Mat& image) {
  if (image.empty()) throw std::runtime_error(path + ": refusing to write an empty image");
  bool ok = false;
  try {
    ok = cv::imwrite(path, image, {cv::IMWRITE_PNG_COMPRESSION, 3});
  } catch (const cv::Exception& e) {
    throw std::runtime_error(path + ": cannot write PNG: " + e.what());
  }
  if (!ok) throw std::runtime_error(path + ": cannot write PNG (does the folder exist and is it writable?)");
}

namespace {
constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;

void translucentBox(cv::Mat& image, cv::Rect box, double alpha = 0.75) {
  box &= cv::Rect(0, 0, image.cols, image.rows);
  if (box.area() <= 0) return;
  cv::Mat roi = image(box);
  cv::Mat white(roi.size(), roi.type(), cv::Scalar::all(255));
  cv::addWeighted(white, alpha, roi, 1.0 - alpha, 0.0, roi);
}

int textWidth(const std::string& s, double scale) {
  int baseline = 0;
  return cv::getTextSize(s, kFont, scale, 1, &baseline).width;
}

// Baseline of a row starting at `top` (text is ~22 * scale px tall above it).
int baselineOf(int top, double scale) { return top + static_cast<int>(std::lround(25.0 * scale)); }
}  // namespace

double labelScale(int width, int height) {
  const double r = std::min(width / 800.0, height / 600.0);
  return std::clamp(0.55 * r, 0.35, 1.5);
}

int textRowHeight(double scale) { return static_cast<int>(std::lround(36.0 * scale)); }

void drawTextLines(cv::Mat& image, const std::vector<std::string>& lines, cv::Point top_left, const Rgb& colour,
                   double scale, bool box) {
  if (lines.empty()) return;
  const int row = textRowHeight(scale), pad = 3;
  if (box) {
    int w = 0;
    for (const auto& l : lines) w = std::max(w, textWidth(l, scale));
    translucentBox(image, cv::Rect(top_left.x, top_left.y, w + 2 * pad, row * static_cast<int>(lines.size()) + pad));
  }
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const int top = top_left.y + row * static_cast<int>(i);
    cv::putText(image, lines[i], cv::Point(top_left.x + pad, baselineOf(top, scale)), kFont, scale,
                colour.bgrScalar(), 1, cv::LINE_AA);
  }
}

int drawRobotLegendRow(cv::Mat& image, int team_size, cv::Point top_left, double scale,
                       const std::vector<std::string>& suffix) {
  // A row that does not fit the image (large teams) says "r<i>" instead of "robot <i>", then
  // shrinks its text, then drops the suffixes: a legend cut off at the edge loses the robots it
  // names last.
  const auto labels = [&](const std::string& prefix, bool with_suffix) {
    std::vector<std::string> out;
    for (int i = 0; i < team_size; ++i) {
      std::string text = prefix + std::to_string(i);
      if (with_suffix && static_cast<std::size_t>(i) < suffix.size() && !suffix[i].empty()) text += " " + suffix[i];
      out.push_back(text);
    }
    return out;
  };
  const auto rowWidth = [&](const std::vector<std::string>& texts, double s) {
    const int row = textRowHeight(s), sw = std::max(6, static_cast<int>(std::lround(0.5 * row)));
    int w = 0;
    for (const auto& t : texts) w += sw + 4 + textWidth(t, s) + row / 2 + 4;
    return w;
  };
  const int available = image.cols - top_left.x;
  std::vector<std::string> texts = labels("robot ", true);
  if (rowWidth(texts, scale) > available) texts = labels("r", true);
  while (rowWidth(texts, scale) > available && scale > 0.3) scale *= 0.9;
  if (rowWidth(texts, scale) > available) texts = labels("r", false);
  while (rowWidth(texts, scale) > available && scale > 0.1) scale *= 0.9;
  const int row = textRowHeight(scale), sw = std::max(6, static_cast<int>(std::lround(0.5 * row)));
  const int base = baselineOf(top_left.y, scale);
  int x = top_left.x;
  for (int i = 0; i < team_size; ++i) {
    cv::rectangle(image, cv::Rect(x, base - sw, sw, sw), robotColour(i).bgrScalar(), cv::FILLED);
    cv::putText(image, texts[i], cv::Point(x + sw + 4, base), kFont, scale, colours::kBlack.bgrScalar(), 1, cv::LINE_AA);
    x += sw + 4 + textWidth(texts[i], scale) + row / 2 + 4;
  }
  return x;
}

int drawGainLegendRow(cv::Mat& image, double max_gain, cv::Point top_left, double scale) {
  const int row = textRowHeight(scale), sw = std::max(6, static_cast<int>(std::lround(0.5 * row)));
  const int base = baselineOf(top_left.y, scale), bar_w = std::max(40, static_cast<int>(std::lround(160 * scale)));
  const cv::Scalar black = colours::kBlack.bgrScalar();
  int x = top_left.x;
  const auto text = [&](const std::string& s) {
    cv::putText(image, s, cv::Point(x, base), kFont, scale, black, 1, cv::LINE_AA);
    x += textWidth(s, scale) + 4;
  };
  text("candidate gain 0");
  for (int i = 0; i < bar_w; ++i)
    cv::line(image, cv::Point(x + i, base - sw), cv::Point(x + i, base - 1),
             viridis(static_cast<double>(i) / (bar_w - 1)).bgrScalar());
  x += bar_w + 4;
  char hi[32];
  std::snprintf(hi, sizeof(hi), "%.0f", max_gain);
  text(hi);
  x += row / 2;
  cv::rectangle(image, cv::Rect(x, base - sw, sw, sw), colours::kInfeasible.bgrScalar(), cv::FILLED);
  x += sw + 4;
  text("unreachable");
  return x;
}

void drawDiskMarker(cv::Mat& image, const cv::Point2d& centre, const Rgb& colour, int radius_px, bool filled) {
  const cv::Point c(static_cast<int>(std::lround(centre.x)), static_cast<int>(std::lround(centre.y)));
  const cv::Scalar dark = colours::kBlack.bgrScalar();
  if (filled) {
    cv::circle(image, c, radius_px, colour.bgrScalar(), cv::FILLED, cv::LINE_AA);
    cv::circle(image, c, radius_px, dark, 1, cv::LINE_AA);
  } else {
    cv::circle(image, c, radius_px, dark, 4, cv::LINE_AA);
    cv::circle(image, c, radius_px, colour.bgrScalar(), 2, cv::LINE_AA);
  }
}

cv::Mat hconcatPanels(const std::vector<cv::Mat>& panels, int gap_px, const Rgb& gap_colour) {
  if (panels.empty()) return cv::Mat();
  std::vector<cv::Mat> parts;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    if (panels[i].rows != panels[0].rows || panels[i].type() != panels[0].type())
      throw std::invalid_argument("hconcatPanels: panels must have the same height and type");
    if (i > 0 && gap_px > 0) parts.emplace_back(panels[0].rows, gap_px, panels[0].type(), gap_colour.bgrScalar());
    parts.push_back(panels[i]);
  }
  cv::Mat out;
  cv::hconcat(parts, out);
  return out;
}

}  // namespace viz
}  // namespace mapnbv
