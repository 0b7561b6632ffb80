// Fuzz test of the ROS layer: random and mutated messages into the parsers and into every
// nodelet. The parsers must return or throw mapnbv::InputError, nothing else; the nodelets
// (loaded in this process) must survive 10,000 messages each and still work afterwards: fusion
// fuses a valid observation, prediction completes a valid cloud, the simulator still publishes
// its state, and a prediction nodelet given a model of the wrong shape passes observations on. Run under AddressSanitizer by launch_scripts/run_tests.sh (the asan build), where any
// out-of-bounds access fails the test.
#include <gtest/gtest.h>
#include <geometry_msgs/PoseStamped.h>
#include <mapnbv_msgs/Beacon.h>
#include <mapnbv_msgs/Claim.h>
#include <mapnbv_msgs/FusionStatus.h>
#include <mapnbv_msgs/Observation.h>
#include <mapnbv_msgs/ObservationDigest.h>
#include <mapnbv_msgs/OctomapBinary.h>
#include <mapnbv_msgs/RobotState.h>
#include <nav_msgs/Path.h>
#include <nodelet/loader.h>
#include <ros/ros.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Empty.h>
#include <tf2_msgs/TFMessage.h>

#include <atomic>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <limits>
#include <random>

#include "mapnbv/common/errors.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv_ros/conversions.h"

namespace {

constexpr int kMessagesPerNodelet = 10000;

class Mutator {
 public:
  explicit Mutator(std::uint32_t seed) : rng_(seed) {}

  int uniform(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < p; }

  // A hostile 32-bit count: small, off by one, zero, or huge.
  std::uint32_t count(std::uint32_t good) {
    switch (uniform(0, 6)) {
      case 0: return 0;
      case 1: return good + 1;
      case 2: return good > 0 ? good - 1 : 0;
      case 3: return std::numeric_limits<std::uint32_t>::max();
      case 4: return std::numeric_limits<std::uint32_t>::max() / static_cast<std::uint32_t>(uniform(2, 9));
      case 5: return static_cast<std::uint32_t>(uniform(0, 100000));
      default: return good;
    }
  }

  double value(double good) {
    switch (uniform(0, 7)) {
      case 0: return std::numeric_limits<double>::quiet_NaN();
      case 1: return std::numeric_limits<double>::infinity();
      case 2: return -std::numeric_limits<double>::infinity();
      case 3: return 1e300;
      case 4: return -good;
      case 5: return 0.0;
      default: return good;
    }
  }

  template <typename T>
  void bytes(std::vector<T>* data) {
    switch (uniform(0, 5)) {
      case 0: data->resize(data->empty() ? 0 : static_cast<std::size_t>(uniform(0, static_cast<int>(data->size()) - 1))); break;
      case 1: data->resize(data->size() + static_cast<std::size_t>(uniform(1, 64))); break;
      case 2: data->clear(); break;
      default:
        for (int k = uniform(1, 16); k > 0 && !data->empty(); --k)
          (*data)[static_cast<std::size_t>(uniform(0, static_cast<int>(data->size()) - 1))] = static_cast<T>(uniform(0, 255));
    }
  }

  std::string text(const std::string& good) {
    static const char* kChoices[] = {"32FC1", "16UC1", "mono8", "8UC1", "rgb8", "64FC1", "", "world", "robot_0/camera_optical",
                                     "\xff\xfe", "OcTree", "ColorOcTree"};
    return chance(0.5) ? good : kChoices[uniform(0, 11)];
  }

  sensor_msgs::PointCloud2 cloud(const sensor_msgs::PointCloud2& good) {
    sensor_msgs::PointCloud2 m = good;
    if (chance(0.3)) m.width = count(m.width);
    if (chance(0.2)) m.height = count(m.height);
    if (chance(0.2)) m.point_step = count(m.point_step);
    if (chance(0.2)) m.row_step = count(m.row_step);
    if (chance(0.1)) m.is_bigendian = !m.is_bigendian;
    if (chance(0.3) && !m.fields.empty()) {
      auto& f = m.fields[static_cast<std::size_t>(uniform(0, static_cast<int>(m.fields.size()) - 1))];
      switch (uniform(0, 4)) {
        case 0: f.datatype = static_cast<std::uint8_t>(uniform(0, 9)); break;
        case 1: f.offset = count(f.offset); break;
        case 2: f.count = count(f.count); break;
        case 3: f.name = text(f.name); break;
        default: m.fields.pop_back();
      }
    }
    if (chance(0.4)) bytes(&m.data);
    if (chance(0.2)) {  // non-finite or huge coordinates in otherwise valid points
      for (std::size_t k = 0; k + 4 <= m.data.size(); k += 4 * static_cast<std::size_t>(uniform(1, 50))) {
        const float v = static_cast<float>(value(1.0));
        std::memcpy(&m.data[k], &v, 4);
      }
    }
    if (chance(0.1)) m.header.frame_id = text(m.header.frame_id);
    return m;
  }

  sensor_msgs::Image image(const sensor_msgs::Image& good) {
    sensor_msgs::Image m = good;
    if (chance(0.3)) m.width = count(m.width);
    if (chance(0.3)) m.height = count(m.height);
    if (chance(0.3)) m.step = count(m.step);
    if (chance(0.2)) m.encoding = text(m.encoding);
    if (chance(0.1)) m.is_bigendian = 1 - m.is_bigendian;
    if (chance(0.4)) bytes(&m.data);
    return m;
  }

  sensor_msgs::CameraInfo info(const sensor_msgs::CameraInfo& good) {
    sensor_msgs::CameraInfo m = good;
    if (chance(0.3)) m.width = count(m.width);
    if (chance(0.3)) m.height = count(m.height);
    for (double& k : m.K)
      if (chance(0.1)) k = value(k);
    return m;
  }

  geometry_msgs::Pose pose(geometry_msgs::Pose p) {
    if (chance(0.3)) p.position.x = value(p.position.x);
    if (chance(0.3)) p.position.z = value(p.position.z);
    if (chance(0.3)) p.orientation.w = value(p.orientation.w);
    if (chance(0.2)) p.orientation.x = value(p.orientation.x);
    return p;
  }

  ros::Time stamp(const ros::Time& good) {
    switch (uniform(0, 5)) {
      case 0: return ros::Time(0, 0);
      case 1: return ros::Time(static_cast<std::uint32_t>(uniform(0, 1 << 30)), 0);  // backwards or far ahead
      case 2: return good - ros::Duration(0, 1);
      default: return good;
    }
  }

 private:
  std::mt19937 rng_;
};

mapnbv::PointCloud boxPoints(int n, float scale) {
  mapnbv::PointCloud pc;
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int i = 0; i < n; ++i) pc.emplace_back(scale * u(rng), 0.5f * scale * u(rng), 2.0f + 0.3f * scale * u(rng));
  return pc;
}

sensor_msgs::Image depthImage(bool millimetres) {
  mapnbv::DepthImage d(32, 24);
  for (auto& v : d.data) v = 5.0f;
  sensor_msgs::Image m = mapnbv_ros::toImage(d, "robot_0/camera_optical", ros::Time(10, 0));
  if (!millimetres) return m;
  m.encoding = "16UC1";
  m.step = m.width * 2;
  m.data.assign(static_cast<std::size_t>(m.step) * m.height, 0);
  for (std::size_t k = 0; k + 1 < m.data.size(); k += 2) m.data[k] = 0x88, m.data[k + 1] = 0x13;  // 5000 mm
  return m;
}

sensor_msgs::CameraInfo cameraInfo() {
  const mapnbv::CameraModel cam(32, 24, 16.0, 16.0, 16.0, 12.0, 0.2, 80.0);
  return mapnbv_ros::toCameraInfo(cam, "robot_0/camera_optical", ros::Time(10, 0));
}

mapnbv_msgs::Observation observation(std::uint64_t seq, int robot, float scale = 5.0f) {
  mapnbv_msgs::Observation o;
  o.header.frame_id = "world";
  o.header.stamp = ros::Time(10 + seq, 0);
  o.robot_id = robot;
  o.sequence = seq;
  o.sensor_origin.x = 20.0;
  o.sensor_origin.z = 3.0;
  o.object_cloud = mapnbv_ros::toPointCloud2(boxPoints(300, scale), "world", o.header.stamp);
  o.scene_cloud = o.object_cloud;
  o.free_ray_ends = mapnbv_ros::toPointCloud2(boxPoints(20, 3.0f * scale), "world", o.header.stamp);
  return o;
}

std::string octomapBinary() {
  mapnbv::SceneOccupancy occ(0.5);
  occ.insertScan(Eigen::Vector3d(20, 0, 3), boxPoints(300, 5.0f));
  return occ.toBinary();
}

// Calls f and accepts only a normal return or mapnbv::InputError.
template <typename F>
void expectReturnsOrInputError(F f, const char* what, int i) {
  try {
    f();
  } catch (const mapnbv::InputError&) {
  } catch (const std::exception& e) {
    ADD_FAILURE() << what << " #" << i << " threw " << typeid(e).name() << ": " << e.what();
  }
}

}  // namespace

TEST(FuzzParsers, HostileMessagesAreParsedOrRejectedWithInputError) {
  Mutator mut(11);
  const sensor_msgs::PointCloud2 cloud = mapnbv_ros::toPointCloud2(boxPoints(200, 5.0f), "world", ros::Time(1, 0));
  const sensor_msgs::Image depth32 = depthImage(false), depth16 = depthImage(true);
  sensor_msgs::Image labels = mapnbv_ros::toImage(mapnbv::LabelImage(32, 24), "robot_0/camera_optical", ros::Time(10, 0));
  const sensor_msgs::CameraInfo info = cameraInfo();
  const std::string octo = octomapBinary();
  int rejected = 0, accepted = 0;
  for (int i = 0; i < kMessagesPerNodelet; ++i) {
    const sensor_msgs::PointCloud2 c = mut.cloud(cloud);
    bool ok = true;
    try {
      mapnbv_ros::fromPointCloud2(c, "fuzz cloud");
    } catch (const mapnbv::InputError&) {
      ok = false;
    } catch (const std::exception& e) {
      ADD_FAILURE() << "cloud #" << i << " threw " << e.what();
    }
    (ok ? accepted : rejected)++;
    expectReturnsOrInputError([&] { mapnbv_ros::depthFromImage(mut.image(i % 2 ? depth32 : depth16)); }, "depth image", i);
    expectReturnsOrInputError([&] { mapnbv_ros::labelsFromImage(mut.image(labels), i % 3 == 0); }, "label image", i);
    expectReturnsOrInputError([&] { mapnbv_ros::fromCameraInfo(mut.info(info), 0.2, 80.0); }, "camera_info", i);
    expectReturnsOrInputError([&] { mapnbv_ros::fromPose(mut.pose(mapnbv_ros::toPose(mapnbv::Transform::Identity())), "pose"); },
                              "pose", i);
    if (i % 10 == 0) {  // OctoMap parsing is slower: 1,000 mutated maps
      std::vector<char> bytes(octo.begin(), octo.end());
      mut.bytes(&bytes);
      expectReturnsOrInputError(
          [&] { mapnbv::SceneOccupancy::fromBinary(std::string(bytes.begin(), bytes.end()), mut.chance(0.1) ? 0.0 : 0.5); },
          "octomap", i);
    }
  }
  // The mutations hit both sides: most are rejected, some stay valid.
  EXPECT_GT(rejected, kMessagesPerNodelet / 4);
  EXPECT_GT(accepted, kMessagesPerNodelet / 20);
}

namespace {

std::map<std::string, int> g_fed;  // messages published per topic

// Publishes n messages made by make(i), a few at a time so that the nodelets' queues see them.
template <typename M>
void feed(ros::NodeHandle& nh, const std::string& topic, int n, const std::function<M(int)>& make) {
  g_fed[topic] += n;
  ros::Publisher pub = nh.advertise<M>(topic, 100);
  for (int i = 0; i < n; ++i) {
    pub.publish(boost::make_shared<M>(make(i)));
    if (i % 25 == 24) ros::WallDuration(0.002).sleep();
  }
}

template <typename M>
struct Latest {
  explicit Latest(ros::NodeHandle& nh, const std::string& topic) {
    sub = nh.subscribe<M>(topic, 10, [this](const typename M::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex);
      msg = m;
      ++count;
    });
  }
  typename M::ConstPtr get() {
    std::lock_guard<std::mutex> l(mutex);
    return msg;
  }
  ros::Subscriber sub;
  std::mutex mutex;
  typename M::ConstPtr msg;
  std::atomic<int> count{0};
};

template <typename P>
bool waitUntil(double seconds, P pred) {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(seconds);
  while (ros::WallTime::now() < end) {
    if (pred()) return true;
    ros::WallDuration(0.05).sleep();
  }
  return pred();
}

}  // namespace

TEST(FuzzNodelets, EveryNodeletSurvivesTenThousandHostileMessagesAndStillWorks) {
  ros::NodeHandle nh("/robot_0");
  nodelet::Loader loader(false);
  const nodelet::M_string remap;
  const nodelet::V_string argv;
  for (const auto& [name, type] : std::vector<std::pair<std::string, std::string>>{
           {"/simulator", "mapnbv_ros/Simulator"},
           {"/robot_0/depth_segmentation", "mapnbv_ros/DepthSegmentation"},
           {"/robot_0/fusion", "mapnbv_ros/Fusion"},
           {"/robot_0/prediction", "mapnbv_ros/Prediction"},
           {"/robot_0/planner", "mapnbv_ros/Planner"},
           {"/robot_1/prediction", "mapnbv_ros/Prediction"}})  // a model of the wrong shape
    ASSERT_TRUE(loader.load(name, type, remap, argv)) << name;
  Latest<sensor_msgs::PointCloud2> fused(nh, "fused_cloud");
  Latest<sensor_msgs::PointCloud2> predicted(nh, "predicted_cloud");
  Latest<mapnbv_msgs::FusionStatus> fusion_status(nh, "fusion_status");
  Latest<mapnbv_msgs::RobotState> state(nh, "state");
  Mutator mut(5);
  const int n = kMessagesPerNodelet;

  // Depth segmentation: depth, labels and camera_info with matching stamps (so that they meet in
  // the synchronizer), tf with NaN and non-monotonic stamps.
  const sensor_msgs::Image d32 = depthImage(false), d16 = depthImage(true);
  const sensor_msgs::Image labels = mapnbv_ros::toImage(mapnbv::LabelImage(32, 24), "robot_0/camera_optical", ros::Time(10, 0));
  const sensor_msgs::CameraInfo info = cameraInfo();
  {
    ros::Publisher dp = nh.advertise<sensor_msgs::Image>("camera/depth/image_raw", 100);
    ros::Publisher lp = nh.advertise<sensor_msgs::Image>("camera/label/image_raw", 100);
    ros::Publisher ip = nh.advertise<sensor_msgs::CameraInfo>("camera/depth/camera_info", 100);
    ros::Publisher tp = nh.advertise<tf2_msgs::TFMessage>("/tf", 100);
    ros::WallDuration(0.5).sleep();
    for (int i = 0; i < n / 4; ++i) {
      const ros::Time t = mut.stamp(ros::Time(100 + i, 0));
      auto d = boost::make_shared<sensor_msgs::Image>(mut.image(i % 2 ? d32 : d16));
      auto l = boost::make_shared<sensor_msgs::Image>(mut.image(labels));
      auto c = boost::make_shared<sensor_msgs::CameraInfo>(mut.info(info));
      d->header.stamp = l->header.stamp = c->header.stamp = t;
      tf2_msgs::TFMessage tf;
      geometry_msgs::TransformStamped ts;
      ts.header.frame_id = "world";
      ts.header.stamp = t;
      ts.child_frame_id = "robot_0/camera_optical";
      const geometry_msgs::Pose p = mut.pose(mapnbv_ros::toPose(mapnbv::Transform::Identity()));
      ts.transform.translation.x = p.position.x;
      ts.transform.translation.z = p.position.z;
      ts.transform.rotation = p.orientation;
      tf.transforms.push_back(ts);
      tp.publish(tf);
      dp.publish(d);
      lp.publish(l);
      ip.publish(c);
      if (i % 10 == 9) ros::WallDuration(0.002).sleep();
    }
    for (const char* t : {"camera/depth/image_raw", "camera/label/image_raw", "camera/depth/camera_info", "/tf"}) g_fed[t] += n / 4;
  }
  // Fusion: own and neighbour observations, digests.
  const mapnbv_msgs::Observation good = observation(0, 0);
  feed<mapnbv_msgs::Observation>(nh, "observation", n / 2, [&](int i) {
    mapnbv_msgs::Observation o = good;
    o.sequence = static_cast<std::uint64_t>(1000 + i);
    o.header.stamp = mut.stamp(o.header.stamp);
    if (mut.chance(0.2)) o.robot_id = static_cast<std::uint32_t>(mut.uniform(0, 3));
    if (mut.chance(0.2)) o.sensor_origin.x = mut.value(o.sensor_origin.x);
    if (mut.chance(0.1)) o.header.frame_id = mut.text(o.header.frame_id);
    o.object_cloud = mut.cloud(o.object_cloud);
    if (mut.chance(0.5)) o.scene_cloud = mut.cloud(o.scene_cloud);
    if (mut.chance(0.5)) o.free_ray_ends = mut.cloud(o.free_ray_ends);
    return o;
  });
  feed<mapnbv_msgs::ObservationDigest>(nh, "neighbour_digests", n / 4, [&](int i) {
    mapnbv_msgs::ObservationDigest d;
    d.robot_id = static_cast<std::uint32_t>(mut.uniform(0, 3));
    d.origins.resize(static_cast<std::size_t>(mut.uniform(0, 20)), 0);
    d.sequences.resize(mut.chance(0.3) ? d.origins.size() + 1 : d.origins.size(), static_cast<std::uint64_t>(i));
    return d;
  });
  feed<mapnbv_msgs::Observation>(nh, "neighbour_observations", n / 4, [&](int i) {
    mapnbv_msgs::Observation o = observation(static_cast<std::uint64_t>(i % 7), 1 + i % 3);
    o.object_cloud = mut.cloud(o.object_cloud);
    return o;
  });
  // Prediction and planner: clouds, OctoMaps, states, claims, beacons, fusion statuses.
  const sensor_msgs::PointCloud2 cloud = good.object_cloud;
  const std::string octo = octomapBinary();
  feed<sensor_msgs::PointCloud2>(nh, "fused_cloud", n, [&](int) { return mut.cloud(cloud); });  // prediction: all 10,000
  feed<sensor_msgs::PointCloud2>(nh, "predicted_cloud", n / 8, [&](int) { return mut.cloud(cloud); });
  feed<mapnbv_msgs::OctomapBinary>(nh, "octomap", n / 8, [&](int) {
    mapnbv_msgs::OctomapBinary m;
    m.id = mut.text("OcTree");
    m.resolution = mut.value(0.5);
    m.data.assign(octo.begin(), octo.end());
    mut.bytes(&m.data);
    return m;
  });
  feed<mapnbv_msgs::RobotState>(nh, "state", n / 8, [&](int i) {
    mapnbv_msgs::RobotState s;
    s.robot_id = 0;
    s.pose = mut.pose(mapnbv_ros::toPose(mapnbv::Transform::Identity()));
    s.captures = static_cast<std::uint64_t>(mut.uniform(0, 3));
    s.moving = i % 2;
    return s;
  });
  feed<mapnbv_msgs::FusionStatus>(nh, "fusion_status", n / 8, [&](int) {
    mapnbv_msgs::FusionStatus s;
    s.own_observations = static_cast<std::uint32_t>(mut.uniform(0, 3));
    s.latest_sequence_per_robot.resize(static_cast<std::size_t>(mut.uniform(0, 4)), mut.uniform(-5, 5));
    s.observations_per_robot.resize(static_cast<std::size_t>(mut.uniform(0, 4)), 1);
    return s;
  });
  feed<mapnbv_msgs::Claim>(nh, "inbox/claims", n / 4, [&](int i) {
    mapnbv_msgs::Claim c;
    c.robot_id = static_cast<std::uint32_t>(mut.uniform(0, 1 << 20));
    c.round = static_cast<std::uint32_t>(mut.uniform(0, 1 << 20));
    c.voxel_size = mut.value(0.2);
    c.view = mut.pose(c.view);
    c.voxels.resize(static_cast<std::size_t>(mut.uniform(0, 200)));
    for (auto& v : c.voxels) v = static_cast<std::int64_t>(mut.uniform(-1000000, 1000000)) * (i + 1);
    return c;
  });
  feed<mapnbv_msgs::Beacon>(nh, "inbox/beacons", n / 4, [&](int) {
    mapnbv_msgs::Beacon b;
    b.robot_id = static_cast<std::uint32_t>(mut.uniform(0, 1 << 20));
    b.round = static_cast<std::uint32_t>(mut.uniform(0, 1 << 20));
    b.captures = static_cast<std::uint32_t>(mut.count(3));
    b.active = mut.chance(0.5);
    b.pose = mut.pose(b.pose);
    return b;
  });
  // Simulator: goals with NaN poses, wrong frames, empty and long paths, captures.
  feed<geometry_msgs::PoseStamped>(nh, "goal_view", n / 4, [&](int) {
    geometry_msgs::PoseStamped g;
    g.header.frame_id = mut.text("world");
    g.pose = mut.pose(mapnbv_ros::toPose(mapnbv::Transform::Identity()));
    return g;
  });
  feed<nav_msgs::Path>(nh, "goal_path", n / 4, [&](int) {
    nav_msgs::Path p;
    p.header.frame_id = mut.text("world");
    p.poses.resize(static_cast<std::size_t>(mut.uniform(0, 50)));
    for (auto& ps : p.poses) ps.pose = mut.pose(mapnbv_ros::toPose(mapnbv::Transform::Identity()));
    return p;
  });
  feed<std_msgs::Empty>(nh, "capture", n / 2, [](int) { return std_msgs::Empty(); });

  // Still working: a valid observation is fused, its cloud is predicted.
  ASSERT_TRUE(waitUntil(20.0, [&] { return fusion_status.get() != nullptr; }));
  const std::uint32_t rejected_before = fusion_status.get()->rejected_inputs;
  EXPECT_GT(rejected_before, 0u) << "the fuzzed observations were all accepted";
  const int fused_before = fused.count;
  ros::Publisher obs_pub = nh.advertise<mapnbv_msgs::Observation>("observation", 1);
  ros::WallDuration(0.3).sleep();
  mapnbv_msgs::Observation valid = observation(900000, 0, 6.0f);
  obs_pub.publish(valid);
  EXPECT_TRUE(waitUntil(20.0, [&] {
    auto s = fusion_status.get();
    return fused.count > fused_before && s && s->own_observations > 0;
  })) << "fusion stopped working after the fuzz";
  ros::Publisher cloud_pub = nh.advertise<sensor_msgs::PointCloud2>("fused_cloud", 1);
  ros::WallDuration(0.3).sleep();
  sensor_msgs::PointCloud2 c = mapnbv_ros::toPointCloud2(boxPoints(500, 5.0f), "world", ros::Time(777, 0));
  // Fusion may still be working off the fuzz and publishing fused clouds of its own on this
  // topic (the prediction keeps only the newest two): send ours until it is answered.
  ros::WallTime last_sent;
  EXPECT_TRUE(waitUntil(60.0, [&] {
    if ((ros::WallTime::now() - last_sent).toSec() > 1.0) {
      cloud_pub.publish(c);
      last_sent = ros::WallTime::now();
    }
    auto p = predicted.get();
    return p && p->header.stamp == ros::Time(777, 0) && p->width > 0;
  })) << "prediction stopped working after the fuzz";
  EXPECT_TRUE(state.get() != nullptr) << "the simulator published no state";
  // The prediction nodelet whose model has the wrong shape runs on: prediction = observation.
  ros::NodeHandle nh1("/robot_1");
  Latest<sensor_msgs::PointCloud2> predicted1(nh1, "predicted_cloud");
  ros::Publisher cloud1_pub = nh1.advertise<sensor_msgs::PointCloud2>("fused_cloud", 1);
  ros::WallDuration(0.3).sleep();
  last_sent = ros::WallTime();
  EXPECT_TRUE(waitUntil(20.0, [&] {
    if ((ros::WallTime::now() - last_sent).toSec() > 1.0) {
      cloud1_pub.publish(c);
      last_sent = ros::WallTime::now();
    }
    auto p = predicted1.get();
    return p && p->header.stamp == c.header.stamp && p->width == c.width;
  })) << "the prediction nodelet with a wrong-shaped model does not pass the observation on";
  for (const auto& kv : g_fed) std::printf("fuzz: %6d messages on %s\n", kv.second, kv.first.c_str());
  loader.clear();
}

int main(int argc, char** argv) {
  testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "fuzz_nodelets");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  const int rc = RUN_ALL_TESTS();
  spinner.stop();
  ros::shutdown();
  return rc;
}
