#include "mapnbv/mapping/scene_occupancy.h"

#include <cmath>

#include <sstream>
#include <stdexcept>

#include "mapnbv/common/errors.h"

namespace mapnbv {

SceneOccupancy::SceneOccupancy(double resolution, double max_range)
    : tree_(new octomap::OcTree(resolution)), max_range_(max_range) {
  if (!(resolution > 0.0)) throw std::invalid_argument("SceneOccupancy: resolution must be positive");
  // No clamping: log-odds updates then commute, so the map is the same whatever order the team's
  // observations arrive in (a robot's own capture and a neighbour's come in either order; with
  // OctoMap's default clamping the order changed free space, paths and gains between runs).
  tree_->setClampingThresMin(0.0);
  tree_->setClampingThresMax(1.0);
}

void SceneOccupancy::insertScan(const Eigen::Vector3d& origin, const PointCloud& hits, const PointCloud& free_ends) {
  const octomap::point3d o(origin.x(), origin.y(), origin.z());
  octomap::Pointcloud cloud;
  cloud.reserve(hits.size());
  for (const auto& p : hits)
    if (p.allFinite()) cloud.push_back(p.x(), p.y(), p.z());
  // discretize: one ray per end voxel, much faster for dense depth images.
  tree_->insertPointCloud(cloud, o, max_range_, /*lazy_eval=*/false, /*discretize=*/true);
  if (!free_ends.empty()) {
    // Rays without a return clear space along them but mark nothing occupied.
    octomap::KeySet free_cells;
    octomap::KeyRay ray;
    for (const auto& p : free_ends) {
      if (!p.allFinite()) continue;
      Eigen::Vector3d end = p.cast<double>();
      const Eigen::Vector3d d = end - origin;
      if (max_range_ > 0.0 && d.norm() > max_range_) end = origin + d * (max_range_ / d.norm());
      if (tree_->computeRayKeys(o, octomap::point3d(end.x(), end.y(), end.z()), ray))
        free_cells.insert(ray.begin(), ray.end());
    }
    for (const auto& k : free_cells) tree_->updateNode(k, false, true);
    tree_->updateInnerOccupancy();
  }
}

Occupancy SceneOccupancy::query(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* n = tree_->search(p.x(), p.y(), p.z());
  if (!n) return Occupancy::kUnknown;
  return tree_->isNodeOccupied(n) ? Occupancy::kOccupied : Occupancy::kFree;
}

bool SceneOccupancy::occupiedWithin(const Eigen::Vector3d& p, double radius) const {
  if (!p.allFinite()) return false;
  if (query(p) == Occupancy::kOccupied) return true;
  if (!(radius > 0.0)) return false;
  octomap::OcTreeKey kmin, kmax;
  const Eigen::Vector3d lo = p.array() - radius, hi = p.array() + radius;
  if (!tree_->coordToKeyChecked(lo.x(), lo.y(), lo.z(), kmin) || !tree_->coordToKeyChecked(hi.x(), hi.y(), hi.z(), kmax))
    return false;  // outside the map's key range: nothing is mapped there
  for (auto it = tree_->begin_leafs_bbx(kmin, kmax), end = tree_->end_leafs_bbx(); it != end; ++it) {
    if (!tree_->isNodeOccupied(*it)) continue;
    // Distance from p to the leaf's cube (leaves can be coarser than the resolution).
    const double h = 0.5 * it.getSize();
    const Eigen::Vector3d c(it.getX(), it.getY(), it.getZ());
    const Eigen::Vector3d d = ((p - c).cwiseAbs().array() - h).cwiseMax(0.0).matrix();
    if (d.norm() <= radius) return true;
  }
  return false;
}

std::size_t SceneOccupancy::numOccupied() const {
  std::size_t n = 0;
  for (auto it = tree_->begin_leafs(); it != tree_->end_leafs(); ++it)
    if (tree_->isNodeOccupied(*it)) ++n;
  return n;
}

PointCloud SceneOccupancy::occupiedCentres() const {
  PointCloud out;
  for (auto it = tree_->begin_leafs(); it != tree_->end_leafs(); ++it)
    if (tree_->isNodeOccupied(*it)) out.emplace_back(it.getX(), it.getY(), it.getZ());
  return out;
}

std::string SceneOccupancy::toBinary() const {
  std::stringstream s;
  // writeBinaryData needs a non-const tree (it prunes a copy); serialise from a copy.
  octomap::OcTree copy(*tree_);
  copy.writeBinaryData(s);
  return s.str();
}

namespace {
// OctoMap's reader trusts its input: on a truncated stream it goes on with uninitialised bytes
// and builds an unbounded tree, and it never checks the depth. So the stream is walked here
// first, in OctoMap's binary layout: per node two bytes of 2-bit child codes (01 occupied leaf,
// 10 free leaf, 11 inner node, 00 none), then the inner children's nodes in child order. Returns
// the bytes one tree takes from `pos`, or 0 when the data is not a tree of at most `max_depth`.
std::size_t binaryTreeSize(const std::string& data, std::size_t pos, int depth, int max_depth) {
  if (pos + 2 > data.size()) return 0;
  const auto b0 = static_cast<unsigned char>(data[pos]), b1 = static_cast<unsigned char>(data[pos + 1]);
  std::size_t end = pos + 2;
  for (int i = 0; i < 8; ++i) {
    const unsigned char b = i < 4 ? b0 : b1;
    const int k = (i % 4) * 2;
    if (((b >> k) & 1) && ((b >> (k + 1)) & 1)) {  // inner child
      if (depth + 1 >= max_depth) return 0;
      const std::size_t n = binaryTreeSize(data, end, depth + 1, max_depth);
      if (n == 0) return 0;
      end += n;
    }
  }
  return end - pos;
}
}  // namespace

std::unique_ptr<SceneOccupancy> SceneOccupancy::fromBinary(const std::string& data, double resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    throw InputError("octomap message", "resolution " + std::to_string(resolution) + " must be a positive number of metres");
  auto out = std::make_unique<SceneOccupancy>(resolution);
  if (data.empty()) return out;  // an empty map
  const std::size_t n = binaryTreeSize(data, 0, 0, static_cast<int>(out->tree_->getTreeDepth()));
  if (n != data.size())
    throw InputError("octomap message", n == 0 ? "binary data is not an OcTree (truncated, or deeper than the tree)"
                                               : "binary data has " + std::to_string(data.size() - n) +
                                                     " bytes after the tree");
  std::stringstream s(data);
  out->tree_->readBinaryData(s);
  if (s.fail() && !s.eof()) throw InputError("octomap message", "binary data could not be parsed");
  return out;
}

PointCloud notKnownFree(const PointCloud& points, const SceneOccupancy& map) {
  PointCloud kept;
  kept.reserve(points.size());
  for (const auto& p : points)
    if (map.query(p.cast<double>()) != Occupancy::kFree) kept.push_back(p);
  return kept;
}

}  // namespace mapnbv
