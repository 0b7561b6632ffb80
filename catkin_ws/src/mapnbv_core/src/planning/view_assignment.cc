#include "mapnbv/planning/view_assignment.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <unordered_map>
#include <stdexcept>
#include <string>

#include "mapnbv/common/errors.h"

namespace mapnbv {
namespace {

using Clock = std::chrono::steady_clock;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kMaxRobots = 16;  // the assignment DP runs over subsets of robots

double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Sums of the same displacements added in another order differ in the last bits: such sums tie.
bool sumLess(double a, double b) { return a < b - 1e-9 * std::max({1.0, std::abs(a), std::abs(b)}); }

// Idle (-1) ranks after every index, so lower ids get the views first on a full tie.
unsigned lexKey(int c) { return static_cast<unsigned>(c); }

// Lexicographic on candidate_of_robot by robot id.
int compareLex(const int* a, const int* b, int n) {
  for (int r = 0; r < n; ++r)
    if (a[r] != b[r]) return lexKey(a[r]) < lexKey(b[r]) ? -1 : 1;
  return 0;
}

// The part of the objective after the gain: max displacement, total displacement, lex order.
// Negative when a ranks first.
int compareTail(double max_a, double sum_a, const int* a, double max_b, double sum_b, const int* b, int n) {
  if (max_a != max_b) return max_a < max_b ? -1 : 1;
  if (sumLess(sum_a, sum_b)) return -1;
  if (sumLess(sum_b, sum_a)) return 1;
  return compareLex(a, b, n);
}

struct Score {
  int assigned = 0;
  std::size_t gain = 0;
  double max = 0.0, sum = 0.0;
};

// The whole objective (header): negative when a ranks first.
int compareScores(const Score& a, const int* asg_a, const Score& b, const int* asg_b, int n) {
  if (a.assigned != b.assigned) return a.assigned > b.assigned ? -1 : 1;
  if (a.gain != b.gain) return a.gain > b.gain ? -1 : 1;
  return compareTail(a.max, a.sum, asg_a, b.max, b.sum, asg_b, n);
}

void validate(const ViewAssignmentProblem& p) {
  const std::size_t k = p.candidate_voxels.size();
  for (std::size_t c = 0; c < k; ++c) {
    const auto& v = p.candidate_voxels[c];
    for (std::size_t i = 1; i < v.size(); ++i)
      if (v[i] <= v[i - 1])
        throw InputError("candidate_voxels[" + std::to_string(c) + "]",
                         "voxel ids must be sorted and unique (id " + std::to_string(v[i]) + " after " +
                             std::to_string(v[i - 1]) + ")");
  }
  for (std::size_t r = 0; r < p.cost.size(); ++r) {
    if (p.cost[r].size() != k)
      throw InputError("cost[" + std::to_string(r) + "]", "has " + std::to_string(p.cost[r].size()) +
                                                              " entries, expected one per candidate (" +
                                                              std::to_string(k) + ")");
    for (std::size_t c = 0; c < k; ++c) {
      const double x = p.cost[r][c];
      if (std::isnan(x) || x < 0.0)
        throw InputError("cost[" + std::to_string(r) + "][" + std::to_string(c) + "]",
                         "displacement must be >= 0 or +inf (unreachable), got " + std::to_string(x));
    }
  }
}

// Voxel sets as bitsets over dense indices of the ids in use: unions by OR, sizes by popcount.
class VoxelBitsets {
 public:
  explicit VoxelBitsets(const ViewAssignmentProblem& p) {
    std::vector<std::uint32_t> ids;
    for (const auto& v : p.candidate_voxels) ids.insert(ids.end(), v.begin(), v.end());
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    words_ = std::max<std::size_t>(1, (ids.size() + 63) / 64);
    bits_.assign(p.candidate_voxels.size() * words_, 0);
    for (std::size_t c = 0; c < p.candidate_voxels.size(); ++c) {
      std::uint64_t* row = &bits_[c * words_];
      auto it = ids.begin();
      for (std::uint32_t id : p.candidate_voxels[c]) {  // both sorted: one forward sweep
        it = std::lower_bound(it, ids.end(), id);
        const std::size_t i = static_cast<std::size_t>(it - ids.begin());
        row[i / 64] |= std::uint64_t{1} << (i % 64);
      }
    }
  }
  std::size_t words() const { return words_; }
  const std::uint64_t* row(int c) const { return &bits_[static_cast<std::size_t>(c) * words_]; }

  static std::size_t count(const std::uint64_t* a, std::size_t w) {
    std::size_t s = 0;
    for (std::size_t i = 0; i < w; ++i) s += __builtin_popcountll(a[i]);
    return s;
  }
  // |row(c) \ covered|: the marginal gain of c.
  std::size_t marginal(int c, const std::uint64_t* covered) const {
    const std::uint64_t* a = row(c);
    std::size_t s = 0;
    for (std::size_t i = 0; i < words_; ++i) s += __builtin_popcountll(a[i] & ~covered[i]);
    return s;
  }
  void unite(int c, std::uint64_t* into) const {
    const std::uint64_t* a = row(c);
    for (std::size_t i = 0; i < words_; ++i) into[i] |= a[i];
  }
  std::size_t unionSize(const std::vector<int>& candidate_of_robot) const {
    std::vector<std::uint64_t> u(words_, 0);
    for (int c : candidate_of_robot)
      if (c >= 0) unite(c, u.data());
    return count(u.data(), words_);
  }

 private:
  std::size_t words_ = 1;
  std::vector<std::uint64_t> bits_;
};

Score scoreOf(const ViewAssignmentProblem& p, const VoxelBitsets& sets, const std::vector<int>& asg) {
  Score s;
  for (std::size_t r = 0; r < asg.size(); ++r) {
    if (asg[r] < 0) continue;
    const double x = p.cost[r][asg[r]];
    ++s.assigned;
    s.max = std::max(s.max, x);
    s.sum += x;  // by robot id, as the header says
  }
  s.gain = sets.unionSize(asg);
  return s;
}

ViewAssignment makeResult(const std::vector<int>& asg, const Score& s, bool optimal, std::uint64_t nodes,
                          Clock::time_point t0) {
  ViewAssignment a;
  a.candidate_of_robot = asg;
  a.joint_gain = s.gain;
  a.max_displacement = s.max;
  a.total_displacement = s.sum;
  a.optimal = optimal;
  a.nodes_expanded = nodes;
  a.solve_ms = msSince(t0);
  return a;
}

// The exact solver. A solution is a set B of M candidates (M = maximum matching of the
// feasibility graph) that the robots can occupy one each -- a basis of the transversal
// matroid of the graph -- plus the robot each candidate goes to.
//
// The gain depends on B only; the rest of the objective on the assignment. Every optimal B
// contains a minimal set Q reaching the optimal gain G*, each of whose members adds something
// new to the others. So the search enumerates sets Q built by adding candidates of positive
// marginal gain (decreasing-gain order, each set once), and completes each Q into the best
// assignment of M robots that covers Q (the other robots park anywhere feasible): minimise the
// max displacement (threshold search + bipartite matching), then sum and lex order (DP over
// subsets of robots). Zero-gain candidates are therefore never branched on, which keeps ties
// in coverage from exploding, yet they are used to park robots.
//
// Bounds: the gain of any extension of Q is at most covered + the largest (M - |Q|) marginal
// gains of the remaining candidates (marginals only shrink). The completion of a superset of
// Q is never better than the completion of Q (fewer assignments cover it), so a branch whose
// gain bound only ties the incumbent is cut when Q's completion does not beat it either.
class BranchAndBound {
 public:
  BranchAndBound(const ViewAssignmentProblem& p, const VoxelBitsets& sets, double budget_s, Clock::time_point t0)
      : p_(p), sets_(sets), n_(static_cast<int>(p.cost.size())), k_(static_cast<int>(p.candidate_voxels.size())),
        budget_s_(budget_s), t0_(t0) {
    for (int c = 0; c < k_; ++c) {
      bool usable = false;
      for (int r = 0; r < n_; ++r) usable = usable || std::isfinite(p_.cost[r][c]);
      if (!usable) continue;  // nobody can get there
      usable_.push_back(c);
      gain_of_.push_back(VoxelBitsets::count(sets_.row(c), sets_.words()));
      for (int r = 0; r < n_; ++r)
        if (std::isfinite(p_.cost[r][c])) thresholds_.push_back(p_.cost[r][c]);
    }
    std::sort(thresholds_.begin(), thresholds_.end());
    thresholds_.erase(std::unique(thresholds_.begin(), thresholds_.end()), thresholds_.end());
    for (std::size_t i = 0; i < usable_.size(); ++i)
      if (gain_of_[i] > 0) order_.push_back(static_cast<int>(i));
    std::stable_sort(order_.begin(), order_.end(), [&](int a, int b) { return gain_of_[a] > gain_of_[b]; });
    for (int& i : order_) i = usable_[i];
    required_.assign(k_, 0);
    M_ = maxMatching({}, kInf);
  }

  ViewAssignment solve(const std::vector<int>& greedy) {
    best_asg_.assign(n_, -1);
    if (M_ == 0) return makeResult(best_asg_, Score{}, true, 0, t0_);
    // Incumbents: the robot-by-robot greedy's views and the set greedy (max marginal gain that
    // keeps the set assignable), each completed.
    std::vector<int> q;
    for (int c : greedy)
      if (c >= 0) q.push_back(c);
    consider(q);
    q.clear();
    std::vector<std::uint64_t> u(sets_.words(), 0);
    while (static_cast<int>(q.size()) < M_) {
      int pick = -1;
      std::size_t pick_gain = 0;
      for (int c : order_) {
        const std::size_t g = sets_.marginal(c, u.data());
        if (g <= pick_gain || std::find(q.begin(), q.end(), c) != q.end()) continue;
        q.push_back(c);
        if (independent(q)) pick = c, pick_gain = g;
        q.pop_back();
      }
      if (pick < 0) break;
      q.push_back(pick);
      sets_.unite(pick, u.data());
    }
    consider(q);

    chosen_.clear();
    stack_.assign((M_ + 1) * sets_.words(), 0);
    cand_.assign(M_ + 1, {});
    dfs(0, 0, 0);
    return makeResult(best_asg_, best_, !aborted_, nodes_, t0_);
  }

 private:
  struct Completion {
    bool feasible = false;
    double max = 0.0, sum = 0.0;
    std::vector<int> asg;
  };

  bool reach(int r, int c, double t) const { return p_.cost[r][c] <= t && p_.cost[r][c] < kInf; }

  // Kuhn's augmenting paths with candidates on the left: the required ones first, so a
  // maximum matching covering all of them is found if there is one (augmenting never
  // unmatches a candidate). Returns -1 if some required candidate cannot be matched.
  int maxMatching(const std::vector<int>& required, double t, int enough = kMaxRobots + 1) const {
    int match_of_robot[kMaxRobots];
    std::fill(match_of_robot, match_of_robot + n_, -1);
    std::function<bool(int, unsigned&)> augment = [&](int c, unsigned& visited) {
      for (int r = 0; r < n_; ++r) {
        if ((visited >> r & 1u) || !reach(r, c, t)) continue;
        visited |= 1u << r;
        if (match_of_robot[r] < 0 || augment(match_of_robot[r], visited)) {
          match_of_robot[r] = c;
          return true;
        }
      }
      return false;
    };
    int matched = 0;
    for (int c : required) {
      unsigned visited = 0;
      if (!augment(c, visited)) return -1;
      ++matched;
    }
    for (int c : usable_) {
      if (matched >= enough || matched == n_) break;
      if (std::find(required.begin(), required.end(), c) != required.end()) continue;
      unsigned visited = 0;
      if (augment(c, visited)) ++matched;
    }
    return matched;
  }
  bool independent(const std::vector<int>& q) const { return maxMatching(q, kInf, 0) >= 0; }
  bool assignable(const std::vector<int>& q, double t) const { return maxMatching(q, t, M_) >= M_; }

  // Smallest threshold under which M robots can be assigned with every candidate of q taken.
  double bottleneck(const std::vector<int>& q) const {
    std::size_t lo = 0, hi = thresholds_.size() - 1;  // q independent: feasible at the largest
    while (lo < hi) {
      const std::size_t mid = (lo + hi) / 2;
      if (assignable(q, thresholds_[mid])) hi = mid;
      else lo = mid + 1;
    }
    return thresholds_[lo];
  }

  // Best assignment of M robots covering q with displacements <= t: candidates in index order,
  // state = the set of robots placed so far; per state the smallest sum, then the lex-smallest
  // assignment (two partial assignments with the same robots placed compare the same way
  // whatever the remaining candidates get, so keeping one per state is exact).
  Completion complete(const std::vector<int>& q, double t) {
    for (int c : q) required_[c] = 1;
    const std::size_t states = std::size_t{1} << n_;
    std::vector<double>& sum = dp_sum_[0];
    std::vector<double>& nsum = dp_sum_[1];
    std::vector<int>& asg = dp_asg_[0];
    std::vector<int>& nasg = dp_asg_[1];
    sum.assign(states, kInf);
    asg.assign(states * n_, -1);
    sum[0] = 0.0;
    auto relax = [&](std::size_t to, double s, const int* from_row, int robot, int cand) {
      int* row = &nasg[to * n_];
      if (nsum[to] != kInf) {
        if (sumLess(nsum[to], s)) return;
        if (!sumLess(s, nsum[to])) {  // tie on the sum: lex order
          for (int r = 0; r < n_; ++r) {
            const int x = r == robot ? cand : from_row[r];
            if (x != row[r]) {
              if (lexKey(x) > lexKey(row[r])) return;
              break;
            }
          }
        }
      }
      nsum[to] = s;
      std::copy(from_row, from_row + n_, row);
      if (robot >= 0) row[robot] = cand;
    };
    for (int c : usable_) {
      nsum.assign(states, kInf);
      nasg.assign(states * n_, -1);
      for (std::size_t mask = 0; mask < states; ++mask) {
        if (sum[mask] == kInf) continue;
        const int* row = &asg[mask * n_];
        if (!required_[c]) relax(mask, sum[mask], row, -1, c);
        for (int r = 0; r < n_; ++r)
          if (!(mask >> r & 1u) && reach(r, c, t)) relax(mask | std::size_t{1} << r, sum[mask] + p_.cost[r][c], row, r, c);
      }
      std::swap(sum, nsum);
      std::swap(asg, nasg);
    }
    for (int c : q) required_[c] = 0;
    Completion out;
    for (std::size_t mask = 0; mask < states; ++mask) {
      if (sum[mask] == kInf || __builtin_popcountll(mask) != M_) continue;
      const int* row = &asg[mask * n_];
      if (out.feasible && (sumLess(out.sum, sum[mask]) ||
                           (!sumLess(sum[mask], out.sum) && compareLex(row, out.asg.data(), n_) >= 0)))
        continue;
      out.feasible = true;
      out.sum = sum[mask];
      out.asg.assign(row, row + n_);
    }
    if (!out.feasible) throw std::logic_error("view assignment: no completion under its own bottleneck");
    out.max = t;
    // Report the sum as every solver does (by robot id).
    out.sum = 0.0;
    for (int r = 0; r < n_; ++r)
      if (out.asg[r] >= 0) out.sum += p_.cost[r][out.asg[r]];
    return out;
  }
  Completion complete(const std::vector<int>& q) { return complete(q, bottleneck(q)); }

  // Offers the completion of q as incumbent; returns it.
  Completion consider(const std::vector<int>& q) {
    Completion comp = complete(q);
    const Score s = scoreOf(p_, sets_, comp.asg);
    if (!have_best_ || compareScores(s, comp.asg.data(), best_, best_asg_.data(), n_) < 0) {
      best_ = s;
      best_asg_ = comp.asg;
      have_best_ = true;
    }
    return comp;
  }

  bool outOfTime() {
    if (aborted_) return true;
    if (budget_s_ > 0.0 && msSince(t0_) > budget_s_ * 1e3) aborted_ = true;
    return aborted_;
  }

  // Node: chosen_ = Q (independent), stack_ row `depth` = its union, next candidates from
  // order_[pos].
  void dfs(int depth, std::size_t pos, std::size_t covered) {
    if (outOfTime()) return;
    ++nodes_;
    const std::size_t w = sets_.words();
    const std::uint64_t* u = &stack_[depth * w];
    Completion comp;
    if (covered >= best_.gain) comp = consider(chosen_);  // may reach or tie the best gain
    if (depth == M_) return;

    auto& next = cand_[depth];  // (position in order_, marginal gain), positive only
    next.clear();
    for (std::size_t j = pos; j < order_.size(); ++j) {
      const std::size_t g = sets_.marginal(order_[j], u);
      if (g > 0) next.emplace_back(j, g);
    }
    if (next.empty()) return;
    const int slots = M_ - depth;
    const std::size_t bound = covered + topSum(next, 0, slots);
    if (bound < best_.gain) return;
    if (bound == best_.gain) {  // extensions can at most tie the gain: compare the rest
      const double t = comp.feasible ? comp.max : bottleneck(chosen_);
      if (t > best_.max) return;
      if (t == best_.max) {
        if (!comp.feasible) comp = complete(chosen_, t);
        if (compareTail(comp.max, comp.sum, comp.asg.data(), best_.max, best_.sum, best_asg_.data(), n_) >= 0) return;
      }
    }
    for (std::size_t i = 0; i < next.size(); ++i) {
      const auto [j, g] = next[i];
      if (covered + g + topSum(next, i + 1, slots - 1) < best_.gain) continue;
      chosen_.push_back(order_[j]);
      if (independent(chosen_)) {
        std::uint64_t* child = &stack_[(depth + 1) * w];
        std::copy(&stack_[depth * w], &stack_[depth * w] + w, child);
        sets_.unite(order_[j], child);
        dfs(depth + 1, j + 1, covered + g);
      }
      chosen_.pop_back();
      if (aborted_) return;
    }
  }

  // Sum of the `count` largest gains among v[from..].
  std::size_t topSum(const std::vector<std::pair<std::size_t, std::size_t>>& v, std::size_t from, int count) {
    if (count <= 0 || from >= v.size()) return 0;
    top_.clear();
    for (std::size_t i = from; i < v.size(); ++i) top_.push_back(v[i].second);
    const std::size_t m = std::min<std::size_t>(count, top_.size());
    std::partial_sort(top_.begin(), top_.begin() + m, top_.end(), std::greater<>());
    std::size_t s = 0;
    for (std::size_t i = 0; i < m; ++i) s += top_[i];
    return s;
  }

  const ViewAssignmentProblem& p_;
  const VoxelBitsets& sets_;
  const int n_, k_;
  const double budget_s_;
  const Clock::time_point t0_;
  std::vector<int> usable_;            // candidates some robot can reach, by index
  std::vector<std::size_t> gain_of_;   // per usable_ entry
  std::vector<int> order_;             // usable candidates with gain > 0, decreasing gain
  std::vector<double> thresholds_;     // distinct finite costs, increasing
  std::vector<char> required_;
  int M_ = 0;

  std::vector<double> dp_sum_[2];
  std::vector<int> dp_asg_[2];
  std::vector<int> chosen_;
  std::vector<std::uint64_t> stack_;
  std::vector<std::vector<std::pair<std::size_t, std::size_t>>> cand_;
  std::vector<std::size_t> top_;

  Score best_;
  std::vector<int> best_asg_;
  bool have_best_ = false;
  bool aborted_ = false;
  std::uint64_t nodes_ = 0;
};

}  // namespace

bool betterAssignment(const ViewAssignment& a, const ViewAssignment& b) {
  if (a.candidate_of_robot.size() != b.candidate_of_robot.size())
    throw InputError("betterAssignment", "assignments of different numbers of robots");
  auto score = [](const ViewAssignment& x) {
    Score s;
    for (int c : x.candidate_of_robot) s.assigned += c >= 0;
    s.gain = x.joint_gain;
    s.max = x.max_displacement;
    s.sum = x.total_displacement;
    return s;
  };
  return compareScores(score(a), a.candidate_of_robot.data(), score(b), b.candidate_of_robot.data(),
                       static_cast<int>(a.candidate_of_robot.size())) < 0;
}

std::size_t jointGain(const ViewAssignmentProblem& p, const std::vector<int>& candidate_of_robot) {
  if (candidate_of_robot.size() != p.cost.size())
    throw InputError("candidate_of_robot", "has " + std::to_string(candidate_of_robot.size()) +
                                               " entries, expected one per robot (" + std::to_string(p.cost.size()) +
                                               ")");
  std::vector<std::uint32_t> ids;
  for (int c : candidate_of_robot) {
    if (c < -1 || c >= static_cast<int>(p.candidate_voxels.size()))
      throw InputError("candidate_of_robot", "candidate index " + std::to_string(c) + " out of range");
    if (c >= 0) ids.insert(ids.end(), p.candidate_voxels[c].begin(), p.candidate_voxels[c].end());
  }
  std::sort(ids.begin(), ids.end());
  return static_cast<std::size_t>(std::unique(ids.begin(), ids.end()) - ids.begin());
}

ViewAssignment greedyAssignment(const ViewAssignmentProblem& p) {
  const auto t0 = Clock::now();
  validate(p);
  const VoxelBitsets sets(p);
  const int n = static_cast<int>(p.cost.size()), k = static_cast<int>(p.candidate_voxels.size());
  std::vector<std::uint64_t> covered(sets.words(), 0);
  std::vector<char> used(k, 0);
  std::vector<int> asg(n, -1);
  for (int r = 0; r < n; ++r) {
    int best = -1;
    std::size_t best_gain = 0;
    for (int c = 0; c < k; ++c) {
      if (used[c] || !std::isfinite(p.cost[r][c])) continue;
      const std::size_t g = sets.marginal(c, covered.data());
      if (best < 0 || g > best_gain || (g == best_gain && p.cost[r][c] < p.cost[r][best])) best = c, best_gain = g;
    }
    if (best < 0) continue;  // everything it can reach is taken
    asg[r] = best;
    used[best] = 1;
    sets.unite(best, covered.data());
  }
  return makeResult(asg, scoreOf(p, sets, asg), false, static_cast<std::uint64_t>(n), t0);
}

ViewAssignment bruteForceAssignment(const ViewAssignmentProblem& p) {
  const auto t0 = Clock::now();
  validate(p);
  const VoxelBitsets sets(p);
  const int n = static_cast<int>(p.cost.size()), k = static_cast<int>(p.candidate_voxels.size());
  double leaves = 1.0;
  for (int r = 0; r < n; ++r) {
    int feasible = 0;
    for (int c = 0; c < k; ++c) feasible += std::isfinite(p.cost[r][c]);
    leaves *= feasible + 1;
  }
  if (leaves > 5e7) throw InputError("bruteForceAssignment", "too many assignments to enumerate for a reference");
  const std::size_t w = sets.words();
  std::vector<std::uint64_t> stack((n + 1) * w, 0);
  std::vector<char> used(k, 0);
  std::vector<int> asg(n, -1), best_asg(n, -1);
  Score best;
  bool have = false;
  std::uint64_t nodes = 0;
  std::function<void(int, int, double, double)> rec = [&](int r, int assigned, double mx, double sum) {
    ++nodes;
    if (r == n) {
      Score s;
      s.assigned = assigned;
      s.gain = VoxelBitsets::count(&stack[n * w], w);
      s.max = mx;
      s.sum = sum;
      if (!have || compareScores(s, asg.data(), best, best_asg.data(), n) < 0) best = s, best_asg = asg, have = true;
      return;
    }
    std::copy(&stack[r * w], &stack[r * w] + w, &stack[(r + 1) * w]);
    asg[r] = -1;
    rec(r + 1, assigned, mx, sum);
    for (int c = 0; c < k; ++c) {
      if (used[c] || !std::isfinite(p.cost[r][c])) continue;
      std::copy(&stack[r * w], &stack[r * w] + w, &stack[(r + 1) * w]);
      sets.unite(c, &stack[(r + 1) * w]);
      used[c] = 1;
      asg[r] = c;
      rec(r + 1, assigned + 1, std::max(mx, p.cost[r][c]), sum + p.cost[r][c]);
      used[c] = 0;
    }
    asg[r] = -1;
  };
  rec(0, 0, 0.0, 0.0);
  return makeResult(best_asg, best, true, nodes, t0);
}

ViewAssignment solveOptimalAssignment(const ViewAssignmentProblem& p, double time_budget_s) {
  const auto t0 = Clock::now();
  validate(p);
  if (p.cost.size() > static_cast<std::size_t>(kMaxRobots))
    throw InputError("cost", std::to_string(p.cost.size()) + " robots; the exact solver handles at most " +
                                 std::to_string(kMaxRobots));
  const std::vector<int> greedy = greedyAssignment(p).candidate_of_robot;
  const VoxelBitsets sets(p);
  BranchAndBound bb(p, sets, time_budget_s, t0);
  return bb.solve(greedy);
}

std::vector<std::vector<std::uint32_t>> candidateVoxelSets(const std::vector<CandidateEvaluation>& candidates,
                                                           std::size_t* distinct) {
  std::unordered_map<VoxelKey, std::uint32_t, VoxelKeyHash> ids;
  std::vector<std::vector<std::uint32_t>> sets;
  sets.reserve(candidates.size());
  for (const auto& e : candidates) {
    std::vector<std::uint32_t> set;
    set.reserve(e.new_voxels.size());
    for (const auto& k : e.new_voxels) set.push_back(ids.emplace(k, static_cast<std::uint32_t>(ids.size())).first->second);
    std::sort(set.begin(), set.end());
    sets.push_back(std::move(set));
  }
  if (distinct) *distinct = ids.size();
  return sets;
}

}  // namespace mapnbv
