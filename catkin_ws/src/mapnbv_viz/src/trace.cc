#include "mapnbv_viz/trace.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <tuple>

#include "mapnbv/common/errors.h"
#include "mapnbv/mapping/point_cloud_io.h"

namespace mapnbv {
namespace viz {

namespace fs = std::filesystem;

// ---------------------------------------------------------------------------------------------
// CsvTable

namespace {

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return s.substr(b, e - b + 1);
}

std::vector<std::string> splitCsvLine(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        cell += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        cell += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.push_back(trim(cell));
      cell.clear();
    } else {
      cell += c;
    }
  }
  out.push_back(trim(cell));
  return out;
}

}  // namespace

CsvTable CsvTable::read(const std::string& path) {
  if (!fs::exists(path)) throw InputError(path, "file does not exist");
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open for reading");
  CsvTable t;
  t.path_ = path;
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (trim(line).empty()) continue;
    std::vector<std::string> cells = splitCsvLine(line);
    if (t.header_.empty()) {
      t.header_ = cells;
      continue;
    }
    if (cells.size() != t.header_.size())
      throw InputError(path, "line " + std::to_string(line_no) + " has " + std::to_string(cells.size()) +
                                 " fields but the header has " + std::to_string(t.header_.size()));
    t.rows_.push_back(std::move(cells));
    t.lines_.push_back(line_no);
  }
  if (t.header_.empty()) throw InputError(path, "empty file (expected a header row)");
  return t;
}

bool CsvTable::hasColumn(const std::string& name) const {
  return std::find(header_.begin(), header_.end(), name) != header_.end();
}

std::size_t CsvTable::column(const std::string& name) const {
  const auto it = std::find(header_.begin(), header_.end(), name);
  if (it == header_.end()) {
    std::string have;
    for (const auto& h : header_) have += (have.empty() ? "" : ",") + h;
    throw InputError(path_, "missing column '" + name + "' (header: " + have + ")");
  }
  return static_cast<std::size_t>(it - header_.begin());
}

double CsvTable::number(std::size_t row, std::size_t col) const {
  const std::string& s = rows_.at(row).at(col);
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw InputError(path_, "line " + std::to_string(lines_[row]) + ", column '" + header_[col] + "': '" + s +
                                "' is not a number");
  return v;
}

long long CsvTable::integer(std::size_t row, std::size_t col) const {
  const std::string& s = rows_.at(row).at(col);
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(s.c_str(), &end, 10);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE)
    throw InputError(path_, "line " + std::to_string(lines_[row]) + ", column '" + header_[col] + "': '" + s +
                                "' is not an integer");
  return v;
}

// ---------------------------------------------------------------------------------------------
// Trace

Eigen::Vector3d TraceCandidate::direction() const {
  return Eigen::Vector3d(std::cos(pitch) * std::cos(yaw), std::cos(pitch) * std::sin(yaw), -std::sin(pitch));
}

int MissionTrace::numRobots() const {
  int n = std::max(info.team_size, 0);
  for (const auto& c : captures) n = std::max(n, c.robot + 1);
  for (const auto& c : predictions) n = std::max(n, c.robot + 1);
  for (const auto& c : candidates) n = std::max(n, c.robot + 1);
  for (const auto& c : paths) n = std::max(n, c.robot + 1);
  return n;
}

std::vector<Eigen::Vector3d> MissionTrace::extentPoints() const {
  std::vector<Eigen::Vector3d> out;
  if (!info.object_box.isEmpty())
    for (int i = 0; i < 8; ++i)
      out.push_back(info.object_box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  for (const auto& c : captures) out.push_back(c.position);
  for (const auto& c : candidates) out.push_back(c.position);
  for (const auto& p : paths) out.insert(out.end(), p.waypoints.begin(), p.waypoints.end());
  return out;
}

namespace {

std::string join(const std::string& dir, const std::string& rel) { return (fs::path(dir) / rel).string(); }

YAML::Node requireKey(const YAML::Node& root, const std::string& key, const std::string& file) {
  const YAML::Node n = root[key];
  if (!n || n.IsNull()) throw InputError(file, "missing key '" + key + "'");
  return n;
}

template <typename T>
T scalarAs(const YAML::Node& n, const std::string& key, const std::string& file, const char* what) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw InputError(file, "key '" + key + "' must be " + what);
  }
}

Eigen::Vector3d vec3(const YAML::Node& root, const std::string& key, const std::string& file) {
  const YAML::Node n = requireKey(root, key, file);
  if (!n.IsSequence() || n.size() != 3) throw InputError(file, "key '" + key + "' must be [x, y, z]");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) v[i] = scalarAs<double>(n[i], key, file, "[x, y, z] (numbers)");
  return v;
}

void readInfo(const std::string& dir, MissionTrace& t) {
  const std::string file = join(dir, "trace.yaml");
  if (!fs::exists(file))
    throw InputError(file, "file does not exist (not a mission trace folder, or the mission did not finish)");
  YAML::Node root;
  try {
    root = YAML::LoadFile(file);
  } catch (const YAML::Exception& e) {
    throw InputError(file, std::string("not valid YAML: ") + e.what());
  }
  if (!root.IsMap()) throw InputError(file, "expected a YAML map");
  TraceInfo& info = t.info;
  if (const YAML::Node o = root["object"]) {
    if (o.IsMap()) {
      if (o["id"]) info.object_id = scalarAs<std::string>(o["id"], "object.id", file, "a string");
      if (o["mesh"]) info.mesh = scalarAs<std::string>(o["mesh"], "object.mesh", file, "a string");
    } else if (o.IsScalar()) {
      info.object_id = o.as<std::string>();
    }
  }
  info.strategy = scalarAs<std::string>(requireKey(root, "strategy", file), "strategy", file, "a string");
  info.team_size = scalarAs<int>(requireKey(root, "team_size", file), "team_size", file, "an integer");
  if (root["seed"] && !root["seed"].IsNull()) info.seed = scalarAs<std::uint64_t>(root["seed"], "seed", file, "an integer");
  if (root["voxel_size"] && !root["voxel_size"].IsNull())
    info.voxel_size = scalarAs<double>(root["voxel_size"], "voxel_size", file, "a number");
  const Eigen::Vector3d lo = vec3(root, "object_min", file), hi = vec3(root, "object_max", file);
  if ((hi.array() < lo.array()).any()) throw InputError(file, "object_min must not exceed object_max");
  info.object_box = Eigen::AlignedBox3d(lo, hi);
  info.has_ground = root["ground_height"] && !root["ground_height"].IsNull();
  if (info.has_ground) info.ground_height = scalarAs<double>(root["ground_height"], "ground_height", file, "a number or null");
  t.rounds = scalarAs<int>(requireKey(root, "rounds", file), "rounds", file, "an integer");
  if (t.rounds < 0) throw InputError(file, "key 'rounds' must be >= 0");
}

PointCloud loadCloud(const std::string& dir, const std::string& rel, const std::string& csv) {
  if (rel.empty()) throw InputError(csv, "empty 'file' cell");
  return readPointCloud(join(dir, rel));  // InputError naming the PLY when missing or malformed
}

bool noFile(const std::string& f) { return f.empty() || f == "none" || f == "-"; }

int robotId(const CsvTable& csv, std::size_t row, std::size_t col) {
  const long long id = csv.integer(row, col);
  if (id < 0 || id > 100000)
    throw InputError(csv.path(), "data row " + std::to_string(row + 1) + ": robot_id " + std::to_string(id) +
                                     " is out of range");
  return static_cast<int>(id);
}

}  // namespace

MissionTrace readMissionTrace(const std::string& dir, bool load_ground_truth) {
  if (!fs::is_directory(dir)) throw InputError(dir, "mission trace folder does not exist");
  MissionTrace t;
  t.dir = dir;
  readInfo(dir, t);

  {  // captures.csv (required)
    const CsvTable csv = CsvTable::read(join(dir, "captures.csv"));
    const std::size_t c_robot = csv.column("robot_id"), c_round = csv.column("round"), c_seq = csv.column("sequence"),
                      c_x = csv.column("x"), c_y = csv.column("y"), c_z = csv.column("z"), c_yaw = csv.column("yaw"),
                      c_points = csv.column("points"), c_file = csv.column("file");
    for (std::size_t r = 0; r < csv.rows(); ++r) {
      TraceCapture c;
      c.robot = robotId(csv, r, c_robot);
      c.round = static_cast<int>(csv.integer(r, c_round));
      c.sequence = static_cast<std::uint64_t>(csv.integer(r, c_seq));
      c.position = Eigen::Vector3d(csv.number(r, c_x), csv.number(r, c_y), csv.number(r, c_z));
      c.yaw = csv.number(r, c_yaw);
      c.points = static_cast<std::size_t>(std::max(0LL, csv.integer(r, c_points)));
      c.file = csv.cell(r, c_file);
      c.cloud = loadCloud(dir, c.file, csv.path());
      t.captures.push_back(std::move(c));
    }
  }

  if (fs::exists(join(dir, "predictions.csv"))) {
    t.has_predictions = true;
    const CsvTable csv = CsvTable::read(join(dir, "predictions.csv"));
    const std::size_t c_robot = csv.column("robot_id"), c_round = csv.column("round"), c_points = csv.column("points"),
                      c_file = csv.column("file");
    for (std::size_t r = 0; r < csv.rows(); ++r) {
      TracePrediction p;
      p.robot = robotId(csv, r, c_robot);
      p.round = static_cast<int>(csv.integer(r, c_round));
      p.file = csv.cell(r, c_file);
      if (noFile(p.file)) continue;  // strategies without a prediction
      p.points = static_cast<std::size_t>(std::max(0LL, csv.integer(r, c_points)));
      p.cloud = loadCloud(dir, p.file, csv.path());
      t.predictions.push_back(std::move(p));
    }
  }

  if (fs::exists(join(dir, "candidates.csv"))) {
    t.has_candidates = true;
    const CsvTable csv = CsvTable::read(join(dir, "candidates.csv"));
    const std::size_t c_robot = csv.column("robot_id"), c_round = csv.column("round"), c_index = csv.column("index"),
                      c_x = csv.column("x"), c_y = csv.column("y"), c_z = csv.column("z"), c_yaw = csv.column("yaw"),
                      c_pitch = csv.column("pitch"), c_gain = csv.column("gain"), c_feas = csv.column("feasible"),
                      c_chosen = csv.column("chosen");
    for (std::size_t r = 0; r < csv.rows(); ++r) {
      TraceCandidate c;
      c.robot = robotId(csv, r, c_robot);
      c.round = static_cast<int>(csv.integer(r, c_round));
      c.index = static_cast<int>(csv.integer(r, c_index));
      c.position = Eigen::Vector3d(csv.number(r, c_x), csv.number(r, c_y), csv.number(r, c_z));
      c.yaw = csv.number(r, c_yaw);
      c.pitch = csv.number(r, c_pitch);
      c.gain = csv.number(r, c_gain);
      c.feasible = static_cast<int>(csv.integer(r, c_feas));
      c.chosen = csv.integer(r, c_chosen) != 0;
      t.candidates.push_back(c);
    }
  }

  if (fs::exists(join(dir, "paths.csv"))) {
    t.has_paths = true;
    const CsvTable csv = CsvTable::read(join(dir, "paths.csv"));
    const std::size_t c_robot = csv.column("robot_id"), c_round = csv.column("round"), c_k = csv.column("k"),
                      c_x = csv.column("x"), c_y = csv.column("y"), c_z = csv.column("z");
    std::map<std::pair<int, int>, std::vector<std::pair<long long, Eigen::Vector3d>>> by_leg;
    for (std::size_t r = 0; r < csv.rows(); ++r) {
      const int robot = robotId(csv, r, c_robot), round = static_cast<int>(csv.integer(r, c_round));
      by_leg[{robot, round}].emplace_back(csv.integer(r, c_k),
                                          Eigen::Vector3d(csv.number(r, c_x), csv.number(r, c_y), csv.number(r, c_z)));
    }
    for (auto& [key, pts] : by_leg) {
      std::stable_sort(pts.begin(), pts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      TracePath p;
      p.robot = key.first;
      p.round = key.second;
      for (const auto& kp : pts) p.waypoints.push_back(kp.second);
      t.paths.push_back(std::move(p));
    }
  }

  const std::string gt = join(dir, "ground_truth.ply");
  if (fs::exists(gt)) {
    t.has_ground_truth = true;
    if (load_ground_truth) t.ground_truth = readPointCloud(gt);
  }
  return t;
}

}  // namespace viz
}  // namespace mapnbv
