#pragma once
// Communication subgraphs (paper Section IV-B): robots within `range` of each other are linked;
// with multi-hop communication each connected component is one subgraph, inside which robots
// share observations and decide in ID order. A robot alone forms its own subgraph (Pred-NBV).
#include <vector>

#include "mapnbv/common/types.h"

namespace mapnbv {

// Components of the range graph, each sorted by robot id, ordered by their lowest id.
// range <= 0 or +inf: everyone is connected.
std::vector<std::vector<int>> communicationSubgraphs(const std::vector<Eigen::Vector3d>& positions, double range);

// A scheduled communication fault: while start <= t < end (seconds), robots talk only inside
// their group; a robot in no group is cut off from everyone (it has stopped answering).
struct CommunicationPartition {
  double start = 0.0, end = 0.0;
  std::vector<std::vector<int>> groups;
  bool active(double t) const { return t >= start && t < end; }
  // Both robots are in one group (meaningful while active).
  bool together(int a, int b) const;
};

// As above, with the links that the partitions active at time t cut removed.
std::vector<std::vector<int>> communicationSubgraphs(const std::vector<Eigen::Vector3d>& positions, double range,
                                                     const std::vector<CommunicationPartition>& partitions, double t);

// When scheduled partitions begin and end. A partition has fixed times (seconds on the relay's
// clock), or begins and ends on what the mission does, so a fault test holds at any machine
// speed: it begins once a named robot has decided a named round (start_after), and ends once a
// named robot has decided a named round (end_after), or once every robot has decided
// `end_after_rounds_apart` rounds with the subgraph the partition implies (its group; alone
// when in none), so that every robot has planned under the fault; a robot that stops counts as
// done. max_duration ends it at the latest that long after it began.
struct RoundTrigger {
  int robot = -1;
  int round = -1;
  bool valid() const { return robot >= 0; }
};

struct PartitionSpec {
  CommunicationPartition partition;  // start/end used when the triggers below are not set
  RoundTrigger start_after, end_after;
  int end_after_rounds_apart = 0;
  double max_duration = 0.0;  // > 0: the latest end, seconds after it began
};

class PartitionSchedule {
 public:
  PartitionSchedule(std::vector<PartitionSpec> specs, int num_robots);
  // A robot's decision (round, the subgraph it planned with) or stop, at clock time t.
  // Returns true when a partition began or ended.
  bool onDecision(int robot, int round, const std::vector<int>& subgraph, bool stopped, double t);
  // Time-based ends (max_duration); true when a partition ended.
  bool update(double t);
  // The partitions with their begin and end times as they are now (unset: +inf).
  const std::vector<CommunicationPartition>& partitions() const { return partitions_; }
  bool eventDriven() const;
  // Per partition: the newest round each robot had decided when it began / ended (-1: none),
  // empty while that has not happened.
  const std::vector<int>& beganAtRounds(int k) const { return began_rounds_.at(k); }
  const std::vector<int>& endedAtRounds(int k) const { return ended_rounds_.at(k); }

 private:
  void begin(int k, double t);
  void end(int k, double t);
  std::vector<int> impliedSubgraph(int k, int robot) const;

  std::vector<PartitionSpec> specs_;
  std::vector<CommunicationPartition> partitions_;
  std::vector<int> latest_round_;
  std::vector<bool> stopped_;
  std::vector<std::vector<int>> began_rounds_, ended_rounds_, apart_;  // apart_[k][robot]: decisions under it
};

// Members of robot `id`'s subgraph with a lower id (they decide before it this round).
std::vector<int> lowerIdNeighbours(const std::vector<std::vector<int>>& subgraphs, int id);

}  // namespace mapnbv
