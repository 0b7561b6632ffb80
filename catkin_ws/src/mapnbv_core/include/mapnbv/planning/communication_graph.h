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

// Members of robot `id`'s subgraph with a lower id (they decide before it this round).
std::vector<int> lowerIdNeighbours(const std::vector<std::vector<int>>& subgraphs, int id);

}  // namespace mapnbv
