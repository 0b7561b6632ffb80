#pragma once
// The simulated world: a target object (the thing to reconstruct), optional obstacles (not of
// interest: another segmentation label, but they block views and paths) and a ground plane.
#include <memory>
#include <string>
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/sim/mesh.h"
#include "mapnbv/sim/mesh_io.h"
#include "mapnbv/sim/ray_caster.h"

namespace mapnbv {

struct SceneObjectConfig {
  std::string mesh;  // path (relative paths resolve against the YAML file's folder)
  MeshPlacement placement;
  MeshLoadOptions load;

  static SceneObjectConfig fromConfig(ConfigReader& reader);
};

struct GroundPlaneConfig {
  bool enabled = false;
  double height = 0.0;
  double half_extent = 200.0;  // metres
};

struct GroundTruthConfig {
  int samples = 16384;
  bool exterior_only = true;  // drop samples buried inside overlapping parts (never visible)
  int exterior_directions = 64;
};

// Obstacles made around the target once it is placed, sized by it (objects of any size get the
// same surroundings): walls beside its long horizontal side, like a hangar's, and trees (boxes)
// on a ring around it at seeded azimuths. They block views and paths like mesh obstacles.
struct SurroundingsConfig {
  int walls = 0;                      // 0, 1 (on the +side) or 2 walls along the target's long side
  double wall_gap_of_size = 0.35;     // between the target's box and a wall, x target size
  double wall_height_of_size = 0.4;
  double wall_length_of_size = 1.4;   // along the long side, centred on the target
  int trees = 0;
  double tree_ring_of_size = 0.9;     // distance of the trees from the box centre, x target size
  double tree_height_of_size = 0.4;
  double tree_width_of_size = 0.08;
};

struct SceneConfig {
  SceneObjectConfig target;
  std::vector<SceneObjectConfig> obstacles;
  SurroundingsConfig surroundings;
  GroundPlaneConfig ground_plane;
  GroundTruthConfig ground_truth;

  static SceneConfig fromConfig(ConfigReader& reader);
};

class Scene {
 public:
  // Loads and places every mesh; throws InputError naming the file or key on bad input.
  Scene(const SceneConfig& config, std::uint64_t seed);

  const RayCaster& rayCaster() const { return all_; }
  const TriangleMesh& target() const { return target_mesh_; }
  const std::vector<TriangleMesh>& obstacles() const { return obstacle_meshes_; }
  const Eigen::AlignedBox3f& targetBounds() const { return target_bounds_; }
  // Longest bounding-box side of the target, metres (the metrics normalise by it).
  double targetSize() const;
  // Evaluation only: ground-truth surface samples of the target.
  const PointCloud& groundTruth() const { return ground_truth_; }
  // True if `p` is enclosed by target or obstacle geometry (rays in all directions hit back faces).
  bool insideGeometry(const Eigen::Vector3d& p) const;
  // First hit between a and b, if any (for flight collision accounting).
  bool segmentBlocked(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;

 private:
  TriangleMesh target_mesh_;
  std::vector<TriangleMesh> obstacle_meshes_;
  RayCaster all_;
  Eigen::AlignedBox3f target_bounds_;
  PointCloud ground_truth_;
};

}  // namespace mapnbv
