#include "mapnbv/planning/communication_graph.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mapnbv {

bool CommunicationPartition::together(int a, int b) const {
  for (const auto& g : groups)
    if (std::find(g.begin(), g.end(), a) != g.end()) return std::find(g.begin(), g.end(), b) != g.end();
  return false;
}

std::vector<std::vector<int>> communicationSubgraphs(const std::vector<Eigen::Vector3d>& positions, double range) {
  return communicationSubgraphs(positions, range, {}, 0.0);
}

std::vector<std::vector<int>> communicationSubgraphs(const std::vector<Eigen::Vector3d>& positions, double range,
                                                     const std::vector<CommunicationPartition>& partitions, double t) {
  const int n = static_cast<int>(positions.size());
  std::vector<int> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](int i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const bool all = !(range > 0.0) || std::isinf(range);
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if ((all || (positions[i] - positions[j]).norm() <= range) &&
          std::all_of(partitions.begin(), partitions.end(),
                      [&](const CommunicationPartition& p) { return !p.active(t) || p.together(i, j); }))
        parent[find(i)] = find(j);
  std::vector<std::vector<int>> groups;
  std::vector<int> group_of(n, -1);
  for (int i = 0; i < n; ++i) {  // i ascending: groups come out ordered by lowest id, members sorted
    const int root = find(i);
    if (group_of[root] < 0) {
      group_of[root] = static_cast<int>(groups.size());
      groups.emplace_back();
    }
    groups[group_of[root]].push_back(i);
  }
  return groups;
}

std::vector<int> lowerIdNeighbours(const std::vector<std::vector<int>>& subgraphs, int id) {
  for (const auto& g : subgraphs)
    if (std::find(g.begin(), g.end(), id) != g.end()) {
      std::vector<int> lower;
      for (int m : g)
        if (m < id) lower.push_back(m);
      return lower;
    }
  return {};
}

}  // namespace mapnbv
