// Signed team messages through real ROS serialization (team_auth_ros.h): what a receiver
// deserializes verifies even though publishers rewrite header.seq on the way; changed bytes,
// another key, a replay and IDs outside the roster do not.
#include <gtest/gtest.h>
#include <mapnbv_msgs/Claim.h>
#include <mapnbv_msgs/Observation.h>

#include <filesystem>

#include "mapnbv_ros/team_auth_ros.h"

namespace {
// The throttled drop logs read ros::Time; no node is needed.
const bool kTimeReady = [] {
  ros::Time::init();
  return true;
}();

std::string tempKey(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("mapnbv_auth_ros_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

mapnbv::TeamAuthConfig config(const std::string& key, std::vector<int> roster = {0, 1}) {
  mapnbv::TeamAuthConfig c;
  c.key_file = key;
  c.create_key = true;
  c.roster = roster;
  return c;
}

template <typename M>
M transmit(const M& m, std::uint32_t seq) {  // serialize, as a publisher does (new seq), deserialize
  M copy = m;
  copy.header.seq = seq;
  const std::uint32_t n = ros::serialization::serializationLength(copy);
  std::vector<std::uint8_t> buf(n);
  ros::serialization::OStream out(buf.data(), n);
  ros::serialization::serialize(out, copy);
  M back;
  ros::serialization::IStream in(buf.data(), n);
  ros::serialization::deserialize(in, back);
  return back;
}

mapnbv_msgs::Claim claim() {
  mapnbv_msgs::Claim c;
  c.header.frame_id = "world";
  c.robot_id = 0;
  c.round = 3;
  c.voxels = {1, 2, 3, 4};
  c.gain = 4;
  return c;
}
}  // namespace

TEST(TeamAuthRos, SignedClaimVerifiesAfterTransitAndOnlyOnce) {
  const std::string key = tempKey("team.key");
  mapnbv_ros::TeamInbox sender("sender", 0, config(key)), receiver("receiver", 1, config(key));
  mapnbv_msgs::Claim c = claim();
  sender.sign(&c, "claims");
  ASSERT_EQ(c.auth.mac.size(), mapnbv::kMacBytes);
  const mapnbv_msgs::Claim got = transmit(c, 77);
  EXPECT_TRUE(receiver.accept(got, got.robot_id, "claims"));
  EXPECT_FALSE(receiver.accept(transmit(c, 78), 0, "claims"));  // a replay
  EXPECT_EQ(receiver.counts().accepted, 1u);
  EXPECT_EQ(receiver.counts().dropped_replayed, 1u);
}

TEST(TeamAuthRos, ChangedBytesOtherKeysUnsignedAndStrangersAreDropped) {
  const std::string key = tempKey("team.key");
  mapnbv_ros::TeamInbox sender("sender", 0, config(key)), receiver("receiver", 1, config(key));
  mapnbv_ros::TeamInbox stranger("stranger", 0, config(tempKey("other.key")));
  mapnbv_msgs::Claim c = claim();
  sender.sign(&c, "claims");
  mapnbv_msgs::Claim changed = c;
  changed.voxels[2] = 99;  // a claim that takes other voxels
  EXPECT_FALSE(receiver.accept(transmit(changed, 1), 0, "claims"));
  mapnbv_msgs::Claim other_sender = c;
  other_sender.robot_id = 1;  // the same signature under another robot's name
  EXPECT_FALSE(receiver.accept(transmit(other_sender, 1), 1, "claims"));
  mapnbv_msgs::Claim forged = claim();
  stranger.sign(&forged, "claims");
  EXPECT_FALSE(receiver.accept(transmit(forged, 1), 0, "claims"));
  EXPECT_FALSE(receiver.accept(transmit(claim(), 1), 0, "claims"));  // unsigned
  mapnbv_msgs::Claim outsider = claim();
  outsider.robot_id = 9;
  sender.sign(&outsider, "claims");
  EXPECT_FALSE(receiver.accept(transmit(outsider, 1), 9, "claims"));
  const mapnbv_msgs::InboxCounts n = receiver.counts();
  EXPECT_EQ(n.accepted, 0u);
  EXPECT_EQ(n.dropped_forged, 3u);
  EXPECT_EQ(n.dropped_unsigned, 1u);
  EXPECT_EQ(n.dropped_not_in_roster, 1u);
}

TEST(TeamAuthRos, ObservationsOverTheRateAreDropped) {
  const std::string key = tempKey("team.key");
  mapnbv::TeamAuthConfig c = config(key);
  c.max_messages_per_s = 2.0;
  c.burst_seconds = 1.0;
  mapnbv_ros::TeamInbox sender("sender", 0, c), receiver("receiver", 1, c);
  int accepted = 0;
  for (int i = 0; i < 50; ++i) {
    mapnbv_msgs::Observation o;
    o.robot_id = 0;
    o.sequence = static_cast<std::uint64_t>(i);
    sender.sign(&o, "observations");
    accepted += receiver.accept(transmit(o, i), 0, "observations");
  }
  EXPECT_GE(accepted, 2);  // the burst, plus what the rate refilled while the loop ran
  EXPECT_LT(accepted, 10);
  EXPECT_EQ(receiver.counts().dropped_over_rate, static_cast<std::uint64_t>(50 - accepted));
}
