#pragma once
// Offline (headless) renderer for point clouds, line strips and arrows on OSMesa: software OpenGL
// into a memory buffer, no X server, no GLX. Legacy fixed-function GL (GL_POINTS / GL_LINES /
// GL_TRIANGLES), depth tested, no lighting, no anti-aliasing: every primitive is drawn in exactly
// the colour it is given, so tests can check pixels.
//
// Conventions
//   World: right-handed, z up (REP-103), metres.
//   Camera: look-at from `eye` towards `target`; image right = normalize(forward x up), image up =
//     right x forward. Seen from +x looking at the origin (z up), +y is to the RIGHT of the image.
//   Image / pixels: image() is CV_8UC3 BGR, row 0 at the top. project() returns continuous pixel
//     coordinates (u, v): u grows to the right, v grows DOWN; the pixel a point lands in is
//     (column, row) = (floor(u), floor(v)); pixel centres are at (col + 0.5, row + 0.5).
//   Fixed views (fitCamera): azimuth is measured from +x towards +y, the eye sits at
//     centre + d * (cos(el) cos(az), cos(el) sin(az), sin(el)):
//       iso   az = -45 deg, el = 30 deg (eye in the +x/-y quadrant, above)
//       front az = -90 deg, el = 0      (eye on -y looking along +y: +x right, +z up)
//       side  az =   0 deg, el = 0      (eye on +x looking along -x: +y right, +z up)
//       top   orthographic, looking straight down with image up = +y: +x right, +y up (a map)
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "mapnbv/common/types.h"
#include "mapnbv_viz/colours.h"

namespace mapnbv {
namespace viz {

struct ProjectedPoint {
  Eigen::Vector2d pixel = Eigen::Vector2d::Zero();  // (u, v) as in project()
  double depth = 0.0;       // window depth in [0, 1] where it is between the clip planes
  bool in_front = false;    // in front of the camera (beyond the near plane, before the far plane)
  bool in_image = false;    // in_front and inside [0, width) x [0, height)
  int col() const;          // floor(u)
  int row() const;          // floor(v)
};

struct RenderCamera {
  Eigen::Vector3d eye = Eigen::Vector3d(5.0, 0.0, 0.0);
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  Eigen::Vector3d up = Eigen::Vector3d::UnitZ();
  double fov_deg = 40.0;  // vertical field of view (perspective)
  int width = 800, height = 600;
  bool orthographic = false;
  double ortho_height = 0.0;  // world height the frame spans (orthographic only, > 0)
  // Clip planes along the viewing axis; <= 0 picks them from the eye-target distance
  // (near = 1/100 of it, far = 100 times it).
  double near_clip = 0.0, far_clip = 0.0;

  // Unit vectors of the camera frame in world coordinates (see the conventions above).
  Eigen::Vector3d forward() const;
  Eigen::Vector3d right() const;
  Eigen::Vector3d trueUp() const;
  double aspect() const { return static_cast<double>(width) / static_cast<double>(height); }
  // OpenGL matrices (column-major, as glLoadMatrixd takes them). Throws std::invalid_argument for
  // a degenerate camera (eye == target, up parallel to the viewing direction, bad size or fov).
  Eigen::Matrix4d viewMatrix() const;
  Eigen::Matrix4d projectionMatrix() const;
  // Where a world point lands in this camera's image (what OffscreenRenderer draws with).
  ProjectedPoint projectPoint(const Eigen::Vector3d& world) const;
  Eigen::Vector2d project(const Eigen::Vector3d& world) const { return projectPoint(world).pixel; }
};

enum class ViewKind { kIso, kFront, kSide, kTop };
// "iso", "front", "side", "top" (throws std::invalid_argument naming the text otherwise).
ViewKind parseViewKind(const std::string& name);
std::string viewKindName(ViewKind view);

// A fixed view (see the conventions above) that fits `box` and every point of `extra` (robot
// positions, candidate views, paths) into a width x height frame with `margin` (fraction of the
// half-frame) left free on each side. The camera looks at the centre of the bounding box of box and
// extra; perspective views use fov_deg and the smallest distance that fits everything.
RenderCamera fitCamera(ViewKind view, const Eigen::AlignedBox3d& box, int width, int height,
                       const std::vector<Eigen::Vector3d>& extra = {}, double margin = 0.08, double fov_deg = 40.0);
// Same for any azimuth/elevation (degrees, perspective).
RenderCamera orbitCamera(double azimuth_deg, double elevation_deg, const Eigen::AlignedBox3d& box, int width,
                         int height, const std::vector<Eigen::Vector3d>& extra = {}, double margin = 0.08,
                         double fov_deg = 40.0);


class OffscreenRenderer {
 public:
  // Creates the OSMesa context (RGBA, 24-bit depth) and a width x height buffer for `camera`;
  // throws std::runtime_error ("OSMesa: ...") when OSMesa cannot create or bind the context.
  explicit OffscreenRenderer(const RenderCamera& camera = RenderCamera());
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Changes the view (and the buffer, if the size changes). Does not clear.
  void setCamera(const RenderCamera& camera);
  const RenderCamera& camera() const { return camera_; }
  int width() const { return camera_.width; }
  int height() const { return camera_.height; }

  // Fills colour and depth buffers.
  void clear(const Rgb& background = colours::kWhite);
  // Depth testing is on by default; off, everything drawn afterwards lands on top.
  void setDepthTest(bool enabled);

  // Square points of size_px pixels centred on each projected point. write_depth = false draws
  // them without occluding what is drawn later (faint backdrops such as ground truth).
  void drawPoints(const PointCloud& points, const Rgb& colour, float size_px = 2.f, bool write_depth = true);
  void drawPoints(const PointCloud& points, const std::vector<Rgb>& colours, float size_px = 2.f,
                  bool write_depth = true);  // colours.size() must equal points.size()
  void drawPoints(const std::vector<Eigen::Vector3d>& points, const Rgb& colour, float size_px = 2.f,
                  bool write_depth = true);
  // Polyline through `points` (nothing for fewer than 2). dashed: 8 px on, 8 px off.
  void drawLineStrip(const std::vector<Eigen::Vector3d>& points, const Rgb& colour, float width_px = 2.f,
                     bool dashed = false);
  void drawSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Rgb& colour, float width_px = 2.f);
  // Arrow from origin along direction (normalized here; zero direction draws nothing) of total
  // `length` (world units): a shaft line of width_px and a solid cone head of head_fraction * length
  // (radius 0.35 of the head length).
  void drawArrow(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double length, const Rgb& colour,
                 float width_px = 2.f, double head_fraction = 0.3);
  // Wire-frame viewing pyramid of a camera at `position` looking along `forward` (image up close to
  // `up`), horizontal / vertical fields of view in degrees, `range` deep.
  void drawCameraFrustum(const Eigen::Vector3d& position, const Eigen::Vector3d& forward, double hfov_deg,
                         double vfov_deg, double range, const Rgb& colour, float width_px = 1.f,
                         const Eigen::Vector3d& up = Eigen::Vector3d::UnitZ());
  // Square grid of lines on the plane z = height, from centre - extent to centre + extent in x and y,
  // every `spacing` (<= 0: about 10 cells across, on a 1-2-5 step).
  void drawGroundGrid(double height, double extent, double spacing = 0.0, const Rgb& colour = colours::kGrid,
                      const Eigen::Vector2d& centre = Eigen::Vector2d::Zero(), float width_px = 1.f);

  // "GL_RENDERER, GL_VERSION" of the context, e.g. "llvmpipe (LLVM 15.0.6, 256 bits), 4.5 (Compatibility Profile) Mesa 22.3.6".
  std::string glInfo() const;

  // What has been drawn: CV_8UC3, BGR, row 0 at the top (a new Mat each call).
  cv::Mat image() const;
  // The projection used for drawing (see conventions at the top of this file).
  Eigen::Vector2d project(const Eigen::Vector3d& world) const;
  ProjectedPoint projectPoint(const Eigen::Vector3d& world) const;

 private:
  struct Context;
  void makeCurrent() const;
  void loadMatrices();

  RenderCamera camera_;
  Eigen::Matrix4d view_, projection_;
  std::unique_ptr<Context> ctx_;
};

}  // namespace viz
}  // namespace mapnbv
