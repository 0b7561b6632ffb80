// Communication subgraphs: the range graph and scheduled faults (communication_graph.h), and
// a decentralized robot's view of its subgraph from the beacons and claims it hears
// (subgraph_membership.h).
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "mapnbv/planning/communication_graph.h"
#include "mapnbv/planning/subgraph_membership.h"

using namespace mapnbv;

TEST(CommunicationGraph, ComponentsAreMultiHopAndOrderedById) {
  // 0 - 1 - 2 chain (each 8 m apart, range 10), 3 far away, 4 near 3.
  const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {8, 0, 0}, {16, 0, 0}, {100, 0, 0}, {105, 0, 0}};
  const auto g = communicationSubgraphs(p, 10.0);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0], (std::vector<int>{0, 1, 2}));  // 0 and 2 are 16 m apart: linked through 1
  EXPECT_EQ(g[1], (std::vector<int>{3, 4}));
  EXPECT_EQ(lowerIdNeighbours(g, 2), (std::vector<int>{0, 1}));
  EXPECT_TRUE(lowerIdNeighbours(g, 3).empty());  // lowest in its subgraph decides first
  EXPECT_EQ(communicationSubgraphs(p, 1.0).size(), 5u);  // all alone: individual greedy
  EXPECT_EQ(communicationSubgraphs(p, 0.0).size(), 1u);  // unlimited range
}

TEST(CommunicationGraph, ScheduledPartitionsCutLinksOnlyWhileActive) {
  const std::vector<Eigen::Vector3d> p = {{0, 0, 0}, {8, 0, 0}, {16, 0, 0}, {24, 0, 0}};
  CommunicationPartition split;  // 10 s <= t < 20 s: {0, 1} and {2, 3}
  split.start = 10.0;
  split.end = 20.0;
  split.groups = {{0, 1}, {2, 3}};
  CommunicationPartition silent;  // 15 s <= t < 30 s: robot 1 in no group, cut off
  silent.start = 15.0;
  silent.end = 30.0;
  silent.groups = {{0, 2, 3}};
  const std::vector<CommunicationPartition> faults = {split, silent};
  EXPECT_EQ(communicationSubgraphs(p, 0.0, faults, 5.0).size(), 1u);  // before: all linked
  auto g = communicationSubgraphs(p, 0.0, faults, 12.0);
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0], (std::vector<int>{0, 1}));
  EXPECT_EQ(g[1], (std::vector<int>{2, 3}));
  g = communicationSubgraphs(p, 0.0, faults, 17.0);  // both: 0 | 1 | 2, 3
  ASSERT_EQ(g.size(), 3u);
  EXPECT_EQ(g[0], (std::vector<int>{0}));
  EXPECT_EQ(g[1], (std::vector<int>{1}));
  EXPECT_EQ(g[2], (std::vector<int>{2, 3}));
  g = communicationSubgraphs(p, 0.0, faults, 25.0);  // robot 1 still silent; 0 - 2 - 3 rejoined
  ASSERT_EQ(g.size(), 2u);
  EXPECT_EQ(g[0], (std::vector<int>{0, 2, 3}));
  EXPECT_EQ(communicationSubgraphs(p, 0.0, faults, 30.0).size(), 1u);  // end is exclusive: back
  // Partitions never add links the range does not give.
  EXPECT_EQ(communicationSubgraphs(p, 9.0, faults, 5.0).size(), 1u);
  EXPECT_EQ(communicationSubgraphs(p, 9.0, faults, 25.0), (std::vector<std::vector<int>>{{0}, {1}, {2, 3}}));
}

TEST(CommunicationGraph, PartitionsBeginAndEndOnWhatTheMissionDoes) {
  // Robot 2 is cut off once it has decided round 1, until every robot has planned one round with
  // the subgraph the cut implies ({0, 1} and {2}); a 60 s limit as well.
  PartitionSpec cut;
  cut.partition.groups = {{0, 1}};
  cut.start_after = {2, 1};
  cut.end_after_rounds_apart = 1;
  cut.max_duration = 60.0;
  PartitionSchedule s({cut}, 3);
  ASSERT_TRUE(s.eventDriven());
  const auto& p = s.partitions()[0];
  for (int r = 0; r < 2; ++r)
    for (int id = 0; id < 3; ++id) {
      EXPECT_FALSE(p.active(10.0 * r + id));
      const bool changed = s.onDecision(id, r, {0, 1, 2}, false, 10.0 * r + id);
      EXPECT_EQ(changed, r == 1 && id == 2);
    }
  EXPECT_TRUE(p.active(12.5));
  EXPECT_EQ(s.beganAtRounds(0), (std::vector<int>{1, 1, 1}));
  // Round 2: robot 0 still counts robot 2 (its beacon not yet aged out), robot 1 already not.
  EXPECT_FALSE(s.onDecision(0, 2, {0, 1, 2}, false, 20.0));
  EXPECT_FALSE(s.onDecision(1, 2, {0, 1}, false, 21.0));
  EXPECT_FALSE(s.onDecision(2, 2, {2}, false, 22.0));
  EXPECT_TRUE(p.active(22.5));
  EXPECT_TRUE(s.onDecision(0, 3, {0, 1}, false, 30.0));  // now everyone has planned apart
  EXPECT_FALSE(p.active(30.0));
  EXPECT_NEAR(p.end, 30.0, 1e-12);
  EXPECT_EQ(s.endedAtRounds(0), (std::vector<int>{3, 2, 2}));
  // The time limit, and a robot that stops counts as done.
  PartitionSchedule limited({cut}, 3);
  limited.onDecision(2, 1, {0, 1, 2}, false, 5.0);
  EXPECT_FALSE(limited.update(64.0));
  EXPECT_TRUE(limited.update(65.0));
  EXPECT_FALSE(limited.partitions()[0].active(65.0));
  PartitionSchedule stops({cut}, 3);
  stops.onDecision(2, 1, {0, 1, 2}, false, 5.0);
  stops.onDecision(0, 2, {0, 1}, false, 6.0);
  stops.onDecision(1, 2, {0, 1}, false, 7.0);
  EXPECT_TRUE(stops.onDecision(2, 2, {}, true, 8.0));
  // Fixed times still work, and report the rounds at their edges.
  PartitionSpec fixed;
  fixed.partition = {10.0, 20.0, {{0, 1}}};
  PartitionSchedule f({fixed}, 3);
  EXPECT_FALSE(f.eventDriven());
  f.onDecision(0, 0, {0, 1, 2}, false, 5.0);
  EXPECT_TRUE(f.update(10.0));
  EXPECT_EQ(f.beganAtRounds(0), (std::vector<int>{0, -1, -1}));
  EXPECT_TRUE(f.partitions()[0].active(15.0));
  EXPECT_TRUE(f.update(20.0));
  EXPECT_FALSE(f.partitions()[0].active(20.0));
}

// A neighbour is in range while its newest beacon is at most the timeout old; one that missed a
// claim is out, beacons or not, until it claims again.
TEST(SubgraphMembership, BeaconsWithinTheTimeoutAndAbsenceUntilTheNextClaim) {
  using Clock = SubgraphMembership::Clock;
  const Clock::time_point t0 = Clock::now();
  const auto at = [&](double s) {
    return t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  };
  SubgraphMembership m(2, 3.0);
  EXPECT_EQ(m.members(at(0)), (std::vector<int>{2}));  // alone until someone is heard
  EXPECT_TRUE(m.inRange(2, at(100)));
  m.heardBeacon(0, {1, 2, true}, at(0));
  m.heardBeacon(3, {1, 2, true}, at(1));
  m.heardBeacon(1, {1, 2, false}, at(1));  // ended its mission: still a member, not waited for
  m.heardBeacon(2, {9, 9, true}, at(1));   // its own beacon echoed back: ignored
  EXPECT_EQ(m.beacon(2), nullptr);
  EXPECT_EQ(m.members(at(2)), (std::vector<int>{0, 1, 2, 3}));
  EXPECT_EQ(m.members(at(3.5)), (std::vector<int>{1, 2, 3}));  // 0 silent for 3.5 s > 3 s
  EXPECT_TRUE(m.inRange(0, at(3.0)));                          // the timeout itself still counts
  const std::vector<int> all{0, 1, 2, 3};
  EXPECT_EQ(m.activeNeighbours(all, true), (std::vector<int>{0}));  // 1 is inactive
  EXPECT_EQ(m.activeNeighbours(all, false), (std::vector<int>{3}));
  ASSERT_NE(m.beacon(3), nullptr);
  EXPECT_EQ(m.beacon(3)->captures, 2);
  // Silent while we waited: dropped from a member list taken earlier.
  std::vector<int> earlier = m.members(at(2));
  m.dropSilent(&earlier, at(3.5));
  EXPECT_EQ(earlier, (std::vector<int>{1, 2, 3}));
  // Robot 3 missed a claim: out, although its beacons keep coming.
  m.markAbsent(3);
  m.markAbsent(2);  // never self
  m.heardBeacon(3, {2, 3, true}, at(4));
  EXPECT_FALSE(m.inRange(3, at(4)));
  EXPECT_EQ(m.members(at(4)), (std::vector<int>{1, 2}));
  EXPECT_EQ(m.absent(), (std::set<int>{3}));
  EXPECT_FALSE(m.heardClaim(1));  // was not absent
  EXPECT_TRUE(m.heardClaim(3));   // back
  EXPECT_EQ(m.members(at(4)), (std::vector<int>{1, 2, 3}));
  EXPECT_TRUE(m.absent().empty());
}
