#include "mapnbv/planning/path_planner.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/util/RandomNumbers.h>

#include <time.h>
#include <algorithm>
#include <cmath>
#include <mutex>

namespace mapnbv {

namespace ob = ompl::base;
namespace og = ompl::geometric;

PathPlannerConfig PathPlannerConfig::fromConfig(ConfigReader& r) {
  PathPlannerConfig c;
  r.get("robot_radius", &c.robot_radius);
  r.get("unknown_margin", &c.unknown_margin);
  r.get("bounds_margin", &c.bounds_margin);
  r.get("min_height", &c.min_height);
  r.get("ground_height", &c.ground_height);
  r.get("max_iterations", &c.max_iterations);
  r.get("max_time", &c.max_time);
  r.get("max_total_time", &c.max_total_time);
  r.get("check_resolution", &c.check_resolution);
  r.get("check_resolution_of_map", &c.check_resolution_of_map);
  r.get("simplify_iterations", &c.simplify_iterations);
  r.checkNonNegative("robot_radius", c.robot_radius);
  r.checkNonNegative("unknown_margin", c.unknown_margin);
  r.checkPositive("bounds_margin", c.bounds_margin);
  r.checkRange("max_iterations", c.max_iterations, 1, 10000000);
  r.checkPositive("max_time", c.max_time);
  r.checkNonNegative("max_total_time", c.max_total_time);
  r.checkPositive("check_resolution", c.check_resolution);
  r.checkRange("check_resolution_of_map", c.check_resolution_of_map, 0.0, 1.0);  // beyond a cell, walls get skipped
  r.checkRange("simplify_iterations", c.simplify_iterations, 0, 100000);
  return c;
}

namespace {

Eigen::Vector3d toEigen(const ob::State* s) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  return Eigen::Vector3d(v->values[0], v->values[1], v->values[2]);
}

// Edges are checked exactly as PathPlanner::segmentFree does, so planned, simplified and
// re-checked paths agree.
class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const PathPlanner& p) : ob::MotionValidator(si), p_(p) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    return p_.segmentFree(toEigen(a), toEigen(b));
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    const Eigen::Vector3d pa = toEigen(a), pb = toEigen(b);
    const int steps = std::max(1, static_cast<int>(std::ceil((pb - pa).norm() / 0.1)));
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      if (!p_.segmentFree(pa + (pb - pa) * ((k - 1.0) / steps), pa + (pb - pa) * t)) {
        last_valid.second = (k - 1.0) / steps;
        if (last_valid.first) si_->getStateSpace()->interpolate(a, b, last_valid.second, last_valid.first);
        return false;
      }
    }
    return true;
  }

 private:
  const PathPlanner& p_;
};

}  // namespace

double pathLength(const std::vector<Eigen::Vector3d>& w) {
  double l = 0.0;
  for (size_t i = 1; i < w.size(); ++i) l += (w[i] - w[i - 1]).norm();
  return l;
}

PathPlanner::PathPlanner(const SceneOccupancy& occupancy, const Eigen::AlignedBox3d& predicted_box,
                         const PathPlannerConfig& config, const Eigen::AlignedBox3d& must_reach)
    : occupancy_(occupancy),
      config_(config),
      check_step_(std::max(config.check_resolution, config.check_resolution_of_map * occupancy.resolution())) {
  unknown_box_ = predicted_box;
  unknown_box_.min().array() -= config.unknown_margin;
  unknown_box_.max().array() += config.unknown_margin;
  bounds_ = predicted_box;
  bounds_.min().array() -= config.bounds_margin;
  bounds_.max().array() += config.bounds_margin;
  if (!must_reach.isEmpty()) {  // with room for the robot around the outermost of them
    const double room = config.robot_radius + check_step_;
    bounds_.extend(must_reach.min() - Eigen::Vector3d::Constant(room));
    bounds_.extend(must_reach.max() + Eigen::Vector3d::Constant(room));
  }
  bounds_.min().z() = std::max(bounds_.min().z(), config.ground_height + config.min_height);
  if (bounds_.max().z() <= bounds_.min().z()) bounds_.max().z() = bounds_.min().z() + config.bounds_margin;
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // OMPL seeds its generators from one global seed, settable once. Each query also reseeds its
  // own generators (below), so this only fixes what OMPL creates internally.
  static std::once_flag seeded;
  std::call_once(seeded, [] { ompl::RNG::setSeed(20230901); });
}

namespace {
// Seed of one query from its start and goal (to the millimetre): a path then depends only on
// the query and the map, not on how many queries the process made before. The ROS nodes (one
// process per robot) and the batch evaluator (one process per team) plan the same paths.
std::uint_fast32_t querySeed(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) {
  std::uint64_t h = 1469598103934665603ULL;  // FNV-1a over the quantised coordinates
  for (const Eigen::Vector3d* p : {&start, &goal})
    for (int i = 0; i < 3; ++i) {
      const auto q = static_cast<std::int64_t>(std::llround((*p)[i] * 1000.0));
      for (int b = 0; b < 8; ++b) {
        h ^= static_cast<std::uint64_t>(q >> (8 * b)) & 0xffu;
        h *= 1099511628211ULL;
      }
    }
  return static_cast<std::uint_fast32_t>((h ^ (h >> 32)) & 0x7fffffffu) + 1u;
}

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint_fast32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// RRT-Connect that tells how far its start tree grew (protected in OMPL).
class StartTreeRRTConnect : public og::RRTConnect {
 public:
  using og::RRTConnect::RRTConnect;
  std::size_t startTreeSize() const { return tStart_ ? tStart_->size() : 0; }
};

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint_fast32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};
}  // namespace

bool PathPlanner::isFree(const Eigen::Vector3d& p) const {
  if (!p.allFinite() || !bounds_.contains(p)) return false;
  const double res = occupancy_.resolution();
  const double r = config_.robot_radius;
  const int n = static_cast<int>(std::ceil(r / res));
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -n; k <= n; ++k) {
        const Eigen::Vector3d d(i * res, j * res, k * res);
        if (d.norm() > r + 0.5 * res) continue;
        const Eigen::Vector3d q = p + d;
        const Occupancy o = occupancy_.query(q);
        if (o == Occupancy::kOccupied) return false;
        if (o == Occupancy::kUnknown && unknown_box_.contains(q) &&
            !((q - start_).norm() <= 2.0 * r + res))  // NaN start_: no exemption
          return false;
      }
  return true;
}

bool PathPlanner::segmentFree(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / check_step_)));
  for (int s = 0; s <= steps; ++s)
    if (!isFree(a + (b - a) * (static_cast<double>(s) / steps))) return false;
  return true;
}

std::optional<PlannedPath> PathPlanner::plan(const Eigen::Vector3d& start, const Eigen::Vector3d& goal) const {
  start_ = start;
  if (!isFree(goal)) return std::nullopt;
  if (segmentFree(start, goal)) return PlannedPath{{start, goal}, (goal - start).norm()};
  if (!isFree(start)) return std::nullopt;  // cannot leave a blocked start by planning
  const bool capped = config_.max_total_time > 0.0;
  if (capped && spent_ >= config_.max_total_time) {
    ++timeouts_;
    return std::nullopt;
  }
  if (boxed_start_ && (*boxed_start_ - start).norm() < 1e-9) {
    ++boxed_in_;
    return std::nullopt;
  }

  auto space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b(3);
  for (int i = 0; i < 3; ++i) {
    b.setLow(i, bounds_.min()[i]);
    b.setHigh(i, bounds_.max()[i]);
  }
  space->setBounds(b);
  const std::uint_fast32_t seed = querySeed(start, goal);
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* sp) -> ob::StateSamplerPtr { return std::make_shared<SeededSampler>(sp, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([this](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    return isFree(Eigen::Vector3d(v->values[0], v->values[1], v->values[2]));
  });
  const double extent = (bounds_.max() - bounds_.min()).norm();
  si->setStateValidityCheckingResolution(std::min(1.0, check_step_ / extent));
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, *this));
  si->setup();
  ob::ScopedState<ob::RealVectorStateSpace> s(space), g(space);
  for (int i = 0; i < 3; ++i) {
    s[i] = start[i];
    g[i] = goal[i];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g);
  StartTreeRRTConnect rrt(si);
  rrt.setProblemDefinition(pdef);
  rrt.setRange(std::max(config_.robot_radius * 4, extent / 20));
  rrt.setup();
  // Deterministic budget: count termination checks (one per iteration), with a cap on the CPU
  // time of this thread (not wall time: other processes keeping the cores busy must not cut a
  // query short and so change the mission).
  int iterations = 0;
  bool out_of_time = false;
  const double t0 = threadCpuSeconds();
  ob::PlannerTerminationCondition ptc([&] {
    if (++iterations > config_.max_iterations) return true;
    const double used = threadCpuSeconds() - t0;
    out_of_time = used > config_.max_time || (capped && spent_ + used > config_.max_total_time);
    return out_of_time;
  });
  const bool solved = rrt.solve(ptc) == ob::PlannerStatus::EXACT_SOLUTION;
  spent_ += threadCpuSeconds() - t0;
  if (!solved) {
    if (out_of_time) ++timeouts_;
    if (rrt.startTreeSize() <= 1) boxed_start_ = start;  // not one step from the start: boxed in
    return std::nullopt;
  }
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  SeededSimplifier simplifier(si, seed + 1);
  simplifier.reduceVertices(*path, config_.simplify_iterations);
  simplifier.shortcutPath(*path, config_.simplify_iterations);
  PlannedPath out;
  for (const auto* st : path->getStates()) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>();
    out.waypoints.emplace_back(v->values[0], v->values[1], v->values[2]);
  }
  out.length = pathLength(out.waypoints);
  return out;
}

}  // namespace mapnbv
