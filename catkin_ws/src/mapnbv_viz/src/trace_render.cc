#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include <opencv2/imgproc.hpp>

#include "mapnbv/common/errors.h"
#include "mapnbv_viz/image_io.h"
#include "mapnbv_viz/trace.h"

namespace mapnbv {
namespace viz {

namespace fs = std::filesystem;

namespace {

// What one image shows: captures with round < capture_limit; paths with round < capture_limit
// solid and (round image only) the path of `round` dashed; predictions and candidates of `round`.
struct Stage {
  int round = 0;
  bool final = false;
  int captureLimit() const { return final ? INT_MAX : round; }
};

double sceneScale(const MissionTrace& t) {
  const double d = t.info.object_box.isEmpty() ? 0.0 : t.info.object_box.diagonal().norm();
  return d > 1e-6 ? d : 1.0;
}

std::string header(const MissionTrace& t) {
  std::ostringstream s;
  s << (t.info.strategy.empty() ? "?" : t.info.strategy) << ", " << t.numRobots()
    << (t.numRobots() == 1 ? " robot" : " robots");
  return s.str();
}

std::vector<std::string> labelLines(const MissionTrace& t, const TraceStyle& style, const std::string& what) {
  std::vector<std::string> lines;
  if (!style.title.empty()) lines.push_back(style.title);
  lines.push_back(what);
  std::string info = header(t);
  if (!t.info.object_id.empty()) {
    // The writer falls back to the mesh path: show its file name only.
    const std::string id = t.info.object_id.find('/') != std::string::npos
                               ? fs::path(t.info.object_id).filename().string()
                               : t.info.object_id;
    info += ", object: " + id;
  }
  lines.push_back(info);
  return lines;
}

// The panel: header text, the rendered view, footer rows (filled in by the caller).
cv::Mat composePanel(const cv::Mat& view, const PanelLayout& layout, const std::vector<std::string>& lines) {
  cv::Mat panel(layout.height, layout.width, CV_8UC3, colours::kWhite.bgrScalar());
  view.copyTo(panel(cv::Rect(0, layout.header_px, view.cols, view.rows)));
  if (layout.header_px > 0) {
    drawTextLines(panel, lines, cv::Point(4, 2), colours::kBlack, layout.text_scale);
    cv::line(panel, cv::Point(0, layout.header_px - 1), cv::Point(layout.width - 1, layout.header_px - 1),
             colours::kGrid.bgrScalar());
  }
  if (layout.footer_px > 0)
    cv::line(panel, cv::Point(0, layout.height - layout.footer_px), cv::Point(layout.width - 1, layout.height - layout.footer_px),
             colours::kGrid.bgrScalar());
  return panel;
}

cv::Point footerRow(const PanelLayout& layout, int row) {
  return cv::Point(6, layout.height - layout.footer_px + 2 + row * textRowHeight(layout.text_scale));
}

int headerLines(const TraceStyle& style) { return style.title.empty() ? 2 : 3; }

void drawGroundAndTruth(OffscreenRenderer& r, const MissionTrace& t, const TraceStyle& style) {
  if (style.ground_grid && t.info.has_ground) {
    Eigen::AlignedBox3d all;
    for (const auto& p : t.extentPoints()) all.extend(p);
    if (!all.isEmpty()) {
      const Eigen::Vector2d c = all.center().head<2>();
      const double extent = 0.6 * std::max(all.sizes().x(), all.sizes().y()) + 0.1 * sceneScale(t);
      r.drawGroundGrid(t.info.ground_height, extent, 0.0, colours::kGrid, c, 1.f);
    }
  }
  if (style.ground_truth && !t.ground_truth.empty())
    r.drawPoints(t.ground_truth, colours::kGroundTruth, style.ground_truth_point_px, /*write_depth=*/false);
}

void drawObserved(OffscreenRenderer& r, const MissionTrace& t, int capture_limit, float size_px, double lighten) {
  PointCloud pts;
  std::vector<Rgb> cols;
  for (const auto& c : t.captures) {
    if (c.round >= capture_limit) continue;
    const Rgb col = robotColour(c.robot).lighter(lighten);
    pts.insert(pts.end(), c.cloud.begin(), c.cloud.end());
    cols.insert(cols.end(), c.cloud.size(), col);
  }
  r.drawPoints(pts, cols, size_px, true);
}

// Latest capture (largest round, then sequence) of each robot among those with round < limit.
std::map<int, const TraceCapture*> latestCaptures(const MissionTrace& t, int capture_limit) {
  std::map<int, const TraceCapture*> out;
  for (const auto& c : t.captures) {
    if (c.round >= capture_limit) continue;
    auto& best = out[c.robot];
    if (!best || std::make_tuple(c.round, c.sequence) >= std::make_tuple(best->round, best->sequence)) best = &c;
  }
  return out;
}

void drawCaptureMarkers(OffscreenRenderer& r, const MissionTrace& t, int capture_limit) {
  for (const auto& c : t.captures)
    if (c.round < capture_limit) r.drawPoints(std::vector<Eigen::Vector3d>{c.position}, robotColour(c.robot), 6.f);
  for (const auto& [robot, c] : latestCaptures(t, capture_limit)) {
    r.drawPoints(std::vector<Eigen::Vector3d>{c->position}, colours::kBlack, 14.f);
    r.drawPoints(std::vector<Eigen::Vector3d>{c->position}, robotColour(robot), 10.f);
  }
}

void drawPaths(OffscreenRenderer& r, const MissionTrace& t, const Stage& st, float width_px) {
  for (const auto& p : t.paths) {
    if (p.round < st.captureLimit()) r.drawLineStrip(p.waypoints, robotColour(p.robot), width_px, false);
    else if (!st.final && p.round == st.round) r.drawLineStrip(p.waypoints, robotColour(p.robot), width_px, true);
  }
}

struct MergedCandidate {
  Eigen::Vector3d position, direction;
  double gain = 0.0;
  int feasible = -1;
};

// Candidates of `round`, merged over robots (same pose): best gain among the robots for which it is
// not unreachable (feasible != 0); feasible 1 if any robot reaches it, else -1 if any robot did not
// plan it, else 0. Also returns the round's best such gain in *max_gain.
std::vector<MergedCandidate> mergedCandidates(const MissionTrace& t, int round, double* max_gain) {
  std::map<std::tuple<long long, long long, long long, long long, long long>, MergedCandidate> by_pose;
  double best_feasible = 0.0, best_any = 0.0;
  bool any_feasible = false;
  const auto q = [](double v) { return static_cast<long long>(std::llround(v * 1e4)); };
  for (const auto& c : t.candidates) {
    if (c.round != round) continue;
    auto key = std::make_tuple(q(c.position.x()), q(c.position.y()), q(c.position.z()), q(c.yaw), q(c.pitch));
    auto it = by_pose.find(key);
    if (it == by_pose.end()) {
      MergedCandidate m;
      m.position = c.position;
      m.direction = c.direction();
      m.gain = c.gain;
      m.feasible = c.feasible;
      by_pose.emplace(key, m);
    } else {
      MergedCandidate& m = it->second;
      if (c.feasible != 0 && (m.feasible == 0 || c.gain > m.gain)) m.gain = c.gain;
      else if (m.feasible == 0 && c.feasible == 0) m.gain = std::max(m.gain, c.gain);
      m.feasible = (m.feasible == 1 || c.feasible == 1) ? 1 : (m.feasible == -1 || c.feasible == -1) ? -1 : 0;
    }
    best_any = std::max(best_any, c.gain);
    if (c.feasible != 0) {
      any_feasible = true;
      best_feasible = std::max(best_feasible, c.gain);
    }
  }
  *max_gain = any_feasible ? best_feasible : best_any;
  std::vector<MergedCandidate> out;
  for (auto& kv : by_pose) out.push_back(kv.second);
  // Draw unreachable first, then by gain, so the best views end up on top where arrows overlap.
  std::sort(out.begin(), out.end(), [](const MergedCandidate& a, const MergedCandidate& b) {
    return std::make_tuple(a.feasible != 0, a.gain) < std::make_tuple(b.feasible != 0, b.gain);
  });
  return out;
}

double drawCandidates(OffscreenRenderer& r, const MissionTrace& t, int round, const TraceStyle& style) {
  double max_gain = 0.0;
  const std::vector<MergedCandidate> merged = mergedCandidates(t, round, &max_gain);
  const double len = 0.15 * sceneScale(t);
  for (const auto& m : merged)
    r.drawArrow(m.position, m.direction, len, gainColour(m.gain, max_gain, m.feasible), style.candidate_width_px, 0.35);
  for (const auto& c : t.candidates)
    if (c.round == round && c.chosen)
      r.drawArrow(c.position, c.direction(), 1.5 * len, robotColour(c.robot), style.chosen_width_px, 0.35);
  return merged.empty() ? -1.0 : max_gain;
}

cv::Mat renderStage(OffscreenRenderer& r, const MissionTrace& t, const Stage& st, ViewKind view,
                    const PanelLayout& layout, const TraceStyle& style) {
  r.setCamera(traceCamera(t, view, layout));
  r.clear(colours::kWhite);
  r.setDepthTest(true);
  drawGroundAndTruth(r, t, style);
  if (!st.final)
    for (const auto& p : t.predictions)
      if (p.round == st.round) r.drawPoints(p.cloud, colours::kPrediction, style.prediction_point_px, false);
  drawObserved(r, t, st.captureLimit(), style.observed_point_px, 0.0);
  drawPaths(r, t, st, style.path_width_px);
  drawCaptureMarkers(r, t, st.captureLimit());
  double max_gain = -1.0;
  if (!st.final) max_gain = drawCandidates(r, t, st.round, style);
  std::string what;
  if (st.final) {
    what = "final state (" + std::to_string(t.rounds) + (t.rounds == 1 ? " round)" : " rounds)");
  } else {
    what = "round " + std::to_string(st.round) + " of " + std::to_string(t.rounds) + ": state when it is decided";
  }
  cv::Mat panel = composePanel(r.image(), layout, labelLines(t, style, what));
  if (layout.footer_px > 0) {
    drawRobotLegendRow(panel, t.numRobots(), footerRow(layout, 0), layout.text_scale);
    if (max_gain >= 0.0) drawGainLegendRow(panel, max_gain, footerRow(layout, 1), layout.text_scale);
    else if (st.final) drawTextLines(panel, {"paths: flown legs; squares: capture positions"}, footerRow(layout, 1),
                                     colours::kDarkGrey, layout.text_scale);
  }
  return panel;
}

double pathLength(const std::vector<Eigen::Vector3d>& w) {
  double s = 0.0;
  for (std::size_t i = 1; i < w.size(); ++i) s += (w[i] - w[i - 1]).norm();
  return s;
}

}  // namespace

PanelLayout panelLayout(int width, int height, const TraceStyle& style) {
  PanelLayout l;
  l.width = width;
  l.height = height;
  l.text_scale = labelScale(width, height);
  if (style.labels) {
    const int row = textRowHeight(l.text_scale);
    l.header_px = headerLines(style) * row + 6;
    l.footer_px = 2 * row + 4;
    if (l.viewHeight() < height / 2) l.header_px = l.footer_px = 0;  // too small for labels
  }
  return l;
}

RenderCamera traceCamera(const MissionTrace& trace, ViewKind view, const PanelLayout& layout) {
  return fitCamera(view, trace.info.object_box, layout.width, layout.viewHeight(), trace.extentPoints());
}

Eigen::Vector2d panelPixel(const MissionTrace& trace, ViewKind view, const PanelLayout& layout,
                           const Eigen::Vector3d& world) {
  return traceCamera(trace, view, layout).project(world) + Eigen::Vector2d(0.0, layout.header_px);
}

cv::Mat renderRound(OffscreenRenderer& renderer, const MissionTrace& trace, int round, ViewKind view,
                    const PanelLayout& layout, const TraceStyle& style) {
  Stage st;
  st.round = round;
  return renderStage(renderer, trace, st, view, layout, style);
}

cv::Mat renderFinal(OffscreenRenderer& renderer, const MissionTrace& trace, ViewKind view, const PanelLayout& layout,
                    const TraceStyle& style) {
  Stage st;
  st.final = true;
  st.round = trace.rounds;
  return renderStage(renderer, trace, st, view, layout, style);
}

cv::Mat renderPathsTop(OffscreenRenderer& r, const MissionTrace& t, const PanelLayout& layout, const TraceStyle& style) {
  r.setCamera(traceCamera(t, ViewKind::kTop, layout));
  r.clear(colours::kWhite);
  r.setDepthTest(true);
  drawGroundAndTruth(r, t, style);
  drawObserved(r, t, INT_MAX, style.observed_point_px, 0.55);
  r.setDepthTest(false);  // flight paths on top of the object, whatever their height
  const int n = t.numRobots();
  std::vector<double> flown(static_cast<std::size_t>(n), 0.0);
  std::map<int, std::vector<Eigen::Vector3d>> route;  // all legs of each robot, in round order
  for (const auto& p : t.paths) {
    r.drawLineStrip(p.waypoints, robotColour(p.robot), style.path_width_px + 0.5f, false);
    flown[static_cast<std::size_t>(p.robot)] += pathLength(p.waypoints);
    auto& w = route[p.robot];
    w.insert(w.end(), p.waypoints.begin(), p.waypoints.end());
  }
  for (const auto& c : t.captures) r.drawPoints(std::vector<Eigen::Vector3d>{c.position}, robotColour(c.robot), 5.f);
  r.setDepthTest(true);
  cv::Mat img = composePanel(r.image(), layout,
                             labelLines(t, style, "flight paths, top view (+x right, +y up)"));
  // Start / end markers: first and last waypoint flown (captures when the trace has no paths).
  const cv::Rect view_rect(0, layout.header_px, layout.width, layout.viewHeight());
  cv::Mat view = img(view_rect);
  for (int robot = 0; robot < n; ++robot) {
    std::vector<Eigen::Vector3d> w = route[robot];
    if (w.empty()) {
      std::vector<const TraceCapture*> cs;
      for (const auto& c : t.captures)
        if (c.robot == robot) cs.push_back(&c);
      std::stable_sort(cs.begin(), cs.end(), [](const TraceCapture* a, const TraceCapture* b) {
        return std::make_tuple(a->round, a->sequence) < std::make_tuple(b->round, b->sequence);
      });
      for (const auto* c : cs) w.push_back(c->position);
    }
    if (w.empty()) continue;
    const Eigen::Vector2d s = r.project(w.front()), e = r.project(w.back());
    const int rad = std::max(4, static_cast<int>(std::lround(12 * layout.text_scale)));
    drawDiskMarker(view, cv::Point2d(e.x(), e.y()), robotColour(robot), rad, true);
    drawDiskMarker(view, cv::Point2d(s.x(), s.y()), robotColour(robot), rad + 2, false);
  }
  if (layout.footer_px > 0) {
    std::vector<std::string> suffix;
    for (double d : flown) {
      char buf[48];
      std::snprintf(buf, sizeof(buf), "(%.1f m)", d);
      suffix.emplace_back(t.has_paths ? buf : "");
    }
    drawRobotLegendRow(img, n, footerRow(layout, 0), layout.text_scale, suffix);
    drawTextLines(img, {"ring: start, disk: end, squares: capture positions"}, footerRow(layout, 1),
                  colours::kDarkGrey, layout.text_scale);
  }
  return img;
}

std::vector<int> parseRounds(const std::string& spec, int num_rounds, bool drop_out_of_range) {
  std::vector<int> out;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(std::remove_if(item.begin(), item.end(), [](unsigned char c) { return std::isspace(c); }), item.end());
    if (item.empty()) continue;
    if (item == "all") {
      for (int i = 0; i < num_rounds; ++i) out.push_back(i);
      continue;
    }
    int v = 0;
    if (item == "last") {
      if (num_rounds <= 0) {
        if (drop_out_of_range) continue;
        throw std::invalid_argument("round 'last': the trace has no rounds");
      }
      v = num_rounds - 1;
    } else {
      std::size_t used = 0;
      try {
        v = std::stoi(item, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != item.size())
        throw std::invalid_argument("round '" + item + "' is not a number, 'last' or 'all'");
      if (v < 0 || v >= num_rounds) {
        if (drop_out_of_range) continue;
        throw std::invalid_argument("round " + item + " is outside the trace's rounds 0.." +
                                    std::to_string(num_rounds - 1));
      }
    }
    out.push_back(v);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

std::vector<ViewKind> parseViews(const std::string& spec) {
  std::vector<ViewKind> out;
  std::stringstream ss(spec);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item.erase(std::remove_if(item.begin(), item.end(), [](unsigned char c) { return std::isspace(c); }), item.end());
    if (item.empty()) continue;
    const ViewKind v = parseViewKind(item);
    if (std::find(out.begin(), out.end(), v) == out.end()) out.push_back(v);
  }
  if (out.empty()) throw std::invalid_argument("no views given (expected e.g. iso,top)");
  return out;
}

std::vector<std::string> renderTraceImages(const MissionTrace& trace, const TraceRenderOptions& o, std::ostream* log) {
  std::error_code ec;
  fs::create_directories(o.out_dir, ec);
  if (!fs::is_directory(o.out_dir)) throw InputError(o.out_dir, "cannot create the output folder: " + ec.message());
  std::vector<std::string> written;
  const auto save = [&](const std::string& name, const cv::Mat& img) {
    const std::string path = (fs::path(o.out_dir) / name).string();
    writePng(path, img);
    written.push_back(path);
    if (log) *log << "wrote " << path << " (" << img.cols << "x" << img.rows << ")" << std::endl;
  };
  const PanelLayout layout = panelLayout(o.width, o.height, o.style);
  OffscreenRenderer renderer(traceCamera(trace, o.views.empty() ? ViewKind::kIso : o.views.front(), layout));
  for (const ViewKind view : o.views) {
    const std::string vn = viewKindName(view);
    std::vector<cv::Mat> panels;
    for (const int t : o.rounds) {
      panels.push_back(renderRound(renderer, trace, t, view, layout, o.style));
      save("round_" + std::to_string(t) + "_" + vn + ".png", panels.back());
    }
    panels.push_back(renderFinal(renderer, trace, view, layout, o.style));
    save("final_" + vn + ".png", panels.back());
    save("strip_" + vn + ".png", hconcatPanels(panels));
  }
  save("paths_top.png", renderPathsTop(renderer, trace, layout, o.style));
  return written;
}

}  // namespace viz
}  // namespace mapnbv
