#include "mapnbv_ros/visualization.h"

#include <octomap/OcTree.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>

#include "mapnbv/common/transforms.h"
#include "mapnbv/planning/communication_graph.h"

namespace mapnbv_ros {
namespace viz {

namespace {

// Okabe & Ito (2008), "Color Universal Design", black left out; as mapnbv_viz and
// scripts/make_rviz_config.py (ROBOT_PALETTE).
constexpr std::array<std::uint32_t, 7> kOkabeIto = {0x0072B2, 0xD55E00, 0x009E73, 0xCC79A7,
                                                     0xE69F00, 0x56B4E9, 0xF0E442};
// matplotlib viridis sampled at t = 0, 0.1, ..., 1.
constexpr std::array<std::uint32_t, 11> kViridis = {0x440154, 0x482475, 0x414487, 0x355F8D, 0x2A788E, 0x21918C,
                                                    0x22A884, 0x44BF70, 0x7AD151, 0xBDDF26, 0xFDE725};
constexpr std::uint32_t kInfeasible = 0x8C8C8C;
constexpr std::uint32_t kDarkGrey = 0x404040;

std_msgs::ColorRGBA fromHex(std::uint32_t c, float alpha) {
  std_msgs::ColorRGBA out;
  out.r = static_cast<float>((c >> 16) & 0xff) / 255.f;
  out.g = static_cast<float>((c >> 8) & 0xff) / 255.f;
  out.b = static_cast<float>(c & 0xff) / 255.f;
  out.a = alpha;
  return out;
}

geometry_msgs::Point toPoint(const Eigen::Vector3d& p) {
  geometry_msgs::Point q;
  q.x = p.x(), q.y = p.y(), q.z = p.z();
  return q;
}

visualization_msgs::Marker baseMarker(const std::string& frame, const ros::Time& stamp, const std::string& ns, int id,
                                      int type) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.ns = ns;
  m.id = id;
  m.type = type;
  m.action = visualization_msgs::Marker::ADD;
  m.pose.orientation.w = 1.0;
  m.scale.x = m.scale.y = m.scale.z = 1.0;
  m.color.a = 1.0f;
  return m;
}

visualization_msgs::Marker deleteAll(const std::string& frame, const ros::Time& stamp) {
  visualization_msgs::Marker m;
  m.header.frame_id = frame;
  m.header.stamp = stamp;
  m.action = visualization_msgs::Marker::DELETEALL;
  m.pose.orientation.w = 1.0;
  return m;
}

visualization_msgs::Marker arrow(const std::string& frame, const ros::Time& stamp, const std::string& ns, int id,
                                 const Eigen::Vector3d& at, double yaw, double pitch, double length, double width) {
  visualization_msgs::Marker m = baseMarker(frame, stamp, ns, id, visualization_msgs::Marker::ARROW);
  m.pose.position = toPoint(at);
  m.pose.orientation = viewOrientation(yaw, pitch);
  m.scale.x = length;  // with a pose: length, width, height
  m.scale.y = width;
  m.scale.z = width;
  return m;
}

}  // namespace

std_msgs::ColorRGBA robotColour(int robot_id, float alpha) {
  if (robot_id < 0) return fromHex(kDarkGrey, alpha);
  return fromHex(kOkabeIto[static_cast<std::size_t>(robot_id) % kOkabeIto.size()], alpha);
}

int robotPaletteSize() { return static_cast<int>(kOkabeIto.size()); }

std_msgs::ColorRGBA colourMap(double t, float alpha) {
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0) * static_cast<double>(kViridis.size() - 1);
  const std::size_t i = std::min(static_cast<std::size_t>(t), kViridis.size() - 2);
  const float u = static_cast<float>(t - static_cast<double>(i));
  const std_msgs::ColorRGBA a = fromHex(kViridis[i], alpha), b = fromHex(kViridis[i + 1], alpha);
  std_msgs::ColorRGBA out;
  out.r = a.r + (b.r - a.r) * u;
  out.g = a.g + (b.g - a.g) * u;
  out.b = a.b + (b.b - a.b) * u;
  out.a = alpha;
  return out;
}

std_msgs::ColorRGBA gainColour(double gain, double max_gain, float alpha) {
  return colourMap(max_gain > 0.0 ? gain / max_gain : 0.0, alpha);
}

std_msgs::ColorRGBA infeasibleColour(float alpha) { return fromHex(kInfeasible, alpha); }

geometry_msgs::Quaternion viewOrientation(double yaw, double pitch) {
  const Eigen::Quaterniond q(mapnbv::poseFromXYZYaw(Eigen::Vector3d::Zero(), yaw, pitch).linear());
  geometry_msgs::Quaternion out;
  out.x = q.x(), out.y = q.y(), out.z = q.z(), out.w = q.w();
  return out;
}

visualization_msgs::MarkerArray planMarkers(const mapnbv::NbvDecision& d, const Eigen::Vector3d& start,
                                            const PlanMarkerOptions& o, const ros::Time& stamp) {
  visualization_msgs::MarkerArray out;
  out.markers.push_back(deleteAll(o.frame, stamp));
  const double L = o.arrow_length;
  std::size_t max_gain = 0;  // colour scale: the largest gain of this round
  for (const auto& c : d.candidates) max_gain = std::max(max_gain, c.gain);
  for (std::size_t k = 0; k < d.candidates.size(); ++k) {
    const mapnbv::CandidateEvaluation& c = d.candidates[k];
    const bool unreachable = c.planned && !c.feasible;
    visualization_msgs::Marker m = arrow(o.frame, stamp, "candidates", static_cast<int>(k), c.view.position, c.view.yaw,
                                         c.view.pitch + o.camera_pitch, L, c.planned ? 0.12 * L : 0.05 * L);
    m.color = unreachable ? infeasibleColour() : gainColour(static_cast<double>(c.gain), static_cast<double>(max_gain));
    out.markers.push_back(std::move(m));
    // Its gain as a number just above the arrow (rviz: namespace "gains", off by default).
    visualization_msgs::Marker g = baseMarker(o.frame, stamp, "gains", static_cast<int>(k),
                                              visualization_msgs::Marker::TEXT_VIEW_FACING);
    g.pose.position = toPoint(c.view.position + Eigen::Vector3d(0, 0, 0.3 * L));
    g.scale.z = 0.3 * L;
    g.color = unreachable ? infeasibleColour() : gainColour(static_cast<double>(c.gain), static_cast<double>(max_gain));
    g.text = std::to_string(c.gain);
    out.markers.push_back(std::move(g));
  }
  if (d.status != mapnbv::NbvDecision::Status::kChosen || d.index < 0 ||
      d.index >= static_cast<int>(d.candidates.size()))
    return out;
  const mapnbv::CandidateEvaluation& e = d.chosen();
  visualization_msgs::Marker chosen =
      arrow(o.frame, stamp, "chosen", 0, e.view.position, e.view.yaw, e.view.pitch + o.camera_pitch, 1.5 * L, 0.3 * L);
  chosen.color = robotColour(o.robot_id);
  out.markers.push_back(std::move(chosen));

  visualization_msgs::Marker path = baseMarker(o.frame, stamp, "path", 0, visualization_msgs::Marker::LINE_STRIP);
  path.scale.x = 0.06 * L;  // line width
  path.color = robotColour(o.robot_id);
  const auto& w = e.path.waypoints;
  if (w.empty() || !(w.front() - start).isZero(1e-6)) path.points.push_back(toPoint(start));
  for (const auto& p : w) path.points.push_back(toPoint(p));
  if (w.empty() || !(w.back() - e.view.position).isZero(1e-6)) path.points.push_back(toPoint(e.view.position));
  out.markers.push_back(std::move(path));

  visualization_msgs::Marker label = baseMarker(o.frame, stamp, "label", 0, visualization_msgs::Marker::TEXT_VIEW_FACING);
  label.pose.position = toPoint(e.view.position + Eigen::Vector3d(0, 0, 0.8 * L));
  label.scale.z = 0.5 * L;  // text height
  label.color = robotColour(o.robot_id);
  label.text = "robot " + std::to_string(o.robot_id) + " round " + std::to_string(o.round) + ": gain " +
               std::to_string(e.gain);
  out.markers.push_back(std::move(label));
  return out;
}

visualization_msgs::MarkerArray linkMarkers(const std::vector<Eigen::Vector3d>& positions, const std::vector<bool>& known,
                                            double range, const std::string& frame, const ros::Time& stamp,
                                            double scale) {
  visualization_msgs::MarkerArray out;
  out.markers.push_back(deleteAll(frame, stamp));
  const int n = static_cast<int>(positions.size());
  auto isKnown = [&](int k) { return k < static_cast<int>(known.size()) && known[k] && positions[k].allFinite(); };
  // As the relay: robots without a known position are reachable only by themselves.
  std::vector<Eigen::Vector3d> pos = positions;
  for (int k = 0; k < n; ++k)
    if (!isKnown(k)) pos[k] = Eigen::Vector3d::Constant(1e9 * (k + 1));
  const bool unlimited = !(range > 0.0) || std::isinf(range);
  int s = 0;
  for (const auto& g : mapnbv::communicationSubgraphs(pos, range)) {
    std::vector<int> members;
    for (int k : g)
      if (isKnown(k)) members.push_back(k);
    if (members.empty()) continue;
    if (members.size() > 1) {
      visualization_msgs::Marker lines = baseMarker(frame, stamp, "links", s, visualization_msgs::Marker::LINE_LIST);
      lines.scale.x = 0.1 * scale;
      lines.color = robotColour(members.front(), 0.8f);
      for (std::size_t a = 0; a < members.size(); ++a)
        for (std::size_t b = a + 1; b < members.size(); ++b) {
          const Eigen::Vector3d& pa = positions[members[a]];
          const Eigen::Vector3d& pb = positions[members[b]];
          if (!unlimited && (pa - pb).norm() > range) continue;  // same subgraph through others
          lines.points.push_back(toPoint(pa));
          lines.points.push_back(toPoint(pb));
        }
      out.markers.push_back(std::move(lines));
    }
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (int k : members) centroid += positions[k];
    centroid /= static_cast<double>(members.size());
    visualization_msgs::Marker label = baseMarker(frame, stamp, "subgraphs", s, visualization_msgs::Marker::TEXT_VIEW_FACING);
    label.pose.position = toPoint(centroid + Eigen::Vector3d(0, 0, 1.5 * scale));
    label.scale.z = scale;
    label.color = robotColour(members.front());
    std::ostringstream t;
    t << "subgraph {";
    for (std::size_t i = 0; i < members.size(); ++i) t << (i ? ", " : "") << members[i];
    t << "}";
    label.text = t.str();
    out.markers.push_back(std::move(label));
    ++s;
  }
  return out;
}

mapnbv::PointCloud occupiedCells(const octomap::OcTree& tree, std::size_t max_cells, bool* truncated_out) {
  mapnbv::PointCloud out;
  const double res = tree.getResolution();
  bool truncated = false;
  for (auto it = tree.begin_leafs(); it != tree.end_leafs() && !truncated; ++it) {
    if (!tree.isNodeOccupied(*it)) continue;
    const int n = std::max(1, static_cast<int>(std::lround(it.getSize() / res)));
    const Eigen::Vector3d corner =
        Eigen::Vector3d(it.getX(), it.getY(), it.getZ()) - Eigen::Vector3d::Constant(0.5 * (n - 1) * res);
    for (int i = 0; i < n && !truncated; ++i)
      for (int j = 0; j < n && !truncated; ++j)
        for (int k = 0; k < n; ++k) {
          if (max_cells > 0 && out.size() >= max_cells) {
            truncated = true;
            break;
          }
          out.push_back((corner + res * Eigen::Vector3d(i, j, k)).cast<float>());
        }
  }
  if (truncated_out) *truncated_out = truncated;
  return out;
}

}  // namespace viz
}  // namespace mapnbv_ros
