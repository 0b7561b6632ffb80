#include "mapnbv/planning/communication_graph.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

PartitionSchedule::PartitionSchedule(std::vector<PartitionSpec> specs, int num_robots)
    : specs_(std::move(specs)), latest_round_(num_robots, -1), stopped_(num_robots, false) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const auto& s : specs_) {
    CommunicationPartition p = s.partition;
    if (s.start_after.valid()) p.start = inf;
    if (s.start_after.valid() || s.end_after.valid() || s.end_after_rounds_apart > 0) p.end = inf;
    partitions_.push_back(p);
  }
  began_rounds_.resize(specs_.size());
  ended_rounds_.resize(specs_.size());
  apart_.assign(specs_.size(), std::vector<int>(num_robots, 0));
}

bool PartitionSchedule::eventDriven() const {
  for (const auto& s : specs_)
    if (s.start_after.valid() || s.end_after.valid() || s.end_after_rounds_apart > 0) return true;
  return false;
}

void PartitionSchedule::begin(int k, double t) {
  partitions_[k].start = t;
  began_rounds_[k] = latest_round_;
}

void PartitionSchedule::end(int k, double t) {
  partitions_[k].end = std::max(t, partitions_[k].start);
  ended_rounds_[k] = latest_round_;
}

std::vector<int> PartitionSchedule::impliedSubgraph(int k, int robot) const {
  for (const auto& g : partitions_[k].groups)
    if (std::find(g.begin(), g.end(), robot) != g.end()) {
      std::vector<int> sorted = g;
      std::sort(sorted.begin(), sorted.end());
      return sorted;
    }
  return {robot};
}

bool PartitionSchedule::onDecision(int robot, int round, const std::vector<int>& subgraph, bool stopped, double t) {
  if (robot < 0 || robot >= static_cast<int>(latest_round_.size())) return false;
  bool changed = update(t);
  // First what this decision says: a partition it starts counts it as made before.
  if (stopped) stopped_[robot] = true;
  else latest_round_[robot] = std::max(latest_round_[robot], round);
  auto passed = [&](const RoundTrigger& r) { return r.robot == robot && (stopped || round >= r.round); };
  std::vector<int> sg = subgraph;
  std::sort(sg.begin(), sg.end());
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    const PartitionSpec& s = specs_[k];
    const int ki = static_cast<int>(k);
    if (began_rounds_[k].empty()) {  // not begun yet
      if (s.start_after.valid() && passed(s.start_after)) {
        begin(ki, t);  // the decision that starts it was made before it
        changed = true;
      }
      continue;
    }
    if (!ended_rounds_[k].empty()) continue;  // over
    if (!stopped && round > began_rounds_[k][robot] && sg == impliedSubgraph(ki, robot)) ++apart_[k][robot];
    bool done = s.end_after.valid() && passed(s.end_after);
    if (s.end_after_rounds_apart > 0) {
      bool all = true;
      for (std::size_t r = 0; r < latest_round_.size(); ++r)
        all = all && (stopped_[r] || apart_[k][r] >= s.end_after_rounds_apart);
      done = done || all;
    }
    if (done) {
      end(ki, t);
      changed = true;
    }
  }
  return changed;
}

bool PartitionSchedule::update(double t) {
  bool changed = false;
  for (std::size_t k = 0; k < specs_.size(); ++k) {
    const CommunicationPartition& p = partitions_[k];
    const int ki = static_cast<int>(k);
    if (began_rounds_[k].empty() && t >= p.start) {  // a fixed start time passed
      began_rounds_[k] = latest_round_;
      changed = true;
    }
    if (began_rounds_[k].empty() || !ended_rounds_[k].empty()) continue;
    if (specs_[k].max_duration > 0.0 && t >= p.start + specs_[k].max_duration) {
      end(ki, p.start + specs_[k].max_duration);
      changed = true;
    } else if (t >= p.end) {  // a fixed end time passed
      ended_rounds_[k] = latest_round_;
      changed = true;
    }
  }
  return changed;
}

}  // namespace mapnbv
