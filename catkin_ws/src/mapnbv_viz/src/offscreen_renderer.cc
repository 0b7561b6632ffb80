#include "mapnbv_viz/offscreen_renderer.h"

#include <GL/osmesa.h>  // includes GL/gl.h

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace mapnbv {
namespace viz {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

void checkSize(int width, int height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw std::invalid_argument("mapnbv_viz: image size " + std::to_string(width) + "x" + std::to_string(height) +
                                " is outside 1..16384");
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// RenderCamera

Eigen::Vector3d RenderCamera::forward() const {
  const Eigen::Vector3d f = target - eye;
  if (!(f.norm() > 1e-12)) throw std::invalid_argument("mapnbv_viz: camera eye and target coincide");
  return f.normalized();
}

Eigen::Vector3d RenderCamera::right() const {
  const Eigen::Vector3d r = forward().cross(up);
  if (!(r.norm() > 1e-9 * std::max(1.0, up.norm())))
    throw std::invalid_argument("mapnbv_viz: camera up vector is parallel to the viewing direction (or zero)");
  return r.normalized();
}

Eigen::Vector3d RenderCamera::trueUp() const { return right().cross(forward()); }

Eigen::Matrix4d RenderCamera::viewMatrix() const {
  const Eigen::Vector3d f = forward(), s = right(), u = s.cross(f);
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.block<1, 3>(0, 0) = s.transpose();
  m.block<1, 3>(1, 0) = u.transpose();
  m.block<1, 3>(2, 0) = -f.transpose();
  m.block<3, 1>(0, 3) = -m.block<3, 3>(0, 0) * eye;
  return m;
}

Eigen::Matrix4d RenderCamera::projectionMatrix() const {
  checkSize(width, height);
  const double dist = (target - eye).norm();
  const double n = near_clip > 0.0 ? near_clip : dist / 100.0;
  const double f = far_clip > 0.0 ? far_clip : dist * 100.0;
  if (!(f > n) || !(n > 0.0) || !std::isfinite(f))
    throw std::invalid_argument("mapnbv_viz: camera clip planes need 0 < near < far");
  Eigen::Matrix4d p = Eigen::Matrix4d::Zero();
  if (orthographic) {
    if (!(ortho_height > 0.0)) throw std::invalid_argument("mapnbv_viz: orthographic camera needs ortho_height > 0");
    const double hh = ortho_height / 2.0, hw = hh * aspect();
    p(0, 0) = 1.0 / hw;
    p(1, 1) = 1.0 / hh;
    p(2, 2) = -2.0 / (f - n);
    p(2, 3) = -(f + n) / (f - n);
    p(3, 3) = 1.0;
  } else {
    if (!(fov_deg > 0.0 && fov_deg < 179.0)) throw std::invalid_argument("mapnbv_viz: camera fov_deg must be in (0, 179)");
    const double c = 1.0 / std::tan(fov_deg * kDegToRad / 2.0);
    p(0, 0) = c / aspect();
    p(1, 1) = c;
    p(2, 2) = (f + n) / (n - f);
    p(2, 3) = 2.0 * f * n / (n - f);
    p(3, 2) = -1.0;
  }
  return p;
}

ViewKind parseViewKind(const std::string& name) {
  if (name == "iso") return ViewKind::kIso;
  if (name == "front") return ViewKind::kFront;
  if (name == "side") return ViewKind::kSide;
  if (name == "top") return ViewKind::kTop;
  throw std::invalid_argument("unknown view '" + name + "' (expected iso, front, side or top)");
}

std::string viewKindName(ViewKind view) {
  switch (view) {
    case ViewKind::kIso: return "iso";
    case ViewKind::kFront: return "front";
    case ViewKind::kSide: return "side";
    case ViewKind::kTop: return "top";
  }
  return "?";
}

namespace {

struct FitPoints {
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 1.0;
};

FitPoints gather(const Eigen::AlignedBox3d& box, const std::vector<Eigen::Vector3d>& extra) {
  FitPoints out;
  Eigen::AlignedBox3d all;
  if (!box.isEmpty()) {
    for (int i = 0; i < 8; ++i) out.points.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  }
  for (const auto& p : extra)
    if (p.allFinite()) out.points.push_back(p);
  if (out.points.empty()) out.points.push_back(Eigen::Vector3d::Zero());
  for (const auto& p : out.points) all.extend(p);
  out.centre = all.center();
  out.radius = std::max(0.5 * all.diagonal().norm(), 1e-3);
  return out;
}

}  // namespace

RenderCamera orbitCamera(double azimuth_deg, double elevation_deg, const Eigen::AlignedBox3d& box, int width,
                         int height, const std::vector<Eigen::Vector3d>& extra, double margin, double fov_deg) {
  checkSize(width, height);
  const FitPoints fp = gather(box, extra);
  const double az = azimuth_deg * kDegToRad, el = elevation_deg * kDegToRad;
  const Eigen::Vector3d w(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));  // towards eye
  RenderCamera cam;
  cam.width = width;
  cam.height = height;
  cam.fov_deg = fov_deg;
  cam.target = fp.centre;
  cam.up = std::abs(w.z()) > 0.999 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitZ();
  cam.eye = fp.centre + w;  // provisional, for the basis
  const Eigen::Vector3d r = cam.right(), u = cam.trueUp();
  const double fill = std::clamp(1.0 - margin, 0.05, 1.0);
  const double tan_v = std::tan(fov_deg * kDegToRad / 2.0) * fill;
  const double tan_h = std::tan(fov_deg * kDegToRad / 2.0) * cam.aspect() * fill;
  // Point p at (x, y, z) in the (right, up, towards-eye) frame about the centre is inside the frame
  // when |x| <= (d - z) tan_h and |y| <= (d - z) tan_v.
  double d = 0.0, z_min = std::numeric_limits<double>::max(), z_max = -z_min;
  for (const auto& p : fp.points) {
    const Eigen::Vector3d q = p - fp.centre;
    const double x = q.dot(r), y = q.dot(u), z = q.dot(w);
    d = std::max({d, z + std::abs(x) / tan_h, z + std::abs(y) / tan_v, z + 0.05 * fp.radius});
    z_min = std::min(z_min, z);
    z_max = std::max(z_max, z);
  }
  cam.eye = fp.centre + d * w;
  cam.near_clip = std::max(1e-3 * d, 0.5 * (d - z_max));
  cam.far_clip = 2.0 * (d - z_min) + fp.radius;
  return cam;
}

RenderCamera fitCamera(ViewKind view, const Eigen::AlignedBox3d& box, int width, int height,
                       const std::vector<Eigen::Vector3d>& extra, double margin, double fov_deg) {
  switch (view) {
    case ViewKind::kIso: return orbitCamera(-45.0, 30.0, box, width, height, extra, margin, fov_deg);
    case ViewKind::kFront: return orbitCamera(-90.0, 0.0, box, width, height, extra, margin, fov_deg);
    case ViewKind::kSide: return orbitCamera(0.0, 0.0, box, width, height, extra, margin, fov_deg);
    case ViewKind::kTop: break;
  }
  checkSize(width, height);
  const FitPoints fp = gather(box, extra);
  RenderCamera cam;
  cam.width = width;
  cam.height = height;
  cam.orthographic = true;
  cam.up = Eigen::Vector3d::UnitY();
  const double fill = std::clamp(1.0 - margin, 0.05, 1.0);
  double hx = 0.0, hy = 0.0, z_min = std::numeric_limits<double>::max(), z_max = -z_min;
  for (const auto& p : fp.points) {
    const Eigen::Vector3d q = p - fp.centre;
    hx = std::max(hx, std::abs(q.x()));
    hy = std::max(hy, std::abs(q.y()));
    z_min = std::min(z_min, q.z());
    z_max = std::max(z_max, q.z());
  }
  cam.ortho_height = std::max({2.0 * hy / fill, 2.0 * hx / fill / cam.aspect(), 1e-3});
  const double lift = z_max + fp.radius + 1.0;
  cam.target = fp.centre;
  cam.eye = fp.centre + Eigen::Vector3d(0.0, 0.0, lift);
  cam.near_clip = 0.5;                                  // eye is >= radius + 1 above everything
  cam.far_clip = lift - z_min + fp.radius + 1.0;
  cam.fov_deg = fov_deg;
  return cam;
}

int ProjectedPoint::col() const { return static_cast<int>(std::floor(pixel.x())); }
int ProjectedPoint::row() const { return static_cast<int>(std::floor(pixel.y())); }

// ---------------------------------------------------------------------------------------------
// OffscreenRenderer

struct OffscreenRenderer::Context {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;  // RGBA, row 0 at the bottom (OSMesa's default, Y up)
  ~Context() {
    if (!ctx) return;
    if (OSMesaGetCurrentContext() == ctx) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(ctx);
  }
};

OffscreenRenderer::OffscreenRenderer(const RenderCamera& camera) : ctx_(std::make_unique<Context>()) {
  checkSize(camera.width, camera.height);
  ctx_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  if (!ctx_->ctx)
    throw std::runtime_error(
        "OSMesa: OSMesaCreateContextExt(OSMESA_RGBA, depth 24) failed: no software OpenGL context "
        "(is libOSMesa from libosmesa6 installed, and does it work without a display?)");
  setCamera(camera);
  clear();
}

OffscreenRenderer::~OffscreenRenderer() = default;

void OffscreenRenderer::makeCurrent() const {
  if (OSMesaGetCurrentContext() == ctx_->ctx) {
    // OSMesa has one current context per thread; another renderer's buffer may be bound to ours only
    // through that context, so the context check is enough.
    return;
  }
  if (!OSMesaMakeCurrent(ctx_->ctx, ctx_->buffer.data(), GL_UNSIGNED_BYTE, camera_.width, camera_.height))
    throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(camera_.width) + "x" +
                             std::to_string(camera_.height) + " RGBA buffer");
}

void OffscreenRenderer::setCamera(const RenderCamera& camera) {
  checkSize(camera.width, camera.height);
  const Eigen::Matrix4d view = camera.viewMatrix(), projection = camera.projectionMatrix();  // validates first
  const bool resize = ctx_->buffer.size() != static_cast<std::size_t>(camera.width) * camera.height * 4;
  camera_ = camera;
  view_ = view;
  projection_ = projection;
  if (resize) {
    ctx_->buffer.assign(static_cast<std::size_t>(camera.width) * camera.height * 4, 0);
    if (!OSMesaMakeCurrent(ctx_->ctx, ctx_->buffer.data(), GL_UNSIGNED_BYTE, camera.width, camera.height))
      throw std::runtime_error("OSMesa: OSMesaMakeCurrent failed for a " + std::to_string(camera.width) + "x" +
                               std::to_string(camera.height) + " RGBA buffer");
  } else {
    makeCurrent();
  }
  glViewport(0, 0, camera.width, camera.height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_TRUE);
  glDisable(GL_LIGHTING);
  glDisable(GL_DITHER);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_POINT_SMOOTH);
  glDisable(GL_LINE_SMOOTH);
  glShadeModel(GL_FLAT);
  loadMatrices();
}

void OffscreenRenderer::loadMatrices() {
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixd(projection_.data());
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixd(view_.data());
}

void OffscreenRenderer::clear(const Rgb& background) {
  makeCurrent();
  glClearColor(background.r, background.g, background.b, 1.f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void OffscreenRenderer::setDepthTest(bool enabled) {
  makeCurrent();
  if (enabled) glEnable(GL_DEPTH_TEST);
  else glDisable(GL_DEPTH_TEST);
}

namespace {
// Points from a client-side vertex array (`type` GL_FLOAT or GL_DOUBLE, xyz at `stride`), in the
// current colour or, with `colours`, one RGB float triple per point. The context is current.
void drawPointArray(GLenum type, GLsizei stride, const void* vertices, std::size_t n, const Rgb* colours,
                    float size_px, bool write_depth) {
  glPointSize(std::max(1.f, size_px));
  glDepthMask(write_depth ? GL_TRUE : GL_FALSE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, type, stride, vertices);
  if (colours) {
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(3, GL_FLOAT, sizeof(Rgb), colours);
  }
  glDrawArrays(GL_POINTS, 0, static_cast<GLsizei>(n));
  if (colours) glDisableClientState(GL_COLOR_ARRAY);
  glDisableClientState(GL_VERTEX_ARRAY);
  glDepthMask(GL_TRUE);
}
}  // namespace

void OffscreenRenderer::drawPoints(const PointCloud& points, const Rgb& colour, float size_px, bool write_depth) {
  if (points.empty()) return;
  makeCurrent();
  glColor3f(colour.r, colour.g, colour.b);
  drawPointArray(GL_FLOAT, sizeof(Point), points.data(), points.size(), nullptr, size_px, write_depth);
}

void OffscreenRenderer::drawPoints(const PointCloud& points, const std::vector<Rgb>& colours, float size_px,
                                   bool write_depth) {
  if (colours.size() != points.size())
    throw std::invalid_argument("mapnbv_viz: drawPoints got " + std::to_string(points.size()) + " points but " +
                                std::to_string(colours.size()) + " colours");
  if (points.empty()) return;
  makeCurrent();
  drawPointArray(GL_FLOAT, sizeof(Point), points.data(), points.size(), colours.data(), size_px, write_depth);
}

void OffscreenRenderer::drawPoints(const std::vector<Eigen::Vector3d>& points, const Rgb& colour, float size_px,
                                   bool write_depth) {
  if (points.empty()) return;
  makeCurrent();
  glColor3f(colour.r, colour.g, colour.b);
  drawPointArray(GL_DOUBLE, sizeof(Eigen::Vector3d), points.data(), points.size(), nullptr, size_px, write_depth);
}

void OffscreenRenderer::drawLineStrip(const std::vector<Eigen::Vector3d>& points, const Rgb& colour, float width_px,
                                      bool dashed) {
  if (points.size() < 2) return;
  makeCurrent();
  glLineWidth(std::max(1.f, width_px));
  if (dashed) {
    glEnable(GL_LINE_STIPPLE);
    glLineStipple(1, 0x00FF);
  }
  glColor3f(colour.r, colour.g, colour.b);
  glEnableClientState(GL_VERTEX_ARRAY);
  glVertexPointer(3, GL_DOUBLE, sizeof(Eigen::Vector3d), points.data());
  glDrawArrays(GL_LINE_STRIP, 0, static_cast<GLsizei>(points.size()));
  glDisableClientState(GL_VERTEX_ARRAY);
  if (dashed) glDisable(GL_LINE_STIPPLE);
}

void OffscreenRenderer::drawSegment(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Rgb& colour,
                                    float width_px) {
  drawLineStrip({a, b}, colour, width_px);
}

void OffscreenRenderer::drawArrow(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double length,
                                  const Rgb& colour, float width_px, double head_fraction) {
  if (!(direction.norm() > 1e-12) || !(length > 0.0)) return;
  const Eigen::Vector3d d = direction.normalized();
  head_fraction = std::clamp(head_fraction, 0.0, 1.0);
  const Eigen::Vector3d tip = origin + length * d;
  const Eigen::Vector3d base = origin + (1.0 - head_fraction) * length * d;
  makeCurrent();
  drawSegment(origin, base, colour, width_px);
  if (head_fraction <= 0.0) return;
  const double radius = 0.35 * head_fraction * length;
  const Eigen::Vector3d a = std::abs(d.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  const Eigen::Vector3d e1 = d.cross(a).normalized(), e2 = d.cross(e1);
  constexpr int kSides = 16;
  glColor3f(colour.r, colour.g, colour.b);
  glBegin(GL_TRIANGLES);
  for (int i = 0; i < kSides; ++i) {
    const double t0 = 2.0 * M_PI * i / kSides, t1 = 2.0 * M_PI * (i + 1) / kSides;
    const Eigen::Vector3d p0 = base + radius * (std::cos(t0) * e1 + std::sin(t0) * e2);
    const Eigen::Vector3d p1 = base + radius * (std::cos(t1) * e1 + std::sin(t1) * e2);
    glVertex3d(tip.x(), tip.y(), tip.z());  // side
    glVertex3d(p0.x(), p0.y(), p0.z());
    glVertex3d(p1.x(), p1.y(), p1.z());
    glVertex3d(base.x(), base.y(), base.z());  // base disk
    glVertex3d(p1.x(), p1.y(), p1.z());
    glVertex3d(p0.x(), p0.y(), p0.z());
  }
  glEnd();
}

void OffscreenRenderer::drawCameraFrustum(const Eigen::Vector3d& position, const Eigen::Vector3d& forward,
                                          double hfov_deg, double vfov_deg, double range, const Rgb& colour,
                                          float width_px, const Eigen::Vector3d& up) {
  if (!(forward.norm() > 1e-12) || !(range > 0.0)) return;
  const Eigen::Vector3d f = forward.normalized();
  Eigen::Vector3d r = f.cross(up);
  if (r.norm() < 1e-9) r = f.cross(std::abs(f.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
  r.normalize();
  const Eigen::Vector3d u = r.cross(f);
  const double hx = range * std::tan(hfov_deg * kDegToRad / 2.0), hy = range * std::tan(vfov_deg * kDegToRad / 2.0);
  const Eigen::Vector3d c = position + range * f;
  const Eigen::Vector3d k[4] = {c + hx * r + hy * u, c - hx * r + hy * u, c - hx * r - hy * u, c + hx * r - hy * u};
  for (const auto& corner : k) drawSegment(position, corner, colour, width_px);
  drawLineStrip({k[0], k[1], k[2], k[3], k[0]}, colour, width_px);
  drawSegment(c + hy * u, c + 1.3 * hy * u, colour, width_px);  // marks image up
}

void OffscreenRenderer::drawGroundGrid(double height, double extent, double spacing, const Rgb& colour,
                                       const Eigen::Vector2d& centre, float width_px) {
  if (!(extent > 0.0)) return;
  if (!(spacing > 0.0)) {  // about 10 cells across, on a 1-2-5 step
    const double raw = 2.0 * extent / 10.0, p = std::pow(10.0, std::floor(std::log10(raw)));
    spacing = raw / p < 1.5 ? p : raw / p < 3.5 ? 2.0 * p : raw / p < 7.5 ? 5.0 * p : 10.0 * p;
  }
  const int n = std::min(static_cast<int>(std::floor(extent / spacing)), 500);
  makeCurrent();
  glLineWidth(std::max(1.f, width_px));
  glColor3f(colour.r, colour.g, colour.b);
  glBegin(GL_LINES);
  for (int i = -n; i <= n; ++i) {
    const double o = i * spacing;
    glVertex3d(centre.x() + o, centre.y() - extent, height);
    glVertex3d(centre.x() + o, centre.y() + extent, height);
    glVertex3d(centre.x() - extent, centre.y() + o, height);
    glVertex3d(centre.x() + extent, centre.y() + o, height);
  }
  glEnd();
}

std::string OffscreenRenderer::glInfo() const {
  makeCurrent();
  const auto str = [](GLenum e) {
    const GLubyte* s = glGetString(e);
    return s ? std::string(reinterpret_cast<const char*>(s)) : std::string("?");
  };
  return str(GL_RENDERER) + ", " + str(GL_VERSION);
}

cv::Mat OffscreenRenderer::image() const {
  makeCurrent();
  glFinish();
  const cv::Mat rgba(camera_.height, camera_.width, CV_8UC4, ctx_->buffer.data());
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  cv::flip(bgr, bgr, 0);  // OSMesa's row 0 is the bottom
  return bgr;
}

namespace {
ProjectedPoint projectWith(const Eigen::Matrix4d& projection, const Eigen::Matrix4d& view, int width, int height,
                           const Eigen::Vector3d& world) {
  ProjectedPoint out;
  const Eigen::Vector4d clip = projection * view * world.homogeneous();
  if (!(std::abs(clip.w()) > 1e-300)) return out;
  const Eigen::Vector3d ndc = clip.head<3>() / clip.w();
  out.pixel = Eigen::Vector2d((ndc.x() + 1.0) * 0.5 * width, (1.0 - ndc.y()) * 0.5 * height);
  out.depth = (ndc.z() + 1.0) * 0.5;
  out.in_front = clip.w() > 0.0 && ndc.z() >= -1.0 && ndc.z() <= 1.0;
  out.in_image = out.in_front && out.pixel.x() >= 0.0 && out.pixel.x() < width && out.pixel.y() >= 0.0 &&
                 out.pixel.y() < height;
  return out;
}
}  // namespace

ProjectedPoint RenderCamera::projectPoint(const Eigen::Vector3d& world) const {
  return projectWith(projectionMatrix(), viewMatrix(), width, height, world);
}

ProjectedPoint OffscreenRenderer::projectPoint(const Eigen::Vector3d& world) const {
  return projectWith(projection_, view_, camera_.width, camera_.height, world);
}

Eigen::Vector2d OffscreenRenderer::project(const Eigen::Vector3d& world) const { return projectPoint(world).pixel; }

}  // namespace viz
}  // namespace mapnbv
