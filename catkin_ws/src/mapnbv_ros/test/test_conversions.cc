#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/ros_params.h"

using namespace mapnbv_ros;

TEST(Conversions, PointCloudRoundTripAndNonFiniteDropped) {
  mapnbv::PointCloud pts{{1, 2, 3}, {-4, 5.5f, 6}, {0, std::numeric_limits<float>::quiet_NaN(), 0}};
  const auto msg = toPointCloud2(pts, "world", ros::Time(1));
  const auto back = fromPointCloud2(msg, "test");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_TRUE(back[1].isApprox(pts[1]));
}

TEST(Conversions, MalformedPointCloudsAreRejected) {
  auto msg = toPointCloud2({{1, 2, 3}, {4, 5, 6}}, "world", ros::Time(1));
  auto truncated = msg;
  truncated.data.resize(10);
  EXPECT_THROW(fromPointCloud2(truncated, "cloud"), mapnbv::InputError);
  auto no_z = msg;
  no_z.fields.pop_back();
  EXPECT_THROW(fromPointCloud2(no_z, "cloud"), mapnbv::InputError);
  auto wrong_type = msg;
  wrong_type.fields[0].datatype = sensor_msgs::PointField::FLOAT64;
  EXPECT_THROW(fromPointCloud2(wrong_type, "cloud"), mapnbv::InputError);
  auto bad_step = msg;
  bad_step.point_step = 4;
  EXPECT_THROW(fromPointCloud2(bad_step, "cloud"), mapnbv::InputError);
}

TEST(Conversions, DepthImagesIn32FAnd16U) {
  mapnbv::DepthImage d(4, 2, 1.5f);
  d.at(3, 1) = std::numeric_limits<float>::infinity();
  const auto back = depthFromImage(toImage(d, "cam", ros::Time(1)));
  EXPECT_EQ(back.at(0, 0), 1.5f);
  EXPECT_TRUE(std::isinf(back.at(3, 1)));
  sensor_msgs::Image mm;
  mm.encoding = "16UC1";
  mm.width = 2;
  mm.height = 1;
  mm.step = 4;
  mm.data = {0xE8, 0x03, 0x00, 0x00};  // 1000 mm, 0 = no data
  const auto m = depthFromImage(mm);
  EXPECT_FLOAT_EQ(m.at(0, 0), 1.0f);
  EXPECT_TRUE(std::isnan(m.at(1, 0)));
  mm.data.resize(3);
  EXPECT_THROW(depthFromImage(mm), mapnbv::InputError);
  mm.encoding = "rgb8";
  EXPECT_THROW(depthFromImage(mm), mapnbv::InputError);
}

TEST(Conversions, PosesRejectNaNAndNonUnitQuaternions) {
  const mapnbv::Transform t = mapnbv::poseFromXYZYaw({1, 2, 3}, 0.4);
  EXPECT_TRUE(fromPose(toPose(t), "p").isApprox(t, 1e-9));
  geometry_msgs::Pose p = toPose(t);
  p.position.x = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(fromPose(p, "p"), mapnbv::InputError);
  p = toPose(t);
  p.orientation.w = 0, p.orientation.x = 0, p.orientation.y = 0, p.orientation.z = 0;
  EXPECT_THROW(fromPose(p, "p"), mapnbv::InputError);
}

TEST(RosParams, XmlRpcTreesBecomeYamlForTheStrictReader) {
  XmlRpc::XmlRpcValue v;
  v["voxel_size"] = 0.25;
  v["robot_id"] = 3;
  v["use_labels"] = false;
  v["box_min"][0] = -1.0;
  v["box_min"][1] = -2.0;
  v["box_min"][2] = -3.0;
  mapnbv::ConfigReader r(toYaml(v), "params");
  double voxel = 0;
  int id = 0;
  bool labels = true;
  Eigen::Vector3d box;
  r.get("voxel_size", &voxel);
  r.get("robot_id", &id);
  r.get("use_labels", &labels);
  r.get("box_min", &box);
  EXPECT_DOUBLE_EQ(voxel, 0.25);
  EXPECT_EQ(id, 3);
  EXPECT_FALSE(labels);
  EXPECT_TRUE(box.isApprox(Eigen::Vector3d(-1, -2, -3)));
  r.rejectUnknownKeys();
}
