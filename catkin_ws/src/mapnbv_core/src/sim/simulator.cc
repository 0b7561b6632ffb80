#include "mapnbv/sim/simulator.h"

#include <cmath>
#include <limits>

#include "mapnbv/common/transforms.h"

namespace mapnbv {

SimulatorConfig SimulatorConfig::fromFile(const std::string& path) {
  ConfigReader r = ConfigReader::fromFile(path);
  return fromConfig(r);
}

SimulatorConfig SimulatorConfig::fromConfig(ConfigReader& r) {
  SimulatorConfig c;
  int seed = 1;
  r.get("seed", &seed);
  r.checkNonNegative("seed", seed);
  c.seed = static_cast<std::uint64_t>(seed);
  if (!r.has("scene")) r.fail("scene", "required key is missing (scene: {target: {mesh: ...}})");
  ConfigReader scene = r.child("scene");
  c.scene = SceneConfig::fromConfig(scene);

  ConfigReader gt = r.child("ground_truth");
  gt.get("samples", &c.scene.ground_truth.samples);
  gt.get("exterior_only", &c.scene.ground_truth.exterior_only);
  gt.get("exterior_directions", &c.scene.ground_truth.exterior_directions);
  gt.rejectUnknownKeys();
  gt.checkRange("samples", c.scene.ground_truth.samples, 1, 10000000);
  gt.checkRange("exterior_directions", c.scene.ground_truth.exterior_directions, 6, 4096);

  ConfigReader cam = r.child("camera");
  c.camera = CameraConfig::fromConfig(cam);

  ConfigReader robots = r.child("robots");
  robots.get("count", &c.num_robots);
  std::vector<std::vector<double>> poses;
  robots.get("initial_poses", &poses);
  robots.get("start_distance_factor", &c.start_distance_factor);
  robots.get("start_standoff", &c.start_standoff);
  robots.get("start_standoff_from", &c.start_standoff_from);
  robots.get("start_height_factor", &c.start_height_factor);
  robots.get("start_spacing", &c.start_spacing);
  robots.get("start_clearance", &c.start_clearance);
  double pitch_deg = 0.0;
  robots.get("camera_pitch_deg", &pitch_deg);
  robots.rejectUnknownKeys();
  robots.checkRange("count", c.num_robots, 1, 1000);
  robots.checkPositive("start_distance_factor", c.start_distance_factor);
  robots.checkNonNegative("start_spacing", c.start_spacing);
  robots.checkNonNegative("start_clearance", c.start_clearance);
  robots.checkNonNegative("start_standoff", c.start_standoff);
  robots.checkOneOf("start_standoff_from", c.start_standoff_from, {"box", "surface"});
  robots.checkRange("camera_pitch_deg", pitch_deg, -90.0, 90.0);
  c.camera_pitch = pitch_deg * M_PI / 180.0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (poses[i].size() != 4)
      robots.fail("initial_poses[" + std::to_string(i) + "]", "expected [x, y, z, yaw_deg]");
    c.initial_poses.push_back({Eigen::Vector3d(poses[i][0], poses[i][1], poses[i][2]), poses[i][3] * M_PI / 180.0});
  }

  ConfigReader motion = r.child("motion");
  motion.get("mode", &c.motion_mode);
  motion.get("speed", &c.speed);
  motion.get("time_step", &c.time_step);
  motion.rejectUnknownKeys();
  motion.checkOneOf("mode", c.motion_mode, {"teleport", "fly"});
  motion.checkPositive("speed", c.speed);
  motion.checkPositive("time_step", c.time_step);

  r.get("render_threads", &c.render_threads);
  r.rejectUnknownKeys();
  r.checkRange("render_threads", c.render_threads, 0, 256);
  return c;
}

Simulator::Simulator(const SimulatorConfig& config)
    : config_(config), scene_(new Scene(config.scene, config.seed)), camera_(CameraModel::fromConfig(config.camera)) {
  T_base_camera_ = Transform::Identity();
  T_base_camera_.linear() = Eigen::AngleAxisd(config.camera_pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                            opticalToBodyRotation();

  const int n = config.initial_poses.empty() ? config.num_robots : static_cast<int>(config.initial_poses.size());
  robots_.resize(n);
  motions_.resize(n);
  std::mt19937_64 rng(config.seed);
  if (!config.initial_poses.empty()) {
    for (int i = 0; i < n; ++i)
      robots_[i].pose = poseFromXYZYaw(config.initial_poses[i].position, config.initial_poses[i].yaw);
  } else {
    // Paper setup: the team starts close together at a random azimuth, facing the object.
    const Eigen::AlignedBox3f& b = scene_->targetBounds();
    const Eigen::Vector3d centre = b.center().cast<double>();
    const double height = b.min().z() + config.start_height_factor * b.sizes().z();
    const double drawn = std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    const auto starts = [&](double azimuth) {
      const Eigen::Vector3d radial(std::cos(azimuth), std::sin(azimuth), 0.0);
      double radius = config.start_distance_factor * 0.5 * b.sizes().head<2>().norm() + 0.5 * config.start_spacing;
      double z = height;
      if (config.start_standoff > 0.0 && config.start_standoff_from == "surface") {
        // The box's corners are often empty air (an airliner's between nose and wingtip): from
        // outside, inwards in 0.5 m steps to the first point this close (horizontally) to the
        // object's footprint, refined. Horizontally, as from the box: in 3D the team would end
        // above a ship's deck, 12 m from its masts.
        const PointCloud& surface = scene_->groundTruth();
        double nearest_z = height;  // of the nearest surface point, at the last gap() asked
        const auto gap = [&](double r) {
          const Eigen::Vector2d q = (centre + r * radial).head<2>();
          double best = std::numeric_limits<double>::infinity();
          for (const auto& s : surface) {
            const double d = (s.head<2>().cast<double>() - q).squaredNorm();
            if (d < best) best = d, nearest_z = s.z();
          }
          return std::sqrt(best);
        };
        double hi = 0.5 * b.sizes().head<2>().norm() + config.start_standoff + 1.0, lo = hi;  // gap(hi) > standoff
        while (lo > 0.0 && gap(lo) > config.start_standoff) lo -= 0.5;
        if (lo > 0.0) {  // else no part of the object comes that close to this ray: the far start
          hi = lo + 0.5;
          for (int k = 0; k < 30; ++k) (gap(0.5 * (lo + hi)) > config.start_standoff ? hi : lo) = 0.5 * (lo + hi);
        }
        radius = hi;
        // The nearest part must be within 80% of half the cameras' vertical field of view (a
        // ship's hull, far below a start at half its mast height, would not be): the start
        // height moves towards it where needed. Cameras look level, or camera_pitch down.
        gap(radius);
        const double reach = 0.8 * config.start_standoff * (0.5 * camera_.height()) / camera_.fy();
        const double aim = nearest_z + config.start_standoff * std::tan(config.camera_pitch);
        z = std::min(std::max(z, aim - reach), aim + reach);
      } else if (config.start_standoff > 0.0) {  // along the azimuth's ray, start_standoff from the box
        const double hx = 0.5 * b.sizes().x(), hy = 0.5 * b.sizes().y();
        auto off = [&](double r) {  // horizontal distance of the ray's point r to the box
          const Eigen::Vector2d q = (r * radial).head<2>();
          return std::hypot(std::max(0.0, std::abs(q.x()) - hx), std::max(0.0, std::abs(q.y()) - hy));
        };
        double lo = 0.0, hi = std::hypot(hx, hy) + config.start_standoff;  // off(hi) >= standoff
        for (int k = 0; k < 60; ++k) (off(0.5 * (lo + hi)) < config.start_standoff ? lo : hi) = 0.5 * (lo + hi);
        radius = hi;
      }
      const Eigen::Vector3d tangent(-radial.y(), radial.x(), 0.0);
      std::vector<Eigen::Vector3d> p(n);
      for (int i = 0; i < n; ++i) {
        p[i] = centre + radius * radial + (i - 0.5 * (n - 1)) * config.start_spacing * tangent;
        p[i].z() = z;
      }
      return p;
    };
    // A start inside an obstacle (a tree, a wall) or touching one would trap or blind the robot:
    // the team turns from the drawn azimuth in 5 degree steps, alternately each way, to the
    // nearest azimuth where every robot is start_clearance from every obstacle. Without obstacles
    // near the ring, the drawn one.
    std::vector<Eigen::Vector3d> p;
    for (int k = 0;; ++k) {
      if (k >= 72)
        throw InputError("robots", "no start azimuth leaves all " + std::to_string(n) + " robots " +
                                       std::to_string(config.start_clearance) +
                                       " m (robots:start_clearance) from every obstacle; change "
                                       "start_distance_factor, start_standoff, start_height_factor or start_spacing");
      const double step = (k % 2 ? 1 : -1) * ((k + 1) / 2) * (5.0 * M_PI / 180.0);
      p = starts(drawn + step);
      bool clear = true;
      for (int i = 0; i < n && clear; ++i) clear = startIsClear(p[i], config.start_clearance);
      if (clear) break;
    }
    for (int i = 0; i < n; ++i) robots_[i].pose = poseFromXYZYaw(p[i], yawFacing(p[i], centre));
  }
  for (int i = 0; i < n; ++i) noise_rngs_.emplace_back(config.seed * 1000003ULL + static_cast<std::uint64_t>(i));
}

bool Simulator::startIsClear(const Eigen::Vector3d& p, double clearance) const {
  if (clearance <= 0.0) return true;
  if (scene_->insideGeometry(p)) return false;
  // 26 directions (the cube's faces, edges and corners): no obstacle within `clearance` (the
  // target's distance and the height above ground are the start rule's own).
  std::vector<Eigen::Vector3f> origins, dirs;
  for (int i = 0; i < 27; ++i) {
    const int x = i % 3 - 1, y = (i / 3) % 3 - 1, z = i / 9 - 1;
    if (x == 0 && y == 0 && z == 0) continue;
    origins.push_back(p.cast<float>());
    dirs.push_back(Eigen::Vector3f(x, y, z).normalized());
  }
  std::vector<RayHit> hits;
  scene_->rayCaster().castRays(origins, dirs, static_cast<float>(clearance), &hits);
  for (const RayHit& h : hits)
    if (!std::isinf(h.distance) && h.label == Label::kObstacle) return false;
  return true;
}

void Simulator::checkId(int id) const {
  if (id < 0 || id >= numRobots())
    throw std::out_of_range("robot id " + std::to_string(id) + " (simulator has " + std::to_string(numRobots()) + " robots)");
}

const RobotStatus& Simulator::robot(int id) const {
  checkId(id);
  return robots_[id];
}

void Simulator::goToView(int id, const Waypoint& view) { followPath(id, {view}); }

void Simulator::followPath(int id, const std::vector<Waypoint>& path) {
  checkId(id);
  if (path.empty()) return;
  for (const auto& w : path)
    if (!w.position.allFinite() || !std::isfinite(w.yaw) || !std::isfinite(w.pitch) || std::abs(w.pitch) > M_PI / 2)
      throw std::invalid_argument("path has a non-finite waypoint or a gimbal pitch beyond +-90 degrees");
  if (config_.motion_mode == "teleport") {
    RobotStatus& r = robots_[id];
    r.pose = poseFromXYZYaw(path.back().position, path.back().yaw);
    r.gimbal_pitch = path.back().pitch;
    r.moving = true;  // arrives at the next step()
    motions_[id].path.clear();
    motions_[id].next = 0;
    return;
  }
  motions_[id].path = path;
  motions_[id].next = 0;
  robots_[id].moving = true;
}

std::vector<int> Simulator::step() {
  std::vector<int> arrived;
  const double dt = config_.time_step;
  time_ += dt;
  for (int id = 0; id < numRobots(); ++id) {
    RobotStatus& r = robots_[id];
    if (!r.moving) continue;
    Motion& m = motions_[id];
    if (config_.motion_mode == "teleport" || m.next >= m.path.size()) {
      r.moving = false;
      arrived.push_back(id);
      continue;
    }
    double budget = config_.speed * dt;
    Eigen::Vector3d p = r.pose.translation();
    double yaw = yawOf(r.pose);
    while (budget > 0.0 && m.next < m.path.size()) {
      const Waypoint& w = m.path[m.next];
      const Eigen::Vector3d d = w.position - p;
      const double dist = d.norm();
      const Eigen::Vector3d before = p;
      if (dist <= budget) {
        p = w.position;
        yaw = w.yaw;
        r.gimbal_pitch = w.pitch;
        budget -= dist;
        ++m.next;
      } else {
        // Turn towards the waypoint's yaw in proportion to progress along the segment.
        yaw = wrapAngle(yaw + wrapAngle(w.yaw - yaw) * (budget / dist));
        p += d * (budget / dist);
        budget = 0.0;
      }
      r.distance_flown += (p - before).norm();
      if (scene_->segmentBlocked(before, p)) ++r.collisions;
    }
    r.pose = poseFromXYZYaw(p, yaw);
    if (m.next >= m.path.size()) {
      r.moving = false;
      m.path.clear();
      arrived.push_back(id);
    }
  }
  return arrived;
}

Capture Simulator::capture(int id) {
  checkId(id);
  RobotStatus& r = robots_[id];
  Capture c;
  c.robot_id = id;
  c.sequence = r.captures++;
  c.stamp = time_;
  c.T_world_base = r.pose;
  c.T_world_camera = r.pose * Transform(Eigen::AngleAxisd(r.gimbal_pitch, Eigen::Vector3d::UnitY())) * T_base_camera_;
  if (scene_->insideGeometry(c.T_world_camera.translation())) {
    // A camera inside a solid sees nothing useful: an empty (all-invalid) frame, not a crash.
    c.inside_geometry = true;
    c.depth.resize(camera_.width(), camera_.height(), std::numeric_limits<float>::quiet_NaN());
    c.labels.resize(camera_.width(), camera_.height(), 0);
    return c;
  }
  scene_->rayCaster().render(camera_, c.T_world_camera, &c.depth, &c.labels, config_.render_threads);
  if (config_.camera.noise_stddev > 0.0) {
    std::normal_distribution<float> noise(0.f, static_cast<float>(config_.camera.noise_stddev));
    auto& rng = noise_rngs_[id];
    for (auto& z : c.depth.data)
      if (std::isfinite(z)) z += noise(rng);
  }
  return c;
}

}  // namespace mapnbv
