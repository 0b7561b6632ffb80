// Fixed-ring mission (main job, first version; the MAP-NBV planner replaces the ring): the
// robots visit a ring of views around the target in turn, and after each round the team's
// reconstruction is scored against the simulator's ground truth (evaluation only).
// Writes <results_dir>/metrics.csv, final clouds (PLY + PCD) and summary.md, then shuts down.
#include <geometry_msgs/PoseStamped.h>
#include <mapnbv_msgs/FusionStatus.h>
#include <mapnbv_msgs/RobotState.h>
#include <mapnbv_msgs/TargetInfo.h>
#include <nav_msgs/Path.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <mutex>
#include <sstream>

#include "mapnbv/common/transforms.h"
#include "mapnbv/mapping/point_cloud_io.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/metrics/reconstruction_metrics.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/ros_params.h"

namespace {

struct RobotView {
  mapnbv_msgs::RobotState state;
  mapnbv_msgs::FusionStatus fusion;
  mapnbv::PointCloud fused;
  bool have_state = false, have_fusion = false;
};

class RingMission {
 public:
  RingMission(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
    mapnbv::ConfigReader p = mapnbv_ros::paramReader(pnh);
    p.require("num_robots", &num_robots_);
    p.require("results_dir", &results_dir_);
    p.get("views", &views_);
    p.get("radius_factor", &radius_factor_);
    p.get("height_factor", &height_factor_);
    p.get("voxel_size_ratio", &voxel_ratio_);
    p.get("coverage_threshold_ratio", &coverage_ratio_);
    p.get("motion_mode", &motion_mode_);
    p.get("wait_timeout", &wait_timeout_);
    p.get("robot_prefix", &prefix_);
    p.rejectUnknownKeys();
    p.checkRange("num_robots", num_robots_, 1, 1000);
    p.checkRange("views", views_, 1, 10000);
    p.checkPositive("radius_factor", radius_factor_);
    p.checkPositive("voxel_size_ratio", voxel_ratio_);
    p.checkPositive("coverage_threshold_ratio", coverage_ratio_);
    p.checkOneOf("motion_mode", motion_mode_, {"teleport", "fly"});
    robots_.resize(num_robots_);
    gt_sub_ = nh_.subscribe<sensor_msgs::PointCloud2>("/simulator/ground_truth", 1, [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex_);
      ground_truth_ = mapnbv_ros::fromPointCloud2(*m, "/simulator/ground_truth");
    });
    info_sub_ = nh_.subscribe<mapnbv_msgs::TargetInfo>("/simulator/target_info", 1, [this](const mapnbv_msgs::TargetInfo::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex_);
      target_ = *m;
      have_target_ = true;
    });
    for (int i = 0; i < num_robots_; ++i) {
      const std::string ns = "/" + prefix_ + std::to_string(i) + "/";
      subs_.push_back(nh_.subscribe<mapnbv_msgs::RobotState>(ns + "state", 10, [this, i](const mapnbv_msgs::RobotState::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex_);
        robots_[i].state = *m;
        robots_[i].have_state = true;
      }));
      subs_.push_back(nh_.subscribe<mapnbv_msgs::FusionStatus>(ns + "fusion_status", 10, [this, i](const mapnbv_msgs::FusionStatus::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex_);
        robots_[i].fusion = *m;
        robots_[i].have_fusion = true;
      }));
      subs_.push_back(nh_.subscribe<sensor_msgs::PointCloud2>(ns + "fused_cloud", 2, [this, i](const sensor_msgs::PointCloud2::ConstPtr& m) {
        mapnbv::PointCloud c = mapnbv_ros::fromPointCloud2(*m, "fused_cloud");
        std::lock_guard<std::mutex> l(mutex_);
        robots_[i].fused = std::move(c);
      }));
      view_pubs_.push_back(nh_.advertise<geometry_msgs::PoseStamped>(ns + "goal_view", 1));
      path_pubs_.push_back(nh_.advertise<nav_msgs::Path>(ns + "goal_path", 1));
    }
  }

  // Returns the process exit code.
  int run() {
    const ros::WallTime start = ros::WallTime::now();
    if (!waitFor([this] { return have_target_ && !ground_truth_.empty() && allStates(); }, "simulator ground truth and robot states"))
      return 2;
    if (!waitFor([this] {
          for (int i = 0; i < num_robots_; ++i)
            if (view_pubs_[i].getNumSubscribers() == 0 || path_pubs_[i].getNumSubscribers() == 0) return false;
          return true;
        }, "the simulator to subscribe to the goal topics"))
      return 2;
    // Initial captures (the simulator captures once at start).
    if (!waitForCaptures(1)) return 2;
    std::filesystem::create_directories(results_dir_);
    csv_.open(results_dir_ + "/metrics.csv");
    csv_ << "round,robot_id,sim_time,wall_time,robot_points_seen,team_points_seen,cd_l2,cd_mean,cd_l2_normalized,"
            "coverage,distance_flown,team_distance_flown,collisions\n";
    record(0, start);

    const Eigen::Vector3d lo(target_.bbox_min.x, target_.bbox_min.y, target_.bbox_min.z);
    const Eigen::Vector3d hi(target_.bbox_max.x, target_.bbox_max.y, target_.bbox_max.z);
    const Eigen::Vector3d centre = 0.5 * (lo + hi);
    const double radius = radius_factor_ * 0.5 * (hi - lo).head<2>().norm();
    const double height = lo.z() + height_factor_ * (hi.z() - lo.z());
    // Each robot starts at the ring view nearest to it and walks the ring in its share.
    const int rounds = (views_ + num_robots_ - 1) / num_robots_;
    std::vector<double> start_az(num_robots_);
    for (int i = 0; i < num_robots_; ++i) {
      const auto& p = robots_[i].state.pose.position;
      start_az[i] = std::atan2(p.y - centre.y(), p.x - centre.x());
    }
    ROS_INFO("ring mission: %d robots, %d views on a ring of radius %.2f m at z = %.2f m, %d rounds", num_robots_,
             views_, radius, height, rounds);
    for (int round = 1; round <= rounds && ros::ok(); ++round) {
      int expected = 1 + round;
      for (int i = 0; i < num_robots_; ++i) {
        // Robots split the ring: robot i covers the arc after its start, offset so they do not overlap.
        const double step = 2 * M_PI / views_;
        const double az0 = start_az[0] + i * step * rounds;
        const double az = az0 + round * step;
        const double az_prev = az0 + (round - 1) * step;
        sendGoal(i, centre, radius, height, round == 1 ? start_az[i] : az_prev, az);
      }
      if (!waitForCaptures(expected)) return 2;
      record(round, start);
      ROS_INFO("ring mission: round %d/%d  team points %zu  coverage %.3f  CD-l2 %.5f m^2", round, rounds,
               last_.points_seen, last_.coverage, last_.cd_l2);
    }
    writeFinal(ros::WallTime::now() - start);
    return 0;
  }

 private:
  template <typename F>
  bool waitFor(F ready, const std::string& what) {
    const ros::WallTime t0 = ros::WallTime::now();
    while (ros::ok()) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        if (ready()) return true;
      }
      if ((ros::WallTime::now() - t0).toSec() > wait_timeout_) {
        ROS_ERROR("ring mission: timed out after %.0f s waiting for %s", wait_timeout_, what.c_str());
        return false;
      }
      ros::WallDuration(0.01).sleep();
    }
    return false;
  }

  bool allStates() const {
    for (const auto& r : robots_)
      if (!r.have_state) return false;
    return true;
  }

  // Every robot has taken `n` captures and every robot has fused all n*num_robots observations.
  bool waitForCaptures(int n) {
    return waitFor([this, n] {
      for (const auto& r : robots_) {
        if (!r.have_state || !r.have_fusion || r.state.moving || static_cast<int>(r.state.captures) < n) return false;
        if (static_cast<int>(r.fusion.own_observations + r.fusion.neighbour_observations) < n * num_robots_) return false;
      }
      return true;
    }, std::to_string(n) + " captures fused by every robot");
  }

  void sendGoal(int i, const Eigen::Vector3d& centre, double radius, double height, double az_from, double az_to) {
    auto viewAt = [&](double az) {
      const Eigen::Vector3d p = centre + radius * Eigen::Vector3d(std::cos(az), std::sin(az), 0.0);
      return Eigen::Vector3d(p.x(), p.y(), height);
    };
    if (motion_mode_ == "teleport") {
      geometry_msgs::PoseStamped g;
      g.header.frame_id = "world";
      const Eigen::Vector3d p = viewAt(az_to);
      g.pose = mapnbv_ros::toPose(mapnbv::poseFromXYZYaw(p, mapnbv::yawFacing(p, centre)));
      view_pubs_[i].publish(g);
      return;
    }
    // Fly along the arc (chords of at most 10 deg stay outside the object's bounding circle).
    nav_msgs::Path path;
    path.header.frame_id = "world";
    const double d = mapnbv::wrapAngle(az_to - az_from);
    const int n = std::max(1, static_cast<int>(std::ceil(std::abs(d) / (10 * M_PI / 180))));
    for (int k = 1; k <= n; ++k) {
      const Eigen::Vector3d p = viewAt(az_from + d * k / n);
      geometry_msgs::PoseStamped ps;
      ps.header.frame_id = "world";
      ps.pose = mapnbv_ros::toPose(mapnbv::poseFromXYZYaw(p, mapnbv::yawFacing(p, centre)));
      path.poses.push_back(ps);
    }
    path_pubs_[i].publish(path);
  }

  void record(int round, const ros::WallTime& start) {
    std::lock_guard<std::mutex> l(mutex_);
    const double size = target_.size;
    mapnbv::VoxelCloud team(voxel_ratio_ * size);
    double team_distance = 0.0;
    for (const auto& r : robots_) {
      team.insert(r.fused);
      team_distance += r.state.distance_flown;
    }
    team_cloud_ = team.points();
    last_ = mapnbv::evaluateReconstruction(ground_truth_, team_cloud_, team.size(), size, coverage_ratio_ * size);
    for (int i = 0; i < num_robots_; ++i) {
      const auto& r = robots_[i];
      csv_ << round << "," << i << "," << std::setprecision(6) << r.state.header.stamp.toSec() << ","
           << (ros::WallTime::now() - start).toSec() << "," << r.fusion.points_seen << "," << last_.points_seen << ","
           << std::setprecision(8) << last_.cd_l2 << "," << last_.cd_mean << "," << last_.cd_l2_normalized << ","
           << last_.coverage << "," << r.state.distance_flown << "," << team_distance << "," << r.state.collisions << "\n";
    }
    csv_.flush();
    history_.push_back({round, last_, team_distance});
  }

  void writeFinal(const ros::WallDuration& wall) {
    std::lock_guard<std::mutex> l(mutex_);
    mapnbv::writePly(results_dir_ + "/reconstruction.ply", team_cloud_);
    mapnbv::writePcd(results_dir_ + "/reconstruction.pcd", team_cloud_);
    mapnbv::writePly(results_dir_ + "/ground_truth.ply", ground_truth_);
    for (int i = 0; i < num_robots_; ++i)
      mapnbv::writePly(results_dir_ + "/robot_" + std::to_string(i) + "_fused.ply", robots_[i].fused);
    std::ostringstream s;
    s << "# Main job: fixed-ring reconstruction\n\n"
      << "Target: `" << target_.mesh << "` (size " << std::fixed << std::setprecision(2) << target_.size << " m), "
      << num_robots_ << " robots, " << views_ << " ring views, " << motion_mode_ << " mode, "
      << std::setprecision(1) << wall.toSec() << " s wall time.\n\n"
      << "| round | points seen | CD-l2 (m^2) | CD mean (m) | CD-l2 / size^2 | coverage | team distance (m) |\n"
      << "|---|---|---|---|---|---|---|\n";
    for (const auto& h : history_)
      s << "| " << h.round << " | " << h.m.points_seen << " | " << std::setprecision(5) << h.m.cd_l2 << " | " << h.m.cd_mean
        << " | " << std::scientific << std::setprecision(3) << h.m.cd_l2_normalized << std::fixed << " | "
        << std::setprecision(3) << h.m.coverage << " | " << std::setprecision(1) << h.distance << " |\n";
    s << "\nCoverage threshold " << std::setprecision(3) << last_.coverage_threshold << " m; ground truth "
      << ground_truth_.size() << " exterior surface samples. Files: metrics.csv (one row per robot per round), "
      << "reconstruction.ply/.pcd (team cloud), robot_<i>_fused.ply, ground_truth.ply.\n";
    std::ofstream(results_dir_ + "/summary.md") << s.str();
    std::cout << "\n" << s.str() << "\nResults in " << results_dir_ << std::endl;
  }

  struct Row {
    int round;
    mapnbv::ReconstructionMetrics m;
    double distance;
  };

  ros::NodeHandle nh_;
  int num_robots_ = 2, views_ = 12;
  double radius_factor_ = 1.5, height_factor_ = 0.5, voxel_ratio_ = 0.01, coverage_ratio_ = 0.02, wait_timeout_ = 120.0;
  std::string results_dir_, motion_mode_ = "fly", prefix_ = "robot_";
  std::vector<RobotView> robots_;
  std::vector<ros::Subscriber> subs_;
  ros::Subscriber gt_sub_, info_sub_;
  std::vector<ros::Publisher> view_pubs_, path_pubs_;
  mapnbv::PointCloud ground_truth_, team_cloud_;
  mapnbv_msgs::TargetInfo target_;
  bool have_target_ = false;
  std::mutex mutex_;
  std::ofstream csv_;
  mapnbv::ReconstructionMetrics last_;
  std::vector<Row> history_;
};

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "ring_mission");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  int code = 0;
  try {
    RingMission mission(nh, pnh);
    code = mission.run();
  } catch (const mapnbv::InputError& e) {
    ROS_FATAL("ring mission: %s", e.what());
    code = 1;
  }
  ros::shutdown();
  return code;
}
