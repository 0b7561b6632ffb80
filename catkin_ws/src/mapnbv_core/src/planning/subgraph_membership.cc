#include "mapnbv/planning/subgraph_membership.h"

#include <algorithm>

namespace mapnbv {

SubgraphMembership::SubgraphMembership(int self, double neighbour_timeout)
    : self_(self),
      timeout_(std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(neighbour_timeout))) {}

void SubgraphMembership::heardBeacon(int id, const NeighbourBeacon& beacon, Clock::time_point at) {
  if (id == self_) return;
  heard_[id] = {beacon, at};
}

bool SubgraphMembership::heardClaim(int id) { return absent_.erase(id) > 0; }

void SubgraphMembership::markAbsent(int id) {
  if (id != self_) absent_.insert(id);
}

bool SubgraphMembership::inRange(int id, Clock::time_point now) const {
  if (id == self_) return true;
  if (absent_.count(id)) return false;
  const auto it = heard_.find(id);
  return it != heard_.end() && now - it->second.at <= timeout_;
}

std::vector<int> SubgraphMembership::members(Clock::time_point now) const {
  std::vector<int> m{self_};
  for (const auto& kv : heard_)
    if (inRange(kv.first, now)) m.push_back(kv.first);
  std::sort(m.begin(), m.end());
  return m;
}

void SubgraphMembership::dropSilent(std::vector<int>* members, Clock::time_point now) const {
  members->erase(std::remove_if(members->begin(), members->end(), [&](int k) { return !inRange(k, now); }),
                 members->end());
}

std::vector<int> SubgraphMembership::activeNeighbours(const std::vector<int>& members, bool lower) const {
  std::vector<int> out;
  for (int k : members) {
    if (lower ? k >= self_ : k <= self_) continue;
    const NeighbourBeacon* b = beacon(k);
    if (b && b->active) out.push_back(k);
  }
  return out;
}

const NeighbourBeacon* SubgraphMembership::beacon(int id) const {
  const auto it = heard_.find(id);
  return it == heard_.end() ? nullptr : &it->second.beacon;
}

}  // namespace mapnbv
