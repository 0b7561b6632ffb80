#pragma once
// Authenticity of team messages on the radio (ROS 1 has none): every message a robot sends to
// its communication subgraph carries an HMAC-SHA256 (OpenSSL libcrypto) under a team key, over
// the message's bytes, which include the sender's ID and a counter that only goes up. Inboxes
// verify, drop and count what is unsigned, forged (wrong key or changed bytes), replayed (a
// counter already seen), from an ID outside the roster, or beyond a peer's rate and storage
// limits. It gives integrity and authenticity, not confidentiality, and no protection against
// a compromised robot that holds the key (README: threat model).
//
// ROS-free: the adapters (mapnbv_ros/team_auth_ros.h) serialize ROS messages and call these.
#include <array>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "mapnbv/common/config_reader.h"

namespace mapnbv {

constexpr std::size_t kTeamKeyBytes = 32;
constexpr std::size_t kMacBytes = 32;
using Mac = std::array<std::uint8_t, kMacBytes>;

struct TeamKey {
  std::uint32_t id = 0;
  std::array<std::uint8_t, kTeamKeyBytes> bytes{};
};

// The team key file: one key per line, "<key id> <64 hex digits>", '#' comments. The first
// key signs; every key listed verifies (two during a key change: new one first, old second).
// The file must be a regular file that neither group nor others can read.
class TeamKeyring {
 public:
  static TeamKeyring load(const std::string& path);
  // Creates `path` with one random key (mode 0600, atomically: concurrent creators agree on
  // one file) if it does not exist, then loads it. For simulation; real teams provision keys.
  static TeamKeyring loadOrCreate(const std::string& path);
  // A new random key in front of the file's first one (the old one stays to verify): the key
  // change procedure, `mapnbv_team_key rotate`. Drops keys beyond the newest two.
  static void rotate(const std::string& path);
  static TeamKey randomKey(std::uint32_t id);
  static std::string format(const std::vector<TeamKey>& keys);

  const TeamKey& signingKey() const { return keys_.front(); }
  const TeamKey* find(std::uint32_t id) const;
  const std::vector<TeamKey>& keys() const { return keys_; }
  const std::string& path() const { return path_; }

 private:
  std::vector<TeamKey> keys_;
  std::string path_;
};

// HMAC-SHA256 over a channel name (domain separation: a claim cannot pass as a beacon) and the
// message bytes.
Mac computeMac(const TeamKey& key, const std::string& channel, const std::uint8_t* data, std::size_t size);
bool macEquals(const std::uint8_t* a, const std::uint8_t* b, std::size_t size);  // constant time

// Anti-replay for one sender and channel: the highest counter seen and a 64-counter window
// below it (as IPsec): a reordered message inside the window passes once, an old one never.
class ReplayWindow {
 public:
  // True (and remembered) if `counter` was not seen and is not older than the window.
  bool accept(std::uint64_t counter);
  std::uint64_t highest() const { return highest_; }

 private:
  std::uint64_t highest_ = 0;
  std::uint64_t seen_ = 0;  // bit k: highest_ - k was seen
  bool any_ = false;
};

// Per-peer token bucket (messages and bytes per second, bursts up to `burst_seconds` of rate).
class PeerRateLimiter {
 public:
  PeerRateLimiter() = default;
  PeerRateLimiter(double messages_per_s, double bytes_per_s, double burst_seconds);
  // True if a message of `bytes` at time `now_s` is within the limits (and spends them).
  bool admit(double now_s, std::size_t bytes);

 private:
  double rate_msgs_ = 0, rate_bytes_ = 0, cap_msgs_ = 0, cap_bytes_ = 0;
  double msgs_ = 0, bytes_ = 0, last_ = -1;
};

struct TeamAuthConfig {
  bool require_signatures = true;  // false: unsigned messages pass (counted), for old robots
  std::string key_file;            // empty: no key (then require_signatures must be false)
  bool create_key = false;         // simulation: create key_file if missing
  std::vector<int> roster;         // team members' IDs; empty: anyone
  double max_messages_per_s = 20.0, max_bytes_per_s = 20e6, burst_seconds = 5.0;  // per peer
  int max_observations_per_peer = 200;  // the first ones are kept, later ones dropped
  static TeamAuthConfig fromConfig(ConfigReader& reader);
};

// What an inbox did with the messages it got (per nodelet, all channels).
struct InboxCounts {
  std::uint64_t accepted = 0, accepted_unsigned = 0;  // the second: with require_signatures false
  std::uint64_t unsigned_ = 0, forged = 0, replayed = 0, not_in_roster = 0, over_rate = 0, over_cap = 0;
  std::uint64_t dropped() const { return unsigned_ + forged + replayed + not_in_roster + over_rate + over_cap; }
};

enum class Verdict { kAccepted, kUnsigned, kForged, kReplayed, kNotInRoster };
const char* verdictName(Verdict v);

// The fields a signed message carries besides its payload (mapnbv_msgs/Auth).
struct AuthFields {
  std::uint32_t key_id = 0;
  std::uint64_t counter = 0;
  std::vector<std::uint8_t> mac;  // empty: unsigned
};

class TeamAuth {
 public:
  explicit TeamAuth(const TeamAuthConfig& config);

  const TeamAuthConfig& config() const { return config_; }
  bool canSign() const { return !keyring_.keys().empty(); }

  // The next counter for this robot's messages: above every earlier one, also across restarts
  // (it starts from the wall clock in microseconds).
  std::uint64_t nextCounter();
  // `signed_bytes`: the message serialized with an empty MAC.
  Mac sign(const std::string& channel, const std::vector<std::uint8_t>& signed_bytes) const;
  std::uint32_t signingKeyId() const { return keyring_.signingKey().id; }

  // Checks roster, signature and counter of a message from `sender` on `channel`, and counts
  // the verdict. `signed_bytes` is the message serialized with an empty MAC.
  Verdict verify(int sender, const std::string& channel, const AuthFields& auth,
                 const std::vector<std::uint8_t>& signed_bytes);
  bool inRoster(int id) const { return roster_.empty() || roster_.count(id) > 0; }

  // Resource limits of an authentic peer, counted as over_rate / over_cap when refused.
  bool admitRate(int sender, double now_s, std::size_t bytes);
  bool admitObservation(int sender);  // the first max_observations_per_peer are kept

  const InboxCounts& counts() const { return counts_; }
  InboxCounts& counts() { return counts_; }

 private:
  TeamAuthConfig config_;
  TeamKeyring keyring_;
  std::set<int> roster_;
  std::uint64_t last_counter_ = 0;
  std::map<std::pair<int, std::string>, ReplayWindow> windows_;
  std::map<int, PeerRateLimiter> rates_;
  std::map<int, int> observations_;
  InboxCounts counts_;
};

}  // namespace mapnbv
