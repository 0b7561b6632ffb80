// Fusion nodelet (per robot): own observations plus those received from neighbours ->
// voxel-filtered object cloud and scene OctoMap (paper Algorithm 1, line 5).
//
// Subscribes observation (own, from depth segmentation), neighbour_observations (delivered by
// the communication relay, or a shared team topic; own robot_id is ignored there).
// Publishes fused_cloud (PointCloud2, world), octomap (mapnbv_msgs/OctomapBinary),
// fusion_status, observation_out (own observations, to be shared with neighbours), digest_out
// (mapnbv_msgs/ObservationDigest every ~digest_period wall s: what is fused here; subscribed as
// neighbour_digests, a neighbour's digest makes us re-send the own observations it lacks, at most
// ~resend_batch per digest and each at most once per ~resend_period: lost messages are repaired,
// late joiners catch up; with ~state_dir every fused observation is also kept on disk and a
// restarted robot resumes from them, robot_state_store.h), and for rviz
// octomap_occupied (latched PointCloud2 of the occupied cells' centres at the OctoMap's
// resolution, world frame; built every ~visualization/octomap_every updates while someone
// listens, at most ~visualization/max_cells cells).
// Team messages (observations, digests) are signed going out and verified coming in
// (~security, config/security.yaml; team_auth_ros.h): unsigned, forged, replayed, non-roster and
// over-limit ones are dropped and counted in fusion_status.inbox. Each peer's first
// ~security/max_observations_per_peer observations are fused, later ones dropped.
// Neighbours' observations are verified on a thread of their own (the inbox thread) and fused
// on another (the fusion thread): a flood of forged messages is then dropped as fast as it comes,
// and cannot push a genuine observation out of the subscriber queue while the manager's worker
// threads are busy segmenting, fusing and predicting.
#include <mapnbv_msgs/FusionStatus.h>
#include <mapnbv_msgs/Observation.h>
#include <mapnbv_msgs/ObservationDigest.h>
#include <mapnbv_msgs/OctomapBinary.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>


#include <atomic>
#include <condition_variable>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "mapnbv/mapping/observation_fusion.h"
#include "mapnbv_ros/callback_thread.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/robot_state_store.h"
#include "mapnbv_ros/ros_params.h"
#include "mapnbv_ros/team_auth_ros.h"
#include "mapnbv_ros/visualization.h"

namespace mapnbv_ros {

class FusionNodelet : public nodelet::Nodelet {
 public:
  ~FusionNodelet() override {
    running_ = false;
    neighbour_sub_.shutdown();
    accepted_cv_.notify_all();
    inbox_callbacks_.reset();
    if (fusion_thread_.joinable()) fusion_thread_.join();
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    ros::NodeHandle& pnh = getPrivateNodeHandle();
    mapnbv::FusionConfig config;
    mapnbv::TeamAuthConfig security;
    try {
      mapnbv::ConfigReader params = paramReader(pnh);
      params.require("robot_id", &robot_id_);
      params.get("world_frame", &world_frame_);
      params.get("octomap_every", &octomap_every_);
      params.get("digest_period", &digest_period_);
      params.get("state_dir", &state_dir_);
      params.get("resend_period", &resend_period_);
      params.get("resend_batch", &resend_batch_);
      config = mapnbv::FusionConfig::fromConfig(params);
      mapnbv::ConfigReader vis = params.child("visualization");
      vis.get("octomap_every", &occupied_every_);
      int max_cells = static_cast<int>(occupied_max_cells_);
      vis.get("max_cells", &max_cells);
      vis.rejectUnknownKeys();
      vis.checkRange("octomap_every", occupied_every_, 0, 1000000);  // 0: never
      vis.checkNonNegative("max_cells", max_cells);
      occupied_max_cells_ = static_cast<std::size_t>(max_cells);
      mapnbv::ConfigReader sec = params.child("security");  // read last: fusion's own mistakes first
      params.rejectUnknownKeys();
      params.checkNonNegative("robot_id", robot_id_);
      params.checkRange("octomap_every", octomap_every_, 1, 1000000);
      params.checkNonNegative("digest_period", digest_period_);  // 0: no digests, no repair
      params.checkNonNegative("resend_period", resend_period_);
      params.checkRange("resend_batch", resend_batch_, 1, 100000);
      security = mapnbv::TeamAuthConfig::fromConfig(sec);
    } catch (const mapnbv::InputError& e) {
      NODELET_FATAL("fusion: %s", e.what());
      throw;
    }
    try {
      inbox_ = std::make_unique<TeamInbox>("fusion " + std::to_string(robot_id_), robot_id_, security);
    } catch (const mapnbv::InputError& e) {
      NODELET_FATAL("fusion: security: %s", e.what());
      throw;
    }
    fusion_ = std::make_unique<mapnbv::ObservationFusion>(config);
    if (!state_dir_.empty()) {
      try {
        store_ = std::make_unique<RobotStateStore>(state_dir_ + "/robot_" + std::to_string(robot_id_));
      } catch (const mapnbv::InputError& e) {
        NODELET_FATAL("fusion: %s", e.what());
        throw;
      }
    }
    cloud_pub_ = nh.advertise<sensor_msgs::PointCloud2>("fused_cloud", 2, true);
    octomap_pub_ = nh.advertise<mapnbv_msgs::OctomapBinary>("octomap", 2, true);
    status_pub_ = nh.advertise<mapnbv_msgs::FusionStatus>("fusion_status", 10, true);
    if (occupied_every_ > 0)
      occupied_pub_ = nh.advertise<sensor_msgs::PointCloud2>(
          "octomap_occupied", 1, [this](const ros::SingleSubscriberPublisher&) { onOccupiedSubscriber(); },
          ros::SubscriberStatusCallback(), ros::VoidConstPtr(), true);
    // Latched: a neighbour that connects late still gets our latest observation.
    share_pub_ = nh.advertise<mapnbv_msgs::Observation>("observation_out", 10, true);
    own_sub_ = nh.subscribe<mapnbv_msgs::Observation>("observation", 10,
                                                      [this](const mapnbv_msgs::Observation::ConstPtr& m) { onObservation(m, true); });
    inbox_callbacks_ = std::make_unique<CallbackThread>(nh, true, 0.05);
    neighbour_sub_ = inbox_callbacks_->nodeHandle().subscribe<mapnbv_msgs::Observation>(
        "neighbour_observations", 50, [this](const mapnbv_msgs::Observation::ConstPtr& m) { onNeighbourObservation(m); });
    fusion_thread_ = std::thread([this] { fuseAccepted(); });
    if (digest_period_ > 0.0) {
      digest_pub_ = nh.advertise<mapnbv_msgs::ObservationDigest>("digest_out", 10);
      digest_sub_ = nh.subscribe<mapnbv_msgs::ObservationDigest>("neighbour_digests", 50,
                                                                 [this](const mapnbv_msgs::ObservationDigest::ConstPtr& m) { onDigest(*m); });
      digest_timer_ = nh.createWallTimer(ros::WallDuration(digest_period_), [this](const ros::WallTimerEvent&) { sendDigest(); });
    }
    if (store_) restoreState();
    NODELET_INFO("fusion for robot %d: voxel %.3f m, octomap %.3f m (object size %.2f m)", robot_id_,
                 config.effectiveVoxelSize(), config.effectiveOctomapResolution(), config.object_size);
  }

  // Inbox thread: verify, and hand what passes to the fusion thread. Only accepted messages
  // wait there, and the inbox's rate limits bound how many a peer can send.
  void onNeighbourObservation(const mapnbv_msgs::Observation::ConstPtr& msg) {
    if (static_cast<int>(msg->robot_id) == robot_id_) return;  // our own, echoed back
    if (!inbox_->accept(*msg, msg->robot_id, "observations")) return;
    {
      std::lock_guard<std::mutex> lock(accepted_mutex_);
      accepted_.push_back(msg);
    }
    accepted_cv_.notify_one();
  }

  // Fusion thread: fuse the accepted neighbour observations in the order they passed the inbox.
  void fuseAccepted() {
    while (running_) {
      mapnbv_msgs::Observation::ConstPtr msg;
      {
        std::unique_lock<std::mutex> lock(accepted_mutex_);
        accepted_cv_.wait_for(lock, std::chrono::milliseconds(100), [this] { return !accepted_.empty() || !running_; });
        if (accepted_.empty()) continue;
        msg = accepted_.front();
        accepted_.pop_front();
      }
      onObservation(msg, false);
    }
  }

  // A verified neighbour observation (own false) or the own robot's (own true).
  void onObservation(const mapnbv_msgs::Observation::ConstPtr& msg, bool own) {
    if (!own) {
      std::lock_guard<std::mutex> lock(mutex_);
      if (fusion_->integrated().count({static_cast<int>(msg->robot_id), msg->sequence})) return;  // a copy
      if (!inbox_->admitObservation(msg->robot_id)) return;
    }
    if (own && static_cast<int>(msg->robot_id) != robot_id_) {
      NODELET_ERROR("fusion: own observation topic carries robot_id %u, expected %d; dropped", msg->robot_id, robot_id_);
      std::lock_guard<std::mutex> lock(mutex_);
      ++rejected_;
      return;
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (!integrateLocked(msg, own)) return;
    if (store_) {
      try {
        store_->appendObservation(*msg);
      } catch (const mapnbv::InputError& e) {
        NODELET_ERROR_THROTTLE(10.0, "fusion: %s; the observation is fused but not kept for a restart", e.what());
      }
    }
    if (own) {
      // The first send counts as one: a digest that crossed it in flight does not repeat it.
      last_resent_[msg->sequence] = ros::WallTime::now();
      share(msg);
    }
    publishNewState(msg->header.stamp);
  }

  // Own observations go out signed, each copy with a counter of its own (a re-send is new).
  void share(const mapnbv_msgs::Observation::ConstPtr& msg) {
    auto out = boost::make_shared<mapnbv_msgs::Observation>(*msg);
    inbox_->sign(out.get(), "observations");
    share_pub_.publish(out);
  }

  // Converts and fuses one observation (lock held); false if rejected or already fused.
  bool integrateLocked(const mapnbv_msgs::Observation::ConstPtr& msg, bool own) {
    mapnbv::Observation obs;
    try {
      obs.robot_id = static_cast<int>(msg->robot_id);
      obs.sequence = msg->sequence;
      obs.stamp = msg->header.stamp.toSec();
      obs.sensor_origin = Eigen::Vector3d(msg->sensor_origin.x, msg->sensor_origin.y, msg->sensor_origin.z);
      if (!obs.sensor_origin.allFinite()) throw mapnbv::InputError("observation.sensor_origin", "is not finite");
      if (!msg->header.frame_id.empty() && msg->header.frame_id != world_frame_)
        throw mapnbv::InputError("observation", "frame '" + msg->header.frame_id + "', expected '" + world_frame_ + "'");
      obs.object_points = fromPointCloud2(msg->object_cloud, "observation.object_cloud");
      obs.scene_points = fromPointCloud2(msg->scene_cloud, "observation.scene_cloud");
      obs.free_ray_ends = fromPointCloud2(msg->free_ray_ends, "observation.free_ray_ends");
    } catch (const mapnbv::InputError& e) {
      NODELET_ERROR("fusion: rejected observation from robot %u: %s", msg->robot_id, e.what());
      ++rejected_;
      return false;
    }
    const std::size_t before = fusion_->pointsSeen();
    if (!fusion_->integrate(obs)) return false;  // duplicate delivery
    if (own) own_messages_[msg->sequence] = msg;  // kept to repair neighbours that lost it
    ++updates_;
    // One line per fused capture: the order and content of a fused state, to tell two runs apart.
    NODELET_INFO("fusion %d: fused capture %llu of robot %d from (%.3f, %.3f, %.3f): %zu object points, +%zu seen, %zu in all",
                 robot_id_, static_cast<unsigned long long>(obs.sequence), obs.robot_id, obs.sensor_origin.x(),
                 obs.sensor_origin.y(), obs.sensor_origin.z(), obs.object_points.size(), fusion_->pointsSeen() - before,
                 fusion_->pointsSeen());
    return true;
  }

  // Each fused state gets its own, increasing stamp (observations can arrive out of stamp
  // order): cloud, OctoMap and status of one state share it, so consumers can match them.
  void publishNewState(ros::Time stamp) {
    if (stamp <= last_stamp_) stamp = last_stamp_ + ros::Duration(0, 1000);
    last_stamp_ = stamp;
    publish(stamp);
  }

  // A restart: fuse what this robot had gathered before (its own captures and its neighbours').
  void restoreState() {
    const RobotStateStore::Loaded loaded = store_->loadObservations();
    std::lock_guard<std::mutex> lock(mutex_);
    std::size_t fused = 0;
    ros::Time newest;
    for (const auto& m : loaded.observations) {
      if (integrateLocked(m, static_cast<int>(m->robot_id) == robot_id_)) ++fused;
      newest = std::max(newest, m->header.stamp);
    }
    if (loaded.bytes_dropped > 0)
      NODELET_WARN("fusion: %s/observations.bin ends in %zu bytes that are not a complete observation (a crash while "
                   "writing); the %zu before them are kept", store_->dir().c_str(), loaded.bytes_dropped,
                   loaded.observations.size());
    if (fused == 0) return;
    NODELET_INFO("fusion for robot %d: resumed from %s: %zu observations (%zu own), %zu points", robot_id_,
                 store_->dir().c_str(), fused, own_messages_.size(), fusion_->pointsSeen());
    publishNewState(newest);
  }

  void publish(const ros::Time& stamp) {
    cloud_pub_.publish(toPointCloud2(fusion_->objectCloud().points(), world_frame_, stamp));
    if (updates_ % octomap_every_ == 0) {
      mapnbv_msgs::OctomapBinary m;
      m.header.frame_id = world_frame_;
      m.header.stamp = stamp;
      m.id = "OcTree";
      m.resolution = fusion_->occupancy().resolution();
      m.num_occupied = static_cast<uint32_t>(fusion_->occupancy().numOccupied());
      const std::string data = fusion_->occupancy().toBinary();
      m.data.assign(data.begin(), data.end());
      octomap_pub_.publish(m);
    }
    if (occupied_every_ > 0 && updates_ % occupied_every_ == 0) {
      // Built only for listeners; one that connects later gets the current map on connecting.
      occupied_stale_ = true;
      if (occupied_pub_.getNumSubscribers() > 0) publishOccupied(stamp);
    }
    mapnbv_msgs::FusionStatus s;
    s.header.stamp = stamp;
    s.header.frame_id = world_frame_;
    s.robot_id = robot_id_;
    for (const auto& kv : fusion_->observationsPerRobot()) {
      if (kv.first == robot_id_) s.own_observations = kv.second;
      else s.neighbour_observations += kv.second;
      if (kv.first >= 0 && kv.first < 100000) {
        if (s.observations_per_robot.size() <= static_cast<size_t>(kv.first)) {
          s.observations_per_robot.resize(kv.first + 1, 0);
          s.latest_sequence_per_robot.resize(kv.first + 1, -1);
        }
        s.observations_per_robot[kv.first] = kv.second;
        s.latest_sequence_per_robot[kv.first] = static_cast<int64_t>(fusion_->latestSequencePerRobot().at(kv.first));
      }
    }
    s.points_seen = static_cast<uint32_t>(fusion_->pointsSeen());
    s.rejected_inputs = rejected_;
    s.observations_resent = static_cast<std::uint32_t>(resent_);
    s.inbox = inbox_->counts();
    last_status_ = s;
    status_pub_.publish(s);
  }

  // Drops change no fused state, so the status also goes out again when only they changed.
  void republishStatusIfDropped() {
    std::lock_guard<std::mutex> lock(mutex_);
    const mapnbv_msgs::InboxCounts c = inbox_->counts();
    if (c == last_status_.inbox) return;
    last_status_.inbox = c;
    status_pub_.publish(last_status_);
  }

  void sendDigest() {
    republishStatusIfDropped();
    mapnbv_msgs::ObservationDigest d;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      d.header.stamp = ros::Time::now();
      d.robot_id = robot_id_;
      for (const auto& k : fusion_->integrated()) {
        d.origins.push_back(static_cast<std::uint32_t>(k.first));
        d.sequences.push_back(k.second);
      }
    }
    inbox_->sign(&d, "digests");
    digest_pub_.publish(d);
  }

  // A neighbour's digest: re-send the own observations it has not fused.
  void onDigest(const mapnbv_msgs::ObservationDigest& d) {
    if (static_cast<int>(d.robot_id) == robot_id_) return;
    if (!inbox_->accept(d, d.robot_id, "digests")) return;
    if (d.origins.size() != d.sequences.size()) {
      NODELET_ERROR("fusion: digest from robot %u has %zu origins but %zu sequences; ignored", d.robot_id,
                    d.origins.size(), d.sequences.size());
      std::lock_guard<std::mutex> lock(mutex_);
      ++rejected_;
      return;
    }
    std::vector<mapnbv_msgs::Observation::ConstPtr> resend;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      std::set<std::uint64_t> has;
      for (size_t k = 0; k < d.origins.size(); ++k)
        if (static_cast<int>(d.origins[k]) == robot_id_) has.insert(d.sequences[k]);
      const ros::WallTime now = ros::WallTime::now();
      for (const auto& kv : own_messages_) {
        if (static_cast<int>(resend.size()) >= resend_batch_) break;
        if (has.count(kv.first)) continue;
        ros::WallTime& last = last_resent_[kv.first];
        if (!last.isZero() && (now - last).toSec() < resend_period_) continue;
        last = now;
        resend.push_back(kv.second);
      }
      resent_ += resend.size();
    }
    for (const auto& m : resend) share(m);
    if (!resend.empty())
      NODELET_DEBUG("fusion %d: re-sent %zu observations robot %u lacks", robot_id_, resend.size(), d.robot_id);
  }

  void publishOccupied(const ros::Time& stamp) {
    bool truncated = false;
    const mapnbv::PointCloud cells = viz::occupiedCells(fusion_->occupancy().tree(), occupied_max_cells_, &truncated);
    if (truncated)
      NODELET_WARN_THROTTLE(10.0, "fusion: octomap_occupied shows only %zu occupied cells (visualization/max_cells)",
                            occupied_max_cells_);
    occupied_pub_.publish(toPointCloud2(cells, world_frame_, stamp));
    occupied_stale_ = false;
  }

  void onOccupiedSubscriber() {
    std::lock_guard<std::mutex> lock(mutex_);
    if (occupied_stale_) publishOccupied(last_stamp_);
  }

  int robot_id_ = 0;
  std::string world_frame_ = "world";
  int octomap_every_ = 1;
  int occupied_every_ = 1;
  std::size_t occupied_max_cells_ = 200000;
  bool occupied_stale_ = false;  // the published octomap_occupied is older than the map
  std::unique_ptr<mapnbv::ObservationFusion> fusion_;
  std::unique_ptr<TeamInbox> inbox_;
  mapnbv_msgs::FusionStatus last_status_;
  ros::Publisher cloud_pub_, octomap_pub_, status_pub_, share_pub_, occupied_pub_;
  // Neighbour observations arrive on a thread of their own (callback_thread.h); the accepted
  // ones await fusion on another.
  std::unique_ptr<CallbackThread> inbox_callbacks_;
  ros::Subscriber own_sub_, neighbour_sub_;
  std::mutex mutex_;
  std::thread fusion_thread_;
  std::atomic<bool> running_{true};
  std::mutex accepted_mutex_;
  std::condition_variable accepted_cv_;
  std::deque<mapnbv_msgs::Observation::ConstPtr> accepted_;
  std::uint64_t updates_ = 0;
  ros::Time last_stamp_;
  std::uint32_t rejected_ = 0;
  double digest_period_ = 1.0, resend_period_ = 2.0;
  int resend_batch_ = 4;
  ros::Publisher digest_pub_;
  ros::Subscriber digest_sub_;
  ros::WallTimer digest_timer_;
  std::map<std::uint64_t, mapnbv_msgs::Observation::ConstPtr> own_messages_;  // by sequence
  std::string state_dir_;
  std::unique_ptr<RobotStateStore> store_;
  std::map<std::uint64_t, ros::WallTime> last_resent_;
  std::uint64_t resent_ = 0;
};

}  // namespace mapnbv_ros

PLUGINLIB_EXPORT_CLASS(mapnbv_ros::FusionNodelet, nodelet::Nodelet)
