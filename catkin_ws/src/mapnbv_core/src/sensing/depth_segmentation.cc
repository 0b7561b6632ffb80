#include "mapnbv/sensing/depth_segmentation.h"

#include <cmath>
#include <limits>

#include "mapnbv/common/errors.h"

namespace mapnbv {

SegmentationConfig SegmentationConfig::fromConfig(ConfigReader& r) {
  SegmentationConfig c;
  r.get("use_labels", &c.use_labels);
  r.get("min_range", &c.min_range);
  r.get("max_range", &c.max_range);
  r.get("box_min", &c.box_min);
  r.get("box_max", &c.box_max);
  r.get("scene_stride", &c.scene_stride);
  r.get("free_stride", &c.free_stride);
  r.rejectUnknownKeys();
  r.checkNonNegative("min_range", c.min_range);
  if (!(c.max_range > c.min_range)) r.fail("max_range", "expected max_range > min_range");
  if (!(c.box_min.array() < c.box_max.array()).all()) r.fail("box_max", "expected box_max > box_min on every axis");
  r.checkRange("scene_stride", c.scene_stride, 1, 64);
  r.checkRange("free_stride", c.free_stride, 1, 256);
  return c;
}

SegmentedFrame segmentDepth(const CameraModel& camera, const DepthImage& depth, const LabelImage* labels,
                            const Transform& T_world_camera, const SegmentationConfig& config) {
  if (depth.width != camera.width() || depth.height != camera.height())
    throw InputError("depth image", "size " + std::to_string(depth.width) + "x" + std::to_string(depth.height) +
                                        " disagrees with camera_info " + std::to_string(camera.width()) + "x" +
                                        std::to_string(camera.height()));
  if (config.use_labels) {
    if (!labels) throw InputError("label image", "segmentation is configured with use_labels but got no label image");
    if (labels->width != depth.width || labels->height != depth.height)
      throw InputError("label image", "size disagrees with the depth image");
  }
  SegmentedFrame out;
  out.sensor_origin = T_world_camera.translation();
  const Eigen::Matrix3f R = T_world_camera.linear().cast<float>();
  const Eigen::Vector3f t = T_world_camera.translation().cast<float>();
  const float zmin = static_cast<float>(std::max(config.min_range, camera.minRange()));
  const float zmax = static_cast<float>(std::min(config.max_range, camera.maxRange()));
  const Eigen::Vector3f bmin = config.box_min.cast<float>(), bmax = config.box_max.cast<float>();
  const int stride = std::max(1, config.scene_stride);
  const int free_stride = std::max(1, config.free_stride);
  out.object_points.reserve(depth.data.size() / 4);

  for (int v = 0; v < depth.height; ++v) {
    const bool scene_row = (v % stride) == 0;
    for (int u = 0; u < depth.width; ++u) {
      const float z = depth.at(u, v);
      const bool scene_px = scene_row && (u % stride) == 0;
      if (std::isnan(z) || z == -std::numeric_limits<float>::infinity() || z < zmin) {
        ++out.dropped_invalid;
        continue;
      }
      if (z > zmax) {  // +inf (no return) or beyond range: free space up to the range limit
        if (v % free_stride == 0 && u % free_stride == 0) out.free_rays_end.push_back(R * (camera.pixelRay(u, v) * zmax) + t);
        if (!std::isinf(z)) ++out.dropped_invalid;
        continue;
      }
      const Eigen::Vector3f p = R * (camera.pixelRay(u, v) * z) + t;
      if (scene_px) out.scene_points.push_back(p);
      bool is_object;
      if (config.use_labels) {
        is_object = labels->at(u, v) == static_cast<std::uint8_t>(Label::kTarget);
      } else {
        is_object = (p.array() >= bmin.array()).all() && (p.array() <= bmax.array()).all();
      }
      if (is_object) out.object_points.push_back(p);
    }
  }
  return out;
}

}  // namespace mapnbv
