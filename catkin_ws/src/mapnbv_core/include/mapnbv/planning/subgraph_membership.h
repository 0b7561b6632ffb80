#pragma once
// Who is in a decentralized robot's communication subgraph, from what it hears (paper Section
// IV-B without a central view of the positions): a robot whose newest beacon is at most
// `neighbour_timeout` old is in range (the relay delivers only in range); one that beacons but
// missed a claim or the round barrier is absent, out of the subgraph until it claims again, so
// a peer that stopped deciding costs one claim_timeout, not one per round. ROS-free: the
// planner nodelet feeds it beacons and claims as they arrive, and holds its own lock.
#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <vector>

namespace mapnbv {

// What a beacon says about its sender.
struct NeighbourBeacon {
  int round = 0;
  std::int64_t captures = 0;  // captures taken so far
  bool active = true;         // false: its mission has ended (it decides no more rounds)
};

class SubgraphMembership {
 public:
  using Clock = std::chrono::steady_clock;

  SubgraphMembership(int self, double neighbour_timeout);

  void heardBeacon(int id, const NeighbourBeacon& beacon, Clock::time_point at = Clock::now());
  // A claim from `id`: an absent robot is back. True when it was absent.
  bool heardClaim(int id);
  // Missed a claim or the barrier: out until it claims again.
  void markAbsent(int id);

  // Self always; another robot when heard within the timeout and not absent.
  bool inRange(int id, Clock::time_point now = Clock::now()) const;
  // Self plus the robots in range, ascending id.
  std::vector<int> members(Clock::time_point now = Clock::now()) const;
  // Removes the robots no longer in range (gone silent while we waited).
  void dropSilent(std::vector<int>* members, Clock::time_point now = Clock::now()) const;
  // Of `members`, those below (lower = true) or above self whose last beacon says they still
  // decide rounds: the claims to wait for, and the round barrier.
  std::vector<int> activeNeighbours(const std::vector<int>& members, bool lower) const;
  // The newest beacon of `id`; null when none was heard.
  const NeighbourBeacon* beacon(int id) const;
  const std::set<int>& absent() const { return absent_; }

 private:
  struct Heard {
    NeighbourBeacon beacon;
    Clock::time_point at;
  };
  int self_;
  Clock::duration timeout_;
  std::map<int, Heard> heard_;
  std::set<int> absent_;
};

}  // namespace mapnbv
