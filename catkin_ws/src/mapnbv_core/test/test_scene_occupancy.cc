#include <gtest/gtest.h>

#include <cmath>

#include "mapnbv/common/errors.h"

#include "mapnbv/mapping/scene_occupancy.h"

using namespace mapnbv;

TEST(SceneOccupancy, RayMarksFreeUpToTheHitAndOccupiedAtIt) {
  SceneOccupancy occ(0.1);
  occ.insertScan(Eigen::Vector3d(0.05, 0.05, 0.05), PointCloud{{5.05f, 0.05f, 0.05f}});
  for (double x = 0.15; x < 4.9; x += 0.1) EXPECT_EQ(occ.query({x, 0.05, 0.05}), Occupancy::kFree) << x;
  EXPECT_EQ(occ.query({5.05, 0.05, 0.05}), Occupancy::kOccupied);
  EXPECT_EQ(occ.query({6.05, 0.05, 0.05}), Occupancy::kUnknown);  // behind the hit
  EXPECT_EQ(occ.query({0.05, 3.05, 0.05}), Occupancy::kUnknown);  // never swept
  EXPECT_EQ(occ.numOccupied(), 1u);
}

TEST(SceneOccupancy, NoReturnRaysOnlyClearSpace) {
  SceneOccupancy occ(0.1);
  occ.insertScan(Eigen::Vector3d(0.05, 0.05, 0.05), {}, PointCloud{{0.05f, 3.05f, 0.05f}});
  EXPECT_EQ(occ.query({0.05, 2.05, 0.05}), Occupancy::kFree);
  EXPECT_EQ(occ.numOccupied(), 0u);
}

TEST(SceneOccupancy, BinaryRoundTripKeepsStates) {
  SceneOccupancy occ(0.2);
  occ.insertScan(Eigen::Vector3d(0.1, 0.1, 0.1), PointCloud{{3.1f, 0.1f, 0.1f}, {0.1f, 2.1f, 0.1f}});
  const auto back = SceneOccupancy::fromBinary(occ.toBinary(), 0.2);
  EXPECT_EQ(back->numOccupied(), occ.numOccupied());
  EXPECT_EQ(back->query({3.1, 0.1, 0.1}), Occupancy::kOccupied);
  EXPECT_EQ(back->query({1.5, 0.1, 0.1}), Occupancy::kFree);
  EXPECT_EQ(back->query({-3, -3, -3}), Occupancy::kUnknown);
}

TEST(SceneOccupancy, TheOrderOfObservationsDoesNotChangeTheMap) {
  // A wall seen many times from one place, then a robot crossing in front of it: with clamped
  // log-odds the last observations would decide; here the map is the same in either order.
  PointCloud wall;
  for (float y = -1.f; y <= 1.f; y += 0.1f) wall.emplace_back(3.f, y, 0.05f);
  PointCloud through;  // a later view that sees the cells in front of the wall as a hit
  for (float y = -1.f; y <= 1.f; y += 0.1f) through.emplace_back(2.f, y, 0.05f);
  SceneOccupancy a(0.1), b(0.1);
  const Eigen::Vector3d o(0.05, 0.05, 0.05);
  for (int k = 0; k < 12; ++k) a.insertScan(o, wall);
  for (int k = 0; k < 3; ++k) a.insertScan(o, through);
  for (int k = 0; k < 3; ++k) b.insertScan(o, through);
  for (int k = 0; k < 12; ++k) b.insertScan(o, wall);
  for (double x = 0.05; x < 3.5; x += 0.1)
    for (double y = -1.05; y < 1.1; y += 0.1) EXPECT_EQ(a.query({x, y, 0.05}), b.query({x, y, 0.05})) << x << " " << y;
}

#include "mapnbv/mapping/observation_fusion.h"

TEST(SceneOccupancy, MalformedBinaryIsRejectedBeforeOctoMapReadsIt) {
  SceneOccupancy a(0.5);
  a.insertScan(Eigen::Vector3d(0, 0, 0), {Point(5, 0, 0), Point(0, 4, 1)});
  const std::string bin = a.toBinary();
  ASSERT_GT(bin.size(), 4u);
  EXPECT_NO_THROW(SceneOccupancy::fromBinary(bin, 0.5));
  EXPECT_EQ(SceneOccupancy::fromBinary("", 0.5)->numOccupied(), 0u);  // an empty map
  // Truncated: OctoMap itself would read on past the end and grow a tree of garbage.
  EXPECT_THROW(SceneOccupancy::fromBinary(bin.substr(0, bin.size() - 1), 0.5), InputError);
  EXPECT_THROW(SceneOccupancy::fromBinary(bin + "xx", 0.5), InputError);  // trailing bytes
  // Every child an inner node, level after level: deeper than the tree's 16 levels.
  EXPECT_THROW(SceneOccupancy::fromBinary(std::string(40, '\xff'), 0.5), InputError);
  EXPECT_THROW(SceneOccupancy::fromBinary(bin, 0.0), InputError);
  EXPECT_THROW(SceneOccupancy::fromBinary(bin, std::nan("")), InputError);
}

TEST(ObservationFusion, OwnAndNeighbourObservationsFuseOnce) {
  FusionConfig cfg;
  cfg.voxel_size = 0.1;
  cfg.octomap_resolution = 0.1;
  ObservationFusion fusion(cfg);
  Observation a;
  a.robot_id = 0;
  a.sequence = 0;
  a.sensor_origin = Eigen::Vector3d(0.05, 0.05, 0.05);
  a.object_points = {{2.05f, 0.05f, 0.05f}, {2.05f, 0.15f, 0.05f}};
  a.scene_points = a.object_points;
  Observation b = a;
  b.robot_id = 1;
  b.object_points = {{2.05f, 0.15f, 0.05f}, {2.05f, 0.25f, 0.05f}};  // one voxel shared with a
  EXPECT_TRUE(fusion.integrate(a));
  EXPECT_TRUE(fusion.integrate(b));
  EXPECT_FALSE(fusion.integrate(a));  // relayed again: ignored
  EXPECT_EQ(fusion.pointsSeen(), 3u);
  EXPECT_EQ(fusion.observationsPerRobot().at(0), 1u);
  EXPECT_EQ(fusion.observationsPerRobot().at(1), 1u);
  EXPECT_EQ(fusion.occupancy().query({2.05, 0.05, 0.05}), Occupancy::kOccupied);
  EXPECT_EQ(fusion.occupancy().query({1.05, 0.05, 0.05}), Occupancy::kFree);
}

TEST(ObservationFusion, SizesFollowTheObjectSizeByDefault) {
  FusionConfig cfg;
  cfg.object_size = 30.0;
  EXPECT_NEAR(cfg.effectiveVoxelSize(), 0.3, 1e-12);
  EXPECT_NEAR(cfg.effectiveOctomapResolution(), 0.6, 1e-12);
  cfg.voxel_size = 0.05;
  EXPECT_NEAR(cfg.effectiveVoxelSize(), 0.05, 1e-12);
}
