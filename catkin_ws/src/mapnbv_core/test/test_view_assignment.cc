#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <random>
#include <set>

#include "mapnbv/common/errors.h"
#include "mapnbv/planning/view_assignment.h"

using namespace mapnbv;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Maximum matching of the feasibility graph, written independently of the solver.
int maxMatching(const ViewAssignmentProblem& p) {
  const int n = static_cast<int>(p.cost.size()), k = static_cast<int>(p.candidate_voxels.size());
  std::vector<int> robot_of(k, -1);
  std::function<bool(int, std::vector<char>&)> aug = [&](int r, std::vector<char>& seen) {
    for (int c = 0; c < k; ++c) {
      if (seen[c] || !std::isfinite(p.cost[r][c])) continue;
      seen[c] = 1;
      if (robot_of[c] < 0 || aug(robot_of[c], seen)) {
        robot_of[c] = r;
        return true;
      }
    }
    return false;
  };
  int m = 0;
  for (int r = 0; r < n; ++r) {
    std::vector<char> seen(k, 0);
    m += aug(r, seen);
  }
  return m;
}

// Distinct feasible candidates, reported numbers consistent, idle robots have nowhere left to go.
void expectValid(const ViewAssignmentProblem& p, const ViewAssignment& a, bool maximum_cardinality = true) {
  const int n = static_cast<int>(p.cost.size());
  ASSERT_EQ(a.candidate_of_robot.size(), p.cost.size());
  std::set<int> used;
  double mx = 0.0, sum = 0.0;
  int assigned = 0;
  for (int r = 0; r < n; ++r) {
    const int c = a.candidate_of_robot[r];
    if (c < 0) continue;
    ASSERT_LT(c, static_cast<int>(p.candidate_voxels.size()));
    EXPECT_TRUE(std::isfinite(p.cost[r][c])) << "robot " << r << " at unreachable candidate " << c;
    EXPECT_TRUE(used.insert(c).second) << "candidate " << c << " given twice";
    mx = std::max(mx, p.cost[r][c]);
    sum += p.cost[r][c];
    ++assigned;
  }
  for (int r = 0; r < n; ++r) {
    if (a.candidate_of_robot[r] >= 0) continue;
    for (std::size_t c = 0; c < p.candidate_voxels.size(); ++c)
      if (std::isfinite(p.cost[r][c])) EXPECT_TRUE(used.count(static_cast<int>(c))) << "robot " << r << " idle";
  }
  if (maximum_cardinality) EXPECT_EQ(assigned, maxMatching(p));
  EXPECT_EQ(a.joint_gain, jointGain(p, a.candidate_of_robot));
  EXPECT_EQ(a.max_displacement, mx);
  EXPECT_NEAR(a.total_displacement, sum, 1e-9 * (1.0 + sum));
}

struct RandomSpec {
  int n = 3, k = 7;
  int universe = 20;
  double p_inf = 0.2;    // unreachable pair
  double p_empty = 0.1;  // candidate sees nothing new
  double p_copy = 0.1;   // candidate sees exactly what an earlier one sees
  bool integer_costs = false;  // many exact ties
};

ViewAssignmentProblem randomInstance(std::mt19937& rng, const RandomSpec& s) {
  ViewAssignmentProblem p;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::uniform_int_distribution<int> size(1, std::max(1, s.universe / 2));
  for (int c = 0; c < s.k; ++c) {
    std::vector<std::uint32_t> v;
    if (c > 0 && u01(rng) < s.p_copy) {
      v = p.candidate_voxels[std::uniform_int_distribution<int>(0, c - 1)(rng)];
    } else if (u01(rng) >= s.p_empty) {
      std::set<std::uint32_t> ids;
      const int m = size(rng);
      for (int i = 0; i < m; ++i)
        ids.insert(1000000u + 7919u * std::uniform_int_distribution<std::uint32_t>(0, s.universe - 1)(rng));
      v.assign(ids.begin(), ids.end());
    }
    p.candidate_voxels.push_back(v);
  }
  p.cost.assign(s.n, std::vector<double>(s.k));
  for (auto& row : p.cost)
    for (double& x : row) {
      x = s.integer_costs ? std::uniform_int_distribution<int>(0, 4)(rng) : 10.0 * u01(rng);
      if (u01(rng) < s.p_inf) x = kInf;
    }
  return p;
}

// Candidates on a circle of radius 10 around the object, each seeing an arc of a ring of
// `ring` voxels (100-800 of them, 10% dropped) plus a few anywhere; robots anywhere inside
// radius 12, Euclidean displacements, 5% of pairs unreachable.
ViewAssignmentProblem ringInstance(std::mt19937& rng, int n, int k, int ring = 3000) {
  ViewAssignmentProblem p;
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  std::vector<double> cx(k), cy(k);
  for (int c = 0; c < k; ++c) {
    const double a = 2.0 * M_PI * (c + 0.3 * (u01(rng) - 0.5)) / k;
    cx[c] = 10.0 * std::cos(a);
    cy[c] = 10.0 * std::sin(a);
    const int centre = static_cast<int>(a / (2.0 * M_PI) * ring);
    const int width = std::uniform_int_distribution<int>(100, 800)(rng);
    std::set<std::uint32_t> ids;
    for (int i = centre - width / 2; i < centre + width / 2; ++i)
      if (u01(rng) < 0.9) ids.insert(5000000u + 13u * static_cast<std::uint32_t>(((i % ring) + ring) % ring));
    for (int i = 0; i < 15; ++i)
      ids.insert(5000000u + 13u * std::uniform_int_distribution<std::uint32_t>(0, ring - 1)(rng));
    p.candidate_voxels.emplace_back(ids.begin(), ids.end());
  }
  p.cost.assign(n, std::vector<double>(k));
  for (int r = 0; r < n; ++r) {
    const double rr = 12.0 * std::sqrt(u01(rng)), a = 2.0 * M_PI * u01(rng);
    const double x = rr * std::cos(a), y = rr * std::sin(a);
    for (int c = 0; c < k; ++c) p.cost[r][c] = u01(rng) < 0.05 ? kInf : std::hypot(cx[c] - x, cy[c] - y);
  }
  return p;
}

std::vector<std::uint32_t> range(std::uint32_t lo, std::uint32_t hi) {  // [lo, hi)
  std::vector<std::uint32_t> v;
  for (std::uint32_t i = lo; i < hi; ++i) v.push_back(i);
  return v;
}

}  // namespace

TEST(ViewAssignment, OptimalMatchesBruteForceOnSmallInstances) {
  std::mt19937 rng(20240611);
  int instances = 0, with_idle = 0, with_ties = 0;
  for (int it = 0; it < 1500; ++it) {
    RandomSpec s;
    s.n = 1 + it % 4;
    s.k = it % 8;  // 0..7, so also fewer candidates than robots
    if (s.n == 4) s.k = std::min(s.k, 6);
    s.universe = 4 + static_cast<int>(rng() % 30);  // small universes: coverage saturates, gains tie
    s.p_inf = std::array<double, 4>{0.0, 0.2, 0.5, 0.8}[(it / 8) % 4];
    s.p_empty = (it / 32) % 3 == 0 ? 0.0 : 0.25;
    s.p_copy = (it / 96) % 2 == 0 ? 0.0 : 0.3;
    s.integer_costs = it % 3 == 0;
    const ViewAssignmentProblem p = randomInstance(rng, s);
    const ViewAssignment bf = bruteForceAssignment(p);
    const ViewAssignment opt = solveOptimalAssignment(p);
    SCOPED_TRACE("instance " + std::to_string(it));
    expectValid(p, bf);
    expectValid(p, opt);
    EXPECT_TRUE(opt.optimal);
    EXPECT_EQ(opt.joint_gain, bf.joint_gain);
    EXPECT_EQ(opt.max_displacement, bf.max_displacement);
    EXPECT_NEAR(opt.total_displacement, bf.total_displacement, 1e-9 * (1.0 + bf.total_displacement));
    EXPECT_EQ(opt.candidate_of_robot, bf.candidate_of_robot);
    EXPECT_FALSE(betterAssignment(bf, opt));
    EXPECT_FALSE(betterAssignment(opt, bf));
    ++instances;
    with_idle += std::count(opt.candidate_of_robot.begin(), opt.candidate_of_robot.end(), -1) > 0;
    with_ties += s.integer_costs;
  }
  EXPECT_GT(with_idle, 100);  // the "more robots than usable candidates" case is exercised
  std::printf("[          ] %d instances (%d with an idle robot, %d with integer costs)\n", instances, with_idle,
              with_ties);
}

TEST(ViewAssignment, SmallRingsMatchBruteForce) {
  std::mt19937 rng(7);
  for (int it = 0; it < 12; ++it) {
    const int n = 2 + it % 3, k = 8 + it % 5;
    const ViewAssignmentProblem p = ringInstance(rng, n, k, 600);
    const ViewAssignment bf = bruteForceAssignment(p), opt = solveOptimalAssignment(p);
    SCOPED_TRACE("ring " + std::to_string(it));
    expectValid(p, opt);
    EXPECT_EQ(opt.joint_gain, bf.joint_gain);
    EXPECT_EQ(opt.max_displacement, bf.max_displacement);
    EXPECT_EQ(opt.candidate_of_robot, bf.candidate_of_robot);
  }
}

TEST(ViewAssignment, OptimalNeverBelowGreedy) {
  std::mt19937 rng(99);
  int strictly_better = 0;
  for (int it = 0; it < 300; ++it) {
    RandomSpec s;
    s.n = 2 + it % 5;
    s.k = 5 + it % 16;
    s.universe = 40 + static_cast<int>(rng() % 300);
    s.p_inf = it % 4 == 0 ? 0.0 : 0.15;
    s.integer_costs = it % 2 == 0;
    const ViewAssignmentProblem p = randomInstance(rng, s);
    const ViewAssignment g = greedyAssignment(p), opt = solveOptimalAssignment(p);
    SCOPED_TRACE("instance " + std::to_string(it));
    expectValid(p, g, /*maximum_cardinality=*/false);
    expectValid(p, opt);
    EXPECT_TRUE(opt.optimal);
    EXPECT_FALSE(g.optimal);
    EXPECT_GE(opt.joint_gain, g.joint_gain);
    EXPECT_FALSE(betterAssignment(g, opt));
    strictly_better += opt.joint_gain > g.joint_gain;
  }
  EXPECT_GT(strictly_better, 0);
}

TEST(ViewAssignment, AmongOptimalSetsTheMinMaxDisplacementPermutationWins) {
  // Two disjoint views, both needed. Robot 0 -> A, 1 -> B: max 8 (sum 9);
  // 0 -> B, 1 -> A: max 6 (sum 11). The paper minimises the max displacement.
  ViewAssignmentProblem p;
  p.candidate_voxels = {range(0, 10), range(10, 20)};
  p.cost = {{1.0, 6.0}, {5.0, 8.0}};
  const ViewAssignment opt = solveOptimalAssignment(p);
  EXPECT_EQ(opt.candidate_of_robot, (std::vector<int>{1, 0}));
  EXPECT_EQ(opt.joint_gain, 20u);
  EXPECT_EQ(opt.max_displacement, 6.0);
  EXPECT_DOUBLE_EQ(opt.total_displacement, 11.0);
  EXPECT_EQ(bruteForceAssignment(p).candidate_of_robot, opt.candidate_of_robot);

  // A third view C duplicates A: {B, C} has the same gain, and robot 1 is close to C.
  p.candidate_voxels.push_back(range(0, 10));
  p.cost = {{1.0, 6.0, 9.0}, {5.0, 8.0, 2.0}};
  const ViewAssignment dup = solveOptimalAssignment(p);
  EXPECT_EQ(dup.candidate_of_robot, (std::vector<int>{1, 2}));  // max 6 beats 0->A,1->B (8)
  EXPECT_EQ(dup.max_displacement, 6.0);
  EXPECT_EQ(dup.joint_gain, 20u);
}

TEST(ViewAssignment, RemainingTiesBySumThenLexOrder) {
  // Same max displacement 5 either way; sums 7 and 9.
  ViewAssignmentProblem p;
  p.candidate_voxels = {range(0, 5), range(5, 10)};
  p.cost = {{2.0, 5.0}, {5.0, 4.0}};
  EXPECT_EQ(solveOptimalAssignment(p).candidate_of_robot, (std::vector<int>{0, 1}));  // 2+4: max 4
  p.cost = {{5.0, 2.0}, {2.0, 5.0}};
  EXPECT_EQ(solveOptimalAssignment(p).candidate_of_robot, (std::vector<int>{1, 0}));  // max 2
  p.cost = {{5.0, 1.0}, {3.0, 5.0}};  // {0,1}: max 5 sum 10; {1,0}: max 3 sum 4
  EXPECT_EQ(solveOptimalAssignment(p).candidate_of_robot, (std::vector<int>{1, 0}));
  p.cost = {{5.0, 5.0}, {3.0, 5.0}};  // max 5 both; sums 10 and 8
  EXPECT_EQ(solveOptimalAssignment(p).candidate_of_robot, (std::vector<int>{1, 0}));
  p.cost = {{1.0, 1.0}, {1.0, 1.0}};  // full tie: lexicographically smallest
  const ViewAssignment tie = solveOptimalAssignment(p);
  EXPECT_EQ(tie.candidate_of_robot, (std::vector<int>{0, 1}));
  EXPECT_EQ(bruteForceAssignment(p).candidate_of_robot, tie.candidate_of_robot);
}

TEST(ViewAssignment, GreedyIsStrictlyWorseOnAKnownInstance) {
  // Classic max-coverage trap: Z (7 voxels) overlaps X and Y (6 each, disjoint). Greedy takes Z
  // then adds 3; optimal takes X and Y: 12.
  ViewAssignmentProblem p;
  p.candidate_voxels = {range(1, 7), range(7, 13), {1, 2, 3, 7, 8, 9, 13}};
  p.cost = {{1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}};
  const ViewAssignment g = greedyAssignment(p), opt = solveOptimalAssignment(p);
  EXPECT_EQ(g.candidate_of_robot[0], 2);
  EXPECT_EQ(g.joint_gain, 10u);
  EXPECT_EQ(opt.joint_gain, 12u);
  EXPECT_EQ(opt.candidate_of_robot, (std::vector<int>{0, 1}));
  EXPECT_TRUE(betterAssignment(opt, g));

  // Robot order strands a robot: robot 0 takes the big view, the only one robot 1 can reach.
  ViewAssignmentProblem q;
  q.candidate_voxels = {range(0, 10), range(20, 22)};
  q.cost = {{1.0, 1.0}, {1.0, kInf}};
  const ViewAssignment g2 = greedyAssignment(q), opt2 = solveOptimalAssignment(q);
  EXPECT_EQ(g2.candidate_of_robot, (std::vector<int>{0, -1}));
  EXPECT_EQ(g2.joint_gain, 10u);
  EXPECT_EQ(opt2.candidate_of_robot, (std::vector<int>{1, 0}));
  EXPECT_EQ(opt2.joint_gain, 12u);
}

TEST(ViewAssignment, SpareRobotsParkOrStayIdle) {
  // One useful view and three empty ones: every robot still gets a candidate, the spare ones
  // the closest free position (max displacement first).
  ViewAssignmentProblem p;
  p.candidate_voxels = {{}, range(0, 50), {}, {}};
  p.cost = {{3.0, 1.0, 7.0, 2.0}, {1.0, 4.0, 6.0, 9.0}, {8.0, 2.0, 5.0, 1.0}};
  const ViewAssignment opt = solveOptimalAssignment(p);
  expectValid(p, opt);
  EXPECT_EQ(opt.joint_gain, 50u);
  EXPECT_EQ(opt.candidate_of_robot, bruteForceAssignment(p).candidate_of_robot);
  EXPECT_EQ(opt.candidate_of_robot, (std::vector<int>{1, 0, 3}));

  // Four robots, two usable views (nobody reaches the third): two robots stay idle.
  ViewAssignmentProblem q;
  q.candidate_voxels = {range(0, 5), range(5, 9), range(0, 100)};
  q.cost.assign(4, {2.0, 3.0, kInf});
  q.cost[3] = {kInf, 1.0, kInf};
  const ViewAssignment opt2 = solveOptimalAssignment(q);
  expectValid(q, opt2);
  EXPECT_EQ(opt2.joint_gain, 9u);
  EXPECT_EQ(std::count(opt2.candidate_of_robot.begin(), opt2.candidate_of_robot.end(), -1), 2);
  EXPECT_EQ(opt2.candidate_of_robot, (std::vector<int>{0, -1, -1, 1}));  // max 2 (robot 3 -> 1 m)
  EXPECT_EQ(opt2.candidate_of_robot, bruteForceAssignment(q).candidate_of_robot);
}

TEST(ViewAssignment, DegenerateProblems) {
  ViewAssignmentProblem none;
  EXPECT_TRUE(solveOptimalAssignment(none).candidate_of_robot.empty());
  ViewAssignmentProblem no_candidates;
  no_candidates.cost.assign(3, {});
  const ViewAssignment a = solveOptimalAssignment(no_candidates);
  EXPECT_EQ(a.candidate_of_robot, (std::vector<int>{-1, -1, -1}));
  EXPECT_TRUE(a.optimal);
  ViewAssignmentProblem unreachable;
  unreachable.candidate_voxels = {range(0, 3), range(3, 6)};
  unreachable.cost.assign(2, {kInf, kInf});
  EXPECT_EQ(solveOptimalAssignment(unreachable).candidate_of_robot, (std::vector<int>{-1, -1}));
  EXPECT_EQ(greedyAssignment(unreachable).candidate_of_robot, (std::vector<int>{-1, -1}));
  EXPECT_EQ(bruteForceAssignment(unreachable).candidate_of_robot, (std::vector<int>{-1, -1}));
  ViewAssignmentProblem nothing_new;  // all views empty: shortest moves
  nothing_new.candidate_voxels = {{}, {}, {}};
  nothing_new.cost = {{3.0, 1.0, 2.0}, {1.0, 2.0, 3.0}};
  const ViewAssignment b = solveOptimalAssignment(nothing_new);
  EXPECT_EQ(b.joint_gain, 0u);
  EXPECT_EQ(b.candidate_of_robot, (std::vector<int>{1, 0}));
}

TEST(ViewAssignment, MalformedInputThrows) {
  ViewAssignmentProblem ok;
  ok.candidate_voxels = {{1, 5, 9}, {2, 3}};
  ok.cost = {{1.0, 2.0}, {3.0, kInf}};
  EXPECT_NO_THROW(solveOptimalAssignment(ok));

  auto bad = ok;
  bad.cost[1] = {1.0};  // row of the wrong length
  EXPECT_THROW(solveOptimalAssignment(bad), InputError);
  EXPECT_THROW(greedyAssignment(bad), InputError);
  EXPECT_THROW(bruteForceAssignment(bad), InputError);
  bad = ok;
  bad.cost[0][1] = std::nan("");
  EXPECT_THROW(solveOptimalAssignment(bad), InputError);
  bad = ok;
  bad.cost[0][0] = -1.0;
  EXPECT_THROW(solveOptimalAssignment(bad), InputError);
  bad = ok;
  bad.cost[0][0] = -kInf;
  EXPECT_THROW(greedyAssignment(bad), InputError);
  bad = ok;
  bad.candidate_voxels[0] = {5, 1, 9};  // unsorted
  EXPECT_THROW(solveOptimalAssignment(bad), InputError);
  bad.candidate_voxels[0] = {1, 5, 5};  // repeated
  EXPECT_THROW(solveOptimalAssignment(bad), InputError);
  EXPECT_THROW(bruteForceAssignment(bad), InputError);
  bad = ok;
  bad.cost.assign(17, {1.0, 1.0});  // beyond the DP over subsets of robots
  EXPECT_THROW(solveOptimalAssignment(bad), InputError);

  EXPECT_EQ(jointGain(ok, {0, 1}), 5u);
  EXPECT_EQ(jointGain(ok, {-1, 1}), 2u);
  EXPECT_THROW(jointGain(ok, {0}), InputError);
  EXPECT_THROW(jointGain(ok, {0, 2}), InputError);
  EXPECT_THROW(jointGain(ok, {-2, 0}), InputError);
}

TEST(ViewAssignment, TiedCoverageDoesNotExplode) {
  // 6 robots, 36 candidates that all see the same voxels (or nothing): every set of 6 covers
  // everything, so only the displacements decide -- without enumerating C(36, 6) subsets.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  ViewAssignmentProblem p;
  for (int c = 0; c < 36; ++c) p.candidate_voxels.push_back(c % 3 == 2 ? std::vector<std::uint32_t>{} : range(0, 400));
  p.cost.assign(6, std::vector<double>(36));
  for (auto& row : p.cost)
    for (double& x : row) x = u(rng);
  const ViewAssignment opt = solveOptimalAssignment(p);
  expectValid(p, opt);
  EXPECT_TRUE(opt.optimal);
  EXPECT_EQ(opt.joint_gain, 400u);
  EXPECT_LT(opt.nodes_expanded, 1000u);
  std::printf("[          ] identical views 6x36: %.2f ms, %llu nodes\n", opt.solve_ms,
              static_cast<unsigned long long>(opt.nodes_expanded));
}

TEST(ViewAssignment, RealisticRingSixRobotsThirtySixViews) {
  std::mt19937 rng(42);
  double worst_ms = 0.0;
  for (int it = 0; it < 5; ++it) {
    const ViewAssignmentProblem p = ringInstance(rng, 6, 36);
    const ViewAssignment g = greedyAssignment(p);
    const ViewAssignment opt = solveOptimalAssignment(p);
    SCOPED_TRACE("ring " + std::to_string(it));
    expectValid(p, opt);
    EXPECT_TRUE(opt.optimal);
    EXPECT_GE(opt.joint_gain, g.joint_gain);
    worst_ms = std::max(worst_ms, opt.solve_ms);
    std::printf("[          ] ring 6x36 #%d: gain %zu (greedy %zu), max displacement %.2f m, %.1f ms, %llu nodes\n",
                it, opt.joint_gain, g.joint_gain, opt.max_displacement, opt.solve_ms,
                static_cast<unsigned long long>(opt.nodes_expanded));
  }
  std::printf("[          ] worst 6x36 solve: %.1f ms\n", worst_ms);
}

TEST(ViewAssignment, TimeBudgetReturnsTheBestFound) {
  std::mt19937 rng(42);
  const ViewAssignmentProblem p = ringInstance(rng, 6, 36);
  const ViewAssignment cut = solveOptimalAssignment(p, 1e-9);
  expectValid(p, cut);
  EXPECT_FALSE(cut.optimal);
  EXPECT_GE(cut.joint_gain, greedyAssignment(p).joint_gain);
  const ViewAssignment full = solveOptimalAssignment(p, 60.0);
  EXPECT_TRUE(full.optimal);
  EXPECT_GE(full.joint_gain, cut.joint_gain);
}
