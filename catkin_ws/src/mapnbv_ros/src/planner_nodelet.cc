// MAP-NBV planner nodelet, one per robot (paper Algorithm 1, decentralized):
//  each round t: wait until the own capture t and the subgraph's observations of round t are
//  fused; stop when novelty |S_{t-1}|/|S_t| > tau; wait for the prediction of the fused cloud;
//  prepare the decision (candidate views and what each would see: NbvPlanner::prepare, while
//  the lower IDs decide); wait for the claims of the lower-ID members of the communication
//  subgraph (a claim that does not come within claim_timeout is skipped with a warning); select
//  (NbvPlanner::decide on the prepared views and the claims); broadcast the claim; send the
//  goal; wait for arrival and capture.
// The subgraph is the set of robots whose beacons arrive (the relay delivers only in range).
// Beacons and claims are signed going out and verified coming in (~security; team_auth_ros.h).
// A member that beacons but misses a claim (or the round barrier) is treated as absent until
// it claims again: a peer that stopped deciding costs one claim_timeout, not one per round.
//
// Subscribes fusion_status, fused_cloud, octomap, predicted_cloud, state, inbox/claims,
// inbox/beacons (these two, and the beacon timer, on a thread of their own). With
// ~resend_claims the latest claim goes out again with every beacon (lossy links). A capture
// that is taken but never fused (lost while this robot's nodes were down) is asked for again
// after ~recapture_timeout. With ~state_dir the round, the novelty baseline and the stop are
// kept on disk (planner_state.yaml) and a restarted planner resumes there. Publishes goal_view
// (teleport) or goal_path (fly), capture, outbox/claims, outbox/beacons, planner_status, and
// visualization (latched MarkerArray of each round's candidates, chosen view and path, for
// rviz; ~visualization/enabled, ~visualization/arrow_length).
#include <geometry_msgs/PoseStamped.h>
#include <mapnbv_msgs/Beacon.h>
#include <mapnbv_msgs/Claim.h>
#include <mapnbv_msgs/FusionStatus.h>
#include <mapnbv_msgs/OctomapBinary.h>
#include <mapnbv_msgs/PlannerStatus.h>
#include <mapnbv_msgs/RobotState.h>
#include <nav_msgs/Path.h>
#include <nodelet/nodelet.h>
#include <pluginlib/class_list_macros.hpp>
#include <std_msgs/Empty.h>
#include <visualization_msgs/MarkerArray.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <condition_variable>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "mapnbv/common/transforms.h"
#include "mapnbv/mapping/point_cloud_io.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/planning/claim_encoding.h"
#include "mapnbv/planning/communication_graph.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/planning/novelty.h"
#include "mapnbv/planning/subgraph_membership.h"
#include "mapnbv_ros/callback_thread.h"
#include "mapnbv_ros/conversions.h"
#include "mapnbv_ros/planner_messages.h"
#include "mapnbv_ros/robot_state_store.h"
#include "mapnbv_ros/ros_params.h"
#include "mapnbv_ros/team_auth_ros.h"
#include "mapnbv_ros/visualization.h"

namespace mapnbv_ros {

class PlannerNodelet : public nodelet::Nodelet {
 public:
  ~PlannerNodelet() override {
    running_ = false;
    cv_.notify_all();
    beacon_timer_.stop();
    for (auto& s : comm_subs_) s.shutdown();
    comm_.reset();
    if (worker_.joinable()) worker_.join();
  }

 private:
  void onInit() override {
    ros::NodeHandle& nh = getNodeHandle();
    try {
      mapnbv::ConfigReader p = paramReader(getPrivateNodeHandle());
      p.require("robot_id", &robot_id_);
      p.get("world_frame", &world_frame_);
      p.get("motion_mode", &motion_mode_);
      stopping_.read(p);
      p.get("claim_timeout", &claim_timeout_);
      p.get("neighbour_timeout", &neighbour_timeout_);
      p.get("observation_timeout", &observation_timeout_);
      p.get("neighbour_observation_timeout", &neighbour_observation_timeout_);
      p.get("prediction_timeout", &prediction_timeout_);
      p.get("beacon_period", &beacon_period_);
      p.get("resend_claims", &resend_claims_);
      p.get("recapture_timeout", &recapture_timeout_);
      p.get("state_dir", &state_dir_);
      p.get("results_dir", &results_dir_);
      double object_size = 20.0, voxel_size_ratio = 0.01;
      p.get("object_size", &object_size);
      p.get("voxel_size_ratio", &voxel_size_ratio);
      mapnbv::ConfigReader planner = p.child("planner");
      if (!planner.has("voxel_size")) {
        p.checkPositive("object_size", object_size);
        p.checkPositive("voxel_size_ratio", voxel_size_ratio);
      }
      config_ = mapnbv::NbvPlannerConfig::fromConfig(planner);
      config_.object_size = object_size;  // bounds the object's continuation past a cut-off edge
      stopping_.camera_range = mapnbv::CameraModel::fromConfig(config_.camera).maxRange();
      mapnbv::ConfigReader vis = p.child("visualization");
      vis.get("enabled", &visualize_);
      double arrow_length = 0.0;  // 0: 0.15 x the object size
      vis.get("arrow_length", &arrow_length);
      vis.rejectUnknownKeys();
      vis.checkNonNegative("arrow_length", arrow_length);
      arrow_length_ = arrow_length > 0.0 ? arrow_length : 0.15 * object_size;
      if (!planner.has("voxel_size")) {
        config_.voxel_size = voxel_size_ratio * object_size;  // as fusion's default
        config_.visibility.point_spacing = config_.voxel_size;
      }
      planner.rejectUnknownKeys();
      mapnbv::ConfigReader sec = p.child("security");  // read last: the planner's own mistakes first
      p.rejectUnknownKeys();
      p.checkNonNegative("robot_id", robot_id_);
      p.checkOneOf("motion_mode", motion_mode_, {"teleport", "fly"});
      p.checkPositive("claim_timeout", claim_timeout_);
      p.checkPositive("neighbour_timeout", neighbour_timeout_);
      p.checkPositive("observation_timeout", observation_timeout_);
      p.checkPositive("neighbour_observation_timeout", neighbour_observation_timeout_);
      p.checkPositive("prediction_timeout", prediction_timeout_);
      p.checkPositive("beacon_period", beacon_period_);
      p.checkPositive("recapture_timeout", recapture_timeout_);
      const mapnbv::TeamAuthConfig security = mapnbv::TeamAuthConfig::fromConfig(sec);
      // View spaces follow the team: its size is the roster's (candidate_views.h).
      if (!security.roster.empty()) config_.candidates.team_size = static_cast<int>(security.roster.size());
      planner_ = std::make_unique<mapnbv::NbvPlanner>(config_);
      membership_ = std::make_unique<mapnbv::SubgraphMembership>(robot_id_, neighbour_timeout_);
      inbox_ = std::make_unique<TeamInbox>("planner " + std::to_string(robot_id_), robot_id_, security);
      if (!state_dir_.empty()) {
        store_ = std::make_unique<RobotStateStore>(state_dir_ + "/robot_" + std::to_string(robot_id_));
        restoreState();
      }
    } catch (const mapnbv::InputError& e) {
      NODELET_FATAL("planner: %s", e.what());
      throw;
    }
    goal_view_pub_ = nh.advertise<geometry_msgs::PoseStamped>("goal_view", 1);
    goal_path_pub_ = nh.advertise<nav_msgs::Path>("goal_path", 1, true);
    capture_pub_ = nh.advertise<std_msgs::Empty>("capture", 1);
    claim_pub_ = nh.advertise<mapnbv_msgs::Claim>("outbox/claims", 10);
    beacon_pub_ = nh.advertise<mapnbv_msgs::Beacon>("outbox/beacons", 10);
    status_pub_ = nh.advertise<mapnbv_msgs::PlannerStatus>("planner_status", 10, true);
    if (visualize_) viz_pub_ = nh.advertise<visualization_msgs::MarkerArray>("visualization", 1, true);
    subs_.push_back(nh.subscribe<mapnbv_msgs::FusionStatus>("fusion_status", 10, [this](const mapnbv_msgs::FusionStatus::ConstPtr& m) {
      update([&] { fusion_ = *m; have_fusion_ = true; });
    }));
    subs_.push_back(nh.subscribe<sensor_msgs::PointCloud2>("fused_cloud", 2, [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
      update([&] { fused_ = m; });
    }));
    subs_.push_back(nh.subscribe<sensor_msgs::PointCloud2>("predicted_cloud", 2, [this](const sensor_msgs::PointCloud2::ConstPtr& m) {
      update([&] { predicted_ = m; });
    }));
    subs_.push_back(nh.subscribe<mapnbv_msgs::OctomapBinary>("octomap", 2, [this](const mapnbv_msgs::OctomapBinary::ConstPtr& m) {
      update([&] { octomap_ = m; });
    }));
    subs_.push_back(nh.subscribe<mapnbv_msgs::RobotState>("state", 10, [this](const mapnbv_msgs::RobotState::ConstPtr& m) {
      update([&] { state_ = *m; have_state_ = true; });
    }));
    // Beacons and claims, in and out, on a thread of their own: presence must not wait for the
    // sibling nodelets' callbacks (callback_thread.h).
    comm_ = std::make_unique<CallbackThread>(nh);
    ros::NodeHandle& comm = comm_->nodeHandle();
    comm_subs_.push_back(comm.subscribe<mapnbv_msgs::Claim>("inbox/claims", 50, [this](const mapnbv_msgs::Claim::ConstPtr& m) {
      const int k = static_cast<int>(m->robot_id);
      if (k == robot_id_ || !inbox_->accept(*m, m->robot_id, "claims")) return;
      // Only each member's newest round is ever used (newestClaim): one claim per peer is kept.
      update([&] {
        auto& c = claims_[k];
        if (!c || m->round >= c->round) c = m;
        if (membership_->heardClaim(k)) NODELET_INFO("planner %d: robot %d claims again; back in the subgraph", robot_id_, k);
      });
    }));
    comm_subs_.push_back(comm.subscribe<mapnbv_msgs::Beacon>("inbox/beacons", 50, [this](const mapnbv_msgs::Beacon::ConstPtr& m) {
      if (static_cast<int>(m->robot_id) == robot_id_ || !inbox_->accept(*m, m->robot_id, "beacons")) return;
      const mapnbv::NeighbourBeacon b{static_cast<int>(m->round), static_cast<std::int64_t>(m->captures), m->active != 0};
      update([&] { membership_->heardBeacon(static_cast<int>(m->robot_id), b); });
    }));
    beacon_timer_ = comm.createWallTimer(ros::WallDuration(beacon_period_), [this](const ros::WallTimerEvent&) { sendBeacon(); });
    running_ = true;
    worker_ = std::thread([this] { run(); });
    NODELET_INFO("planner for robot %d: %s mode, lambda %.2f, tau %.2f, %s visibility, %s distance, voxel %.3f m",
                 robot_id_, motion_mode_.c_str(), config_.lambda, stopping_.tau, config_.visibility.type.c_str(),
                 config_.distance.c_str(), config_.voxel_size);
  }

  template <typename F>
  void update(F f) {
    {
      std::lock_guard<std::mutex> l(mutex_);
      f();
    }
    cv_.notify_all();
  }

  // Wait (wall clock) until pred() holds under the lock; false on timeout or shutdown.
  template <typename P>
  bool waitFor(std::unique_lock<std::mutex>& l, double timeout, P pred) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point deadline =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout));
    while (running_ && ros::ok() && !pred()) {
      if (Clock::now() >= deadline) return pred();
      // Wake at least every 100 ms to notice shutdown.
      cv_.wait_until(l, std::min(deadline, Clock::now() + std::chrono::milliseconds(100)));
    }
    return running_ && ros::ok() && pred();
  }

  // Captures of robot `id` up to its newest one fused here (gaps from times out of range are
  // not waited for: they are not coming).
  std::int64_t capturesUpToLatest(int id) const {
    return id < static_cast<int>(fusion_.latest_sequence_per_robot.size()) ? fusion_.latest_sequence_per_robot[id] + 1 : 0;
  }

  // Subgraph members this round: self plus robots whose beacons are fresh (sorted by id).
  std::vector<int> subgraph() const { return membership_->members(); }
  bool inRange(int id) const { return membership_->inRange(id); }
  // A member whose beacons stop while we wait for it has left the subgraph: it is not waited
  // for any longer, and the round is planned without it (as if it had gone before the round).
  void dropSilent(std::vector<int>* members) const { membership_->dropSilent(members); }

  void sendBeacon() {
    mapnbv_msgs::Beacon b;
    {
      std::lock_guard<std::mutex> l(mutex_);
      if (!have_state_) return;
      b.header.stamp = ros::Time::now();
      b.header.frame_id = world_frame_;
      b.robot_id = robot_id_;
      b.round = round_;
      b.captures = static_cast<std::uint32_t>(state_.captures);
      b.active = !stopped_;
      b.pose = state_.pose;
    }
    inbox_->sign(&b, "beacons");
    beacon_pub_.publish(b);
    // The latest claim again with every beacon: a lossy link loses copies, not decisions.
    mapnbv_msgs::Claim c;
    {
      std::lock_guard<std::mutex> l(mutex_);
      if (!resend_claims_ || !have_claim_ || stopped_) return;
      c = last_claim_;
    }
    inbox_->sign(&c, "claims");  // a counter of its own: the receivers' replay check passes it
    claim_pub_.publish(c);
  }

  void run() {
    std::unique_lock<std::mutex> l(mutex_);
    // The mission starts once the first capture is fused.
    while (running_ && ros::ok() && !waitFor(l, observation_timeout_, [&] { return have_state_ && have_fusion_ && fusion_.own_observations >= 1; }))
      NODELET_WARN("planner %d: still waiting for the first fused capture", robot_id_);
    // Discovery: hear the beacons of robots in range before the first decision.
    waitFor(l, 2.5 * beacon_period_, [] { return false; });
    if (stopped_) {  // resumed after the stop: nothing left to do but say so
      publishStatus("stopped", subgraph(), {}, {}, fusion_.points_seen, 1.0, nullptr);
      l.unlock();
      sendBeacon();
      return;
    }
    while (running_ && ros::ok()) {
      const std::uint32_t expected = round_ + 1;  // captures so far: the start plus one per round
      auto last_request = std::chrono::steady_clock::now();
      if (!waitFor(l, observation_timeout_, [&] {
            if (state_.captures >= expected && !state_.moving && fusion_.own_observations >= expected && fused_) return true;
            // Taken but not fused (the capture went to nodes that were down), or never taken
            // and the robot is not moving (its goal was lost: sent just before this planner
            // died, or dropped on the way): take it again where the robot is.
            const auto now = std::chrono::steady_clock::now();
            const bool not_fused = state_.captures >= expected && fusion_.own_observations < expected;
            const bool not_taken = state_.captures < expected;
            if (have_state_ && !state_.moving && (not_fused || not_taken) &&
                std::chrono::duration<double>(now - last_request).count() > recapture_timeout_) {
              NODELET_WARN("planner %d: capture %u was %s after %.0f s; capturing again where the robot is", robot_id_,
                           expected, not_fused ? "taken but is not fused" : "not taken and the robot is not moving",
                           recapture_timeout_);
              last_request = now;
              ++timeouts_.recapture;
              capture_pub_.publish(std_msgs::Empty());
            }
            return false;
          })) {
        if (!running_ || !ros::ok()) break;
        ++timeouts_.observation;
        NODELET_WARN("planner %d: capture %u not fused after %.0f s; still waiting", robot_id_, expected, observation_timeout_);
        continue;
      }
      // Observations of this round from the subgraph (Algorithm 1, line 5): each member's
      // capture of round t (its expected-th) is fused; a member that has stopped has taken all
      // it will. A member still flying is waited for up to neighbour_observation_timeout.
      std::vector<int> members = subgraph();
      auto missing = [&](int k) {  // a member in range whose round-t capture is not fused yet
        if (k == robot_id_ || !inRange(k)) return false;
        const mapnbv::NeighbourBeacon& b = *membership_->beacon(k);  // in range: heard
        return capturesUpToLatest(k) < (b.active ? expected : std::min<std::int64_t>(expected, b.captures));
      };
      const bool all_in = waitFor(l, neighbour_observation_timeout_,
                                  [&] { return std::none_of(members.begin(), members.end(), missing); });
      if (!all_in) {
        ++timeouts_.neighbour_observations;
        std::string late;
        for (int k : members)
          if (missing(k)) late += (late.empty() ? "" : ", ") + std::to_string(k);
        NODELET_WARN("planner %d: round %u observations of robot(s) %s did not arrive within %.1f s", robot_id_, round_,
                     late.c_str(), neighbour_observation_timeout_);
      }
      dropSilent(&members);
      const std::size_t points_now = fusion_.points_seen;
      const double novelty = stopping_.novelty(points_before_, points_now);
      double extent = 0.0;  // of the subgraph's cloud, for a tau that follows the view's share
      if (round_ > 0 && stopping_.tau_follows_view_share && fused_) {
        try {
          extent = mapnbv::largestExtent(fromPointCloud2(*fused_, "fused_cloud"));
        } catch (const mapnbv::InputError& e) {  // the round's planning reports it; here tau stays as given
          NODELET_WARN("planner %d: %s; the novelty stop uses tau as given", robot_id_, e.what());
        }
      }
      if (round_ > 0 && stopping_.shouldStop(points_before_, points_now, static_cast<int>(round_), extent)) {
        stopped_ = true;
        saveState();
        saveFinalModel();
        publishStatus("stopped", members, {}, {}, points_now, novelty, nullptr);
        NODELET_INFO("planner %d: stopped at round %u (novelty %.3f > tau %.4f, %zu points)", robot_id_, round_, novelty,
                     stopping_.effectiveTau(extent), points_now);
        break;
      }
      points_before_ = points_now;
      // The fused cloud of exactly this fusion state, and its prediction (fusion stamps each
      // state uniquely; the prediction carries the stamp of the cloud it came from).
      const ros::Time fused_stamp = fusion_.header.stamp;
      const bool need_octomap = config_.distance == "path";
      if (!waitFor(l, prediction_timeout_, [&] {
            return fused_ && fused_->header.stamp == fused_stamp && predicted_ && predicted_->header.stamp == fused_stamp &&
                   (!need_octomap || (octomap_ && octomap_->header.stamp == fused_stamp));
          })) {
        ++timeouts_.prediction;
        NODELET_WARN("planner %d: no prediction for the fused cloud after %.0f s: planning on the observation", robot_id_,
                     prediction_timeout_);
      }
      // Prepare the decision on copies of this fusion state, without holding the lock: the
      // visibility of every candidate view needs no claims, so it runs while the lower IDs decide
      // (nbv_planner.h); only the selection waits for their claims.
      const auto observed_msg = fused_;
      const auto predicted_msg = predicted_ && predicted_->header.stamp == fused_->header.stamp ? predicted_ : fused_;
      const auto octomap_msg = octomap_;
      mapnbv::Transform pose;
      try {
        pose = fromPose(state_.pose, "state.pose");
      } catch (const mapnbv::InputError& e) {
        NODELET_ERROR("planner %d: %s; waiting for a valid pose", robot_id_, e.what());
        continue;
      }
      // Lower IDs that will claim first: the fallback is then prepared while waiting for them.
      const bool claims_expected = !membership_->activeNeighbours(members, true).empty();
      l.unlock();
      bool ok = true;
      std::unique_ptr<mapnbv::SceneOccupancy> occupancy;  // outlives `prepared`, which points to it
      mapnbv::PreparedDecision prepared;
      try {
        const mapnbv::PointCloud observed = fromPointCloud2(*observed_msg, "fused_cloud");
        const mapnbv::PointCloud predicted = fromPointCloud2(*predicted_msg, "predicted_cloud");
        // The OctoMap serves the paths and keeps candidate views out of obstacles.
        if (config_.distance == "path" && !octomap_msg) throw mapnbv::InputError("octomap", "no OctoMap received yet");
        if (octomap_msg)
          occupancy = mapnbv::SceneOccupancy::fromBinary(std::string(octomap_msg->data.begin(), octomap_msg->data.end()),
                                                         octomap_msg->resolution);
        if (config_.refute_unseen && !looked_.empty()) {  // as the batch strategies (sequential_greedy.cc)
          auto next = refuted_ ? std::make_shared<mapnbv::VoxelKeySet>(*refuted_) : std::make_shared<mapnbv::VoxelKeySet>();
          const mapnbv::VoxelKeySet unseen = planner_->unseenAfterLooking(looked_, observed);
          next->insert(unseen.begin(), unseen.end());
          refuted_ = std::move(next);
          looked_.clear();
        }
        prepared = planner_->prepare(pose, observed, predicted, occupancy.get(), claims_expected, refuted_);
      } catch (const mapnbv::InputError& e) {
        NODELET_ERROR("planner %d: cannot plan round %d: %s; holding position", robot_id_, static_cast<int>(round_),
                      e.what());
        ok = false;
      }
      l.lock();
      // Claims of the lower-ID, still active members for this round.
      std::vector<int> lower = membership_->activeNeighbours(members, true);
      // In a subgraph that formed from robots at different rounds, a neighbour's decision for
      // this round or a later one is its current intention: use its newest such claim.
      const int round = static_cast<int>(round_);
      auto newestClaim = [&](int k) -> mapnbv_msgs::Claim::ConstPtr {
        auto it = claims_.find(k);
        return it != claims_.end() && static_cast<int>(it->second->round) >= round ? it->second : nullptr;
      };
      auto undecided = [&](int k) { return inRange(k) && !newestClaim(k); };  // in range, no claim for this round yet
      const auto wait_start = std::chrono::steady_clock::now();
      waitFor(l, claim_timeout_, [&] { return std::none_of(lower.begin(), lower.end(), undecided); });
      claim_wait_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wait_start).count();
      // Gone silent while we waited, and no claim: out of the subgraph, not a missed claim.
      lower.erase(std::remove_if(lower.begin(), lower.end(),
                                 [&](int k) { return !inRange(k) && !newestClaim(k); }),
                  lower.end());
      members.erase(std::remove_if(members.begin(), members.end(),
                                   [&](int k) { return k < robot_id_ && !inRange(k) && !newestClaim(k); }),
                    members.end());
      std::vector<mapnbv::Claim> claims;
      std::vector<std::uint32_t> used, missed;
      for (int k : lower) {
        const mapnbv_msgs::Claim::ConstPtr claim = newestClaim(k);
        if (!claim) {
          missed.push_back(k);
          ++timeouts_.claims;
          membership_->markAbsent(k);
          NODELET_WARN("planner %d: no claim of robot %d for round >= %d within %.1f s; skipped, and not waited for "
                       "again until it claims", robot_id_, k, round, claim_timeout_);
          continue;
        }
        used.push_back(k);
        mapnbv::Claim c;
        c.robot_id = k;
        c.round = round;
        for (auto v : claim->voxels) c.voxels.push_back(mapnbv::unpackVoxelKey(v));
        claims.push_back(std::move(c));
      }
      // Complete the decision with the claims, without holding the lock.
      l.unlock();
      mapnbv::NbvDecision decision;
      if (ok) {
        try {
          decision = planner_->decide(prepared, claims);
          timeouts_.path += decision.path_timeouts;
        } catch (const mapnbv::InputError& e) {
          NODELET_ERROR("planner %d: cannot plan round %d: %s; holding position", robot_id_, round, e.what());
          ok = false;
        }
      }
      publishMarkers(ok ? decision : mapnbv::NbvDecision{}, pose.translation(), round);
      l.lock();
      const bool chosen = ok && decision.status == mapnbv::NbvDecision::Status::kChosen;
      if (config_.refute_unseen) looked_ = chosen ? decision.chosen().new_voxels : std::vector<mapnbv::VoxelKey>{};
      broadcastClaim(round, chosen ? &decision : nullptr);
      publishStatus(!ok ? "error"
                        : decision.status == mapnbv::NbvDecision::Status::kChosen      ? "chosen"
                          : decision.status == mapnbv::NbvDecision::Status::kNoGain ? "no_gain"
                                                                                    : "no_feasible_candidate",
                    members, used, missed, points_now, novelty, ok ? &decision : nullptr);
      NODELET_INFO("planner %d round %d: %s", robot_id_, round, ok ? decision.describe().c_str() : "error");
      // Round barrier: move only once the higher-ID members have decided this round too, so
      // none of them plans on an observation from our next round (synchronous rounds, as in
      // the paper; it costs no simulated time, and at most claim_timeout of wall time).
      const std::vector<int> higher = membership_->activeNeighbours(members, false);
      if (!waitFor(l, claim_timeout_, [&] { return std::none_of(higher.begin(), higher.end(), undecided); }) &&
          running_ && ros::ok()) {
        ++timeouts_.barrier;
        std::string late;
        for (int k : higher)
          if (undecided(k)) {
            membership_->markAbsent(k);
            late += (late.empty() ? "" : ", ") + std::to_string(k);
          }
        NODELET_WARN("planner %d: robot(s) %s did not decide round %d within %.1f s; moving on, and not waiting for "
                     "them again until they claim", robot_id_, late.c_str(), round, claim_timeout_);
      }
      ++round_;
      saveState();
      if (chosen) sendGoal(decision.chosen());
      else capture_pub_.publish(std_msgs::Empty());  // hold: capture again where we are
    }
    // Tell the subgraph we are done.
    l.unlock();
    sendBeacon();
  }

  void saveState() {
    if (!store_) return;
    try {
      store_->saveText("planner_state.yaml", "round: " + std::to_string(round_) + "\npoints_before: " +
                                                 std::to_string(points_before_) + "\nstopped: " + (stopped_ ? "true" : "false") + "\n");
    } catch (const mapnbv::InputError& e) {
      NODELET_ERROR_THROTTLE(10.0, "planner %d: %s; a restart would begin again at round 0", robot_id_, e.what());
    }
  }

  void restoreState() {
    const std::string path = store_->dir() + "/planner_state.yaml";
    if (store_->loadText("planner_state.yaml").empty()) return;
    mapnbv::ConfigReader r = mapnbv::ConfigReader::fromFile(path);
    int round = 0, points_before = 0;
    r.require("round", &round);
    r.require("points_before", &points_before);
    r.require("stopped", &stopped_);
    r.rejectUnknownKeys();
    r.checkRange("round", round, 0, 1000000);
    r.checkNonNegative("points_before", points_before);
    round_ = static_cast<std::uint32_t>(round);
    points_before_ = static_cast<std::size_t>(points_before);
    NODELET_INFO("planner %d: resumed from %s at round %u%s", robot_id_, path.c_str(), round_, stopped_ ? " (stopped)" : "");
  }

  // Paper line 14: the robot's final model (its fused cloud holds its subgraph's observations);
  // the union over robots is the team's (mission monitor: reconstruction.ply).
  void saveFinalModel() {
    if (results_dir_.empty() || !fused_) return;
    try {
      std::filesystem::create_directories(results_dir_);
      const std::string path = results_dir_ + "/robot_" + std::to_string(robot_id_) + "_final.ply";
      mapnbv::writePly(path, fromPointCloud2(*fused_, "fused_cloud"));
      NODELET_INFO("planner %d: final model saved to %s", robot_id_, path.c_str());
    } catch (const std::exception& e) {
      NODELET_ERROR("planner %d: cannot save the final model: %s", robot_id_, e.what());
    }
  }

  // rviz: this round's candidates (coloured by gain), chosen view and path (visualization.h).
  void publishMarkers(const mapnbv::NbvDecision& d, const Eigen::Vector3d& start, int round) {
    if (!visualize_) return;
    viz::PlanMarkerOptions o;
    o.frame = world_frame_;
    o.robot_id = robot_id_;
    o.round = round;
    o.arrow_length = arrow_length_;
    o.camera_pitch = config_.camera_pitch;
    viz_pub_.publish(viz::planMarkers(d, start, o, ros::Time::now()));
  }

  void broadcastClaim(int round, const mapnbv::NbvDecision* d) {
    mapnbv_msgs::Claim c = claimMessage(robot_id_, round, config_.voxel_size, world_frame_, ros::Time::now(), d, state_.pose);
    last_claim_ = c;
    have_claim_ = true;
    inbox_->sign(&c, "claims");
    claim_pub_.publish(c);
  }

  void publishStatus(const std::string& status, const std::vector<int>& members, const std::vector<std::uint32_t>& used,
                     const std::vector<std::uint32_t>& missed, std::size_t points, double novelty,
                     const mapnbv::NbvDecision* d) {
    mapnbv_msgs::PlannerStatus s;
    s.header.stamp = ros::Time::now();
    s.robot_id = robot_id_;
    s.round = round_;
    s.status = status;
    s.subgraph.assign(members.begin(), members.end());
    s.claims_used = used;
    s.claims_missed = missed;
    s.points_seen = static_cast<std::uint32_t>(points);
    s.novelty = novelty;
    s.view_index = -1;
    s.timeouts_observation = timeouts_.observation;
    s.timeouts_neighbour_observations = timeouts_.neighbour_observations;
    s.timeouts_prediction = timeouts_.prediction;
    s.timeouts_claims = timeouts_.claims;
    s.timeouts_barrier = timeouts_.barrier;
    s.timeouts_path = timeouts_.path;
    s.timeouts_recapture = timeouts_.recapture;
    s.inbox = inbox_->counts();
    s.absent.assign(membership_->absent().begin(), membership_->absent().end());
    if (d) {
      fillDecision(*d, &s);
      s.claim_wait_ms = claim_wait_ms_;
    }
    status_pub_.publish(s);
  }

  void sendGoal(const mapnbv::CandidateEvaluation& e) {
    const mapnbv::Transform goal = e.view.pose();
    if (motion_mode_ == "teleport") {
      geometry_msgs::PoseStamped g;
      g.header.frame_id = world_frame_;
      g.header.stamp = ros::Time::now();
      g.pose = toPose(goal);
      goal_view_pub_.publish(g);
      return;
    }
    const nav_msgs::Path path = flightPath(e, world_frame_, ros::Time::now());
    if (path.poses.empty()) {
      capture_pub_.publish(std_msgs::Empty());
      return;
    }
    goal_path_pub_.publish(path);
  }

  int robot_id_ = 0;
  std::string world_frame_ = "world", motion_mode_ = "fly", results_dir_;
  double claim_timeout_ = 5.0, neighbour_timeout_ = 3.0, observation_timeout_ = 30.0,
         neighbour_observation_timeout_ = 5.0, prediction_timeout_ = 10.0,
         beacon_period_ = 0.5;
  bool visualize_ = true;
  double arrow_length_ = 2.0;
  mapnbv::StoppingRule stopping_;
  mapnbv::NbvPlannerConfig config_;
  std::unique_ptr<mapnbv::NbvPlanner> planner_;
  ros::Publisher goal_view_pub_, goal_path_pub_, capture_pub_, claim_pub_, beacon_pub_, status_pub_, viz_pub_;
  std::vector<ros::Subscriber> subs_;
  std::unique_ptr<CallbackThread> comm_;  // beacons and claims (before what is made on it)
  std::vector<ros::Subscriber> comm_subs_;
  ros::WallTimer beacon_timer_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::thread worker_;
  std::atomic<bool> running_{false};
  // Guarded by mutex_:
  mapnbv_msgs::FusionStatus fusion_;
  mapnbv_msgs::RobotState state_;
  bool have_fusion_ = false, have_state_ = false, stopped_ = false;
  bool resend_claims_ = true, have_claim_ = false;
  double recapture_timeout_ = 10.0;
  std::string state_dir_;
  std::unique_ptr<RobotStateStore> store_;
  std::size_t points_before_ = 0;  // |S_{t-1}| for the novelty of the next round
  // refute_unseen (worker thread only; a restart begins again with none refuted):
  std::vector<mapnbv::VoxelKey> looked_;                 // what the last chosen view was to see
  std::shared_ptr<const mapnbv::VoxelKeySet> refuted_;  // predicted voxels refuted by looking
  mapnbv_msgs::Claim last_claim_;
  std::uint32_t round_ = 0;
  double claim_wait_ms_ = 0.0;  // this round's wait for the lower IDs' claims
  struct {  // wall-clock waits that ran out (planner_status reports them)
    std::uint32_t observation = 0, neighbour_observations = 0, prediction = 0, claims = 0, barrier = 0, path = 0,
                  recapture = 0;
  } timeouts_;
  sensor_msgs::PointCloud2::ConstPtr fused_, predicted_;
  mapnbv_msgs::OctomapBinary::ConstPtr octomap_;
  std::map<int, mapnbv_msgs::Claim::ConstPtr> claims_;  // each member's newest claim
  std::unique_ptr<TeamInbox> inbox_;
  std::unique_ptr<mapnbv::SubgraphMembership> membership_;  // beacons heard, absences
};

}  // namespace mapnbv_ros

PLUGINLIB_EXPORT_CLASS(mapnbv_ros::PlannerNodelet, nodelet::Nodelet)
