#pragma once
// One MAP-NBV decision of robot r_i (paper Algorithm 1, lines 7-9):
//  - candidate views around the predicted cloud;
//  - information gain of a candidate phi: the predicted voxels phi would see (hidden point
//    removal over predicted + observed points, restricted to the camera's FOV and range) that
//    the robot's subgraph has not observed and that lower-ID neighbours have not claimed this
//    round. This is the paper's I(xi_i U phi) - I_seen: what the subgraph has observed covers
//    the trajectories flown so far (their observations are shared and fused), and the claims
//    of the lower-ID members cover the views they chose this round, so only the new part of
//    I(xi_i U phi) counts;
//  - selection: among feasible candidates with gain >= lambda * max gain, the one with the
//    shortest path (RRT-Connect, or Euclidean distance in the free-floating camera setup).
//    Candidates are planned in order of straight-line distance (a lower bound on path length),
//    stopping once none left can beat the best path. When every candidate above the threshold
//    is unreachable, the maximum is recomputed over the remaining ones;
//  - fallback: when no candidate would see anything new, or none with gain is reachable, or the
//    best gain is negligible (below fallback_min_gain x the observed voxels: a prediction that
//    adds only strays), or the prediction adds nothing within a voxel of the observation and only
//    the cut-off continuation gives gain (predictor none: its crumbs would keep the fallback
//    away and the novelty stop would end the mission), the prediction may be what is wrong (views placed around stray points,
//    a shape the network got wrong), not the object covered: the decision is made again on a
//    prediction without learning (`fallback`), and says so. Only if that finds nothing either
//    does the first decision stand. far_side: a closed object goes on behind what is seen, so
//    the observation is reflected about the plane through its farthest point as seen from the
//    robot, facing it (for a compact object seen from one side this is its back; the footprint
//    symmetries would mirror a one-sided patch about its own centre, and put views inside it);
//    principal_symmetry and mirror: the predictors of those names.
//  - what is worth a flight (min_gain_ratio > 0): new surface, the gain voxels more than one
//    voxel from any observed one (a predicted point a fraction of a voxel off the observed
//    surface falls in the next voxel and would count as gain forever), against the predicted
//    surface (the voxels of the prediction, free-space refuted, and of the observation). When
//    the chosen view would see less than min_gain_ratio x that much new surface, the robot
//    holds this round instead of flying for crumbs (it captures in place, adds nothing, and the
//    novelty stop ends its mission once its subgraph's cloud stops growing). 0: every gain
//    counts (the paper). Predicted surface that no view can show (below the ground, inside the
//    object) would keep its gain forever: refute_unseen drops what a view taken was to see and
//    did not.
// A decision comes in two parts, so that a team's rounds scale: prepare() (candidate views and
// the voxels each would see that the robot has not observed: the costly visibility; and the
// paths the selection would plan if no claims came) needs only the robot's own fused state and
// prediction, and runs as soon as they are ready, in parallel with the other robots;
// decide(prepared, claims) then removes what the lower IDs claimed and selects, looking the
// prepared paths up and planning only those the claims make it try besides. A robot whose
// lower IDs will claim (or whose claim-free selection already needs it) also prepares the
// fallback's candidates and paths there: in a large team the claims often leave a high ID
// nothing, and the fallback would otherwise be the costly part of its turn in ID order.
// Decisions are exactly those of doing both at once.
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/completion/predictor.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/planning/candidate_views.h"
#include "mapnbv/planning/path_planner.h"
#include "mapnbv/planning/visibility.h"
#include "mapnbv/sensing/camera_model.h"

namespace mapnbv {

using VoxelKeySet = std::unordered_set<VoxelKey, VoxelKeyHash>;

// What a robot broadcasts to its subgraph after deciding (paper line 11).
struct Claim {
  int robot_id = 0;
  int round = 0;
  CandidateView view;
  std::vector<VoxelKey> voxels;  // predicted voxels the view is expected to observe
};

struct NbvPlannerConfig {
  CandidateViewConfig candidates;
  VisibilityConfig visibility;
  PathPlannerConfig path;
  CameraConfig camera;
  double camera_pitch = 0.0;   // rad, camera mount (0: the paper's horizontal views)
  double voxel_size = 0.2;     // metres, as the fusion's voxel cloud
  double object_size = 0.0;    // metres, the object's longest side (callers set it, no YAML key; 0: unknown)
  double lambda = 0.9;         // information gain threshold (authors' code: 0.9)
  std::string distance = "path";  // path (RRT-Connect through the OctoMap) | euclidean
  int threads = 0;             // 0 = OpenMP default
  // Predicted points in space the (fused) OctoMap knows to be free are refuted by observation:
  // they neither count as gain nor occlude. Without this, a wrong prediction keeps a view that
  // was just captured attractive and the robot stays where it is.
  bool discard_free_space_predictions = true;
  std::string fallback = "far_side";            // none | far_side | principal_symmetry | mirror
  double fallback_min_gain = 0.01;              // x observed voxels: a smaller best gain is no gain
  // false: the fallback only where the claim-free decision needs it (the prediction is what
  // fails). Where only the lower IDs' claims leave a robot no gain, the prediction is covered
  // by the team this round: flying to the far side of its own observation then costs distance
  // for surface the next round's prediction will place anyway. true: either (before 2026-12).
  bool fallback_after_claims = true;
  double min_gain_ratio = 0.0;                  // x predicted surface voxels: less is not worth a flight
  // Predicted voxels that a view the robot took was to see, and that its observation does not
  // hold within one voxel after the capture, are refuted by looking (as known-free space
  // refutes): the caller keeps them (unseenAfterLooking) and passes them to prepare().
  bool refute_unseen = false;
  // Past an observed top or bottom that the images cut off (space not yet observed beyond it),
  // the object goes on this x the observed height in the plan: candidate placement and gain
  // (planning/continuation.h; 0: off, the paper's planner).
  double continuation_of_height = 0.0;

  // Reads keys lambda, distance, voxel_size, camera_pitch_deg, threads,
  // discard_free_space_predictions, fallback, fallback_min_gain, fallback_after_claims, min_gain_ratio,
  // refute_unseen, continuation_of_height and the sub-maps
  // candidates, visibility, path_planner, camera; rejects unknown keys.
  static NbvPlannerConfig fromConfig(ConfigReader& reader);
  static const std::vector<std::string>& fallbackTypes();  // the values `fallback` takes
  // The worth-a-flight, fallback and continuation keys (min_gain_ratio, refute_unseen,
  // fallback*, continuation_of_height), checked;
  // absent keys keep their values. Also read per strategy, for experiments that compare them.
  void readWorthAndFallbackKeys(ConfigReader& reader);
};

struct CandidateEvaluation {
  CandidateView view;
  std::vector<VoxelKey> new_voxels;  // visible, unobserved, unclaimed predicted voxels
  std::size_t gain = 0;
  double straight_line = 0.0;
  bool planned = false;
  bool feasible = false;
  double distance = 0.0;  // control effort when planned and feasible
  PlannedPath path;
};

struct NbvDecision {
  enum class Status { kChosen, kNoGain, kNoFeasibleCandidate };
  Status status = Status::kNoGain;
  int index = -1;  // into candidates
  std::size_t max_gain = 0;
  std::vector<CandidateEvaluation> candidates;
  double planning_ms = 0.0;
  int paths_planned = 0;
  int path_timeouts = 0;  // path queries cut by the planner's CPU-time cap (path_planner.max_time)
  int path_boxed_in = 0;  // path queries refused: no search could take a step from here (PathPlanner::boxedIn)
  double prepare_ms = 0.0;  // of planning_ms: before the claims (visibility of every candidate)
  double select_ms = 0.0;   // of planning_ms: after the claims (what a round waits for in ID order)
  std::string fallback;  // non-empty: why the decision was made on the fallback prediction
  std::size_t min_gain = 0;  // min_gain_ratio > 0: the new surface worth a flight (voxels)
  std::size_t continued_points = 0;  // planned on the observation continued past a cut-off edge
  std::string view_space;  // that placed the candidates (generateCandidateViews' placed_by)
  bool view_space_switched = false;  // another than the configured one (pitched_cap_or_contour's contour)

  const CandidateEvaluation& chosen() const { return candidates.at(index); }
  std::string describe() const;
};

// A path query's answer, kept for the selection (per candidate).
struct PathQuery {
  bool known = false;
  std::optional<PlannedPath> path;  // nullopt: unreachable
  bool timed_out = false;           // cut by path_planner.max_time
  bool boxed_in = false;            // refused: an earlier search could not leave the start
};

// What a robot computes before its lower IDs' claims arrive (NbvPlanner::prepare).
struct PreparedDecision {
  Transform pose = Transform::Identity();
  PointCloud observed;                          // for the fallback
  const SceneOccupancy* occupancy = nullptr;    // not owned: must outlive decide()
  std::vector<CandidateEvaluation> candidates;  // new_voxels: visible and unobserved, claims not yet removed
  // min_gain_ratio > 0 only: the voxels of the prediction (free-space refuted) and the
  // observation, and the observed voxels with their 26 neighbours (NbvPlanner::newSurface).
  std::size_t surface_voxels = 0;
  std::shared_ptr<const VoxelKeySet> near_observed;
  std::shared_ptr<const VoxelKeySet> refuted;  // predicted voxels refuted by looking (may be null)
  Eigen::AlignedBox3d predicted_box;            // the path planner's bounds
  Eigen::AlignedBox3d views_box;                // the start and every candidate view: in bounds too
  // Paths to the candidates that the selection without claims plans (distance: path), planned
  // here, before the claims: the selection in ID order then looks most of them up instead of
  // planning them while the higher IDs wait. Each query is seeded by its start and goal, so a
  // looked-up path is the one the selection would have planned.
  std::vector<PathQuery> paths;
  // The same for the fallback prediction (null: prepared after the claims, if they need it).
  std::shared_ptr<const PreparedDecision> fallback;
  // Why the decision without claims calls for the fallback (empty: it does not).
  std::string claim_free_fallback;
  // Every predicted point lies within one voxel of the observation, so only the continuation's
  // points could give gain: the fallback decides however much gain they give.
  bool prediction_adds_nothing = false;
  std::size_t continued_points = 0;  // added past a cut-off top or bottom (continuation_of_height)
  std::string view_space;  // that placed the candidates (generateCandidateViews' placed_by)
  double prepare_ms = 0.0;
};

class NbvPlanner {
 public:
  explicit NbvPlanner(const NbvPlannerConfig& config);

  // `occupancy` may be null when distance == euclidean. Throws InputError on an empty
  // prediction (nothing to plan around).
  NbvDecision decide(const Transform& current_pose, const PointCloud& observed, const PointCloud& predicted,
                     const SceneOccupancy* occupancy, const std::vector<Claim>& lower_id_claims) const;
  // The same decision in its two parts (see the top of this file). `claims_expected`: lower IDs
  // will claim this round, so the fallback is prepared too (it changes no decision, only when
  // the work is done).
  // `refuted`: predicted voxels refuted by looking (refute_unseen); the prediction and the
  // fallback lose their points there.
  PreparedDecision prepare(const Transform& current_pose, const PointCloud& observed, const PointCloud& predicted,
                           const SceneOccupancy* occupancy, bool claims_expected = false,
                           std::shared_ptr<const VoxelKeySet> refuted = nullptr) const;
  NbvDecision decide(const PreparedDecision& prepared, const std::vector<Claim>& lower_id_claims) const;

  // The gain part alone (also used by the centralized strategies). With `occupancy`, predicted
  // points in known-free space are discarded first (discard_free_space_predictions).
  std::vector<CandidateEvaluation> evaluateGains(const std::vector<CandidateView>& views, const PointCloud& observed,
                                                 const PointCloud& predicted, const std::vector<Claim>& claims,
                                                 const SceneOccupancy* occupancy = nullptr) const;
  // The points the cut-off continuation adds to `predicted` (planning/continuation.h; empty when
  // continuation_of_height is 0, without `occupancy` or where nothing is cut off). The view space
  // and the gains are computed on `predicted` plus these (also by the centralized strategies).
  PointCloud continuation(const PointCloud& observed, const PointCloud& predicted,
                          const SceneOccupancy* occupancy) const;
  // Of the voxels a view was to see (its claim), those that `observed` (after its capture)
  // holds nowhere within one voxel: refuted by looking (refute_unseen).
  VoxelKeySet unseenAfterLooking(const std::vector<VoxelKey>& expected, const PointCloud& observed) const;
  // What of `c`'s gain is new surface (not next to an observed voxel); its gain without the set.
  static std::size_t newSurface(const CandidateEvaluation& c, const PreparedDecision& p);
  const NbvPlannerConfig& config() const { return config_; }
  Transform cameraPose(const CandidateView& v) const;

 private:
  // With `record`, every path query's answer is stored there (by candidate); without it, the
  // answers in prepared.paths are used where known.
  NbvDecision select(const PreparedDecision& prepared, const std::vector<Claim>& lower_id_claims,
                     std::vector<PathQuery>* record = nullptr) const;
  // prepare() without the fallback.
  PreparedDecision prepareCandidates(const Transform& current_pose, const PointCloud& observed,
                                     const PointCloud& predicted, const SceneOccupancy* occupancy,
                                     NbvDecision* claim_free = nullptr) const;
  // Why `d` (made on the prediction) calls for the fallback; empty: it does not.
  std::string fallbackReason(const NbvDecision& d, const PointCloud& observed) const;
  PointCloud fallbackPrediction(const PointCloud& observed, const Transform& pose) const;
  // Whether some predicted point lies farther than one voxel (26-neighbourhood) from `observed`.
  bool addsToObservation(const PointCloud& predicted, const PointCloud& observed) const;
  // Visible predicted voxels of each view that `observed` does not hold (sorted keys); with
  // `surface_voxels`, the voxels of the (free-space refuted) prediction and the observation.
  std::vector<CandidateEvaluation> visibleUnobserved(const std::vector<CandidateView>& views, const PointCloud& observed,
                                                     const PointCloud& predicted, const SceneOccupancy* occupancy,
                                                     std::size_t* surface_voxels = nullptr) const;
  PointCloud withoutRefuted(const PointCloud& predicted, const VoxelKeySet* refuted) const;
  // min_gain_ratio x the prepared prediction's surface voxels (0: the ratio is off).
  std::size_t minGain(const PreparedDecision& p) const;

  NbvPlannerConfig config_;
  std::unique_ptr<Predictor> fallback_;
  CameraModel camera_;
  Transform T_base_camera_;
  std::unique_ptr<VisibilityEstimator> visibility_;
};

}  // namespace mapnbv
