#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>
#include <limits>

#include "mapnbv/common/errors.h"
#include "mapnbv/mapping/point_cloud_io.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "test_helpers.h"

using namespace mapnbv;

TEST(VoxelCloud, SamePointTwiceCountsOnce) {
  VoxelCloud v(0.1);
  EXPECT_EQ(v.insert(Point(0.01f, 0.02f, 0.03f)), 1u);
  EXPECT_EQ(v.insert(Point(0.05f, 0.05f, 0.05f)), 0u);  // same voxel
  EXPECT_EQ(v.insert(Point(0.15f, 0.05f, 0.05f)), 1u);  // neighbour voxel
  EXPECT_EQ(v.size(), 2u);
}

TEST(VoxelCloud, OverlappingCloudsFromTwoRobotsDeduplicate) {
  PointCloud a, b;
  for (int i = 0; i < 100; ++i) a.emplace_back(i * 0.1f + 0.05f, 0.05f, 0.05f);   // 100 voxels
  for (int i = 50; i < 150; ++i) b.emplace_back(i * 0.1f + 0.05f, 0.05f, 0.05f);  // 50 shared
  VoxelCloud v(0.1);
  EXPECT_EQ(v.insert(a), 100u);
  EXPECT_EQ(v.insert(b), 50u);
  EXPECT_EQ(v.size(), 150u);
}

TEST(VoxelCloud, NegativeCoordinatesUseFloorKeys) {
  VoxelCloud v(1.0);
  EXPECT_EQ(v.keyOf(Point(-0.5f, 0.5f, -1.5f)), VoxelKey(-1, 0, -2));
  EXPECT_TRUE(v.centreOf(VoxelKey(-1, 0, -2)).isApprox(Point(-0.5f, 0.5f, -1.5f)));
}

TEST(VoxelCloud, RepresentativeIsTheMeanOfItsPoints) {
  VoxelCloud v(1.0);
  v.insert(Point(0.2f, 0.2f, 0.2f));
  v.insert(Point(0.4f, 0.6f, 0.8f));
  const PointCloud pts = v.points();
  ASSERT_EQ(pts.size(), 1u);
  EXPECT_TRUE(pts[0].isApprox(Point(0.3f, 0.4f, 0.5f), 1e-5));
}

TEST(VoxelCloud, PointsDoNotDependOnInsertionOrder) {
  PointCloud a;
  for (int i = 0; i < 500; ++i) a.emplace_back(std::sin(i) * 5.f, std::cos(i * 1.3f) * 5.f, 0.01f * i);
  PointCloud b(a.rbegin(), a.rend());
  VoxelCloud va(0.2), vb(0.2);
  va.insert(a);
  vb.insert(b);
  const PointCloud pa = va.points(), pb = vb.points();
  ASSERT_EQ(pa.size(), pb.size());
  for (size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(pa[i].isApprox(pb[i], 1e-6f)) << i;
}

TEST(VoxelCloud, NonFinitePointsAreIgnored) {
  VoxelCloud v(0.1);
  const float nan = std::numeric_limits<float>::quiet_NaN(), inf = std::numeric_limits<float>::infinity();
  EXPECT_EQ(v.insert(PointCloud{{nan, 0, 0}, {0, inf, 0}, {0, 0, 0}}), 1u);
}

TEST(VoxelCloud, RejectsNonPositiveVoxelSize) {
  EXPECT_THROW(VoxelCloud(0.0), std::invalid_argument);
  EXPECT_THROW(VoxelCloud(-1.0), std::invalid_argument);
}

TEST(PointCloudIo, PlyAndPcdRoundTrip) {
  const std::string dir = test::tempDir("pcio");
  PointCloud pts{{1.5f, -2.25f, 3.0f}, {0.f, 0.f, 0.f}, {1e3f, 1e-3f, -7.f}};
  writePly(dir + "/a.ply", pts);
  writePcd(dir + "/a.pcd", pts);
  for (const std::string f : {"/a.ply", "/a.pcd"}) {
    const PointCloud back = readPointCloud(dir + f);
    ASSERT_EQ(back.size(), pts.size()) << f;
    for (std::size_t i = 0; i < pts.size(); ++i) EXPECT_TRUE(back[i].isApprox(pts[i], 1e-6)) << f;
  }
  EXPECT_THROW(readPointCloud(dir + "/missing.ply"), InputError);
}

TEST(VoxelCloud, TheMeanDoesNotDependOnTheOrderOfInsertion) {
  // Floating-point sums depend on their order; the fixed-point ones must not.
  PointCloud pts;
  unsigned s = 11;
  auto rnd = [&s] { s = s * 1103515245u + 12345u; return ((s >> 8) & 0xFFFF) / 65535.0f; };
  for (int i = 0; i < 5000; ++i) pts.emplace_back(3.f * rnd() - 1.f, 2.f * rnd(), 1000.f + rnd());
  VoxelCloud a(0.2), b(0.2);
  a.insert(pts);
  std::reverse(pts.begin(), pts.end());
  b.insert(pts);
  const PointCloud pa = a.points(), pb = b.points();
  ASSERT_EQ(pa.size(), pb.size());
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_EQ(pa[i], pb[i]) << i;
  // and the mean is still the mean
  VoxelCloud c(1.0);
  c.insert(PointCloud{{0.1f, 0.2f, 0.3f}, {0.3f, 0.4f, 0.5f}});
  EXPECT_TRUE(c.points()[0].isApprox(Point(0.2f, 0.3f, 0.4f), 1e-5f));
}
