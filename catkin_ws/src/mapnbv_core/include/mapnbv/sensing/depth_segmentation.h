#pragma once
// Depth image -> object-only cloud in world (using the label image when there is one, else a
// range/box filter, as for a real camera), plus a decimated scene cloud (object, obstacles,
// ground) for OctoMap ray insertion at the sensor origin.
#include <optional>

#include "mapnbv/common/config_reader.h"
#include "mapnbv/common/types.h"
#include "mapnbv/sensing/camera_model.h"
#include "mapnbv/sensing/image.h"

namespace mapnbv {

struct SegmentationConfig {
  bool use_labels = true;  // label image available (simulator, or a segmentation network)
  // Without labels: keep points within [min_range, max_range] and inside the world box.
  double min_range = 0.1;
  double max_range = 100.0;
  Eigen::Vector3d box_min = Eigen::Vector3d::Constant(-1e9);
  Eigen::Vector3d box_max = Eigen::Vector3d::Constant(1e9);
  // Every `scene_stride`-th pixel (in u and v) goes into the scene cloud used for OctoMap rays;
  // no-return pixels become free-space rays to `max_range` there.
  int scene_stride = 4;
  // No-return pixels are sampled more sparsely: each such ray sweeps many free cells.
  int free_stride = 16;

  static SegmentationConfig fromConfig(ConfigReader& reader);
};

struct SegmentedFrame {
  PointCloud object_points;  // world frame
  PointCloud scene_points;   // world frame: hits (any label)
  PointCloud free_rays_end;  // world frame: end points of no-return rays (free space only)
  Eigen::Vector3d sensor_origin = Eigen::Vector3d::Zero();
  int dropped_invalid = 0;   // NaN, -inf (too close), out-of-range pixels
};

// `labels` may be null when config.use_labels is false. Throws InputError naming "depth image"
// when the image size disagrees with the camera model or labels.
SegmentedFrame segmentDepth(const CameraModel& camera, const DepthImage& depth,
                            const LabelImage* labels, const Transform& T_world_camera,
                            const SegmentationConfig& config);

}  // namespace mapnbv
