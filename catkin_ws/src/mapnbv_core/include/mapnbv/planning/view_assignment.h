#pragma once
// Centralized view assignment of the baseline CO(c)-CP(c)-Optimal: a central server knows one
// set of candidate views, the predicted voxels each would newly observe (robot-independent) and
// every robot's displacement to every candidate, and gives each robot a distinct candidate.
//
// Objective, shared by all solvers below so their results are comparable (betterAssignment):
//  0. as many robots as possible get a candidate: the size M of a maximum matching of the
//     feasibility graph (robot r -- candidate c when cost[r][c] is finite). A robot is left
//     without one (-1) only when fewer than n candidates can be used; M robots assigned implies
//     the paper's rule that a robot is idle only if no feasible distinct candidate remains for
//     it. More robots never lower the joint gain (an augmenting path keeps every chosen
//     candidate), so this costs no coverage;
//  1. the joint gain |U_r voxels(c_r)| is maximal;
//  2. then the largest displacement of any assigned robot is minimal (paper: "Among all
//     possible permutations of robots that result in the optimal setting, we select the one
//     that minimizes the maximum displacement for any robot");
//  3. then the smaller sum of displacements (sums within 1e-9 relative count as equal: they are
//     added in different orders by different solvers), then the lexicographically smallest
//     candidate_of_robot vector, -1 ranking after every index (lower ids get views first),
//     for determinism.
// Robots with nothing new to see still take a candidate (zero-gain views park a robot; the
// tie rules then prefer short moves).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "mapnbv/planning/nbv_planner.h"

namespace mapnbv {

struct ViewAssignmentProblem {
  std::vector<std::vector<std::uint32_t>> candidate_voxels;  // per candidate: sorted unique voxel ids
  std::vector<std::vector<double>> cost;                     // [robot][candidate] metres, +inf = unreachable
};

struct ViewAssignment {
  std::vector<int> candidate_of_robot;  // -1 = none
  std::size_t joint_gain = 0;
  double max_displacement = 0.0;    // over assigned robots (0 when none)
  double total_displacement = 0.0;  // summed by robot id
  bool optimal = true;              // proven optimal: false for greedy and when the time budget cut the search
  std::uint64_t nodes_expanded = 0;
  double solve_ms = 0.0;
};

// Exact branch and bound over sets of candidates (not robot permutations), with bitset unions.
// time_budget_s <= 0: no limit; when the budget runs out the best assignment found is returned
// with optimal = false. Throws InputError on malformed input (cost rows of the wrong length,
// NaN or negative costs, unsorted or repeated voxel ids) and for more than 16 robots (the
// assignment step is a dynamic programme over subsets of robots).
ViewAssignment solveOptimalAssignment(const ViewAssignmentProblem& p, double time_budget_s = 0.0);

// Sequential greedy by robot id: each robot takes the feasible unused candidate with the largest
// marginal gain, ties by smaller cost then smaller index; -1 when none is left. It may assign
// fewer robots than the optimum does (an earlier robot can take a later one's only candidate).
ViewAssignment greedyAssignment(const ViewAssignmentProblem& p);

// Exhaustive reference for tests: every injective assignment (each robot: -1 or a feasible
// unused candidate), ranked by the objective above. Throws InputError beyond 5e7 assignments.
ViewAssignment bruteForceAssignment(const ViewAssignmentProblem& p);

// |union of the voxel sets of the chosen candidates| (-1 entries are skipped). Throws
// InputError when the vector's length is not the number of robots or an index is out of range.
std::size_t jointGain(const ViewAssignmentProblem& p, const std::vector<int>& candidate_of_robot);

// The candidates' new voxels (NbvPlanner::evaluateGains) as ViewAssignmentProblem voxel sets:
// sorted dense ids. `distinct` (optional) gets the number of different voxels over all.
std::vector<std::vector<std::uint32_t>> candidateVoxelSets(const std::vector<CandidateEvaluation>& candidates,
                                                           std::size_t* distinct = nullptr);

// Objective order on two assignments of the same problem (e.g. from different solvers): true when
// a ranks strictly before b: more robots assigned, larger joint gain, smaller max displacement,
// smaller total displacement (1e-9 relative), lexicographically smaller candidate_of_robot.
bool betterAssignment(const ViewAssignment& a, const ViewAssignment& b);

}  // namespace mapnbv
