#pragma once
// Mission traces (folder format: mapnbv_core/include/mapnbv/evaluation/mission_trace.h) read back
// for drawing, and the scenes mapnbv_render_trace draws from them.
//
// "State when round t is decided" (round_<t>_<view>.png):
//   observed    every capture with round < t (the initial captures have round -1), each point in
//               the colour of the robot that captured it, plus a marker at each capture position
//               (bigger for each robot's latest one: where it stands when round t is decided)
//   predictions the clouds the robots planned on in round t (light grey, small points)
//   candidates  round t's candidate views as arrows coloured by gain (viridis, normalised by the
//               round's best gain among views not known to be unreachable; grey = unreachable,
//               feasible = 0; views without a planned path, feasible = -1, keep their gain colour).
//               A view scored by several robots is drawn once, with the best gain over the robots
//               that are not known to be unable to reach it. The chosen views: bold arrows in the
//               choosing robot's colour.
//   paths       flown in rounds < t: solid lines; round t's path (to the chosen view): dashed
//   ground truth faint points (unless disabled)
// Final state (final_<view>.png, last strip panel): every capture, every path, no candidates.
#include <cstdint>
#include <map>
#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "mapnbv/common/types.h"
#include "mapnbv/evaluation/mission_trace.h"
#include "mapnbv_viz/offscreen_renderer.h"

namespace mapnbv {
namespace viz {

// A CSV file with a header row, read whole. Cells are trimmed; "quoted, cells" are unquoted.
class CsvTable {
 public:
  // Throws mapnbv::InputError naming the file when it is missing, empty or has ragged rows.
  static CsvTable read(const std::string& path);
  const std::string& path() const { return path_; }
  const std::vector<std::string>& header() const { return header_; }
  std::size_t rows() const { return rows_.size(); }
  bool hasColumn(const std::string& name) const;
  // Index of a column; throws InputError(path, "missing column 'name' ...") when absent.
  std::size_t column(const std::string& name) const;
  const std::string& cell(std::size_t row, std::size_t col) const { return rows_[row][col]; }
  // Typed cells; throw InputError naming the file, the line and the column when they do not parse.
  double number(std::size_t row, std::size_t col) const;
  long long integer(std::size_t row, std::size_t col) const;

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
  std::vector<int> lines_;  // file line of each row (1-based), for messages
};

struct TraceCapture {
  int robot = 0, round = -1;
  std::uint64_t sequence = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0;
  std::size_t points = 0;  // as listed in captures.csv
  std::string file;        // relative to the trace folder
  PointCloud cloud;        // world frame
};

struct TracePrediction {
  int robot = 0, round = 0;
  std::size_t points = 0;
  std::string file;
  PointCloud cloud;
};

struct TraceCandidate {
  int robot = 0, round = 0, index = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double yaw = 0.0, pitch = 0.0, gain = 0.0;
  int feasible = -1;  // 1 reachable, 0 unreachable, -1 not planned
  bool chosen = false;
  // Viewing direction: yaw about z, then pitch about the body y (> 0 looks down).
  Eigen::Vector3d direction() const;
};

struct TracePath {
  int robot = 0, round = 0;
  std::vector<Eigen::Vector3d> waypoints;  // ordered by k
};

struct MissionTrace {
  std::string dir;
  TraceInfo info;  // mapnbv::TraceInfo: object, strategy, team size, box, ground
  int rounds = 0;
  std::vector<TraceCapture> captures;        // in file order
  std::vector<TracePrediction> predictions;  // empty when predictions.csv is absent
  std::vector<TraceCandidate> candidates;    // empty when candidates.csv is absent
  std::vector<TracePath> paths;              // sorted by (robot, round); empty when paths.csv is absent
  PointCloud ground_truth;                   // empty when ground_truth.ply is absent (or not loaded)
  bool has_predictions = false, has_candidates = false, has_paths = false, has_ground_truth = false;

  // max(team_size, 1 + the largest robot id in any file).
  int numRobots() const;
  // Everything that should fit in a view: object box corners, capture positions, candidate views,
  // path waypoints.
  std::vector<Eigen::Vector3d> extentPoints() const;
};

// Reads trace.yaml and captures.csv (required) and predictions.csv, candidates.csv, paths.csv,
// ground_truth.ply (each optional) with the PLY files they name. Throws mapnbv::InputError naming
// the file (and key or column) on a missing required file, key or column, or a bad value.
MissionTrace readMissionTrace(const std::string& dir, bool load_ground_truth = true);

// ---- scene composition -------------------------------------------------------------------------

struct TraceStyle {
  bool ground_truth = true;  // faint ground-truth points
  bool ground_grid = true;   // grid on the ground plane (when the trace has one)
  bool labels = true;        // text label, robot legend, gain colour bar
  std::string title;         // first label line when not empty
  float observed_point_px = 2.f, prediction_point_px = 1.f, ground_truth_point_px = 1.f;
  float path_width_px = 2.5f, candidate_width_px = 1.5f, chosen_width_px = 4.f;
};

// A panel (one image, or one strip panel) of width x height: a header band with the text label
// (title, "round t of R", strategy, team size, object), the 3-D view, and a footer band with the
// robot legend and (round images) the gain colour bar. Without labels the view fills the panel.
struct PanelLayout {
  int width = 800, height = 600;
  int header_px = 0, footer_px = 0;
  double text_scale = 0.55;
  int viewHeight() const { return height - header_px - footer_px; }
};
PanelLayout panelLayout(int width, int height, const TraceStyle& style);

// The camera of a panel's 3-D view (width x viewHeight()) for `view`: fits the object box and
// trace.extentPoints(), the same for every panel of that view. A point lands in the panel at
// camera.project(p) + (0, layout.header_px).
RenderCamera traceCamera(const MissionTrace& trace, ViewKind view, const PanelLayout& layout);
// Panel pixel (u right, v down) of a world point in a panel drawn by the functions below.
Eigen::Vector2d panelPixel(const MissionTrace& trace, ViewKind view, const PanelLayout& layout,
                           const Eigen::Vector3d& world);

// The functions below set the renderer's camera (traceCamera) and return a layout.width x
// layout.height CV_8UC3 BGR panel.
// State when round `round` is decided (see the top of this file). round in [0, trace.rounds)
// (larger values are allowed and show everything captured before them).
cv::Mat renderRound(OffscreenRenderer& renderer, const MissionTrace& trace, int round, ViewKind view,
                    const PanelLayout& layout, const TraceStyle& style);
// Final state: all captures and paths.
cv::Mat renderFinal(OffscreenRenderer& renderer, const MissionTrace& trace, ViewKind view, const PanelLayout& layout,
                    const TraceStyle& style);
// Top-down flight paths (Fig. 5 analogue) over the final observed cloud (lightened robot
// colours), drawn on top whatever their height; start: ring, end: disk; distance flown per robot.
cv::Mat renderPathsTop(OffscreenRenderer& renderer, const MissionTrace& trace, const PanelLayout& layout,
                       const TraceStyle& style);

// "0,1,last", "all", "2" -> sorted unique round numbers in [0, num_rounds). "last" is
// num_rounds - 1. Out-of-range numbers throw std::invalid_argument unless drop_out_of_range.
std::vector<int> parseRounds(const std::string& spec, int num_rounds, bool drop_out_of_range = false);
// "iso,top" -> views (throws std::invalid_argument on an unknown one).
std::vector<ViewKind> parseViews(const std::string& spec);

struct TraceRenderOptions {
  std::string out_dir;
  std::vector<int> rounds;       // already resolved (parseRounds)
  std::vector<ViewKind> views = {ViewKind::kIso, ViewKind::kTop};
  int width = 800, height = 600;
  TraceStyle style;
};

// Writes round_<t>_<view>.png, strip_<view>.png, final_<view>.png for each view and round, and
// paths_top.png into out_dir (created when missing). Prints "wrote PATH (WxH)" per image to `log`
// (when not null). Returns the paths written.
std::vector<std::string> renderTraceImages(const MissionTrace& trace, const TraceRenderOptions& options,
                                           std::ostream* log = nullptr);

}  // namespace viz
}  // namespace mapnbv
