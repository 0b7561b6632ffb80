#pragma once
// PNG writing and 2-D annotation of rendered images (OpenCV imgcodecs / imgproc).
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "mapnbv_viz/colours.h"

namespace mapnbv {
namespace viz {

// Writes `image` (CV_8UC3 BGR or CV_8UC1) as PNG; throws std::runtime_error naming the path when
// the image is empty or the file cannot be written. Creates no folders.
void writePng(const std::string& path, const cv::Mat& image);

// Font scale for labels on a width x height image: 0.55 at 800x600, proportional to the smaller
// of width / 800 and height / 600, kept within 0.35..1.5.
double labelScale(int width, int height);
// Pixels one text row of that scale takes (text, descenders and spacing).
int textRowHeight(double scale);

// Lines of text (Hershey simplex, anti-aliased), one row each from `top_left` down; with
// `box`, on a translucent white box.
void drawTextLines(cv::Mat& image, const std::vector<std::string>& lines, cv::Point top_left,
                   const Rgb& colour = colours::kBlack, double scale = 0.55, bool box = false);
// One row from `top_left`: per robot a swatch in its palette colour and "robot i" (plus " " +
// suffix[i] when given); a row wider than the image says "r<i>", shrinks its text and at last
// drops the suffixes to fit.
// Returns the x just after the row.
int drawRobotLegendRow(cv::Mat& image, int team_size, cv::Point top_left, double scale,
                       const std::vector<std::string>& suffix = {});
// One row from `top_left`: "candidate gain 0 [viridis bar] max_gain", then a grey swatch for
// unreachable views. Returns the x just after the row.
int drawGainLegendRow(cv::Mat& image, double max_gain, cv::Point top_left, double scale);
// Circle markers in image space: filled disk (end) or ring (start), with a dark outline.
void drawDiskMarker(cv::Mat& image, const cv::Point2d& centre, const Rgb& colour, int radius_px, bool filled);
// Panels side by side (heights must match), separated by gap_px columns of gap_colour.
cv::Mat hconcatPanels(const std::vector<cv::Mat>& panels, int gap_px = 4, const Rgb& gap_colour = colours::kDarkGrey);

}  // namespace viz
}  // namespace mapnbv
