#pragma once
// Normalisation of a partial (fused, object-only) cloud for the point-cloud completion network.
// The training-data generator (tools/make_completion_data.cc) and the ROS prediction node use
// exactly these functions, so the network sees the same frame in training and in flight:
//
//   centre = centre of the partial cloud's axis-aligned bounding box (world / gravity-aligned axes)
//   scale  = max_i |p_i - centre| over the partial points
//   normalised point = (p - centre) / scale      (partial max norm = 1; no rotation)
//
// The ground truth / prediction is expressed in the same frame (normalised with the partial's
// centre and scale), and a prediction is mapped back with denormalize().
#include "mapnbv/common/types.h"

namespace mapnbv {

struct Normalization {
  Eigen::Vector3f centre = Eigen::Vector3f::Zero();
  float scale = 1.f;
};

// Throws InputError naming "partial cloud" when the cloud is empty, has non-finite points, or
// its scale is <= 1e-9 (all points coincide).
Normalization computeNormalization(const PointCloud& partial);

// (p - centre) / scale for every point.
PointCloud normalize(const PointCloud& points, const Normalization& n);
// p * scale + centre for every point (inverse of normalize).
PointCloud denormalize(const PointCloud& points, const Normalization& n);

}  // namespace mapnbv
