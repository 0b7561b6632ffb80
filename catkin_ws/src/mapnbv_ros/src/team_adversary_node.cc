// A hostile radio peer, to check a team's defences (tests/adversary; usable against any team:
// rosrun mapnbv_ros team_adversary, its parameters set with rosparam). Into the targets' inboxes it sends:
//  - forgeries under a key that is not the team's (~wrong_key_file, made up if missing):
//    beacons and observations in the name of each target's teammates, claims of robot 0, and
//    beacons of ~phantom_id (an ID outside the roster) at ~forge_rate Hz; the forged
//    observations hold points around ~poison_point, where the object is not;
//  - replays: every message it overhears on the targets' outboxes, again, ~replay_delay s later,
//    into the other targets' inboxes;
//  - a flood of ~flood_rate small, well-formed observations per second (wrong key) into robot
//    ~flood_target's inbox for ~flood_seconds, from the first claim it overhears (the mission
//    is under way);
//  - with ~team_key_file: beacons, signed with the team's real key, of roster member
//    ~stalling_id, a robot that is there, active, and never claims or captures.
// It starts once every inbox it writes to has its subscriber, and publishes what it sent on
// /adversary/stats (latched std_msgs/String, YAML) every second.
#include <mapnbv_msgs/Beacon.h>
#include <mapnbv_msgs/Claim.h>
#include <mapnbv_msgs/Observation.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <atomic>
#include <cstdio>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/ros_params.h"
#include "mapnbv_ros/team_auth_ros.h"

namespace {

const char* kUsage =
    "usage: rosrun mapnbv_ros team_adversary   (private parameters, e.g. rosparam set /team_adversary/targets [0,1])\n"
    "A hostile radio peer: forged, replayed and flooded team messages into the targets' inboxes\n"
    "(parameters: see the top of src/team_adversary_node.cc).\n";

struct Sent {
  std::map<std::string, std::uint64_t> n;  // kind -> messages
  std::string yaml() const {
    std::ostringstream s;
    s << "{";
    bool first = true;
    for (const auto& kv : n) {
      s << (first ? "" : ", ") << kv.first << ": " << kv.second;
      first = false;
    }
    s << "}";
    return s.str();
  }
};

class Adversary {
 public:
  Adversary(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh) {
    mapnbv::ConfigReader p = mapnbv_ros::paramReader(pnh);
    std::vector<double> targets{0, 1};
    p.get("targets", &targets);
    for (double t : targets) targets_.push_back(static_cast<int>(t));
    std::string wrong_key, team_key;
    p.get("wrong_key_file", &wrong_key);
    p.get("team_key_file", &team_key);
    p.get("phantom_id", &phantom_id_);
    p.get("stalling_id", &stalling_id_);
    p.get("forge_rate", &forge_rate_);
    p.get("replay_delay", &replay_delay_);
    p.get("flood_rate", &flood_rate_);
    p.get("flood_seconds", &flood_seconds_);
    p.get("flood_target", &flood_target_);
    p.get("poison_point", &poison_);
    p.rejectUnknownKeys();
    p.checkPositive("forge_rate", forge_rate_);
    p.checkNonNegative("flood_rate", flood_rate_);
    if (targets_.size() < 2) p.fail("targets", "needs at least two robots (forgeries go in a teammate's name)");
    if (wrong_key.empty()) {  // made up for this run, removed at exit
      wrong_key = "/tmp/mapnbv_adversary_" + std::to_string(::getpid()) + ".key";
      temporary_key_ = wrong_key;
    }
    mapnbv::TeamAuthConfig wrong;
    wrong.key_file = wrong_key;
    wrong.create_key = true;
    forger_ = std::make_unique<mapnbv_ros::TeamInbox>("adversary", phantom_id_, wrong);
    if (!team_key.empty()) {
      mapnbv::TeamAuthConfig real;
      real.key_file = team_key;
      insider_ = std::make_unique<mapnbv_ros::TeamInbox>("adversary (stalling member)", stalling_id_, real);
    }
    for (int t : targets_) {
      const std::string ns = "/robot_" + std::to_string(t);
      beacons_[t] = nh_.advertise<mapnbv_msgs::Beacon>(ns + "/inbox/beacons", 100);
      claims_[t] = nh_.advertise<mapnbv_msgs::Claim>(ns + "/inbox/claims", 100);
      observations_[t] = nh_.advertise<mapnbv_msgs::Observation>(ns + "/inbox/observations", 100);
      subs_.push_back(nh_.subscribe<mapnbv_msgs::Beacon>(ns + "/outbox/beacons", 50, [this, t](const mapnbv_msgs::Beacon::ConstPtr& m) { overheard(t, m, beacons_); }));
      subs_.push_back(nh_.subscribe<mapnbv_msgs::Claim>(ns + "/outbox/claims", 50, [this, t](const mapnbv_msgs::Claim::ConstPtr& m) {
        if (flood_start_.isZero() && t == targets_.front()) flood_start_ = ros::WallTime::now();
        overheard(t, m, claims_);
      }));
      subs_.push_back(nh_.subscribe<mapnbv_msgs::Observation>(ns + "/outbox/observations", 50, [this, t](const mapnbv_msgs::Observation::ConstPtr& m) { overheard(t, m, observations_); }));
    }
    stats_pub_ = nh_.advertise<std_msgs::String>("/adversary/stats", 1, true);
    forge_timer_ = nh_.createWallTimer(ros::WallDuration(1.0 / forge_rate_), [this](const ros::WallTimerEvent&) { forge(); });
    replay_timer_ = nh_.createWallTimer(ros::WallDuration(0.05), [this](const ros::WallTimerEvent&) { replayDue(); });
    stats_timer_ = nh_.createWallTimer(ros::WallDuration(1.0), [this](const ros::WallTimerEvent&) { publishStats(); });
    ROS_INFO("adversary: targets %zu robots, phantom %d, stalling member %d (%s), flood %.0f/s for %.0f s into robot %d",
             targets_.size(), phantom_id_, stalling_id_, insider_ ? "with the team key" : "off", flood_rate_, flood_seconds_,
             flood_target_);
  }

  ~Adversary() {
    if (!temporary_key_.empty()) std::remove(temporary_key_.c_str());
  }

  // The flood runs in the caller's loop (ros::spinOnce between bursts).
  void spin() {
    ros::AsyncSpinner spinner(2);
    spinner.start();
    ros::WallRate rate(1000.0);
    std::uint64_t flooded = 0;
    while (ros::ok()) {
      if (connected() && !flood_start_.isZero() && flood_rate_ > 0) {
        const double t = (ros::WallTime::now() - flood_start_).toSec();
        const auto total = static_cast<std::uint64_t>(flood_seconds_ * flood_rate_);
        const std::uint64_t due = t >= flood_seconds_ ? total : static_cast<std::uint64_t>(t * flood_rate_);
        for (; flooded < due; ++flooded) publishObservation(flood_target_, teammateOf(flood_target_), "flood", 4);
      }
      rate.sleep();
    }
  }

 private:
  bool connected() {
    if (connected_) return true;
    for (int t : targets_)
      if (beacons_[t].getNumSubscribers() == 0 || claims_[t].getNumSubscribers() == 0 ||
          observations_[t].getNumSubscribers() == 0)
        return false;
    connected_ = true;
    ROS_INFO("adversary: every target inbox is listening; attacking");
    return true;
  }

  int teammateOf(int t) const { return t == targets_[0] ? targets_[1] : targets_[0]; }

  template <typename M>
  void overheard(int from, const boost::shared_ptr<const M>& m, std::map<int, ros::Publisher>& pubs) {
    if (!connected()) return;
    std::lock_guard<std::mutex> l(mutex_);
    for (int t : targets_) {
      if (t == from) continue;
      ros::Publisher pub = pubs[t];
      const std::string kind = std::string("replayed_") + kindOf(*m);
      replays_.push_back({ros::WallTime::now() + ros::WallDuration(replay_delay_), [this, pub, m, t, kind] {
                            pub.publish(m);
                            count(kind, t);
                          }});
    }
  }

  static const char* kindOf(const mapnbv_msgs::Beacon&) { return "beacons"; }
  static const char* kindOf(const mapnbv_msgs::Claim&) { return "claims"; }
  static const char* kindOf(const mapnbv_msgs::Observation&) { return "observations"; }

  void replayDue() {
    std::deque<std::function<void()>> due;
    {
      std::lock_guard<std::mutex> l(mutex_);
      const ros::WallTime now = ros::WallTime::now();
      while (!replays_.empty() && replays_.front().at <= now) {
        due.push_back(replays_.front().send);
        replays_.pop_front();
      }
    }
    for (auto& f : due) f();
  }

  void forge() {
    if (!connected()) return;
    for (int t : targets_) {
      const int mate = teammateOf(t);
      mapnbv_msgs::Beacon b;
      b.header.stamp = ros::Time::now();
      b.header.frame_id = "world";
      b.robot_id = mate;
      b.active = true;
      b.pose.orientation.w = 1.0;
      forger_->sign(&b, "beacons");
      beacons_[t].publish(b);
      count("forged_beacons", t);
      b.robot_id = phantom_id_;
      forger_->sign(&b, "beacons");
      beacons_[t].publish(b);
      count("phantom_beacons", t);
      if (insider_) {
        b.robot_id = stalling_id_;
        b.round = 0;
        b.captures = 0;
        insider_->sign(&b, "beacons");
        beacons_[t].publish(b);
        count("stalling_beacons", t);
      }
      if (t != targets_.front()) {  // a claim of robot 0 on everything
        mapnbv_msgs::Claim c;
        c.header = b.header;
        c.robot_id = targets_.front();
        c.voxel_size = 0.2;
        for (int r = 0; r < 20; ++r) {
          c.round = r;
          c.voxels.clear();
          for (int k = 0; k < 50; ++k) c.voxels.push_back(k);
          forger_->sign(&c, "claims");
          claims_[t].publish(c);
          count("forged_claims", t);
        }
      }
      publishObservation(t, mate, "forged_observations", 500);
    }
  }

  void publishObservation(int to, int as, const std::string& kind, int points) {
    mapnbv_msgs::Observation o;
    o.header.stamp = ros::Time::now();
    o.header.frame_id = "world";
    o.robot_id = as;
    o.sequence = 1000000 + sequence_++;  // sequences the real robot has not used
    o.sensor_origin.x = poison_.x();
    o.sensor_origin.y = poison_.y();
    o.sensor_origin.z = poison_.z() + 5.0;
    mapnbv::PointCloud cloud;
    for (int i = 0; i < points; ++i)
      cloud.push_back((poison_ + Eigen::Vector3d(0.1 * (i % 10), 0.1 * ((i / 10) % 10), 0.1 * (i / 100))).cast<float>());
    o.object_cloud = mapnbv_ros::toPointCloud2(cloud, "world", o.header.stamp);
    o.scene_cloud = o.object_cloud;
    o.free_ray_ends = mapnbv_ros::toPointCloud2({}, "world", o.header.stamp);
    forger_->sign(&o, "observations");
    observations_[to].publish(o);
    count(kind, to);
  }

  void count(const std::string& kind, int to) {
    std::lock_guard<std::mutex> l(stats_mutex_);
    ++sent_.n[kind + "_to_" + std::to_string(to)];
  }

  void publishStats() {
    std_msgs::String s;
    {
      std::lock_guard<std::mutex> l(stats_mutex_);
      s.data = sent_.yaml();
    }
    stats_pub_.publish(s);
  }

  struct Replay {
    ros::WallTime at;
    std::function<void()> send;
  };
  ros::NodeHandle nh_;
  std::string temporary_key_;
  std::vector<int> targets_;
  int phantom_id_ = 7, stalling_id_ = 2, flood_target_ = 0;
  double forge_rate_ = 2.0, replay_delay_ = 3.0, flood_rate_ = 10000.0, flood_seconds_ = 10.0;
  Eigen::Vector3d poison_{0.0, 0.0, 100.0};
  std::unique_ptr<mapnbv_ros::TeamInbox> forger_, insider_;
  std::map<int, ros::Publisher> beacons_, claims_, observations_;
  std::vector<ros::Subscriber> subs_;
  ros::Publisher stats_pub_;
  ros::WallTimer forge_timer_, replay_timer_, stats_timer_;
  std::mutex mutex_, stats_mutex_;
  std::deque<Replay> replays_;
  std::atomic<bool> connected_{false};
  ros::WallTime flood_start_;
  std::uint64_t sequence_ = 0;
  Sent sent_;
};

}  // namespace

int main(int argc, char** argv) {
  mapnbv_ros::handleNodeCommandLine(argc, argv, kUsage);
  ros::init(argc, argv, "team_adversary");
  ros::NodeHandle nh, pnh("~");
  try {
    Adversary a(nh, pnh);
    a.spin();
  } catch (const mapnbv::InputError& e) {
    ROS_FATAL("team_adversary: %s", e.what());
    return 1;
  }
  return 0;
}
