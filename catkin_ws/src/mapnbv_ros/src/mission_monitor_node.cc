// Mission monitor (evaluation only; it reads the simulator's ground truth, which planners never
// do): after every planning round of every robot it scores the team's reconstruction (union of
// the robots' fused clouds) and writes a row to metrics.csv; when every planner has stopped it
// writes the final reconstruction, each robot's cloud and summary.md, and exits.
// A robot whose beacons (its outbox) stop for ~lost_timeout (0: the planners' neighbour_timeout)
// before it stopped is lost: a row "lost", a line in the report, and the mission ends once the
// live robots have stopped (a lost robot that beacons again is live again). The planners'
// wall-clock timeouts (planner_status) go into metrics.csv and the report: a loaded machine
// cannot change a mission unnoticed. Statuses that come before the ground truth are scored when it
// arrives (tests/mission_monitor).
#include <mapnbv_msgs/Beacon.h>
#include <mapnbv_msgs/PlannerStatus.h>
#include <mapnbv_msgs/RobotState.h>
#include <mapnbv_msgs/TargetInfo.h>
#include <ros/ros.h>
#include <sensor_msgs/PointCloud2.h>
#include <std_msgs/String.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>

#include "mapnbv/mapping/point_cloud_io.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/metrics/reconstruction_metrics.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/ros_params.h"

namespace {

struct RobotRecord {
  mapnbv_msgs::RobotState state;
  mapnbv::PointCloud fused;
  std::string last_status;
  mapnbv_msgs::PlannerStatus last;  // newest planner status (its timeout counters)
  bool heard = false, lost = false;
  ros::WallTime last_beacon;
  double lost_at = 0.0;             // wall s since the monitor started
  int last_round = -1;
};

std::uint32_t timeouts(const mapnbv_msgs::PlannerStatus& s) {
  return s.timeouts_observation + s.timeouts_neighbour_observations + s.timeouts_prediction + s.timeouts_claims +
         s.timeouts_barrier + s.timeouts_path + s.timeouts_recapture;
}

class MissionMonitor {
 public:
  MissionMonitor(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
    mapnbv::ConfigReader p = mapnbv_ros::paramReader(pnh);
    p.require("num_robots", &num_robots_);
    p.require("results_dir", &results_dir_);
    p.get("voxel_size_ratio", &voxel_ratio_);
    p.get("coverage_threshold_ratio", &coverage_ratio_);
    p.get("strict_threshold_ratio", &strict_ratio_);
    p.get("mission_timeout", &mission_timeout_);
    p.get("lost_timeout", &lost_timeout_);
    p.get("robot_prefix", &prefix_);
    p.get("title", &title_);
    std::string planner_config;  // only for max_iterations (the progress line's bound)
    p.get("planner_config", &planner_config);
    p.rejectUnknownKeys();
    double neighbour_timeout = 3.0;
    if (!planner_config.empty()) {
      mapnbv::ConfigReader planner = mapnbv::ConfigReader::fromFile(planner_config);
      planner.get("max_iterations", &max_iterations_);
      planner.get("neighbour_timeout", &neighbour_timeout);
    }
    p.checkNonNegative("lost_timeout", lost_timeout_);
    if (!(lost_timeout_ > 0.0)) lost_timeout_ = neighbour_timeout;
    p.checkRange("num_robots", num_robots_, 1, 1000);
    p.checkPositive("voxel_size_ratio", voxel_ratio_);
    p.checkPositive("coverage_threshold_ratio", coverage_ratio_);
    p.checkPositive("strict_threshold_ratio", strict_ratio_);
    p.checkPositive("mission_timeout", mission_timeout_);
    robots_.resize(num_robots_);
    std::filesystem::create_directories(results_dir_);
    csv_.open(results_dir_ + "/metrics.csv");
    csv_ << "robot_id,round,status,sim_time,wall_time,robot_points_seen,team_points_seen,cd_l2,cd_mean,"
            "cd_l2_normalized,coverage,distance_flown,team_distance_flown,planning_ms,path_length,gain,max_gain,"
            "subgraph_size,claims_missed,novelty,relay_bytes_sent,view_index,view_x,view_y,view_z,timeouts,fallback,"
            "coverage_strict,fscore_strict,cd_l2_accuracy,prepare_ms,select_ms,claim_wait_ms\n";
    subs_.push_back(nh_.subscribe<sensor_msgs::PointCloud2>("/simulator/ground_truth", 1, [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex_);
      try {
        ground_truth_ = mapnbv_ros::fromPointCloud2(*m, "/simulator/ground_truth");
      } catch (const mapnbv::InputError& e) {  // the monitor must live on to write what it has
        ROS_ERROR("mission monitor: rejected the ground truth: %s", e.what());
        return;
      }
      if (ground_truth_.empty()) ROS_WARN("mission monitor: /simulator/ground_truth is an empty cloud; rounds wait for one with points");
      scorePending();
    }));
    subs_.push_back(nh_.subscribe<mapnbv_msgs::TargetInfo>("/simulator/target_info", 1, [this](const mapnbv_msgs::TargetInfo::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex_);
      target_ = *m;
      scorePending();
    }));
    subs_.push_back(nh_.subscribe<std_msgs::String>("/relay/stats", 1, [this](const std_msgs::String::ConstPtr& m) {
      std::lock_guard<std::mutex> l(mutex_);
      relay_stats_ = m->data;
    }));
    for (int i = 0; i < num_robots_; ++i) {
      const std::string ns = "/" + prefix_ + std::to_string(i) + "/";
      subs_.push_back(nh_.subscribe<mapnbv_msgs::RobotState>(ns + "state", 10, [this, i](const mapnbv_msgs::RobotState::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex_);
        robots_[i].state = *m;
      }));
      subs_.push_back(nh_.subscribe<sensor_msgs::PointCloud2>(ns + "fused_cloud", 2, [this, i](const sensor_msgs::PointCloud2::ConstPtr& m) {
        mapnbv::PointCloud c;
        try {
          c = mapnbv_ros::fromPointCloud2(*m, "/" + prefix_ + std::to_string(i) + "/fused_cloud");
        } catch (const mapnbv::InputError& e) {  // keep the robot's last good cloud
          ROS_ERROR("mission monitor: rejected robot %d's fused cloud: %s", i, e.what());
          return;
        }
        std::lock_guard<std::mutex> l(mutex_);
        robots_[i].fused = std::move(c);
      }));
      subs_.push_back(nh_.subscribe<mapnbv_msgs::PlannerStatus>(ns + "planner_status", 20, [this, i](const mapnbv_msgs::PlannerStatus::ConstPtr& m) {
        onStatus(i, *m);
      }));
      // What the robot sends, before any radio: silence here means its nodes are gone.
      subs_.push_back(nh_.subscribe<mapnbv_msgs::Beacon>(ns + "outbox/beacons", 20, [this, i](const mapnbv_msgs::Beacon::ConstPtr&) {
        std::lock_guard<std::mutex> l(mutex_);
        RobotRecord& r = robots_[i];
        r.heard = true;
        r.last_beacon = ros::WallTime::now();
        if (r.lost) {
          r.lost = false;
          ROS_WARN("mission monitor: robot %d is back after being lost", i);
        }
      }));
    }
    start_ = ros::WallTime::now();
  }

  int run() {
    while (ros::ok()) {
      {
        std::lock_guard<std::mutex> l(mutex_);
        markLost();
        bool all = true;
        int lost = 0;
        for (const auto& r : robots_) {
          all = all && (r.last_status == "stopped" || r.lost);
          lost += r.lost;
        }
        if (all) {
          writeFinal(lost ? "completed by the live robots (" + std::to_string(lost) + " lost)" : "completed");
          return 0;
        }
        if ((ros::WallTime::now() - start_).toSec() > mission_timeout_) {
          ROS_ERROR("mission monitor: mission did not finish within %.0f s; writing what was gathered", mission_timeout_);
          writeFinal(pending_.empty() ? "timed out"
                                      : "timed out with " + std::to_string(pending_.size()) +
                                            " planner statuses unscored: no ground truth with points on "
                                            "/simulator/ground_truth, or no target size on /simulator/target_info");
          return 3;
        }
      }
      ros::WallDuration(0.05).sleep();
    }
    return 4;
  }

 private:
  // A robot that was heard, has not stopped, and has been silent for lost_timeout is lost.
  void markLost() {
    const ros::WallTime now = ros::WallTime::now();
    for (int i = 0; i < num_robots_; ++i) {
      RobotRecord& r = robots_[i];
      if (r.lost || !r.heard || r.last_status == "stopped" || (now - r.last_beacon).toSec() <= lost_timeout_) continue;
      r.lost = true;
      r.lost_at = (now - start_).toSec();
      ROS_WARN("mission monitor: robot %d is lost: no beacon for %.1f s (after its round %d); the mission goes on "
               "without it", i, lost_timeout_, r.last_round);
      csv_ << i << "," << r.last_round + 1 << ",lost," << r.state.header.stamp.toSec() << "," << r.lost_at
           << ",,,,,,,,,,,,,,,,,,,,,,,,,\n";
      csv_.flush();
      rows_.push_back({i, r.last_round + 1, "lost", last_, 0.0, 0.0});
    }
  }

  std::uint64_t relayBytesSent() const {
    std::uint64_t total = 0;
    std::istringstream in(relay_stats_);
    std::string line;
    while (std::getline(in, line)) {
      const auto p = line.find("bytes_sent: ");
      if (p != std::string::npos) total += std::stoull(line.substr(p + 12));
    }
    return total;
  }

  bool canScore() const { return !ground_truth_.empty() && target_.size > 0; }

  // A status that comes before the ground truth and target size (a slow simulator start, a
  // restarted monitor) is kept and scored, in order, when they arrive: a robot's rounds, and its
  // stop, are never lost.
  void onStatus(int i, const mapnbv_msgs::PlannerStatus& s) {
    std::lock_guard<std::mutex> l(mutex_);
    if (!canScore()) {
      if (pending_.empty())
        ROS_WARN("mission monitor: robot %d's planner status (round %u, %s) came before /simulator/ground_truth and "
                 "/simulator/target_info; it is scored when they arrive", i, s.round, s.status.c_str());
      pending_.emplace_back(i, s);
      return;
    }
    score(i, s);
  }

  void scorePending() {
    if (!canScore() || pending_.empty()) return;
    ROS_INFO("mission monitor: ground truth arrived; scoring %zu planner statuses that came before it", pending_.size());
    const auto pending = std::move(pending_);
    pending_.clear();
    for (const auto& p : pending) score(p.first, p.second);
  }

  void score(int i, const mapnbv_msgs::PlannerStatus& s) {
    robots_[i].last_status = s.status;
    robots_[i].last = s;
    if (s.status != "stopped") robots_[i].last_round = static_cast<int>(s.round);
    const double size = target_.size;
    mapnbv::VoxelCloud team(voxel_ratio_ * size);
    double team_distance = 0.0;
    for (const auto& r : robots_) {
      team.insert(r.fused);
      team_distance += r.state.distance_flown;
    }
    team_cloud_ = team.points();
    last_ = mapnbv::evaluateReconstruction(ground_truth_, team_cloud_, team.size(), size, coverage_ratio_ * size,
                                           strict_ratio_ * size);
    const auto& r = robots_[i];
    csv_ << i << "," << s.round << "," << s.status << "," << std::setprecision(6) << r.state.header.stamp.toSec() << ","
         << (ros::WallTime::now() - start_).toSec() << "," << s.points_seen << "," << last_.points_seen << ","
         << std::setprecision(8) << last_.cd_l2 << "," << last_.cd_mean << "," << last_.cd_l2_normalized << ","
         << last_.coverage << "," << r.state.distance_flown << "," << team_distance << "," << s.planning_ms << ","
         << s.path_length << "," << s.gain << "," << s.max_gain << "," << s.subgraph.size() << ","
         << s.claims_missed.size() << "," << s.novelty << "," << relayBytesSent() << "," << s.view_index << ","
         << s.view.x << "," << s.view.y << "," << s.view.z << "," << timeouts(s) << ","
         << (s.fallback.empty() ? "" : "yes") << "," << last_.coverage_strict << "," << last_.fscore_strict << ","
         << last_.cd_l2_accuracy << "," << s.prepare_ms << "," << s.select_ms << "," << s.claim_wait_ms << "\n";
    csv_.flush();
    rows_.push_back({i, static_cast<int>(s.round), s.status, last_, team_distance, s.planning_ms});
    std::printf("[mission] robot %d round %u %-22s team points %6zu  coverage %.3f  CD-l2 %.5f m^2  flown %.1f m  (%.0f ms)\n", i,
                s.round, s.status.c_str(), last_.points_seen, last_.coverage, last_.cd_l2, team_distance, s.planning_ms);
    progressLine(i, static_cast<int>(s.round), s.status == "stopped");
    std::fflush(stdout);
  }

  // One line per round once every robot still in the mission has reported it: robots active,
  // what the team has, and a bound on the time left (max_iterations rounds at the mean pace).
  void progressLine(int robot, int round, bool stopped) {
    auto& reported = reported_[round];
    reported.insert(robot);
    if (stopped) stopped_at_.emplace(robot, round);
    int expected = 0, active = 0;
    for (int r = 0; r < num_robots_; ++r) {
      const auto it = stopped_at_.find(r);
      if (it != stopped_at_.end() && it->second < round) continue;  // gone before this round
      ++expected;
      if (it == stopped_at_.end() || it->second > round) ++active;
    }
    if (static_cast<int>(reported.size()) < expected || round <= last_summary_round_) return;
    last_summary_round_ = round;
    const double elapsed = (ros::WallTime::now() - start_).toSec();
    const int left = active > 0 ? std::max(0, max_iterations_ - round - 1) : 0;
    std::printf("== round %d: %d/%d robots active, team points %zu, coverage %.3f, CD-l2 %.5f, %.1f s; at most %d "
                "rounds left (ETA <= %.0f s)\n",
                round, active, num_robots_, last_.points_seen, last_.coverage, last_.cd_l2, elapsed, left,
                elapsed / (round + 1) * left);
  }

  void writeFinal(const std::string& outcome) {
    mapnbv::writePly(results_dir_ + "/reconstruction.ply", team_cloud_);
    mapnbv::writePcd(results_dir_ + "/reconstruction.pcd", team_cloud_);
    mapnbv::writePly(results_dir_ + "/ground_truth.ply", ground_truth_);
    for (int i = 0; i < num_robots_; ++i)
      mapnbv::writePly(results_dir_ + "/robot_" + std::to_string(i) + "_fused.ply", robots_[i].fused);
    std::ostringstream s;
    s << "# " << title_ << "\n\nMission " << outcome << ": target `" << target_.mesh << "` (size " << std::fixed
      << std::setprecision(2) << target_.size << " m), " << num_robots_ << " robots, "
      << std::setprecision(1) << (ros::WallTime::now() - start_).toSec() << " s wall time.\n\n"
      << "| robot | round | status | team points seen | CD-l2 (m^2) | CD-l2 / size^2 | coverage | team distance (m) | planning (ms) |\n"
      << "|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& h : rows_)
      s << "| " << h.robot << " | " << h.round << " | " << h.status << " | " << h.m.points_seen << " | "
        << std::setprecision(5) << h.m.cd_l2 << " | " << std::scientific << std::setprecision(3) << h.m.cd_l2_normalized
        << std::fixed << " | " << std::setprecision(3) << h.m.coverage << " | " << std::setprecision(1) << h.distance << " | "
        << std::setprecision(0) << h.planning_ms << " |\n";
    s << "\nFinal: " << last_.points_seen << " points seen, CD-l2 " << std::setprecision(5) << last_.cd_l2
      << " m^2, mean distance " << last_.cd_mean << " m, coverage " << std::setprecision(3) << last_.coverage << " (within "
      << last_.coverage_threshold << " m); at " << last_.strict_threshold << " m (1% of the size): coverage "
      << last_.coverage_strict << ", precision " << last_.precision_strict << ", F-score " << last_.fscore_strict
      << "; CD-l2 observed -> ground truth " << std::setprecision(5) << last_.cd_l2_accuracy << " m^2.\n\n" << robotsSection() << "Relay traffic:\n\n```\n" << relay_stats_ << "```\n\n"
      << "Files: metrics.csv (one row per robot per round), reconstruction.ply/.pcd (team cloud), robot_<i>_fused.ply, "
      << "ground_truth.ply.\n";
    std::ofstream(results_dir_ + "/summary.md") << s.str();
    std::cout << "\n" << s.str() << "\nResults in " << results_dir_ << std::endl;
  }

  // Lost robots, and the planners' wall-clock waits that ran out.
  std::string robotsSection() const {
    std::ostringstream s;
    std::uint32_t total = 0;
    for (int i = 0; i < num_robots_; ++i) {
      const RobotRecord& r = robots_[i];
      if (r.lost)
        s << "**Robot " << i << " was lost:** no beacon for more than " << std::fixed << std::setprecision(1) << lost_timeout_
          << " s from " << r.lost_at << " s (after its round " << r.last_round << "); the mission ended when the "
          << "live robots had stopped.\n\n";
      total += timeouts(r.last);
    }
    s << "Wall-clock waits that ran out (planner_status; a loaded machine can change a mission through them): "
      << total << " in all.\n\n| robot | own capture | subgraph captures | prediction | claims | round barrier | paths | recaptures |\n"
      << "|---|---|---|---|---|---|---|---|\n";
    for (int i = 0; i < num_robots_; ++i) {
      const auto& t = robots_[i].last;
      s << "| " << i << " | " << t.timeouts_observation << " | " << t.timeouts_neighbour_observations << " | "
        << t.timeouts_prediction << " | " << t.timeouts_claims << " | " << t.timeouts_barrier << " | " << t.timeouts_path
        << " | " << t.timeouts_recapture << " |\n";
    }
    s << "\nTeam messages the planners' inboxes dropped (beacons and claims; security.yaml, fusion_status has the "
         "observations'):\n\n| robot | accepted | unsigned | forged | replayed | outside the roster | over rate | "
         "treated as absent |\n|---|---|---|---|---|---|---|---|\n";
    for (int i = 0; i < num_robots_; ++i) {
      const auto& n = robots_[i].last.inbox;
      std::string absent;
      for (auto k : robots_[i].last.absent) absent += (absent.empty() ? "" : ", ") + std::to_string(k);
      s << "| " << i << " | " << n.accepted << " | " << n.dropped_unsigned << " | " << n.dropped_forged << " | "
        << n.dropped_replayed << " | " << n.dropped_not_in_roster << " | " << n.dropped_over_rate << " | "
        << (absent.empty() ? "-" : absent) << " |\n";
    }
    s << "\n";
    return s.str();
  }

  struct Row {
    int robot, round;
    std::string status;
    mapnbv::ReconstructionMetrics m;
    double distance, planning_ms;
  };

  ros::NodeHandle nh_;
  int num_robots_ = 2;
  int max_iterations_ = 20;
  std::map<int, std::set<int>> reported_;  // round -> robots that reported it
  std::map<int, int> stopped_at_;          // robot -> round of its stop
  int last_summary_round_ = -1;
  double voxel_ratio_ = 0.01, coverage_ratio_ = 0.02, strict_ratio_ = 0.01, mission_timeout_ = 600.0, lost_timeout_ = 0.0;
  std::string results_dir_, prefix_ = "robot_", title_ = "MAP-NBV mission";
  std::vector<RobotRecord> robots_;
  std::vector<ros::Subscriber> subs_;
  mapnbv::PointCloud ground_truth_, team_cloud_;
  mapnbv_msgs::TargetInfo target_;
  std::string relay_stats_;
  std::mutex mutex_;
  std::ofstream csv_;
  mapnbv::ReconstructionMetrics last_;
  std::vector<Row> rows_;
  std::vector<std::pair<int, mapnbv_msgs::PlannerStatus>> pending_;  // statuses before the ground truth
  ros::WallTime start_;
};

}  // namespace

namespace {
const char* kUsage =
    "usage: rosrun mapnbv_ros mission_monitor [ROS remaps] (parameters: ~num_robots, ~results_dir,\n"
    "  ~voxel_size_ratio, ~coverage_threshold_ratio, ~strict_threshold_ratio, ~mission_timeout, ~lost_timeout,\n"
    "  ~planner_config, ~title)\n"
    "Scores the team's reconstruction every round and writes metrics.csv and summary.md (config/mission.yaml).\n";
}  // namespace

int main(int argc, char** argv) {
  mapnbv_ros::handleNodeCommandLine(argc, argv, kUsage);
  ros::init(argc, argv, "mission_monitor");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);
  spinner.start();
  int code = 0;
  try {
    MissionMonitor m(nh, pnh);
    code = m.run();
  } catch (const mapnbv::InputError& e) {
    ROS_FATAL("mission monitor: %s", e.what());
    code = 1;
  }
  ros::shutdown();
  return code;
}
