#pragma once
// Control effort d(phi, phi_t) (paper Section IV-B): length of a collision-free path from the
// current pose to a candidate view, planned with OMPL's RRT-Connect through the scene OctoMap.
// Occupied cells are inflated by the robot radius; unknown cells near the object (inside its
// predicted bounding box grown by a margin) count as occupied, so paths never cut through
// unseen parts of the object. Straight segments that are free are taken as they are.
#include <limits>
#include <optional>
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/mapping/scene_occupancy.h"

namespace mapnbv {

struct PathPlannerConfig {
  double robot_radius = 0.5;        // metres
  double unknown_margin = 0.5;      // metres around the predicted object's box
  double bounds_margin = 10.0;      // planning volume = predicted box grown by this (metres)
  double min_height = 0.5;          // metres above the lowest allowed z (ground)
  double ground_height = 0.0;
  int max_iterations = 4000;        // RRT-Connect iterations per query (deterministic budget)
  double max_time = 0.5;            // CPU seconds of the planning thread per query (safety cap)
  // CPU seconds for all the searches of one planner (one selection); 0: no cap. Once spent,
  // goals that need a search count as unreachable (and as timeouts): a robot boxed in by unknown
  // space then gives up in bounded time instead of trying every candidate for max_time.
  double max_total_time = 0.0;
  double check_resolution = 0.25;   // metres between collision checks along edges (at least)
  // x the OctoMap's resolution: edges are checked every max(check_resolution, this x resolution).
  // Checks much closer than the map's cells look up the same cell again and again: around a
  // 300 m ship (7.5 m cells) a 0.25 m step made a search ~15x dearer for the same answer.
  double check_resolution_of_map = 0.0;
  int simplify_iterations = 50;

  static PathPlannerConfig fromConfig(ConfigReader& reader);
};

struct PlannedPath {
  std::vector<Eigen::Vector3d> waypoints;  // start ... goal
  double length = 0.0;
};

class PathPlanner {
 public:
  // The planning volume is the predicted box grown by bounds_margin, extended to hold
  // `must_reach` (the start and the candidate views: a view space's stand-off can lie farther
  // out than the margin around a large object).
  PathPlanner(const SceneOccupancy& occupancy, const Eigen::AlignedBox3d& predicted_box, const PathPlannerConfig& config,
              const Eigen::AlignedBox3d& must_reach = Eigen::AlignedBox3d());

  bool isFree(const Eigen::Vector3d& p) const;
  // The robot is where it is: unknown cells around the start of the current query are free
  // (it occupies them), or a robot next to a just-updated unknown region could never leave.
  bool segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const;
  // Shortest path found within the budget; nullopt if the goal (or start) is blocked or no path
  // was found (the candidate is infeasible).
  std::optional<PlannedPath> plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) const;
  const Eigen::AlignedBox3d& bounds() const { return bounds_; }
  // Queries that the CPU-time cap (max_time) ended before max_iterations: a slower CPU can turn
  // a reachable view into an unreachable one there, so the planners count and report them.
  int timeouts() const { return timeouts_; }
  // Queries refused without a search because an earlier search from the same start could not
  // take one step from it (its start tree never grew: the robot sits in a pocket of free space,
  // typically the cells around it that count as free only because it occupies them, boxed in
  // by unknown space). Every search from there would spend its whole budget for nothing; a
  // robot with ~100 candidate views would spend 100 x max_time.
  int boxedIn() const { return boxed_in_; }
  // Metres between collision checks along an edge (check_resolution, check_resolution_of_map).
  double checkStep() const { return check_step_; }

 private:
  const SceneOccupancy& occupancy_;
  mutable Eigen::Vector3d start_ = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  Eigen::AlignedBox3d unknown_box_, bounds_;
  PathPlannerConfig config_;
  double check_step_;
  mutable int timeouts_ = 0;
  mutable double spent_ = 0.0;  // CPU seconds of searches so far (max_total_time)
  mutable std::optional<Eigen::Vector3d> boxed_start_;  // a start no search could leave
  mutable int boxed_in_ = 0;
};

double pathLength(const std::vector<Eigen::Vector3d>& waypoints);

}  // namespace mapnbv
