#include <gtest/gtest.h>

#include <set>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/planning/candidate_views.h"
#include "mapnbv/planning/novelty.h"

using namespace mapnbv;

TEST(CandidateViews, ThreeRingsOfTwelveFacingTheCentre) {
  // Predicted cloud: points on a vertical segment x = y = 0, z in [0, 4] plus one at radius 2.
  PointCloud pred;
  for (int i = 0; i <= 40; ++i) pred.emplace_back(0.f, 0.f, 0.1f * i);
  const auto views = generateCandidateViews(pred, CandidateViewConfig{});
  ASSERT_EQ(views.size(), 36u);
  const Eigen::Vector3d centre(0, 0, 2.0);
  const double d_max = 2.0, z_range = 4.0;
  int per_ring[3] = {0, 0, 0};
  for (const auto& v : views) {
    const double r = (v.position - centre).head<2>().norm();
    const double dz = v.position.z() - centre.z();
    if (std::abs(dz) < 1e-6) {
      EXPECT_NEAR(r, 1.5 * d_max, 1e-6);
      ++per_ring[0];
    } else {
      EXPECT_NEAR(std::abs(dz), 0.25 * z_range, 1e-6);
      EXPECT_NEAR(r, 1.2 * d_max, 1e-6);
      ++per_ring[dz > 0 ? 1 : 2];
    }
    EXPECT_NEAR(wrapAngle(v.yaw - yawFacing(v.position, centre)), 0.0, 1e-9);
    EXPECT_EQ(v.pitch, 0.0);
  }
  EXPECT_EQ(per_ring[0], 12);
  EXPECT_EQ(per_ring[1], 12);
  EXPECT_EQ(per_ring[2], 12);
  // 30 degree steps between neighbours on a ring.
  const double a0 = std::atan2(views[0].position.y(), views[0].position.x());
  const double a1 = std::atan2(views[1].position.y(), views[1].position.x());
  EXPECT_NEAR(wrapAngle(a1 - a0), M_PI / 6, 1e-9);
  EXPECT_THROW(generateCandidateViews({}, CandidateViewConfig{}), InputError);
}

TEST(StoppingRule, NoveltyAboveTauStops) {
  StoppingRule rule;
  EXPECT_FALSE(rule.shouldStop(900, 1000, 1));  // 0.90: still 10% new
  EXPECT_TRUE(rule.shouldStop(960, 1000, 1));   // 0.96 > 0.95
  EXPECT_FALSE(rule.shouldStop(0, 0, 1));       // nothing seen yet
  EXPECT_TRUE(rule.shouldStop(0, 1000, rule.max_iterations));
}

TEST(StoppingRule, TauFollowsTheShareOfTheObjectAViewCanSee) {
  StoppingRule rule;
  rule.camera_range = 25.0;
  // Off (the paper): the extent changes nothing.
  EXPECT_TRUE(rule.shouldStop(960, 1000, 1, 150.0));
  rule.tau_follows_view_share = true;
  // A camera that reaches across the object: tau as given.
  EXPECT_DOUBLE_EQ(rule.effectiveTau(20.0), 0.95);
  EXPECT_TRUE(rule.shouldStop(960, 1000, 1, 20.0));
  // A 150 m hull: a round that added 4% is a round's worth (share (25/150)^2), not the end.
  EXPECT_NEAR(rule.viewShare(150.0), 1.0 / 36.0, 1e-12);
  EXPECT_NEAR(rule.effectiveTau(150.0), 1.0 - 0.05 / 36.0, 1e-12);
  EXPECT_FALSE(rule.shouldStop(960, 1000, 1, 150.0));
  EXPECT_TRUE(rule.shouldStop(999, 1000, 1, 150.0));   // 0.1% new: stop
  EXPECT_TRUE(rule.shouldStop(0, 1000, rule.max_iterations, 150.0));
  // No camera range known, or no extent: tau as given.
  EXPECT_DOUBLE_EQ(rule.effectiveTau(0.0), 0.95);
  rule.camera_range = 0.0;
  EXPECT_DOUBLE_EQ(rule.effectiveTau(150.0), 0.95);
  // The extent is the largest side of the cloud's box.
  EXPECT_DOUBLE_EQ(largestExtent({}), 0.0);
  EXPECT_DOUBLE_EQ(largestExtent({Point(0, 0, 0), Point(3, -40, 2), Point(1, 10, 8)}), 50.0);
  ConfigReader r(YAML::Load("{tau_follows_view_share: true}"), "planner.yaml");
  StoppingRule read;
  read.read(r);
  EXPECT_TRUE(read.tau_follows_view_share);
}

TEST(StoppingRule, ReadNamesTheKeyThatIsOutOfRange) {
  StoppingRule rule;
  ConfigReader ok(YAML::Load("{tau: 0.9, max_iterations: 7}"), "planner.yaml");
  rule.read(ok);
  EXPECT_DOUBLE_EQ(rule.tau, 0.9);
  EXPECT_EQ(rule.max_iterations, 7);
  ConfigReader bad(YAML::Load("{tau: 1.5}"), "planner.yaml");
  try {
    rule.read(bad);
    FAIL() << "tau 1.5 was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("tau"), std::string::npos) << e.what();
  }
}

#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/planning/path_planner.h"
#include "test_helpers.h"

using test::fibonacciSphere;

namespace {
// The points with x above `x`: the cap of a sphere already observed.
PointCloud capBeyondX(const PointCloud& points, float x) {
  PointCloud out;
  for (const auto& p : points)
    if (p.x() > x) out.push_back(p);
  return out;
}
}  // namespace

namespace {
using test::smallPlannerConfig;
// A wall x in [-0.2, 0.2], y in [-3, 3], z in [0, 4], scanned from both sides so that the air
// around it is known free.
SceneOccupancy wallScene(double resolution = 0.2) {
  SceneOccupancy occ(resolution);
  PointCloud wall;
  for (double y = -3; y <= 3; y += 0.1)
    for (double z = 0.1; z <= 4; z += 0.1) wall.emplace_back(0.f, y, z);
  for (double y = -8; y <= 8; y += 2)
    for (double z = 0.5; z <= 7; z += 1.5) {
      occ.insertScan(Eigen::Vector3d(-5, y, z), wall);
      occ.insertScan(Eigen::Vector3d(5, y, z), wall);
    }
  return occ;
}
}  // namespace

TEST(InformationGain, ObservedAndClaimedVoxelsDoNotCount) {
  const PointCloud predicted = fibonacciSphere(3000, 1.0f, {0, 0, 1});
  NbvPlanner planner(smallPlannerConfig());
  const std::vector<CandidateView> views = generateCandidateViews(predicted, CandidateViewConfig{});
  const auto fresh = planner.evaluateGains(views, {}, predicted, {});
  ASSERT_EQ(fresh.size(), 36u);
  for (const auto& e : fresh) EXPECT_GT(e.gain, 100u);
  // Observe what view 0 sees: its gain drops to ~0, the opposite view keeps its gain.
  PointCloud observed;
  VoxelCloud keys(0.1);
  for (const auto& k : fresh[0].new_voxels) observed.push_back(keys.centreOf(k));
  const auto after = planner.evaluateGains(views, observed, predicted, {});
  EXPECT_LT(after[0].gain, fresh[0].gain / 10);
  EXPECT_GT(after[6].gain, fresh[6].gain * 8 / 10);  // 180 deg away
  // A lower-ID neighbour claimed view 6's voxels: they no longer count for us.
  Claim c;
  c.robot_id = 0;
  c.voxels = fresh[6].new_voxels;
  const auto claimed = planner.evaluateGains(views, {}, predicted, {c});
  EXPECT_EQ(claimed[6].gain, 0u);
  EXPECT_GT(claimed[0].gain, fresh[0].gain * 8 / 10);
}

TEST(NbvSelection, ClosestViewAboveLambdaOfMaxGain) {
  const PointCloud predicted = fibonacciSphere(3000, 1.0f, {0, 0, 1});
  NbvPlanner planner(smallPlannerConfig());
  const auto views = generateCandidateViews(predicted, CandidateViewConfig{});
  // Stand next to view 3: on a symmetric sphere all gains are similar, so the nearest wins.
  const Transform here = views[3].pose();
  const NbvDecision d = planner.decide(here, {}, predicted, nullptr, {});
  ASSERT_EQ(d.status, NbvDecision::Status::kChosen);
  EXPECT_LT(d.chosen().distance, 1e-6 + (views[3].position - here.translation()).norm() + 1e-9);
  EXPECT_GE(d.chosen().gain, 0.9 * d.max_gain);
  // Everything observed: nothing to gain, hold (without a fallback: the far-side prior would
  // put a second sphere behind this one, which only free space seen in a mission refutes).
  NbvPlannerConfig paper = smallPlannerConfig();
  paper.fallback = "none";
  const NbvDecision none = NbvPlanner(paper).decide(here, predicted, predicted, nullptr, {});
  EXPECT_EQ(none.status, NbvDecision::Status::kNoGain);
  EXPECT_TRUE(none.fallback.empty());
  const NbvDecision rescued = planner.decide(here, predicted, predicted, nullptr, {});
  EXPECT_EQ(rescued.status, NbvDecision::Status::kChosen);
  EXPECT_NE(rescued.fallback.find("no candidate view would see anything new"), std::string::npos) << rescued.fallback;
  EXPECT_THROW(planner.decide(here, {}, {}, nullptr, {}), InputError);
}

TEST(PathPlanner, AroundAWallIsLongerThanTheStraightLine) {
  const SceneOccupancy occ = wallScene();
  PathPlannerConfig cfg;
  cfg.robot_radius = 0.3;
  cfg.unknown_margin = 0.0;
  cfg.bounds_margin = 6.0;
  Eigen::AlignedBox3d box(Eigen::Vector3d(-0.2, -3, 0), Eigen::Vector3d(0.2, 3, 4));
  PathPlanner planner(occ, box, cfg);
  const Eigen::Vector3d a(-3, 0, 2), b(3, 0, 2);
  EXPECT_FALSE(planner.segmentFree(a, b));
  const auto path = planner.plan(a, b);
  ASSERT_TRUE(path.has_value());
  EXPECT_GT(path->length, (b - a).norm() + 1.0);
  for (size_t i = 1; i < path->waypoints.size(); ++i)
    EXPECT_TRUE(planner.segmentFree(path->waypoints[i - 1], path->waypoints[i]));
  // A goal inside the wall is infeasible.
  EXPECT_FALSE(planner.plan(a, Eigen::Vector3d(0, 0, 2)).has_value());
  // Free straight line: the path is the segment.
  const auto straight = planner.plan(Eigen::Vector3d(-3, 0, 2), Eigen::Vector3d(-3, 2, 2));
  ASSERT_TRUE(straight.has_value());
  EXPECT_NEAR(straight->length, 2.0, 1e-9);
}

#include "mapnbv/planning/claim_encoding.h"

TEST(ClaimEncoding, PackedKeysRoundTrip) {
  for (const VoxelKey& k : {VoxelKey(0, 0, 0), VoxelKey(-1, 2, -3), VoxelKey(1048575, -1048576, 77),
                            VoxelKey(-1048576, 1048575, -1048576)}) {
    ASSERT_TRUE(packableKey(k));
    EXPECT_EQ(unpackVoxelKey(packVoxelKey(k)), k);
  }
  EXPECT_FALSE(packableKey(VoxelKey(1048576, 0, 0)));
  EXPECT_NE(packVoxelKey(VoxelKey(1, 0, 0)), packVoxelKey(VoxelKey(0, 1, 0)));
}

TEST(PathPlanner, AStartInUnknownSpaceNearTheObjectCanStillLeave) {
  // Nothing observed yet: everything is unknown, and the start lies inside the object's box +
  // margin. The robot occupies its own position, so it must be able to move away.
  SceneOccupancy occ(0.2);
  occ.insertScan(Eigen::Vector3d(-10, 0, 2), PointCloud{{-9.f, 0.f, 2.f}}, PointCloud{{10.f, 0.f, 2.f}});
  PathPlannerConfig cfg;
  cfg.robot_radius = 0.3;
  cfg.unknown_margin = 1.0;
  Eigen::AlignedBox3d box(Eigen::Vector3d(-2, -2, 0), Eigen::Vector3d(2, 2, 4));
  PathPlanner planner(occ, box, cfg);
  // Start just inside the margin on the swept (free) line; goal further out on it.
  const auto path = planner.plan(Eigen::Vector3d(-2.8, 0, 2), Eigen::Vector3d(-8, 0, 2));
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->length, 5.2, 1e-6);
  // But a goal in unknown space near the object stays infeasible.
  EXPECT_FALSE(planner.plan(Eigen::Vector3d(-8, 0, 2), Eigen::Vector3d(-2.8, 1.5, 2)).has_value());
}

// A decision prepared before the claims arrive and completed after them is the decision made
// with the claims from the start, whatever the claims: one preparation serves any of them.
TEST(NbvSelection, PreparedBeforeTheClaimsDecidesAsWithThem) {
  const PointCloud predicted = fibonacciSphere(3000, 1.0f, {0, 0, 1});
  NbvPlanner planner(smallPlannerConfig());
  const auto views = generateCandidateViews(predicted, CandidateViewConfig{});
  const Transform here = views[3].pose();
  const PointCloud observed = capBeyondX(predicted, 0.6f);  // a cap already seen
  const PreparedDecision prepared = planner.prepare(here, observed, predicted, nullptr);
  ASSERT_EQ(prepared.candidates.size(), views.size());
  const auto fresh = planner.evaluateGains(views, observed, predicted, {});
  std::vector<std::vector<Claim>> claim_sets(1);  // none
  for (int taken : {3, 4, 9}) {  // lower IDs took the nearest views, one after another
    Claim c;
    c.robot_id = static_cast<int>(claim_sets.size()) - 1;
    c.voxels = fresh[taken].new_voxels;
    claim_sets.push_back(claim_sets.back());
    claim_sets.back().push_back(c);
  }
  std::vector<int> chosen;
  for (const auto& claims : claim_sets) {
    const NbvDecision a = planner.decide(prepared, claims);
    const NbvDecision b = planner.decide(here, observed, predicted, nullptr, claims);
    ASSERT_EQ(a.status, b.status);
    ASSERT_EQ(a.index, b.index);
    EXPECT_EQ(a.max_gain, b.max_gain);
    const auto gains = planner.evaluateGains(views, observed, predicted, claims);
    for (std::size_t k = 0; k < views.size(); ++k) {
      EXPECT_EQ(a.candidates[k].gain, b.candidates[k].gain);
      EXPECT_EQ(a.candidates[k].gain, gains[k].gain);
      EXPECT_EQ(a.candidates[k].new_voxels, gains[k].new_voxels);  // the claim it would broadcast
    }
    EXPECT_GT(a.prepare_ms, 0.0);
    EXPECT_DOUBLE_EQ(a.planning_ms, a.prepare_ms + a.select_ms);
    chosen.push_back(a.index);
  }
  // The claims did change the decisions (else this test shows nothing).
  EXPECT_NE(chosen.front(), chosen.back());
}

// Around a large object a view space's stand-off lies beyond bounds_margin: the volume grows to
// hold the start and the views it is given, and only where they are outside it.
TEST(PathPlanner, TheVolumeHoldsTheViewsItMustReach) {
  SceneOccupancy occ(0.5);
  occ.insertScan(Eigen::Vector3d(-60, 0, 5), PointCloud{{-59.f, 0.f, 5.f}}, PointCloud{{60.f, 0.f, 5.f}});
  PathPlannerConfig cfg;
  cfg.robot_radius = 0.5;
  cfg.unknown_margin = 0.0;
  cfg.bounds_margin = 10.0;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-5, -5, 0), Eigen::Vector3d(5, 5, 10));
  const Eigen::Vector3d start(-14, 0, 5), far_view(-50, 0, 5);
  const PathPlanner narrow(occ, box, cfg);
  EXPECT_FALSE(narrow.plan(start, far_view).has_value());  // outside box + margin
  Eigen::AlignedBox3d views;
  views.extend(start);
  views.extend(far_view);
  const PathPlanner wide(occ, box, cfg, views);
  EXPECT_TRUE(wide.bounds().contains(far_view));
  const auto path = wide.plan(start, far_view);
  ASSERT_TRUE(path.has_value());
  EXPECT_NEAR(path->length, 36.0, 1e-6);  // the swept line is free: straight
  // Views inside box + margin leave the volume as it was (the paper's setup is unchanged).
  Eigen::AlignedBox3d near_views;
  near_views.extend(Eigen::Vector3d(-12, 3, 5));
  near_views.extend(Eigen::Vector3d(8, -2, 7));
  const PathPlanner same(occ, box, cfg, near_views);
  EXPECT_TRUE(same.bounds().isApprox(narrow.bounds()));
}

// A sphere seen from all around: its surface is occupied, the air around it free.
SceneOccupancy sphereSeenFromAround(const PointCloud& sphere) {
  SceneOccupancy occ(0.2);
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * M_PI * k / 16;
    for (double z : {0.8, 2.0, 3.2}) occ.insertScan(Eigen::Vector3d(4 * std::cos(a), 4 * std::sin(a), z), sphere);
  }
  return occ;
}

// With path distances the prepared decision also holds the paths its claim-free selection
// plans; the selection after the claims looks them up and plans only the others. The decisions
// (views, paths, lengths, what was planned) are those of planning everything after the claims.
TEST(NbvSelection, PreparedPathsDecideAsPlanningAfterTheClaims) {
  const PointCloud predicted = fibonacciSphere(3000, 1.0f, {0, 0, 2});
  NbvPlannerConfig cfg = smallPlannerConfig();
  cfg.distance = "path";
  cfg.path.robot_radius = 0.2;
  cfg.path.unknown_margin = 0.0;
  cfg.path.bounds_margin = 3.0;
  cfg.path.check_resolution = 0.1;
  NbvPlanner planner(cfg);
  const SceneOccupancy occ = sphereSeenFromAround(predicted);
  const auto views = generateCandidateViews(predicted, CandidateViewConfig{});
  const Transform here = views[0].pose();
  const PointCloud observed = capBeyondX(predicted, 0.6f);
  const PreparedDecision prepared = planner.prepare(here, observed, predicted, &occ);
  ASSERT_EQ(prepared.paths.size(), views.size());
  const auto known = std::count_if(prepared.paths.begin(), prepared.paths.end(), [](const PathQuery& q) { return q.known; });
  EXPECT_GT(known, 0);
  // A team of five in ID order: each claims what it chose, the next decides with the claims.
  std::vector<Claim> claims;
  std::set<int> chosen;
  bool detour = false;
  for (int robot = 0; robot < 5; ++robot) {
    const NbvDecision a = planner.decide(prepared, claims);
    const NbvDecision b = planner.decide(here, observed, predicted, &occ, claims);
    ASSERT_EQ(a.status, b.status);
    ASSERT_EQ(a.index, b.index);
    EXPECT_EQ(a.paths_planned, b.paths_planned);
    ASSERT_EQ(a.status, NbvDecision::Status::kChosen);
    EXPECT_EQ(a.chosen().path.waypoints, b.chosen().path.waypoints);
    EXPECT_DOUBLE_EQ(a.chosen().distance, b.chosen().distance);
    for (std::size_t k = 0; k < views.size(); ++k) {
      EXPECT_EQ(a.candidates[k].planned, b.candidates[k].planned) << k;
      EXPECT_EQ(a.candidates[k].feasible, b.candidates[k].feasible) << k;
      // Robot 0 has no claims to wait for: every query it makes was prepared.
      if (robot == 0 && a.candidates[k].planned) EXPECT_TRUE(prepared.paths[k].known) << k;
    }
    detour |= a.chosen().path.waypoints.size() > 2;
    chosen.insert(a.index);
    Claim c;
    c.robot_id = robot;
    c.voxels = a.chosen().new_voxels;
    claims.push_back(c);
  }
  EXPECT_GT(chosen.size(), 1u);  // the claims changed the decisions
  EXPECT_TRUE(detour);           // and some path went around the sphere (RRT, not a line)
}

// A robot whose lower IDs will claim prepares the fallback before the claims; claims that leave
// it nothing on the prediction then send it to the fallback, and the decision is the one made
// when the fallback is prepared after them (views, paths, what was planned, the reason given).
TEST(NbvSelection, FallbackPreparedBeforeTheClaimsDecidesTheSame) {
  const PointCloud predicted = fibonacciSphere(3000, 1.0f, {0, 0, 2});
  const SceneOccupancy occ = sphereSeenFromAround(predicted);
  const PointCloud observed = capBeyondX(predicted, 0.6f);
  for (const std::string distance : {"euclidean", "path"}) {
    SCOPED_TRACE(distance);
    NbvPlannerConfig cfg = smallPlannerConfig();
    cfg.distance = distance;
    cfg.path.robot_radius = 0.2;
    cfg.path.unknown_margin = 0.0;
    cfg.path.bounds_margin = 3.0;
    cfg.path.check_resolution = 0.1;
    const NbvPlanner planner(cfg);
    const Transform here = generateCandidateViews(predicted, cfg.candidates)[0].pose();
    const PreparedDecision late = planner.prepare(here, observed, predicted, &occ, false);
    const PreparedDecision early = planner.prepare(here, observed, predicted, &occ, true);
    EXPECT_FALSE(late.fallback) << "the claim-free decision has gain: no fallback needed yet";
    ASSERT_TRUE(early.fallback);
    // The lower IDs claimed everything the prediction's views would see.
    Claim all;
    all.robot_id = 0;
    for (const auto& c : late.candidates) all.voxels.insert(all.voxels.end(), c.new_voxels.begin(), c.new_voxels.end());
    for (const std::vector<Claim>& claims : {std::vector<Claim>{}, std::vector<Claim>{all}}) {
      const NbvDecision a = planner.decide(early, claims);
      const NbvDecision b = planner.decide(late, claims);
      const NbvDecision c = planner.decide(here, observed, predicted, &occ, claims);
      EXPECT_EQ(a.fallback.empty(), claims.empty()) << a.fallback;
      for (const NbvDecision* other : {&b, &c}) {
        ASSERT_EQ(a.status, other->status);
        ASSERT_EQ(a.index, other->index);
        EXPECT_EQ(a.max_gain, other->max_gain);
        EXPECT_EQ(a.fallback, other->fallback);
        EXPECT_EQ(a.paths_planned, other->paths_planned);
        ASSERT_EQ(a.status, NbvDecision::Status::kChosen);
        EXPECT_EQ(a.chosen().path.waypoints, other->chosen().path.waypoints);
        EXPECT_DOUBLE_EQ(a.chosen().distance, other->chosen().distance);
      }
    }
    // A claim-free decision that already needs the fallback prepares it unasked.
    EXPECT_TRUE(planner.prepare(here, predicted, predicted, &occ, false).fallback);
  }
}

// fallback_after_claims false: claims that leave a robot nothing on the prediction do not send it
// to the fallback (the team covers the prediction this round; it holds), and nothing is prepared
// for them; a claim-free decision that needs the fallback still gets it.
TEST(NbvSelection, FallbackOnlyWhereThePredictionFailsWithoutAfterClaims) {
  const PointCloud predicted = fibonacciSphere(3000, 1.0f, {0, 0, 2});
  const PointCloud observed = capBeyondX(predicted, 0.6f);
  NbvPlannerConfig cfg = smallPlannerConfig();
  cfg.distance = "euclidean";
  cfg.fallback_after_claims = false;
  const NbvPlanner planner(cfg);
  const Transform here = generateCandidateViews(predicted, cfg.candidates)[0].pose();
  const PreparedDecision prepared = planner.prepare(here, observed, predicted, nullptr, true);
  EXPECT_TRUE(prepared.claim_free_fallback.empty());
  EXPECT_FALSE(prepared.fallback) << "claims alone no longer call for it";
  Claim all;
  all.robot_id = 0;
  for (const auto& c : prepared.candidates) all.voxels.insert(all.voxels.end(), c.new_voxels.begin(), c.new_voxels.end());
  const NbvDecision claimed = planner.decide(prepared, {all});
  EXPECT_EQ(claimed.status, NbvDecision::Status::kNoGain);
  EXPECT_TRUE(claimed.fallback.empty()) << claimed.fallback;
  EXPECT_EQ(planner.decide(here, observed, predicted, nullptr, {all}).status, NbvDecision::Status::kNoGain);
  // The same claims with the key on: the fallback, as before.
  cfg.fallback_after_claims = true;
  const NbvDecision before = NbvPlanner(cfg).decide(here, observed, predicted, nullptr, {all});
  EXPECT_FALSE(before.fallback.empty());
  // Everything predicted is observed: the prediction fails on its own, and the fallback decides.
  const PreparedDecision covered = planner.prepare(here, predicted, predicted, nullptr, true);
  EXPECT_FALSE(covered.claim_free_fallback.empty());
  ASSERT_TRUE(covered.fallback);
  const NbvDecision f = planner.decide(covered, {});
  EXPECT_FALSE(f.fallback.empty());
  EXPECT_NE(f.fallback.find("no candidate view would see anything new"), std::string::npos) << f.fallback;
}

// max_total_time bounds what one planner spends on searches: after it, goals that need a search
// are unreachable and counted as timeouts; straight lines are still free.
TEST(PathPlanner, ATotalSearchBudgetEndsFurtherSearches) {
  const SceneOccupancy occ = wallScene();
  PathPlannerConfig cfg;
  cfg.robot_radius = 0.3;
  cfg.unknown_margin = 0.0;
  cfg.bounds_margin = 6.0;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.2, -3, 0), Eigen::Vector3d(0.2, 3, 4));
  const Eigen::Vector3d a(-3, 0, 2), b(3, 0, 2);
  const PathPlanner unlimited(occ, box, cfg);
  ASSERT_TRUE(unlimited.plan(a, b).has_value());
  EXPECT_EQ(unlimited.timeouts(), 0);
  cfg.max_total_time = 1e-9;  // spent by the first search
  const PathPlanner capped(occ, box, cfg);
  EXPECT_FALSE(capped.plan(a, b).has_value());
  EXPECT_FALSE(capped.plan(a, Eigen::Vector3d(3, 1, 2)).has_value());
  EXPECT_EQ(capped.timeouts(), 2);
  const auto straight = capped.plan(a, Eigen::Vector3d(-3, 2, 2));  // no search needed
  ASSERT_TRUE(straight.has_value());
  EXPECT_NEAR(straight->length, 2.0, 1e-9);
}

// A robot in a closed 1.6 m box (its walls seen from inside): the first search cannot take a
// step from the start, and the planner refuses the other goals from there without searching
// (each would spend its whole budget); from outside, the same planner still plans, and a goal
// inside the box does not mark the start outside as boxed in.
TEST(PathPlanner, ABoxedInStartIsSearchedOnce) {
  SceneOccupancy occ(0.2);
  const Eigen::Vector3d inside(0, 0, 3);
  PointCloud walls;
  for (double u = -0.8; u <= 0.8 + 1e-9; u += 0.1)
    for (double v = -0.8; v <= 0.8 + 1e-9; v += 0.1)
      for (double w : {-0.8, 0.8}) {
        walls.emplace_back(w, u, 3 + v);
        walls.emplace_back(u, w, 3 + v);
        walls.emplace_back(u, v, 3 + w);
      }
  occ.insertScan(inside, walls);
  PathPlannerConfig cfg;
  cfg.robot_radius = 0.5;
  cfg.unknown_margin = 0.0;
  cfg.bounds_margin = 10.0;
  cfg.max_iterations = 2000;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, 2), Eigen::Vector3d(1, 1, 4));
  const PathPlanner planner(occ, box, cfg);
  ASSERT_TRUE(planner.isFree(inside));
  const std::vector<Eigen::Vector3d> goals = {{6, 0, 3}, {0, 6, 3}, {-6, 0, 3}, {0, 0, 9}};
  for (const auto& g : goals) EXPECT_FALSE(planner.plan(inside, g).has_value());
  EXPECT_EQ(planner.boxedIn(), 3);
  const Eigen::Vector3d outside(6, 0, 3);
  EXPECT_TRUE(planner.plan(outside, Eigen::Vector3d(0, 6, 3)).has_value());  // a search round the box
  const PathPlanner other(occ, box, cfg);
  EXPECT_FALSE(other.plan(outside, inside).has_value());  // the goal is boxed in, not the start
  EXPECT_TRUE(other.plan(outside, Eigen::Vector3d(-6, 0, 3)).has_value());
  EXPECT_EQ(other.boxedIn(), 0);
}

// Edges are checked at half the map's cells, not every check_resolution: on a coarse map (1 m
// cells, a wall one cell thick) the half-cell step still stops at the wall, and the paths it
// plans are free at a 0.1 m step too.
TEST(PathPlanner, EdgesAreCheckedAtHalfTheMapsCells) {
  const SceneOccupancy occ = wallScene(1.0);
  PathPlannerConfig cfg;
  cfg.robot_radius = 0.3;
  cfg.unknown_margin = 0.0;
  cfg.bounds_margin = 6.0;
  cfg.check_resolution = 0.1;
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-0.5, -3, 0), Eigen::Vector3d(0.5, 3, 4));
  const PathPlanner fine(occ, box, cfg);
  EXPECT_DOUBLE_EQ(fine.checkStep(), 0.1);
  cfg.check_resolution_of_map = 0.5;
  const PathPlanner coarse(occ, box, cfg);
  EXPECT_DOUBLE_EQ(coarse.checkStep(), 0.5);
  const Eigen::Vector3d a(-4, 0.3, 1.2), b(4, -0.2, 1.7);
  EXPECT_FALSE(coarse.segmentFree(a, b));
  for (double y : {-2.5, 0.0, 2.5}) EXPECT_FALSE(coarse.segmentFree(Eigen::Vector3d(-2, y, 1), Eigen::Vector3d(2, y + 0.4, 3.5)));
  const auto path = coarse.plan(a, b);
  ASSERT_TRUE(path.has_value());
  EXPECT_GT(path->length, (b - a).norm() + 1.0);
  for (size_t i = 1; i < path->waypoints.size(); ++i)
    EXPECT_TRUE(fine.segmentFree(path->waypoints[i - 1], path->waypoints[i])) << i;
  cfg.check_resolution = 2.0;  // check_resolution stays a lower bound
  EXPECT_DOUBLE_EQ(PathPlanner(occ, box, cfg).checkStep(), 2.0);
  ConfigReader bad(YAML::Load("{check_resolution_of_map: 1.5}"), "planner.yaml");
  try {
    PathPlannerConfig::fromConfig(bad);
    FAIL() << "a step past the map's cells was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("check_resolution_of_map"), std::string::npos) << e.what();
  }
}

// min_gain_ratio: a view that would see less new surface than that share of the predicted
// surface is not worth a flight, and the robot holds; new surface leaves out the predicted voxels
// next to observed ones (a point a fraction of a voxel off the observed surface).
TEST(NbvSelection, MinGainRatioHoldsForCrumbs) {
  const PointCloud predicted = fibonacciSphere(3000, 1.0f, {0, 0, 1});
  const PointCloud observed = capBeyondX(predicted, -0.8f);  // all but the cap behind x = -0.8
  NbvPlannerConfig cfg = smallPlannerConfig();
  cfg.fallback = "none";
  const Transform here = generateCandidateViews(predicted, cfg.candidates)[0].pose();
  const NbvDecision every_gain = NbvPlanner(cfg).decide(here, observed, predicted, nullptr, {});
  ASSERT_EQ(every_gain.status, NbvDecision::Status::kChosen);  // ratio 0: the paper
  EXPECT_EQ(every_gain.min_gain, 0u);
  const std::size_t cap_gain = every_gain.chosen().gain;

  cfg.min_gain_ratio = 0.5;  // half the sphere: the cap is far less
  const NbvPlanner strict(cfg);
  const PreparedDecision prepared = strict.prepare(here, observed, predicted, nullptr, true);
  EXPECT_GT(prepared.surface_voxels, 4 * cap_gain);
  ASSERT_TRUE(prepared.near_observed);
  const std::size_t cap_new_surface = NbvPlanner::newSurface(every_gain.chosen(), prepared);
  EXPECT_LT(cap_new_surface, cap_gain);  // the band next to the observed edge is left out
  EXPECT_GT(cap_new_surface, cap_gain / 4);
  const NbvDecision hold = strict.decide(prepared, {});
  EXPECT_EQ(hold.status, NbvDecision::Status::kNoGain);
  EXPECT_EQ(hold.min_gain, (prepared.surface_voxels + 1) / 2);
  EXPECT_GT(hold.max_gain, 0u);
  EXPECT_NE(hold.describe().find("holding position"), std::string::npos) << hold.describe();
  EXPECT_EQ(strict.decide(here, observed, predicted, nullptr, {}).status, NbvDecision::Status::kNoGain);

  // A ratio the cap passes; the lower IDs claimed all of it but 3 voxels: hold.
  cfg.min_gain_ratio = 0.5 * static_cast<double>(cap_new_surface) / static_cast<double>(prepared.surface_voxels);
  const NbvPlanner mild(cfg);
  const PreparedDecision p2 = mild.prepare(here, observed, predicted, nullptr, true);
  ASSERT_EQ(mild.decide(p2, {}).status, NbvDecision::Status::kChosen);
  Claim most;
  most.robot_id = 0;
  for (const auto& c : p2.candidates) most.voxels.insert(most.voxels.end(), c.new_voxels.begin(), c.new_voxels.end());
  std::sort(most.voxels.begin(), most.voxels.end(), [](const VoxelKey& a, const VoxelKey& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  });
  most.voxels.erase(std::unique(most.voxels.begin(), most.voxels.end()), most.voxels.end());
  ASSERT_GT(most.voxels.size(), 3u);
  most.voxels.resize(most.voxels.size() - 3);
  const NbvDecision crumbs = mild.decide(p2, {most});
  EXPECT_EQ(crumbs.status, NbvDecision::Status::kNoGain);
  EXPECT_NE(crumbs.describe().find("holding position"), std::string::npos) << crumbs.describe();
}

// refute_unseen: what a view taken was to see and the observation after it lacks is refuted;
// the prediction loses it, so no view promises it again.
TEST(NbvSelection, WhatAViewTakenDidNotShowIsRefuted) {
  const PointCloud predicted = fibonacciSphere(3000, 1.0f, {0, 0, 1});
  const PointCloud observed = capBeyondX(predicted, 0.0f);
  NbvPlannerConfig cfg = smallPlannerConfig();
  cfg.fallback = "none";
  cfg.refute_unseen = true;
  const NbvPlanner planner(cfg);
  const Transform here = generateCandidateViews(predicted, cfg.candidates)[0].pose();
  const NbvDecision first = planner.decide(planner.prepare(here, observed, predicted, nullptr), {});
  ASSERT_EQ(first.status, NbvDecision::Status::kChosen);
  const std::vector<VoxelKey>& looked = first.chosen().new_voxels;
  // The capture there showed nothing of it (a phantom): all of it is refuted but what lies
  // next to the observed half.
  const auto unseen = std::make_shared<const VoxelKeySet>(planner.unseenAfterLooking(looked, observed));
  EXPECT_GT(unseen->size(), looked.size() / 2);
  EXPECT_LT(unseen->size(), looked.size());
  // Had it shown all of it, nothing is refuted.
  PointCloud seen = observed;
  VoxelCloud grid(cfg.voxel_size);
  for (const auto& k : looked) seen.push_back(grid.centreOf(k));
  EXPECT_TRUE(planner.unseenAfterLooking(looked, seen).empty());
  const PreparedDecision again = planner.prepare(here, observed, predicted, nullptr, false, unseen);
  EXPECT_EQ(again.refuted, unseen);
  std::size_t promised = 0;  // no view promises a refuted voxel again
  for (const auto& c : again.candidates)
    for (const auto& k : c.new_voxels) promised += unseen->count(k);
  EXPECT_EQ(promised, 0u);
  std::size_t before = 0;
  for (const auto& c : planner.prepare(here, observed, predicted, nullptr).candidates)
    for (const auto& k : c.new_voxels) before += unseen->count(k);
  EXPECT_GT(before, unseen->size());  // without the refutation several views promised them
}
