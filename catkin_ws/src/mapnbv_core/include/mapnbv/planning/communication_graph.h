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

// Members of robot `id`'s subgraph with a lower id (they decide before it this round).
std::vector<int> lowerIdNeighbours(const std::vector<std::vector<int>>& subgraphs, int id);

}  // namespace mapnbv
