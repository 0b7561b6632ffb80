#pragma once
// Signed team messages for ROS (core: mapnbv/security/team_auth.h). A message's `auth` field is
// its last, so its serialization with an empty MAC is the serialized message minus the MAC's
// bytes with a zero length: what is signed is exactly what travels, through the simulation
// relay or a radio bridge that carries the bytes, except header.seq (the first 4 bytes of every
// team message), which each ROS publisher on the way rewrites: it counts as 0.
//   TeamInbox inbox(nodelet_name, robot_id, config);   // from the nodelet's ~security parameters
//   inbox.sign(&msg, "claims");                        // before every publish (re-sends too)
//   if (!inbox.accept(*msg, msg->robot_id, "claims")) return;   // in the inbox callback
#include <mapnbv_msgs/InboxCounts.h>
#include <ros/ros.h>
#include <std_msgs/Header.h>

#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "mapnbv/security/team_auth.h"

namespace mapnbv_ros {

// The serialization of `m` with an empty MAC (m.auth is the last field) and header.seq 0.
template <typename M>
std::vector<std::uint8_t> signedBytes(const M& m) {
  static_assert(std::is_same<std::decay_t<decltype(m.header)>, std_msgs::Header>::value, "team messages start with a Header");
  const std::uint32_t mac_len = static_cast<std::uint32_t>(m.auth.mac.size());
  const std::uint32_t n = ros::serialization::serializationLength(m);
  std::vector<std::uint8_t> buf(n);
  ros::serialization::OStream out(buf.data(), n);
  ros::serialization::serialize(out, m);
  buf.resize(n - mac_len);
  std::fill(buf.end() - 4, buf.end(), 0);  // the MAC's uint32 length: 0
  std::fill(buf.begin(), buf.begin() + 4, 0);  // header.seq: rewritten by every publisher
  return buf;
}

class TeamInbox {
 public:
  // `where` names the nodelet in logs ("planner 1").
  TeamInbox(std::string where, int robot_id, const mapnbv::TeamAuthConfig& config)
      : where_(std::move(where)), robot_id_(robot_id), auth_(config) {
    if (!auth_.canSign())
      ROS_WARN("%s: no team key (security.key_file empty): team messages go out unsigned", where_.c_str());
    if (!auth_.config().roster.empty() && !auth_.inRoster(robot_id))
      ROS_WARN("%s: robot %d is not in security.roster: its team will drop its messages", where_.c_str(), robot_id);
  }

  template <typename M>
  void sign(M* m, const std::string& channel) {
    std::lock_guard<std::mutex> l(mutex_);
    m->auth.mac.clear();
    if (!auth_.canSign()) return;
    m->auth.key_id = auth_.signingKeyId();
    m->auth.counter = auth_.nextCounter();
    const mapnbv::Mac mac = auth_.sign(channel, signedBytes(*m));
    m->auth.mac.assign(mac.begin(), mac.end());
  }

  // True if `m` may be used: in the roster, authentic, fresh, and within the sender's rate.
  template <typename M>
  bool accept(const M& m, std::uint32_t sender, const std::string& channel) {
    mapnbv::AuthFields f;
    f.key_id = m.auth.key_id;
    f.counter = m.auth.counter;
    f.mac = m.auth.mac;
    const std::vector<std::uint8_t> bytes = signedBytes(m);  // before the lock: the costly part
    std::lock_guard<std::mutex> l(mutex_);
    const mapnbv::Verdict v = auth_.verify(static_cast<int>(sender), channel, f, bytes);
    if (v != mapnbv::Verdict::kAccepted) {
      ROS_WARN_THROTTLE(5.0, "%s: dropped a %s message claiming to be from robot %u: %s (%s)", where_.c_str(),
                        channel.c_str(), sender, mapnbv::verdictName(v), summary().c_str());
      return false;
    }
    if (!auth_.admitRate(static_cast<int>(sender), ros::WallTime::now().toSec(), bytes.size())) {
      ROS_WARN_THROTTLE(5.0, "%s: robot %u sends %s beyond its rate limit (security.max_messages_per_s, "
                        "max_bytes_per_s); dropped (%s)", where_.c_str(), sender, channel.c_str(), summary().c_str());
      return false;
    }
    return true;
  }

  // The first max_observations_per_peer new observations of each peer are kept.
  bool admitObservation(std::uint32_t sender) {
    std::lock_guard<std::mutex> l(mutex_);
    if (auth_.admitObservation(static_cast<int>(sender))) return true;
    ROS_WARN_THROTTLE(10.0, "%s: robot %u has sent more than %d observations (security.max_observations_per_peer); "
                      "later ones are dropped", where_.c_str(), sender, auth_.config().max_observations_per_peer);
    return false;
  }

  bool inRoster(int id) const { return auth_.inRoster(id); }

  mapnbv_msgs::InboxCounts counts() {
    std::lock_guard<std::mutex> l(mutex_);
    const mapnbv::InboxCounts& c = auth_.counts();
    mapnbv_msgs::InboxCounts m;
    m.accepted = c.accepted;
    m.accepted_unsigned = c.accepted_unsigned;
    m.dropped_unsigned = c.unsigned_;
    m.dropped_forged = c.forged;
    m.dropped_replayed = c.replayed;
    m.dropped_not_in_roster = c.not_in_roster;
    m.dropped_over_rate = c.over_rate;
    m.dropped_over_cap = c.over_cap;
    return m;
  }

 private:
  std::string summary() const {  // lock held
    const mapnbv::InboxCounts& c = auth_.counts();
    char s[256];
    std::snprintf(s, sizeof s, "so far: %llu unsigned, %llu forged, %llu replayed, %llu outside the roster, %llu over rate",
                  static_cast<unsigned long long>(c.unsigned_), static_cast<unsigned long long>(c.forged),
                  static_cast<unsigned long long>(c.replayed), static_cast<unsigned long long>(c.not_in_roster),
                  static_cast<unsigned long long>(c.over_rate));
    return s;
  }

  std::string where_;
  int robot_id_;
  std::mutex mutex_;
  mapnbv::TeamAuth auth_;
};

}  // namespace mapnbv_ros
