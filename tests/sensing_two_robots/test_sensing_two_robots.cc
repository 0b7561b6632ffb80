// Integration: simulator + depth segmentation + fusion for 2 robots (robot_0 looks at the
// target's -x face, robot_1 at its +x face, an obstacle stands in robot_0's view).
// Each robot's fused cloud must hold both faces (own + shared observations), no obstacle points,
// and robot_0's OctoMap must show the obstacle as occupied and the air in front as free.
#include <gtest/gtest.h>
#include <mapnbv_msgs/FusionStatus.h>
#include <mapnbv_msgs/OctomapBinary.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>

#include <cmath>
#include <mutex>

#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/metrics/reconstruction_metrics.h"
#include "mapnbv_ros/conversions.h"

namespace {

struct Listener {
  std::mutex m;
  mapnbv_msgs::FusionStatus status[2];
  bool have_status[2] = {false, false};
  mapnbv::PointCloud fused[2];
  mapnbv_msgs::OctomapBinary octomap;
  bool have_octomap = false;
  mapnbv::PointCloud ground_truth;
};

bool inBox(const mapnbv::Point& p, const Eigen::Vector3f& lo, const Eigen::Vector3f& hi, float margin) {
  return (p.array() >= lo.array() - margin).all() && (p.array() <= hi.array() + margin).all();
}

// Coverage of the ground-truth samples that lie on one face of the target box.
double faceCoverage(const mapnbv::PointCloud& gt, const mapnbv::PointCloud& obs, int axis, float value) {
  mapnbv::PointCloud face;
  for (const auto& p : gt)
    if (std::abs(p[axis] - value) < 1e-3f) face.push_back(p);
  EXPECT_GT(face.size(), 50u) << "axis " << axis << " value " << value;
  return mapnbv::coverageFraction(face, obs, 0.1);
}

}  // namespace

TEST(SensingTwoRobots, FusedCloudCoversBothFacesAndExcludesTheObstacle) {
  ros::NodeHandle nh;
  Listener L;
  std::vector<ros::Subscriber> subs;
  for (int i = 0; i < 2; ++i) {
    const std::string ns = "/robot_" + std::to_string(i) + "/";
    subs.push_back(nh.subscribe<mapnbv_msgs::FusionStatus>(ns + "fusion_status", 10, [&L, i](const mapnbv_msgs::FusionStatus::ConstPtr& s) {
      std::lock_guard<std::mutex> l(L.m);
      L.status[i] = *s;
      L.have_status[i] = true;
    }));
    subs.push_back(nh.subscribe<sensor_msgs::PointCloud2>(ns + "fused_cloud", 10, [&L, i](const sensor_msgs::PointCloud2::ConstPtr& c) {
      auto pts = mapnbv_ros::fromPointCloud2(*c, "fused_cloud");
      std::lock_guard<std::mutex> l(L.m);
      L.fused[i] = pts;
    }));
  }
  subs.push_back(nh.subscribe<mapnbv_msgs::OctomapBinary>("/robot_0/octomap", 10, [&L](const mapnbv_msgs::OctomapBinary::ConstPtr& o) {
    std::lock_guard<std::mutex> l(L.m);
    L.octomap = *o;
    L.have_octomap = true;
  }));
  subs.push_back(nh.subscribe<sensor_msgs::PointCloud2>("/simulator/ground_truth", 1, [&L](const sensor_msgs::PointCloud2::ConstPtr& c) {
    auto pts = mapnbv_ros::fromPointCloud2(*c, "ground_truth");
    std::lock_guard<std::mutex> l(L.m);
    L.ground_truth = pts;
  }));

  ros::AsyncSpinner spinner(2);
  spinner.start();
  // Both robots have fused their own first capture and the neighbour's.
  const ros::WallTime t0 = ros::WallTime::now();
  bool ready = false;
  while (!ready && (ros::WallTime::now() - t0).toSec() < 60.0) {
    {
      std::lock_guard<std::mutex> l(L.m);
      ready = L.have_octomap && !L.ground_truth.empty();
      for (int i = 0; i < 2; ++i)
        ready = ready && L.have_status[i] && L.status[i].own_observations == 1 && L.status[i].neighbour_observations == 1 &&
                L.fused[i].size() == L.status[i].points_seen;
    }
    ros::WallDuration(0.05).sleep();
  }
  ASSERT_TRUE(ready) << "robots did not fuse their own and their neighbour's observation within 60 s";
  ros::WallDuration(0.5).sleep();  // last octomap message
  std::lock_guard<std::mutex> l(L.m);

  const Eigen::Vector3f target_lo(-2, -1, 0), target_hi(2, 1, 2), obst_lo(-4, 2.5f, 0), obst_hi(-3, 3.5f, 2);
  for (int i = 0; i < 2; ++i) {
    const auto& cloud = L.fused[i];
    ASSERT_GT(cloud.size(), 100u);
    for (const auto& p : cloud) {
      ASSERT_TRUE(inBox(p, target_lo, target_hi, 0.05f)) << "robot " << i << " point off the target: " << p.transpose();
      ASSERT_FALSE(inBox(p, obst_lo, obst_hi, 0.1f)) << "robot " << i << " obstacle point in the object cloud";
    }
    // Own face and the neighbour's face are covered; faces nobody saw are not.
    EXPECT_GT(faceCoverage(L.ground_truth, cloud, 0, -2.f), 0.95) << "robot " << i << " -x face";
    EXPECT_GT(faceCoverage(L.ground_truth, cloud, 0, 2.f), 0.95) << "robot " << i << " +x face";
    EXPECT_LT(faceCoverage(L.ground_truth, cloud, 2, 2.f), 0.05) << "robot " << i << " top face (cameras at z = 1)";
    EXPECT_LT(faceCoverage(L.ground_truth, cloud, 1, 1.f), 0.05) << "robot " << i << " +y face (seen edge-on)";
  }
  EXPECT_EQ(L.fused[0].size(), L.fused[1].size()) << "both robots fused the same two observations";

  const std::string data(L.octomap.data.begin(), L.octomap.data.end());
  const auto occ = mapnbv::SceneOccupancy::fromBinary(data, L.octomap.resolution);
  const double r = L.octomap.resolution;
  // The obstacle's face towards robot 0 (x = -4 face is hidden; robot 0 at x = -8 sees x = -4).
  int occupied_on_obstacle = 0;
  for (double y = 2.6; y < 3.45; y += r)
    for (double z = 0.1; z < 1.95; z += r)
      occupied_on_obstacle += occ->query({-4.0 + 0.5 * r, y, z}) == mapnbv::Occupancy::kOccupied ||
                              occ->query({-4.0 - 0.5 * r, y, z}) == mapnbv::Occupancy::kOccupied;
  EXPECT_GT(occupied_on_obstacle, 10) << "obstacle missing from the OctoMap";
  EXPECT_EQ(occ->query({-6.0, 0.0, 1.0}), mapnbv::Occupancy::kFree) << "air between robot 0 and the target";
  EXPECT_EQ(occ->query({0.0, 0.0, 1.0}), mapnbv::Occupancy::kUnknown) << "inside the target is never seen";
  // The target's seen face is occupied in the scene map too (OctoMap holds object and obstacles).
  int occupied_on_target = 0;
  for (double y = -0.9; y < 0.9; y += r)
    for (double z = 0.1; z < 1.9; z += r) occupied_on_target += occ->query({-2.0 + 0.5 * r, y, z}) == mapnbv::Occupancy::kOccupied;
  EXPECT_GT(occupied_on_target, 10);
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_sensing_two_robots");
  return RUN_ALL_TESTS();
}
