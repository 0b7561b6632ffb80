// Communication relay (simulation): delivers robot-to-robot messages only inside communication
// subgraphs (connected components of the range graph, multi-hop), with optional loss, latency
// and scheduled partitions (~partitions: [{start: s, end: s, groups: [[ids], ...]}]; a robot in
// no group is cut off: it has stopped answering), and counts bytes per message type. The
// schedule runs on ~partition_clock: wall (seconds since the relay started: radios fail in real
// time, and the robots' timeouts are wall time too) or ros (ROS time, simulated in simulation).
// A partition can also begin and end on what the mission does, whatever the machine's speed
// (core PartitionSchedule): {start_after: {robot: 2, round: 1}, end_after: {robot: 0, round: 3}
// | {rounds_apart: 1}, max_duration: s, groups: ...}; the relay then follows the planners'
// planner_status. /relay/faults (latched std_msgs/String, YAML) says which partitions are
// active, on every change, and when each began and ended: clock time and the newest round each
// robot had decided then (a checker classifies decisions by those rounds, not by wall time). Each robot publishes on /<robot>/outbox/<channel>
// and receives on /<robot>/inbox/<channel>; with real radios the same nodes run with the inbox
// and outbox remapped onto the radio's topics, no code change.
// For rviz it publishes /relay/links (latched visualization_msgs/MarkerArray in ~world_frame):
// the links between robots in range and a label per subgraph, from the positions it decides
// delivery with (each robot's state, which the simulator publishes at captures, departures and
// arrivals; not during a flight).
#include <mapnbv_msgs/Beacon.h>
#include <mapnbv_msgs/Claim.h>
#include <mapnbv_msgs/Observation.h>
#include <mapnbv_msgs/ObservationDigest.h>
#include <mapnbv_msgs/PlannerStatus.h>
#include <mapnbv_msgs/RobotState.h>
#include <ros/ros.h>
#include <std_msgs/String.h>
#include <visualization_msgs/MarkerArray.h>

#include <functional>

#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <sstream>

#include "mapnbv/planning/communication_graph.h"
#include "mapnbv_ros/ros_params.h"
#include "mapnbv_ros/visualization.h"

namespace {

struct ChannelStats {
  std::uint64_t messages_sent = 0, bytes_sent = 0;          // accepted from a robot's outbox
  std::uint64_t messages_delivered = 0, bytes_delivered = 0;  // copies delivered to inboxes
  std::uint64_t messages_dropped = 0;                        // lost (loss model)
  std::uint64_t messages_out_of_range = 0;                   // copies not delivered: other subgraph
};

class CommunicationRelay {
 public:
  CommunicationRelay(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
    mapnbv::ConfigReader p = mapnbv_ros::paramReader(pnh);
    p.require("num_robots", &num_robots_);
    p.get("range", &range_);
    p.get("loss", &loss_);
    p.get("latency", &latency_);
    int seed = 1;
    p.get("seed", &seed);
    p.get("robot_prefix", &prefix_);
    std::vector<mapnbv::PartitionSpec> specs;
    for (mapnbv::ConfigReader w : p.children("partitions")) {
      mapnbv::PartitionSpec spec;
      auto trigger = [&](const char* key, mapnbv::RoundTrigger* t) {
        if (!w.has(key)) return;
        mapnbv::ConfigReader r = w.child(key);
        if (r.has("rounds_apart")) {
          if (std::string(key) != "end_after") r.fail("rounds_apart", "only end_after takes rounds_apart");
          r.require("rounds_apart", &spec.end_after_rounds_apart);
          r.checkRange("rounds_apart", spec.end_after_rounds_apart, 1, 1000);
        } else {
          r.require("robot", &t->robot);
          r.require("round", &t->round);
          r.checkNonNegative("robot", t->robot);
          r.checkNonNegative("round", t->round);
        }
        r.rejectUnknownKeys();
      };
      trigger("start_after", &spec.start_after);
      trigger("end_after", &spec.end_after);
      const bool event_start = spec.start_after.valid();
      const bool event_end = spec.end_after.valid() || spec.end_after_rounds_apart > 0;
      if (event_start == w.has("start")) w.fail("start", "give exactly one of start (s) and start_after");
      if (event_end == w.has("end")) w.fail("end", "give exactly one of end (s) and end_after");
      if (!event_start) w.require("start", &spec.partition.start);
      if (!event_end) w.require("end", &spec.partition.end);
      w.get("max_duration", &spec.max_duration);
      std::vector<std::vector<double>> groups;
      w.require("groups", &groups);
      w.rejectUnknownKeys();
      if (!event_start && !event_end && !(spec.partition.end > spec.partition.start)) w.fail("end", "expected end > start");
      w.checkNonNegative("max_duration", spec.max_duration);
      for (const auto& g : groups) {
        spec.partition.groups.emplace_back();
        for (double id : g) {
          if (id < 0 || id != std::floor(id)) w.fail("groups", "expected lists of robot ids (integers >= 0)");
          spec.partition.groups.back().push_back(static_cast<int>(id));
        }
      }
      specs.push_back(spec);
    }
    p.get("partition_clock", &partition_clock_);
    p.checkOneOf("partition_clock", partition_clock_, {"wall", "ros"});
    std::vector<std::string> channels = {"observations", "claims", "beacons", "digests"};
    p.get("channels", &channels);
    p.get("stats_period", &stats_period_);
    p.get("world_frame", &world_frame_);
    p.get("marker_scale", &marker_scale_);
    p.rejectUnknownKeys();
    p.checkPositive("marker_scale", marker_scale_);
    p.checkRange("num_robots", num_robots_, 1, 1000);
    p.checkRange("loss", loss_, 0.0, 1.0);
    p.checkNonNegative("latency", latency_);
    p.checkPositive("stats_period", stats_period_);
    rng_.seed(static_cast<std::uint64_t>(seed));
    schedule_ = std::make_unique<mapnbv::PartitionSchedule>(specs, num_robots_);
    positions_.assign(num_robots_, Eigen::Vector3d::Zero());
    known_.assign(num_robots_, false);
    links_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("/relay/links", 1, true);
    for (int i = 0; i < num_robots_; ++i) {
      const std::string ns = "/" + prefix_ + std::to_string(i);
      subs_.push_back(nh_.subscribe<mapnbv_msgs::RobotState>(ns + "/state", 10, [this, i](const mapnbv_msgs::RobotState::ConstPtr& m) {
        std::lock_guard<std::mutex> l(mutex_);
        positions_[i] = Eigen::Vector3d(m->pose.position.x, m->pose.position.y, m->pose.position.z);
        known_[i] = positions_[i].allFinite();
        links_pub_.publish(mapnbv_ros::viz::linkMarkers(positions_, known_, range_, world_frame_, m->header.stamp,
                                                        marker_scale_));
      }));
      if (schedule_->eventDriven())
        subs_.push_back(nh_.subscribe<mapnbv_msgs::PlannerStatus>(ns + "/planner_status", 20,
                                                                  [this, i](const mapnbv_msgs::PlannerStatus::ConstPtr& m) {
          std::vector<int> sg(m->subgraph.begin(), m->subgraph.end());
          bool changed;
          {
            std::lock_guard<std::mutex> l(mutex_);
            changed = schedule_->onDecision(i, static_cast<int>(m->round), sg, m->status == "stopped", scheduleTime());
          }
          if (changed) publishFaults();
        }));
      for (const auto& c : channels) {
        if (c == "observations") addChannel<mapnbv_msgs::Observation>(i, c);
        else if (c == "claims") addChannel<mapnbv_msgs::Claim>(i, c);
        else if (c == "beacons") addChannel<mapnbv_msgs::Beacon>(i, c);
        else if (c == "digests") addChannel<mapnbv_msgs::ObservationDigest>(i, c);
        else p.fail("channels", "unknown channel '" + c + "' (known: observations, claims, beacons, digests)");
      }
    }
    stats_pub_ = nh_.advertise<std_msgs::String>("/relay/stats", 1, true);
    faults_pub_ = nh_.advertise<std_msgs::String>("/relay/faults", 1, true);
    started_ = ros::WallTime::now();
    publishFaults();
    faults_timer_ = nh_.createWallTimer(ros::WallDuration(0.05), [this](const ros::WallTimerEvent&) { publishFaults(); });
    timer_ = nh_.createWallTimer(ros::WallDuration(0.005), [this](const ros::WallTimerEvent&) { deliverDue(); });
    stats_timer_ = nh_.createWallTimer(ros::WallDuration(stats_period_), [this](const ros::WallTimerEvent&) { publishStats(); });
    ROS_INFO("relay: %d robots, range %s, loss %.2f, latency %.3f s, %zu scheduled partitions%s", num_robots_,
             range_ > 0 ? (std::to_string(range_) + " m").c_str() : "unlimited", loss_, latency_, specs.size(),
             schedule_->eventDriven() ? " (following the planners' rounds)" : "");
  }

  ~CommunicationRelay() { publishStats(); }

 private:
  struct Pending {
    int to;
    std::string channel;
    std::function<void()> publish;
    std::uint32_t bytes;
  };

  // Inbox publishers are advertised up front (latched, for late subscribers), so nothing sent
  // early is lost to a connection still being set up.
  template <typename M>
  void addChannel(int robot, const std::string& channel) {
    const std::string ns = "/" + prefix_ + std::to_string(robot);
    inbox_[{robot, channel}] = nh_.advertise<M>(ns + "/inbox/" + channel, 50, true);
    subs_.push_back(nh_.subscribe<M>(ns + "/outbox/" + channel, 50, [this, robot, channel](const typename M::ConstPtr& m) {
      const std::uint32_t bytes = ros::serialization::serializationLength(*m);
      onMessage(robot, channel, bytes, [this, channel, m](int to) { inbox_[{to, channel}].publish(m); });
    }));
  }

  void onMessage(int from, const std::string& channel, std::uint32_t bytes, const std::function<void(int)>& publish_to) {
    std::lock_guard<std::mutex> l(mutex_);
    ChannelStats& s = stats_[channel];
    ++s.messages_sent;
    s.bytes_sent += bytes;
    // Robots without a known position yet are reachable only by themselves.
    std::vector<Eigen::Vector3d> pos = positions_;
    for (int k = 0; k < num_robots_; ++k)
      if (!known_[k]) pos[k] = Eigen::Vector3d::Constant(1e9 * (k + 1));
    for (const auto& g : mapnbv::communicationSubgraphs(pos, range_, schedule_->partitions(), scheduleTime())) {
      if (std::find(g.begin(), g.end(), from) == g.end()) continue;
      s.messages_out_of_range += num_robots_ - static_cast<int>(g.size());
      for (int to : g) {
        if (to == from) continue;
        if (loss_ > 0.0 && std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < loss_) {
          ++s.messages_dropped;
          continue;
        }
        Pending p{to, channel, [publish_to, to] { publish_to(to); }, bytes};
        if (latency_ > 0.0) queue_.emplace(ros::WallTime::now() + ros::WallDuration(latency_), std::move(p));
        else deliver(p);
      }
    }
  }

  double scheduleTime() const {
    return partition_clock_ == "wall" ? (ros::WallTime::now() - started_).toSec() : ros::Time::now().toSec();
  }

  void publishFaults() {
    std::lock_guard<std::mutex> l(mutex_);
    const double t = scheduleTime();
    schedule_->update(t);
    const auto& parts = schedule_->partitions();
    std::ostringstream y;
    y << "active: [";
    bool first = true;
    for (size_t k = 0; k < parts.size(); ++k)
      if (parts[k].active(t)) y << (first ? "" : ", ") << k, first = false;
    y << "]";
    std::ostringstream detail;  // when each began and ended, and the rounds decided by then
    auto list = [](const std::vector<int>& v) {
      std::string s = "[";
      for (size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + std::to_string(v[i]);
      return s + "]";
    };
    for (size_t k = 0; k < parts.size(); ++k) {
      const auto& b = schedule_->beganAtRounds(static_cast<int>(k));
      const auto& e = schedule_->endedAtRounds(static_cast<int>(k));
      detail << "\n  - {began: " << (b.empty() ? std::string("null") : std::to_string(parts[k].start))
             << ", ended: " << (e.empty() ? std::string("null") : std::to_string(parts[k].end))
             << ", began_rounds: " << list(b) << ", ended_rounds: " << list(e) << "}";
    }
    const std::string state = y.str() + detail.str();
    if (state == last_faults_) return;
    last_faults_ = state;
    std_msgs::String m;
    m.data = y.str() + "\nclock: " + partition_clock_ + "\nt: " + std::to_string(t) + "\npartitions:" +
             (parts.empty() ? std::string(" []") : detail.str());
    faults_pub_.publish(m);
    ROS_INFO("relay: partitions %s at %s time %.2f s", y.str().c_str(), partition_clock_.c_str(), t);
  }

  void deliver(const Pending& p) {
    p.publish();
    ChannelStats& s = stats_[p.channel];
    ++s.messages_delivered;
    s.bytes_delivered += p.bytes;
  }

  void deliverDue() {
    std::lock_guard<std::mutex> l(mutex_);
    const ros::WallTime now = ros::WallTime::now();
    while (!queue_.empty() && queue_.begin()->first <= now) {
      deliver(queue_.begin()->second);
      queue_.erase(queue_.begin());
    }
  }

  void publishStats() {
    std::lock_guard<std::mutex> l(mutex_);
    std::ostringstream y;
    for (const auto& kv : stats_) {
      const ChannelStats& s = kv.second;
      y << kv.first << ": {messages_sent: " << s.messages_sent << ", bytes_sent: " << s.bytes_sent
        << ", messages_delivered: " << s.messages_delivered << ", bytes_delivered: " << s.bytes_delivered
        << ", messages_dropped: " << s.messages_dropped << ", copies_out_of_range: " << s.messages_out_of_range << "}\n";
    }
    std_msgs::String m;
    m.data = y.str();
    stats_pub_.publish(m);
  }

  ros::NodeHandle nh_;
  int num_robots_ = 2;
  double range_ = 0.0, loss_ = 0.0, latency_ = 0.0, stats_period_ = 1.0;
  std::string prefix_ = "robot_", world_frame_ = "world";
  double marker_scale_ = 1.0;  // text height of the link labels (m)
  std::mt19937_64 rng_;
  std::vector<Eigen::Vector3d> positions_;
  std::vector<bool> known_;
  std::unique_ptr<mapnbv::PartitionSchedule> schedule_;
  std::string partition_clock_ = "wall", last_faults_;
  ros::WallTime started_;
  ros::Publisher faults_pub_;
  ros::WallTimer faults_timer_;
  std::vector<ros::Subscriber> subs_;
  std::map<std::pair<int, std::string>, ros::Publisher> inbox_;
  std::map<std::string, ChannelStats> stats_;
  std::multimap<ros::WallTime, Pending> queue_;
  ros::Publisher stats_pub_, links_pub_;
  ros::WallTimer timer_, stats_timer_;
  std::mutex mutex_;
};

}  // namespace

namespace {
const char* kUsage =
    "usage: rosrun mapnbv_ros communication_relay [ROS remaps] (parameters: ~num_robots, ~range, ~loss,\n"
    "  ~latency, ~seed, ~partitions, ~partition_clock, ~channels, ~stats_period, ~world_frame, ~marker_scale)\n"
    "Simulation relay of robot-to-robot messages inside communication subgraphs (config/relay.yaml).\n";
}  // namespace

int main(int argc, char** argv) {
  mapnbv_ros::handleNodeCommandLine(argc, argv, kUsage);
  ros::init(argc, argv, "communication_relay");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<CommunicationRelay> relay;
  try {
    relay = std::make_unique<CommunicationRelay>(nh, pnh);
  } catch (const mapnbv::InputError& e) {
    ROS_FATAL("relay: %s", e.what());
    return 1;
  }
  ros::AsyncSpinner spinner(2);
  spinner.start();
  ros::waitForShutdown();
  return 0;
}
