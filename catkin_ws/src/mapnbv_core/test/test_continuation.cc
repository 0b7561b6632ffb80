// The object going on past an observed top or bottom that the images cut off
// (planning/continuation.h) and the planner's use of it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mapnbv/planning/continuation.h"
#include "mapnbv/planning/nbv_planner.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {

constexpr double kRadius = 1.0;  // a vertical cylinder around the z axis, a tower or rocket

// What a camera at (6, 0, 10) sees of the cylinder between z_lo and z_hi (its front half), with
// the rays of that band that pass beside it, and (sky_to > z_hi) those that pass over its top
// up to sky_to, ending free 30 m out. The map knows the free space along every ray.
struct Scan {
  PointCloud observed;
  SceneOccupancy map{0.2};
};
Scan scanCylinder(double z_lo, double z_hi, double sky_to = 0.0) {
  Scan s;
  const Eigen::Vector3d eye(6, 0, 10);
  PointCloud misses;
  for (double z = z_lo; z <= z_hi + 1e-9; z += 0.1) {
    for (double a = -M_PI / 2; a <= M_PI / 2 + 1e-9; a += M_PI / 60)
      s.observed.emplace_back(kRadius * std::cos(a), kRadius * std::sin(a), z);
    for (double y : {-4.0, -2.0, 2.0, 4.0}) misses.emplace_back(-24, y * 5, z);  // beside it
  }
  for (double z = z_hi + 0.1; z <= sky_to; z += 0.1)
    for (double y = -1.2; y <= 1.2 + 1e-9; y += 0.1) misses.emplace_back(-24, 6.0 * y, z + (z - 10.0) * 5.0);  // over the top
  s.map.insertScan(eye, s.observed, misses);
  return s;
}

ContinuationConfig config() { return ContinuationConfig{1.0, 0.2, 0.0}; }


std::pair<float, float> zRange(const PointCloud& c) {
  float lo = 1e9f, hi = -1e9f;
  for (const auto& p : c) lo = std::min(lo, p.z()), hi = std::max(hi, p.z());
  return {lo, hi};
}

}  // namespace

TEST(Continuation, ABandCutOffAtTopAndBottomGoesOnBothWays) {
  const Scan s = scanCylinder(6.0, 14.0);
  const PointCloud past = cutOffContinuation(s.observed, s.observed, s.map, config());
  ASSERT_FALSE(past.empty());
  const auto [lo, hi] = zRange(past);
  EXPECT_NEAR(hi, 14.0 + 8.0, 0.45);  // the observed height (8 m) past the top
  EXPECT_GE(lo, 0.2f - 1e-4f);        // down to the ground, not below it (6 - 8 < 0)
  EXPECT_LE(lo, 0.65f);
  for (const auto& p : past) EXPECT_NEAR(std::hypot(p.x(), p.y()), kRadius, 0.05) << p.transpose();  // the cut section
  // Both ends: points above 14 and below 6, none in the observed band.
  EXPECT_TRUE(std::any_of(past.begin(), past.end(), [](const Point& p) { return p.z() > 14.1f; }));
  EXPECT_TRUE(std::any_of(past.begin(), past.end(), [](const Point& p) { return p.z() < 5.9f; }));
  EXPECT_TRUE(std::none_of(past.begin(), past.end(), [](const Point& p) { return p.z() > 6.f && p.z() < 14.f; }));
  // An object of 10 m: its top within 10 m of the observed bottom, its bottom within 10 m of the top.
  ContinuationConfig ten = config();
  ten.object_size = 10.0;
  const auto [lo10, hi10] = zRange(cutOffContinuation(s.observed, s.observed, s.map, ten));
  EXPECT_LE(hi10, 16.0f + 1e-4f);
  EXPECT_GT(hi10, 15.5f);
  EXPECT_GE(lo10, 4.0f - 1e-4f);
  EXPECT_LT(lo10, 4.5f);
}

TEST(Continuation, ATopSeenInFullEndsThere) {
  // The cylinder ends at 12 and the camera saw past it up to 14: the space over the top is free.
  const Scan s = scanCylinder(6.0, 12.0, 14.0);
  const PointCloud past = cutOffContinuation(s.observed, s.observed, s.map, config());
  ASSERT_FALSE(past.empty());  // the bottom is still cut off
  EXPECT_LT(zRange(past).second, 6.0f);
}

TEST(Continuation, NotWhereThePredictionGoesOnNorWhenOff) {
  const Scan s = scanCylinder(6.0, 14.0);
  PointCloud far = s.observed;  // a prediction that goes on past 22 and down to the ground itself
  for (double z = 0.2; z <= 23.0; z += 0.5) far.emplace_back(kRadius, 0.f, z);
  EXPECT_TRUE(cutOffContinuation(s.observed, far, s.map, config()).empty());
  PointCloud blur = s.observed;  // a network's blur 0.6 m past the cut: still cut off
  blur.emplace_back(kRadius, 0.f, 14.6f);
  blur.emplace_back(kRadius, 0.f, 5.4f);
  EXPECT_EQ(cutOffContinuation(s.observed, blur, s.map, config()).size(),
            cutOffContinuation(s.observed, s.observed, s.map, config()).size());
  ContinuationConfig off = config();
  off.of_height = 0.0;
  EXPECT_TRUE(cutOffContinuation(s.observed, s.observed, s.map, off).empty());
  EXPECT_TRUE(cutOffContinuation({}, s.observed, s.map, config()).empty());
  // Standing on the ground (bottom 0.2 m above it) and seen past the top: nothing goes on.
  const Scan grounded = scanCylinder(0.2, 12.0, 14.0);
  EXPECT_TRUE(cutOffContinuation(grounded.observed, grounded.observed, grounded.map, config()).empty());
}

TEST(Continuation, ThePlannerPlacesItsViewsAroundTheWholeHeightAndSaysSo) {
  const Scan s = scanCylinder(6.0, 14.0);
  NbvPlannerConfig cfg = test::smallPlannerConfig(0.2);
  cfg.fallback = "none";
  const Transform here = Eigen::Translation3d(6, 0, 10) * Transform::Identity();
  const NbvPlanner p0(cfg);
  cfg.continuation_of_height = 1.0;
  const NbvPlanner p1(cfg);
  const PreparedDecision as_seen = p0.prepare(here, s.observed, s.observed, &s.map);
  const PreparedDecision going_on = p1.prepare(here, s.observed, s.observed, &s.map);
  EXPECT_EQ(as_seen.continued_points, 0u);
  ASSERT_GT(going_on.continued_points, 0u);
  const auto top = [](const PreparedDecision& p) {
    double z = -1e9;
    for (const auto& c : p.candidates) z = std::max(z, c.view.position.z());
    return z;
  };
  const auto farthest = [](const PreparedDecision& p) {
    double r = 0;
    for (const auto& c : p.candidates) r = std::max(r, c.view.position.head<2>().norm());
    return r;
  };
  EXPECT_GT(top(going_on), top(as_seen) + 3.0);        // the rings cover the height the object may have
  EXPECT_GT(farthest(going_on), farthest(as_seen) * 1.5);  // and stand back far enough to see it
  const NbvDecision d = p1.decide(going_on, {});
  ASSERT_EQ(d.status, NbvDecision::Status::kChosen);
  EXPECT_EQ(d.continued_points, going_on.continued_points);
  EXPECT_NE(d.describe().find("cut-off edge"), std::string::npos) << d.describe();
}

// A prediction that adds nothing to the observation (predictor none) leaves only the
// continuation's points to see: their gain must not keep the fallback away, or the robots fly
// for crumbs and the novelty stop ends the mission. A prediction that adds surface keeps deciding.
TEST(Continuation, ItsCrumbsAloneDoNotKeepTheFallbackAway) {
  const Scan s = scanCylinder(6.0, 14.0);
  NbvPlannerConfig cfg = test::smallPlannerConfig(0.2);
  cfg.fallback = "far_side";
  cfg.fallback_min_gain = 0.0;
  cfg.fallback_after_claims = false;
  cfg.continuation_of_height = 1.0;
  const NbvPlanner planner(cfg);
  const Transform here = Eigen::Translation3d(6, 0, 10) * Transform::Identity();
  const PreparedDecision only_observed = planner.prepare(here, s.observed, s.observed, &s.map);
  ASSERT_GT(only_observed.continued_points, 0u);
  EXPECT_TRUE(only_observed.prediction_adds_nothing);
  ASSERT_TRUE(only_observed.fallback) << "prepared before the claims, as any fallback the prediction needs";
  NbvPlannerConfig no_fallback = cfg;
  no_fallback.fallback = "none";
  const NbvDecision on_crumbs = NbvPlanner(no_fallback).decide(here, s.observed, s.observed, &s.map, {});
  ASSERT_EQ(on_crumbs.status, NbvDecision::Status::kChosen) << "the continuation alone has gain";
  const NbvDecision d = planner.decide(only_observed, {});
  ASSERT_EQ(d.status, NbvDecision::Status::kChosen);
  EXPECT_NE(d.fallback.find("only the cut-off continuation would show anything new"), std::string::npos) << d.describe();
  EXPECT_GT(d.max_gain, on_crumbs.max_gain);
  // The back half predicted too: the prediction adds surface, no fallback.
  PointCloud whole = s.observed;
  for (const auto& q : s.observed) whole.emplace_back(-q.x(), q.y(), q.z());
  const PreparedDecision predicted = planner.prepare(here, s.observed, whole, &s.map);
  EXPECT_FALSE(predicted.prediction_adds_nothing);
  EXPECT_TRUE(predicted.claim_free_fallback.empty());
  EXPECT_TRUE(planner.decide(predicted, {}).fallback.empty());
  // Without the continuation nothing is new at all: the fallback as ever, for that reason.
  cfg.continuation_of_height = 0.0;
  const NbvDecision plain = NbvPlanner(cfg).decide(here, s.observed, s.observed, &s.map, {});
  EXPECT_NE(plain.fallback.find("no candidate view would see anything new"), std::string::npos) << plain.describe();
}

// The one place both the sequential planners and centralized_optimal take the continuation from.
TEST(Continuation, ThePlannersContinuationIsTheCoreOnesWithItsSettings) {
  const Scan s = scanCylinder(6.0, 14.0);
  NbvPlannerConfig cfg;
  cfg.voxel_size = 0.2;
  cfg.object_size = 10.0;
  cfg.path.ground_height = 0.0;
  EXPECT_TRUE(NbvPlanner(cfg).continuation(s.observed, s.observed, &s.map).empty());  // off by default
  cfg.continuation_of_height = 1.0;
  const NbvPlanner p(cfg);
  ContinuationConfig ten = config();
  ten.object_size = 10.0;
  const PointCloud expected = cutOffContinuation(s.observed, s.observed, s.map, ten);
  ASSERT_FALSE(expected.empty());
  const PointCloud got = p.continuation(s.observed, s.observed, &s.map);
  ASSERT_EQ(got.size(), expected.size());
  for (size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i], expected[i]);
  EXPECT_TRUE(p.continuation(s.observed, s.observed, nullptr).empty());  // no map: nothing known cut off
}

TEST(Continuation, TheKeyIsReadAndChecked) {
  NbvPlannerConfig c;
  ConfigReader ok(YAML::Load("{continuation_of_height: 0.5}"), "planner.yaml");
  c.readWorthAndFallbackKeys(ok);
  EXPECT_DOUBLE_EQ(c.continuation_of_height, 0.5);
  ConfigReader bad(YAML::Load("{continuation_of_height: -1}"), "planner.yaml");
  try {
    c.readWorthAndFallbackKeys(bad);
    FAIL() << "a negative continuation was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("continuation_of_height"), std::string::npos) << e.what();
  }
}
