#pragma once
// Simulated partial observations of one object, for the completion network's training data
// (tools/make_completion_data.cc) and its evaluation (tools/evaluate_completion.cc): depth views
// from given camera poses, ray cast against the scene, with a depth camera's faults (noise that
// grows with range, dropped pixels, occluders in front of the object), segmented as the robots
// segment them. Also where the views come from: the planner's own view spaces (evaluation), or
// a wide random spread of team-like and scattered views (training), 1 to many views.
#include <string>
#include <vector>

#include "mapnbv/common/random.h"
#include "mapnbv/common/types.h"
#include "mapnbv/planning/candidate_views.h"
#include "mapnbv/sensing/camera_model.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/scene.h"

namespace mapnbv {

struct DepthFaults {
  double noise_stddev = 0.003;     // x object size: Gaussian depth noise at any range
  double noise_quadratic = 0.0;    // + x object size x (range / object size)^2 (stereo-like)
  double dropout = 0.0;            // fraction of the object's pixels lost
  double occluder_prob = 0.0;      // per view: chance of 1-3 occluders (elliptic image regions)
  double occluder_max_area = 0.2;  // largest fraction of the image one occluder covers
};

// Renders and segments one view per camera pose (T_world_camera, optical frame); the random
// faults come from `rng`. `object_size` scales the noise.
std::vector<SegmentedFrame> observeViews(const Scene& scene, const CameraModel& camera,
                                         const std::vector<Transform>& cameras, const DepthFaults& faults,
                                         double object_size, Rng& rng);

// Optical frame of a camera at `position` facing yaw `yaw` and pitched down by `pitch` (rad).
Transform cameraPose(const Eigen::Vector3d& position, double yaw, double pitch);
// Optical frame of a candidate view (the planner's base_link pose, camera pitched by the view's
// gimbal pitch plus the mount's `mount_pitch`).
Transform cameraPose(const CandidateView& view, double mount_pitch = 0.0);

// How the views of one evaluation sample lie on a view space's rings.
enum class ViewPattern { kOne, kAdjacent, kOpposite, kSpread3, kMany };
const char* viewPatternName(ViewPattern p);
std::vector<ViewPattern> allViewPatterns();

// Views of `pattern` among `candidates` (a view space around the object, e.g. the paper's
// rings, candidate_views.h): one view; two neighbours on a ring; two opposite on a ring; three
// 120 degrees apart on a ring; 4..8 distinct views anywhere. Indices into candidates.
std::vector<int> pickViews(const std::vector<CandidateView>& candidates, ViewPattern pattern, Rng& rng);

// Training views: everything the planner meets in a mission, from 1 view to nearly complete.
struct TrainingViewConfig {
  int views_min = 1;
  int views_max = 8;
  double distance_min = 1.2;       // x the object's 3-D half-diagonal
  double distance_max = 2.0;
  double distance_margin = 0.1;    // + x object size
  double pitched_prob = 0.5;       // a sample's views look at the centre (else horizontal)
  double cap_prob = 0.15;          // per view: from above the top (cap views)
  // Azimuth patterns of a sample (relative weights): a team that starts together (within
  // +/- cluster_deg), opposite sides, evenly spread, independent.
  double clustered_weight = 0.35, opposite_weight = 0.15, spread_weight = 0.3, random_weight = 0.2;
  double cluster_deg = 60.0;
};

// Camera poses for one training sample around `box`; `pattern` names the azimuth pattern used.
std::vector<Transform> sampleTrainingViews(const Eigen::AlignedBox3f& box, const TrainingViewConfig& config, Rng& rng,
                                           std::string* pattern);

}  // namespace mapnbv
