#pragma once
// What the planner plans on: a prediction made consistent with what was observed.
//   - the observed cloud is kept as it is (PoinTr and SnowflakeNet keep their input points);
//   - a predicted point near an observed one adds nothing: the observation is better there;
//   - the network's own per-point error estimate drops the points it is unsure of;
//   - strays are dropped: a point whose mean distance to its k nearest predicted neighbours is
//     more than outlier_factor times the median of those means (a median, unlike the mean and
//     standard deviation of PCL's statistical filter, is not moved by the strays themselves);
//   - the extent is bounded by the object's size: the object's longest side is object_size, so
//     each coordinate of an object point lies within object_size of the far end of the observed
//     extent (per axis: [observed max - size, observed min + size]); points outside that box,
//     grown by a tolerance, cannot be on the object and are dropped. This bound does not cut the
//     back of an object seen from one side, however thin the observation is in depth;
//   - optionally (enclosed_max_open >= 0), points the observed surface encloses: a point from
//     which (almost) every one of 26 rays meets an observed voxel before it leaves the
//     observation's box lies inside the object, where no camera outside sees it. A point on an
//     unseen side or under the object has open directions; one deep in a narrow opening (a
//     cooling tower's inner wall) has few and is dropped too, which costs missions coverage, so
//     it is off by default (models_onnx/MODEL.md).
// So as more is observed the prediction approaches the observation, never drifts from it. (The
// planner also drops predicted points in space its OctoMap knows to be free: nbv_planner.h.)
#include <vector>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"

namespace mapnbv {

struct PredictionFilterConfig {
  bool enabled = true;             // false: the predictor's raw output (evaluation)
  double voxel_size = 0.2;         // metres: the fused cloud's voxel (callers set it from fusion)
  double observed_radius = 1.5;    // x voxel_size: predicted points this close to an observed one are dropped
  double max_error = 0.0;          // x the observation's radius: network points with a larger predicted error are dropped (0: keep)
  int outlier_neighbours = 8;      // stray removal over the predicted points (0: off)
  double outlier_factor = 3.0;     // drop mean-neighbour distances above factor x their median
  double object_size = 0.0;        // metres: the object's longest side (callers set it; 0: the observed box's)
  double extent_margin = 0.1;      // x object_size: tolerance of the size bound (< 0: off)
  int enclosed_max_open = -1;      // a point with at most this many of its 26 rays escaping the observation is inside it (-1: off)

  // Reads the keys above (except voxel_size and object_size); does not reject unknown keys.
  static PredictionFilterConfig fromConfig(ConfigReader& reader);
};

struct FilterStats {
  std::size_t raw = 0, near_observed = 0, uncertain = 0, outside_extent = 0, enclosed = 0, outliers = 0, kept = 0;
};

// `errors` (optional, one per predicted point): the network's predicted RMS error of each point,
// in units of the observation's radius (normalization.h's scale). Returns observed + kept.
PointCloud filterPrediction(const PointCloud& observed, const PointCloud& predicted, const std::vector<float>* errors,
                            const PredictionFilterConfig& config, FilterStats* stats = nullptr);

}  // namespace mapnbv
