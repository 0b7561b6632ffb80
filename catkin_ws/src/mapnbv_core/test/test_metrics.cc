#include <gtest/gtest.h>

#include <cmath>

#include "mapnbv/metrics/reconstruction_metrics.h"

using namespace mapnbv;

TEST(Metrics, IdenticalCloudsHaveZeroChamferAndFullCoverage) {
  PointCloud a;
  for (int i = 0; i < 10; ++i) a.emplace_back(i, 0, 0);
  const ReconstructionMetrics m = evaluateReconstruction(a, a, 10, 10.0, 0.01);
  EXPECT_DOUBLE_EQ(m.cd_l2, 0.0);
  EXPECT_DOUBLE_EQ(m.coverage, 1.0);
}

TEST(Metrics, DirectionalChamferOnKnownSets) {
  // Ground truth: points at x = 0..3; observed: only x = 0 and 1 -> distances 0, 0, 1, 2.
  const PointCloud gt{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
  const PointCloud obs{{0, 0, 0}, {1, 0, 0}};
  double l2, mean;
  directionalChamfer(gt, obs, &l2, &mean);
  EXPECT_NEAR(l2, (0 + 0 + 1 + 4) / 4.0, 1e-9);
  EXPECT_NEAR(mean, (0 + 0 + 1 + 2) / 4.0, 1e-9);
  // Directional: observed -> gt is zero (every observed point is on the ground truth).
  directionalChamfer(obs, gt, &l2, &mean);
  EXPECT_NEAR(l2, 0.0, 1e-12);
  EXPECT_NEAR(coverageFraction(gt, obs, 0.5), 0.5, 1e-12);
  EXPECT_NEAR(coverageFraction(gt, obs, 1.0), 0.75, 1e-12);
}

TEST(Metrics, NormalisationByObjectSize) {
  const PointCloud gt{{0, 0, 0}, {2, 0, 0}};
  const PointCloud obs{{0, 0, 0}};
  const ReconstructionMetrics m = evaluateReconstruction(gt, obs, 1, 2.0, 0.1);
  EXPECT_NEAR(m.cd_l2, 2.0, 1e-9);
  EXPECT_NEAR(m.cd_l2_normalized, 0.5, 1e-9);
  EXPECT_NEAR(m.cd_mean_normalized, 0.5, 1e-9);
}

TEST(Metrics, EmptyObservationIsInfiniteDistanceAndZeroCoverage) {
  const PointCloud gt{{0, 0, 0}};
  const ReconstructionMetrics m = evaluateReconstruction(gt, {}, 0, 1.0, 0.1);
  EXPECT_TRUE(std::isinf(m.cd_l2));
  EXPECT_EQ(m.coverage, 0.0);
}

TEST(Metrics, NearestNeighbourMatchesBruteForce) {
  PointCloud pts;
  unsigned s = 7;
  auto rnd = [&s] { s = s * 1103515245u + 12345u; return ((s >> 8) & 0xFFFF) / 65535.0f; };
  for (int i = 0; i < 500; ++i) pts.emplace_back(rnd(), rnd(), rnd());
  NearestNeighbors nn(pts);
  for (int q = 0; q < 100; ++q) {
    const Point p(rnd(), rnd(), rnd());
    float best = 1e9f;
    for (const auto& x : pts) best = std::min(best, (x - p).squaredNorm());
    EXPECT_NEAR(nn.squaredDistance(p), best, 1e-7);
  }
}

TEST(Metrics, KNearestAreSortedAndMatchBruteForce) {
  PointCloud pts;
  for (int i = 0; i < 20; ++i) pts.emplace_back(static_cast<float>(i), 0.f, 0.f);
  NearestNeighbors nn(pts);
  const std::vector<float> d = nn.kNearestSquared(Point(4.2f, 0.f, 0.f), 3);
  ASSERT_EQ(d.size(), 3u);
  EXPECT_NEAR(d[0], 0.04f, 1e-5);   // x = 4
  EXPECT_NEAR(d[1], 0.64f, 1e-5);   // x = 5
  EXPECT_NEAR(d[2], 1.44f, 1e-5);   // x = 3
  EXPECT_EQ(nn.kNearestSquared(Point(0, 0, 0), 50).size(), 20u);  // no more than the cloud holds
  EXPECT_TRUE(NearestNeighbors({}).kNearestSquared(Point(0, 0, 0), 3).empty());
}

TEST(Metrics, FScoreCountsBothDirections) {
  // Ground truth x = 0..9; the cloud has x = 0..4 (half the truth) plus 5 points far away.
  PointCloud gt, cloud;
  for (int i = 0; i < 10; ++i) gt.emplace_back(static_cast<float>(i), 0.f, 0.f);
  for (int i = 0; i < 5; ++i) cloud.emplace_back(static_cast<float>(i), 0.f, 0.f);
  for (int i = 0; i < 5; ++i) cloud.emplace_back(static_cast<float>(i), 50.f, 0.f);
  const FScore f = fScore(gt, cloud, 0.1);
  EXPECT_NEAR(f.recall, 0.5, 1e-12);
  EXPECT_NEAR(f.precision, 0.5, 1e-12);
  EXPECT_NEAR(f.fscore, 0.5, 1e-12);
  EXPECT_EQ(fScore(gt, {}, 0.1).fscore, 0.0);
}
