#include "mapnbv/planning/nbv_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>
#include <unordered_set>

#include <omp.h>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/planning/continuation.h"

namespace mapnbv {

NbvPlannerConfig NbvPlannerConfig::fromConfig(ConfigReader& r) {
  NbvPlannerConfig c;
  r.get("lambda", &c.lambda);
  r.get("distance", &c.distance);
  r.get("voxel_size", &c.voxel_size);
  double pitch_deg = 0.0;
  r.get("camera_pitch_deg", &pitch_deg);
  c.camera_pitch = pitch_deg * M_PI / 180.0;
  r.get("threads", &c.threads);
  r.get("discard_free_space_predictions", &c.discard_free_space_predictions);
  c.readWorthAndFallbackKeys(r);
  ConfigReader cand = r.child("candidates");
  c.candidates = CandidateViewConfig::fromConfig(cand);
  cand.rejectUnknownKeys();
  ConfigReader vis = r.child("visibility");
  c.visibility = VisibilityConfig::fromConfig(vis);
  vis.rejectUnknownKeys();
  ConfigReader path = r.child("path_planner");
  c.path = PathPlannerConfig::fromConfig(path);
  path.rejectUnknownKeys();
  ConfigReader cam = r.child("camera");
  c.camera = CameraConfig::fromConfig(cam);
  c.candidates.forCamera(c.camera);
  r.checkRange("lambda", c.lambda, 0.0, 1.0);
  r.checkOneOf("distance", c.distance, {"path", "euclidean"});
  r.checkPositive("voxel_size", c.voxel_size);
  r.checkRange("camera_pitch_deg", pitch_deg, -90.0, 90.0);
  c.visibility.point_spacing = c.voxel_size;
  return c;
}

void NbvPlannerConfig::readWorthAndFallbackKeys(ConfigReader& r) {
  r.get("min_gain_ratio", &min_gain_ratio);
  r.checkRange("min_gain_ratio", min_gain_ratio, 0.0, 1.0);
  r.get("refute_unseen", &refute_unseen);
  r.get("fallback", &fallback);
  r.checkOneOf("fallback", fallback, fallbackTypes());
  r.get("fallback_min_gain", &fallback_min_gain);
  r.checkRange("fallback_min_gain", fallback_min_gain, 0.0, 1.0);
  r.get("fallback_after_claims", &fallback_after_claims);
  r.get("continuation_of_height", &continuation_of_height);
  r.checkRange("continuation_of_height", continuation_of_height, 0.0, 10.0);
}

const std::vector<std::string>& NbvPlannerConfig::fallbackTypes() {
  static const std::vector<std::string> types{"none", "far_side", "principal_symmetry", "mirror"};
  return types;
}

std::string NbvDecision::describe() const {
  std::ostringstream s;
  switch (status) {
    case Status::kChosen:
      s << "view " << index << " gain " << chosen().gain << "/" << max_gain << " distance " << chosen().distance << " m";
      break;
    case Status::kNoGain:
      if (max_gain > 0)
        s << "no reachable view would see " << min_gain << " voxels of new surface: holding position";
      else
        s << "no candidate view would see anything new";
      break;
    case Status::kNoFeasibleCandidate: s << "no candidate view with gain is reachable: holding position"; break;
  }
  s << " (" << candidates.size() << " candidates, " << paths_planned << " paths planned, " << planning_ms << " ms)";
  if (!fallback.empty()) s << "; on the fallback prediction: " << fallback;
  if (path_boxed_in > 0)
    s << "; boxed in: no path search could leave the robot's position (" << path_boxed_in << " views not searched)";
  if (view_space_switched) s << "; views on " << view_space << " (the configured rings would stand beyond the camera's range)";
  if (continued_points > 0) s << "; planned with the object going on past a cut-off edge (" << continued_points << " points)";
  return s.str();
}

NbvPlanner::NbvPlanner(const NbvPlannerConfig& config)
    : config_(config), camera_(CameraModel::fromConfig(config.camera)), visibility_(VisibilityEstimator::create(config.visibility)) {
  // The view spaces tile by this camera's footprint and keep within its range.
  config_.candidates.forCamera(config.camera);
  T_base_camera_ = Transform::Identity();
  T_base_camera_.linear() =
      Eigen::AngleAxisd(config.camera_pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * opticalToBodyRotation();
  if (config.fallback != "none" && config.fallback != "far_side") {
    PredictorConfig pc;
    pc.type = config.fallback;
    pc.filter.voxel_size = config.voxel_size;
    fallback_ = Predictor::create(pc);
  }
}

Transform NbvPlanner::cameraPose(const CandidateView& v) const { return v.pose() * T_base_camera_; }

std::vector<CandidateEvaluation> NbvPlanner::visibleUnobserved(const std::vector<CandidateView>& views,
                                                               const PointCloud& observed, const PointCloud& predicted_in,
                                                               const SceneOccupancy* occupancy,
                                                               std::size_t* surface_voxels) const {
  const bool discard = occupancy && config_.discard_free_space_predictions;
  const PointCloud kept = discard ? notKnownFree(predicted_in, *occupancy) : PointCloud{};
  const PointCloud& predicted = discard ? kept : predicted_in;
  VoxelCloud observed_voxels(config_.voxel_size);
  observed_voxels.insert(observed);
  if (surface_voxels) {
    VoxelCloud surface = observed_voxels;
    surface.insert(predicted);
    *surface_voxels = surface.size();
  }
  // Observed points occlude too: visibility runs on predicted + observed; gain counts the
  // predicted points in voxels not observed yet, so only those need an answer.
  PointCloud all = predicted;
  all.insert(all.end(), observed.begin(), observed.end());
  std::vector<int> targets;
  std::vector<VoxelKey> target_keys(predicted.size());
  for (int i = 0; i < static_cast<int>(predicted.size()); ++i) {
    target_keys[i] = observed_voxels.keyOf(predicted[i]);
    if (!observed_voxels.containsKey(target_keys[i])) targets.push_back(i);
  }
  std::vector<Transform> poses;
  for (const auto& v : views) poses.push_back(cameraPose(v));
  const std::vector<std::vector<int>> visible = visibility_->visibleTargets(all, targets, camera_, poses, config_.threads);

  std::vector<CandidateEvaluation> out(views.size());
  const int n = static_cast<int>(views.size());
#pragma omp parallel for schedule(dynamic, 1) num_threads(config_.threads > 0 ? config_.threads : omp_get_max_threads())
  for (int k = 0; k < n; ++k) {
    CandidateEvaluation& e = out[k];
    e.view = views[k];
    std::unordered_set<VoxelKey, VoxelKeyHash> keys;
    for (int i : visible[k]) keys.insert(target_keys[i]);
    e.new_voxels.assign(keys.begin(), keys.end());
    // Sorted: the claim a robot broadcasts is then independent of hash order (determinism).
    std::sort(e.new_voxels.begin(), e.new_voxels.end(), [](const VoxelKey& a, const VoxelKey& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    e.gain = e.new_voxels.size();
  }
  return out;
}

namespace {
// Removes the claimed voxels from each candidate's (sorted) new voxels; the order stays.
void removeClaimed(const std::vector<Claim>& claims, std::vector<CandidateEvaluation>* candidates) {
  if (claims.empty()) return;
  std::unordered_set<VoxelKey, VoxelKeyHash> claimed;
  for (const auto& c : claims) claimed.insert(c.voxels.begin(), c.voxels.end());
  for (auto& e : *candidates) {
    e.new_voxels.erase(std::remove_if(e.new_voxels.begin(), e.new_voxels.end(),
                                      [&](const VoxelKey& k) { return claimed.count(k) > 0; }),
                       e.new_voxels.end());
    e.gain = e.new_voxels.size();
  }
}
}  // namespace

std::vector<CandidateEvaluation> NbvPlanner::evaluateGains(const std::vector<CandidateView>& views,
                                                           const PointCloud& observed, const PointCloud& predicted,
                                                           const std::vector<Claim>& claims,
                                                           const SceneOccupancy* occupancy) const {
  std::vector<CandidateEvaluation> out = visibleUnobserved(views, observed, predicted, occupancy);
  removeClaimed(claims, &out);
  return out;
}

namespace {
// The observation plus its reflection about the plane, facing the robot, through the observed
// point farthest from it along its view of the observation's centroid (the fallback far_side).
PointCloud farSide(const PointCloud& observed, const Eigen::Vector3d& robot) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& p : observed) c += p.cast<double>();
  c /= static_cast<double>(observed.size());
  Eigen::Vector3d v = c - robot;
  v.z() = 0.0;  // horizontal: objects stand on the ground
  if (v.norm() < 1e-9) return observed;
  v.normalize();
  double far = -1e300;
  for (const auto& p : observed) far = std::max(far, (p.cast<double>() - robot).dot(v));
  PointCloud out = observed;
  out.reserve(2 * observed.size());
  for (const auto& p : observed) {
    const double t = (p.cast<double>() - robot).dot(v);
    out.push_back((p.cast<double>() + 2.0 * (far - t) * v).cast<float>());
  }
  return out;
}
}  // namespace

namespace {
double msSince(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

NbvDecision NbvPlanner::decide(const Transform& current_pose, const PointCloud& observed, const PointCloud& predicted,
                               const SceneOccupancy* occupancy, const std::vector<Claim>& lower_id_claims) const {
  return decide(prepare(current_pose, observed, predicted, occupancy), lower_id_claims);
}

namespace {
// `k` and its 26 neighbours: "within one voxel" for new surface and refutation.
template <typename F>
void forNeighbourhood(const VoxelKey& k, F&& f) {
  for (int dx = -1; dx <= 1; ++dx)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dz = -1; dz <= 1; ++dz) f(VoxelKey(k + VoxelKey(dx, dy, dz)));
}

bool withinOneVoxel(const VoxelCloud& voxels, const VoxelKey& k) {
  bool near = false;
  forNeighbourhood(k, [&](const VoxelKey& n) { near = near || voxels.containsKey(n); });
  return near;
}
}  // namespace

VoxelKeySet NbvPlanner::unseenAfterLooking(const std::vector<VoxelKey>& expected, const PointCloud& observed) const {
  VoxelCloud observed_voxels(config_.voxel_size);
  observed_voxels.insert(observed);
  VoxelKeySet out;
  for (const VoxelKey& k : expected)
    if (!withinOneVoxel(observed_voxels, k)) out.insert(k);
  return out;
}

PointCloud NbvPlanner::withoutRefuted(const PointCloud& predicted, const VoxelKeySet* refuted) const {
  if (!refuted || refuted->empty()) return predicted;
  const VoxelCloud grid(config_.voxel_size);
  PointCloud out;
  out.reserve(predicted.size());
  for (const auto& q : predicted)
    if (!refuted->count(grid.keyOf(q))) out.push_back(q);
  return out;
}

PreparedDecision NbvPlanner::prepare(const Transform& current_pose, const PointCloud& observed,
                                     const PointCloud& predicted_in, const SceneOccupancy* occupancy,
                                     bool claims_expected, std::shared_ptr<const VoxelKeySet> refuted) const {
  const auto t0 = std::chrono::steady_clock::now();
  NbvDecision claim_free;
  const PointCloud predicted = withoutRefuted(predicted_in, refuted.get());
  PreparedDecision p = prepareCandidates(current_pose, observed, predicted, occupancy, &claim_free);
  p.refuted = refuted;
  p.claim_free_fallback = fallbackReason(claim_free, observed);
  // Only the continuation shows anything new: its crumbs are no reason to stay on this prediction.
  p.prediction_adds_nothing = p.continued_points > 0 && !observed.empty() && !addsToObservation(predicted, observed);
  if (p.prediction_adds_nothing && p.claim_free_fallback.empty())
    p.claim_free_fallback = "only the cut-off continuation would show anything new";
  // Claims only take gain away: a claim-free decision that needs the fallback means every
  // decision of this round does. Claims alone need it only with fallback_after_claims.
  if (config_.fallback != "none" && !observed.empty() &&
      ((claims_expected && config_.fallback_after_claims) || !p.claim_free_fallback.empty()))
    p.fallback = std::make_shared<const PreparedDecision>(
        prepareCandidates(current_pose, observed,
                          withoutRefuted(fallbackPrediction(observed, current_pose), refuted.get()), occupancy));
  p.prepare_ms = msSince(t0);
  return p;
}

PointCloud NbvPlanner::continuation(const PointCloud& observed, const PointCloud& predicted,
                                   const SceneOccupancy* occupancy) const {
  if (!occupancy || !(config_.continuation_of_height > 0.0)) return {};
  return cutOffContinuation(observed, predicted, *occupancy,
                            ContinuationConfig{config_.continuation_of_height, config_.voxel_size,
                                               config_.path.ground_height, config_.object_size});
}

PreparedDecision NbvPlanner::prepareCandidates(const Transform& current_pose, const PointCloud& observed,
                                               const PointCloud& predicted_in, const SceneOccupancy* occupancy,
                                               NbvDecision* claim_free) const {
  const auto t0 = std::chrono::steady_clock::now();
  PreparedDecision p;
  p.pose = current_pose;
  p.observed = observed;
  p.occupancy = occupancy;
  PointCloud continued;
  const PointCloud past = continuation(observed, predicted_in, occupancy);
  if (!past.empty()) {
    continued = predicted_in;
    continued.insert(continued.end(), past.begin(), past.end());
    p.continued_points = past.size();
  }
  const PointCloud& predicted = p.continued_points > 0 ? continued : predicted_in;
  const std::vector<CandidateView> views = generateCandidateViews(predicted, config_.candidates, occupancy, &p.view_space);
  p.candidates = visibleUnobserved(views, observed, predicted, occupancy,
                                   config_.min_gain_ratio > 0.0 ? &p.surface_voxels : nullptr);
  p.predicted_box = boundingBox(predicted);
  p.views_box.extend(current_pose.translation());
  for (const auto& v : views) p.views_box.extend(v.position);
  NbvDecision d;
  if (config_.distance == "path" && occupancy) {  // the paths the selection will most likely need
    std::vector<PathQuery> paths(p.candidates.size());
    d = select(p, {}, &paths);
    p.paths = std::move(paths);
  } else if (claim_free) {
    d = select(p, {});
  }
  if (config_.min_gain_ratio > 0.0) {
    auto near = std::make_shared<VoxelKeySet>();
    VoxelCloud observed_voxels(config_.voxel_size);
    observed_voxels.insert(observed);
    observed_voxels.forEachKey(
        [&](const VoxelKey& k) { forNeighbourhood(k, [&](const VoxelKey& n) { near->insert(n); }); });
    p.near_observed = std::move(near);
  }
  if (claim_free) *claim_free = std::move(d);
  p.prepare_ms = msSince(t0);
  return p;
}

std::size_t NbvPlanner::newSurface(const CandidateEvaluation& c, const PreparedDecision& p) {
  if (!p.near_observed) return c.gain;
  return static_cast<std::size_t>(std::count_if(c.new_voxels.begin(), c.new_voxels.end(),
                                                [&](const VoxelKey& k) { return p.near_observed->count(k) == 0; }));
}

std::string NbvPlanner::fallbackReason(const NbvDecision& d, const PointCloud& observed) const {
  const bool negligible = d.status == NbvDecision::Status::kChosen &&
                          static_cast<double>(d.max_gain) < config_.fallback_min_gain * static_cast<double>(observed.size());
  if (d.status == NbvDecision::Status::kChosen && !negligible) return "";
  return negligible ? "the best gain (" + std::to_string(d.max_gain) + " voxels) is negligible"
         : d.status == NbvDecision::Status::kNoGain ? "no candidate view would see anything new"
                                                    : "no candidate view with gain was reachable";
}

std::size_t NbvPlanner::minGain(const PreparedDecision& p) const {
  return static_cast<std::size_t>(std::ceil(config_.min_gain_ratio * static_cast<double>(p.surface_voxels)));
}

bool NbvPlanner::addsToObservation(const PointCloud& predicted, const PointCloud& observed) const {
  VoxelCloud observed_voxels(config_.voxel_size);
  observed_voxels.insert(observed);
  return std::any_of(predicted.begin(), predicted.end(),
                     [&](const Point& q) { return !withinOneVoxel(observed_voxels, observed_voxels.keyOf(q)); });
}

PointCloud NbvPlanner::fallbackPrediction(const PointCloud& observed, const Transform& pose) const {
  return fallback_ ? fallback_->predict(observed) : farSide(observed, pose.translation());
}

NbvDecision NbvPlanner::decide(const PreparedDecision& prepared, const std::vector<Claim>& lower_id_claims) const {
  const auto t0 = std::chrono::steady_clock::now();
  const PointCloud& observed = prepared.observed;
  NbvDecision d = select(prepared, lower_id_claims);
  double prepare_ms = prepared.prepare_ms;
  const PreparedDecision* worth = &prepared;  // what the decision was made on
  std::string why = fallbackReason(d, observed);
  if (why.empty() && prepared.prediction_adds_nothing) why = prepared.claim_free_fallback;
  if (!config_.fallback_after_claims && prepared.claim_free_fallback.empty()) why.clear();  // the claims' doing
  PreparedDecision late;
  if (!why.empty() && config_.fallback != "none" && !observed.empty()) {
    // Prepared before the claims where they were expected; otherwise here, after them.
    const PreparedDecision* again = prepared.fallback.get();
    if (!again) {
      late = prepareCandidates(prepared.pose, observed,
                               withoutRefuted(fallbackPrediction(observed, prepared.pose), prepared.refuted.get()),
                               prepared.occupancy);
      again = &late;
    }
    NbvDecision f = select(*again, lower_id_claims);
    if (f.status == NbvDecision::Status::kChosen && f.max_gain > d.max_gain) {
      worth = again;
      f.fallback = why + std::string(" on the prediction; planned on ") + config_.fallback + " of the observation";
      f.paths_planned += d.paths_planned;
      f.path_timeouts += d.path_timeouts;
      f.path_boxed_in += d.path_boxed_in;
      d = std::move(f);
    }
  }
  d.continued_points = worth->continued_points;
  d.view_space = worth->view_space;
  d.view_space_switched = !d.view_space.empty() && d.view_space != config_.candidates.type;
  // Not worth a flight (min_gain_ratio): hold this round.
  d.min_gain = minGain(prepared);
  if (d.status == NbvDecision::Status::kChosen && d.min_gain > 0 && newSurface(d.chosen(), *worth) < d.min_gain) {
    d.status = NbvDecision::Status::kNoGain;
    d.index = -1;
  }
  d.select_ms = msSince(t0);
  d.prepare_ms = prepare_ms;
  d.planning_ms = d.prepare_ms + d.select_ms;
  return d;
}

NbvDecision NbvPlanner::select(const PreparedDecision& prepared, const std::vector<Claim>& lower_id_claims,
                               std::vector<PathQuery>* record) const {
  NbvDecision d;
  d.candidates = prepared.candidates;
  removeClaimed(lower_id_claims, &d.candidates);
  const SceneOccupancy* occupancy = prepared.occupancy;
  const Eigen::Vector3d here = prepared.pose.translation();
  for (auto& c : d.candidates) c.straight_line = (c.view.position - here).norm();

  std::unique_ptr<PathPlanner> planner;  // made when a query is not looked up
  const bool use_paths = config_.distance == "path";
  if (use_paths && !occupancy) throw InputError("occupancy", "path distances need the scene OctoMap");
  int looked_up_timeouts = 0, looked_up_boxed_in = 0;
  auto pathTo = [&](int k) -> std::optional<PlannedPath> {
    if (!record && k < static_cast<int>(prepared.paths.size()) && prepared.paths[k].known) {
      looked_up_timeouts += prepared.paths[k].timed_out ? 1 : 0;
      looked_up_boxed_in += prepared.paths[k].boxed_in ? 1 : 0;
      return prepared.paths[k].path;
    }
    if (!planner) planner = std::make_unique<PathPlanner>(*occupancy, prepared.predicted_box, config_.path, prepared.views_box);
    const int timeouts_before = planner->timeouts(), boxed_before = planner->boxedIn();
    auto path = planner->plan(here, d.candidates[k].view.position);
    if (record) (*record)[k] = {true, path, planner->timeouts() > timeouts_before, planner->boxedIn() > boxed_before};
    return path;
  };

  std::vector<char> excluded(d.candidates.size(), 0);  // found unreachable
  while (true) {
    std::size_t max_gain = 0;
    for (size_t k = 0; k < d.candidates.size(); ++k)
      if (!excluded[k]) max_gain = std::max(max_gain, d.candidates[k].gain);
    if (d.max_gain == 0) d.max_gain = max_gain;
    if (max_gain == 0) {
      d.status = d.max_gain == 0 ? NbvDecision::Status::kNoGain : NbvDecision::Status::kNoFeasibleCandidate;
      break;
    }
    std::vector<int> eligible;
    for (size_t k = 0; k < d.candidates.size(); ++k)
      if (!excluded[k] && d.candidates[k].gain > 0 && d.candidates[k].gain >= config_.lambda * max_gain)
        eligible.push_back(static_cast<int>(k));
    std::stable_sort(eligible.begin(), eligible.end(),
                     [&](int a, int b) { return d.candidates[a].straight_line < d.candidates[b].straight_line; });
    int best = -1;
    for (int k : eligible) {
      CandidateEvaluation& c = d.candidates[k];
      if (best >= 0 && c.straight_line >= d.candidates[best].distance) break;  // cannot be shorter
      c.planned = true;
      if (use_paths) {
        ++d.paths_planned;
        const auto path = pathTo(k);
        c.feasible = path.has_value();
        if (c.feasible) {
          c.path = *path;
          c.distance = path->length;
        }
      } else {
        c.feasible = true;
        c.path.waypoints = {here, c.view.position};
        c.distance = c.path.length = c.straight_line;
      }
      if (!c.feasible) {
        excluded[k] = 1;
        continue;
      }
      if (best < 0 || c.distance < d.candidates[best].distance) best = k;
    }
    if (best >= 0) {
      d.status = NbvDecision::Status::kChosen;
      d.index = best;
      break;
    }
    // Everything above the threshold is unreachable: threshold again over the rest.
  }
  d.path_timeouts = looked_up_timeouts + (planner ? planner->timeouts() : 0);
  d.path_boxed_in = looked_up_boxed_in + (planner ? planner->boxedIn() : 0);
  return d;
}

}  // namespace mapnbv
