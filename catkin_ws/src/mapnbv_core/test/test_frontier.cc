#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/planning/frontier.h"

using namespace mapnbv;

namespace {

using Cell = std::array<int, 3>;  // voxel index j: centre (j + 0.5) * res

// Hand-built map: sets voxels through the OctoMap API and remembers them for brute-force checks.
struct HandMap {
  explicit HandMap(double res) : occ(res), res(res) {}
  void set(const Cell& c, bool occupied) {
    occ.tree().updateNode(key(c), occupied, /*lazy_eval=*/false);
    cells[c] = occupied;
  }
  void box(const Cell& lo, const Cell& hi_excl, bool occupied, const std::set<Cell>& skip = {}) {
    for (int z = lo[2]; z < hi_excl[2]; ++z)
      for (int y = lo[1]; y < hi_excl[1]; ++y)
        for (int x = lo[0]; x < hi_excl[0]; ++x)
          if (!skip.count({x, y, z})) set({x, y, z}, occupied);
  }
  octomap::OcTreeKey key(const Cell& c) const {
    return occ.tree().coordToKey(octomap::point3d((c[0] + 0.5) * res, (c[1] + 0.5) * res, (c[2] + 0.5) * res));
  }
  Eigen::Vector3d centre(const Cell& c) const { return (Eigen::Vector3d(c[0], c[1], c[2]) + Eigen::Vector3d::Constant(0.5)) * res; }
  // Brute force: known-free cells with a 6-neighbour never set, centre inside `region`.
  std::set<Cell> frontiers(const Eigen::AlignedBox3d& region) const {
    std::set<Cell> out;
    const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& [c, occupied] : cells) {
      if (occupied || !region.contains(centre(c))) continue;
      for (const auto& s : d)
        if (!cells.count({c[0] + s[0], c[1] + s[1], c[2] + s[2]})) out.insert(c);
    }
    return out;
  }
  std::set<Cell> toCells(const std::vector<Eigen::Vector3d>& pts) const {
    std::set<Cell> out;
    for (const auto& p : pts) {
      const Cell c = {static_cast<int>(std::floor(p.x() / res)), static_cast<int>(std::floor(p.y() / res)),
                      static_cast<int>(std::floor(p.z() / res))};
      EXPECT_LT((centre(c) - p).norm(), 1e-9) << "not a voxel centre: " << p.transpose();
      out.insert(c);
    }
    return out;
  }
  SceneOccupancy occ;
  double res;
  std::map<Cell, bool> cells;
};

// Optical camera pose of a body at `p` with yaw (and pitch), camera looking along body x.
Transform cameraAt(const Eigen::Vector3d& p, double yaw, double pitch = 0.0) {
  Transform T_body_optical = Transform::Identity();
  T_body_optical.linear() = opticalToBodyRotation();
  return poseFromXYZYaw(p, yaw, pitch) * T_body_optical;
}

CameraModel defaultCamera() { return CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.1, 80.0); }

// Scene for the gain tests (res 0.5): known-free box x in [-4, 12), y, z in [-6, 6) metres, with
// an unknown block B x in [6, 9), y, z in [-2, 2) (384 voxels) left unset.
HandMap blockScene() {
  HandMap m(0.5);
  std::set<Cell> block;
  for (int z = -4; z < 4; ++z)
    for (int y = -4; y < 4; ++y)
      for (int x = 12; x < 18; ++x) block.insert({x, y, z});
  m.box({-8, -12, -12}, {24, 12, 12}, false, block);
  return m;
}
// Region excluding the outer boundary of the free box: its frontiers are exactly B's faces.
const Eigen::AlignedBox3d kBlockRegion(Eigen::Vector3d(-3, -5, -5), Eigen::Vector3d(11, 5, 5));

}  // namespace

TEST(FrontierVoxels, ExactSetOnAHandBuiltMapWithPrunedLeaves) {
  HandMap m(0.5);
  m.box({0, 0, 0}, {8, 8, 4}, false);   // free block, aligned: OctoMap prunes it into 4^3 / 2^3 leaves
  m.box({0, 0, -1}, {8, 4, 0}, true);   // occupied floor under half of it
  m.box({2, 2, 4}, {4, 4, 5}, true);    // occupied column on top
  m.box({8, 0, 0}, {10, 8, 4}, false);  // free slab next to it, unaligned in x
  ASSERT_LT(m.occ.tree().getNumLeafNodes(), m.cells.size()) << "expected pruned leaves in the test map";

  const Eigen::AlignedBox3d all(Eigen::Vector3d::Constant(-10), Eigen::Vector3d::Constant(10));
  const auto f_all = extractFrontierVoxels(m.occ, all);
  const auto expected_all = m.frontiers(all);
  EXPECT_EQ(f_all.size(), expected_all.size());  // no duplicates either
  EXPECT_EQ(m.toCells(f_all), expected_all);
  // Hand count: the 10 x 8 x 4 free box has 320 - 8 * 6 * 2 = 224 boundary voxels; of these the
  // bottom ones over the floor with x in [1, 7], y in [1, 3] (21) and the 4 top ones under the
  // column touch only known voxels (free or occupied), so they are no frontiers.
  EXPECT_EQ(expected_all.size(), 224u - 21u - 4u);
  for (const auto& p : f_all) {
    EXPECT_EQ(m.occ.query(p), Occupancy::kFree);
    const double r = m.res;
    bool touches_unknown = false;
    for (const Eigen::Vector3d s : {Eigen::Vector3d(r, 0, 0), Eigen::Vector3d(-r, 0, 0), Eigen::Vector3d(0, r, 0),
                                    Eigen::Vector3d(0, -r, 0), Eigen::Vector3d(0, 0, r), Eigen::Vector3d(0, 0, -r)})
      touches_unknown = touches_unknown || m.occ.query(p + s) == Occupancy::kUnknown;
    EXPECT_TRUE(touches_unknown) << p.transpose();
  }

  // A region cutting through pruned leaves: only frontiers whose centre is inside.
  const Eigen::AlignedBox3d part(Eigen::Vector3d(0.6, -1.0, 0.25), Eigen::Vector3d(4.25, 1.6, 1.0));
  const auto f_part = extractFrontierVoxels(m.occ, part);
  EXPECT_EQ(m.toCells(f_part), m.frontiers(part));
  EXPECT_FALSE(f_part.empty());
  for (const auto& p : f_part) EXPECT_TRUE(part.contains(p)) << p.transpose();

  EXPECT_TRUE(extractFrontierVoxels(m.occ, Eigen::AlignedBox3d()).empty());  // empty region
  EXPECT_TRUE(extractFrontierVoxels(m.occ, Eigen::AlignedBox3d(Eigen::Vector3d(20, 20, 20), Eigen::Vector3d(30, 30, 30))).empty());
}

TEST(FrontierVoxels, ScannedMapFrontiersLieOnTheFreeUnknownBoundary) {
  SceneOccupancy occ(0.2);
  PointCloud hits;
  for (int i = -10; i <= 10; ++i)
    for (int k = -10; k <= 10; ++k) hits.emplace_back(5.f, 0.2f * i, 0.2f * k);
  occ.insertScan(Eigen::Vector3d(0, 0, 0), hits);
  const Eigen::AlignedBox3d region(Eigen::Vector3d(-1, -3, -3), Eigen::Vector3d(7, 3, 3));
  const auto f = extractFrontierVoxels(occ, region);
  ASSERT_FALSE(f.empty());
  for (const auto& p : f) {
    EXPECT_TRUE(region.contains(p));
    EXPECT_EQ(occ.query(p), Occupancy::kFree);
  }
}

TEST(FrontierCandidates, SphereAroundTheObservedCentreFacingIt) {
  const PointCloud obs = {{2.f, 0.f, 5.f}, {-2.f, 0.f, 5.f}, {0.f, 2.f, 5.f}, {0.f, -2.f, 5.f}};
  FrontierConfig c;
  const Eigen::Vector3d centre(0, 0, 5);
  const FrontierGeometry g = frontierGeometry(obs, c);
  EXPECT_LT((g.centre - centre).norm(), 1e-9);
  EXPECT_NEAR(g.sphere_radius, 3.0, 1e-6);  // 1.5 * d_max
  EXPECT_NEAR(g.min_separation, 1.5, 1e-6);
  EXPECT_LT((g.region.min() - Eigen::Vector3d(-4, -4, 3)).norm(), 1e-6);
  EXPECT_LT((g.region.max() - Eigen::Vector3d(4, 4, 7)).norm(), 1e-6);

  auto views = frontierCandidateViews(obs, c);
  ASSERT_EQ(views.size(), 36u);  // 3 rings of 12
  std::map<long, int> per_elevation;
  for (const auto& v : views) {
    EXPECT_NEAR((v.position - centre).norm(), 3.0, 1e-6);
    EXPECT_NEAR(wrapAngle(v.yaw - yawFacing(v.position, centre)), 0.0, 1e-9);
    EXPECT_EQ(v.pitch, 0.0);
    ++per_elevation[std::lround(std::asin((v.position.z() - 5.0) / 3.0) * 180.0 / M_PI)];
  }
  EXPECT_EQ(per_elevation, (std::map<long, int>{{-15, 12}, {0, 12}, {15, 12}}));
  const double a0 = std::atan2(views[0].position.y(), views[0].position.x());
  const double a1 = std::atan2(views[1].position.y(), views[1].position.x());
  EXPECT_NEAR(wrapAngle(a1 - a0), M_PI / 6, 1e-9);

  // min_height: the -15 degree ring (z = 5 - 3 sin 15 = 4.22) is below 4.0 + 0.5.
  c.ground_height = 4.0;
  views = frontierCandidateViews(obs, c);
  EXPECT_EQ(views.size(), 24u);
  for (const auto& v : views) EXPECT_GE(v.position.z(), 4.5);

  // pitch_to_centre: the body x axis (the camera's optical axis) points at the centre.
  c.ground_height = 0.0;
  c.pitch_to_centre = true;
  c.elevations_deg = {30.0, -20.0};
  views = frontierCandidateViews(obs, c);
  ASSERT_EQ(views.size(), 24u);
  for (const auto& v : views) {
    const Eigen::Vector3d axis = v.pose().linear().col(0);
    EXPECT_LT((axis - (centre - v.position).normalized()).norm(), 1e-9);
    EXPECT_EQ(v.pitch > 0, v.position.z() > 5.0);  // above the centre: looks down
  }

  // One point: the minimum radius.
  const auto one = frontierCandidateViews({{0.f, 0.f, 5.f}}, FrontierConfig{});
  ASSERT_FALSE(one.empty());
  EXPECT_NEAR((one[0].position - centre).norm(), FrontierConfig{}.min_sphere_radius, 1e-6);
  EXPECT_THROW(frontierCandidateViews({}, FrontierConfig{}), InputError);
  EXPECT_THROW(frontierGeometry({}, FrontierConfig{}), InputError);
}

TEST(FrontierScore, LookingAtTheUnknownBlockBeatsLookingAway) {
  HandMap m = blockScene();
  const auto frontiers = extractFrontierVoxels(m.occ, kBlockRegion);
  EXPECT_EQ(frontiers.size(), 64u + 64u + 96u + 96u);  // B's six faces
  EXPECT_EQ(m.toCells(frontiers), m.frontiers(kBlockRegion));
  const CameraModel cam = defaultCamera();
  const Eigen::Vector3d p(0.1, 0.1, 0.1);

  const FrontierScore toward = scoreFrontierView(m.occ, cam, cameraAt(p, 0.0), kBlockRegion, frontiers, 16);
  const FrontierScore away = scoreFrontierView(m.occ, cam, cameraAt(p, M_PI), kBlockRegion, frontiers, 16);
  EXPECT_GT(toward.unknown_seen, 50u);
  EXPECT_LE(toward.unknown_seen, 384u);
  EXPECT_EQ(toward.frontiers_in_view, frontiers.size());  // nothing occupied: all of B's faces in view
  EXPECT_EQ(away.unknown_seen, 0u);
  EXPECT_EQ(away.frontiers_in_view, 0u);
  // Dense rays see every voxel of B (unknown voxels do not occlude).
  EXPECT_EQ(scoreFrontierView(m.occ, cam, cameraAt(p, 0.0), kBlockRegion, frontiers, 2).unknown_seen, 384u);
  // Unknown voxels outside the region do not count.
  const Eigen::AlignedBox3d near_box(Eigen::Vector3d(-3, -5, -5), Eigen::Vector3d(5.5, 5, 5));
  EXPECT_EQ(scoreFrontierView(m.occ, cam, cameraAt(p, 0.0), near_box, frontiers, 2).unknown_seen, 0u);
  EXPECT_THROW(scoreFrontierView(m.occ, cam, cameraAt(p, 0.0), kBlockRegion, frontiers, 0), std::invalid_argument);

  // An occupied wall at x in [3, 3.5) between the camera and B blocks the gain and the frontiers.
  m.box({6, -12, -12}, {7, 12, 12}, true);
  const FrontierScore blocked = scoreFrontierView(m.occ, cam, cameraAt(p, 0.0), kBlockRegion, frontiers, 16);
  EXPECT_EQ(blocked.unknown_seen, 0u);
  EXPECT_EQ(blocked.frontiers_in_view, 0u);
  // From behind the wall B is visible again.
  const FrontierScore behind = scoreFrontierView(m.occ, cam, cameraAt({4.1, 0.1, 0.1}, 0.0), kBlockRegion, frontiers, 16);
  EXPECT_GT(behind.unknown_seen, 50u);
  EXPECT_GT(behind.frontiers_in_view, 0u);
}

TEST(FrontierScore, SingleRayCountsExactlyTheUnknownVoxelsItCrosses) {
  HandMap m = blockScene();
  // 1 x 1 camera: one ray along the optical axis, here world +x at y = z = 0.25 (voxel centres).
  const CameraModel cam(1, 1, 1.0, 1.0, 0.5, 0.5, 0.1, 80.0);
  const Transform T = cameraAt({0.25, 0.25, 0.25}, 0.0);
  const Eigen::AlignedBox3d big(Eigen::Vector3d::Constant(-20), Eigen::Vector3d::Constant(20));
  EXPECT_EQ(scoreFrontierView(m.occ, cam, T, big, {}, 1).unknown_seen, 6u + 16u);  // B, then x in [12, 20) past the free box
  EXPECT_EQ(scoreFrontierView(m.occ, cam, T, kBlockRegion, {}, 1).unknown_seen, 6u);  // B's 6 voxels along x
  // Max range (a depth) 7.1 m: the ray ends in the voxel [7, 7.5).
  const CameraModel short_cam(1, 1, 1.0, 1.0, 0.5, 0.5, 0.1, 7.1);
  EXPECT_EQ(scoreFrontierView(m.occ, short_cam, T, kBlockRegion, {}, 1).unknown_seen, 3u);
  // Region up to x = 6.9: voxel centres 6.25 and 6.75 only.
  const Eigen::AlignedBox3d cut(Eigen::Vector3d(-3, -5, -5), Eigen::Vector3d(6.9, 5, 5));
  EXPECT_EQ(scoreFrontierView(m.occ, cam, T, cut, {}, 1).unknown_seen, 2u);
  // An occupied voxel on the ray inside B stops it there.
  m.set({15, 0, 0}, true);
  EXPECT_EQ(scoreFrontierView(m.occ, cam, T, kBlockRegion, {}, 1).unknown_seen, 3u);
}

TEST(FrontierRanking, OrderAndMinimumSeparation) {
  std::vector<CandidateView> views(5);
  views[0].position = {0, 0, 0};
  views[1].position = {1, 0, 0};
  views[2].position = {5, 0, 0};
  views[3].position = {10, 0, 0};
  views[4].position = {20, 0, 0};
  std::vector<FrontierScore> s(5);
  s[0] = {10, 9};
  s[1] = {20, 1};
  s[2] = {20, 3};
  s[3] = {0, 50};  // sees no unknown voxel: never ranked
  s[4] = {20, 1};  // ties with 1: smaller index first
  EXPECT_EQ(rankFrontierCandidates(views, s, {}, 3.0), (std::vector<int>{2, 1, 4, 0}));
  // Pose taken at (4.5, 0, 0): candidate 2 is within 3 m; candidate 1 at exactly 3.5 m stays.
  EXPECT_EQ(rankFrontierCandidates(views, s, {{4.5, 0, 0}}, 3.0), (std::vector<int>{1, 4, 0}));
  // Exactly d_min away is allowed.
  EXPECT_EQ(rankFrontierCandidates(views, s, {{4.0, 0, 0}}, 3.0), (std::vector<int>{1, 4, 0}));
  EXPECT_EQ(rankFrontierCandidates(views, s, {{4.0, 0, 0}}, 3.0 + 1e-9), (std::vector<int>{4, 0}));
  EXPECT_EQ(rankFrontierCandidates(views, s, {{2.0, 0, 0}, {19, 0, 0}}, 3.0), (std::vector<int>{2}));
  EXPECT_EQ(rankFrontierCandidates(views, s, {{4.5, 0, 0}}, 0.0), (std::vector<int>{2, 1, 4, 0}));  // no exclusion
  EXPECT_TRUE(rankFrontierCandidates(views, std::vector<FrontierScore>(5), {}, 1.0).empty());
  EXPECT_THROW(rankFrontierCandidates(views, std::vector<FrontierScore>(4), {}, 1.0), std::invalid_argument);
}

TEST(FrontierConfig, ReadsKeysAndRejectsBadValues) {
  ConfigReader r(YAML::Load("{region_margin: 3.0, sphere_radius_factor: 2.0, min_sphere_radius: 4.0, "
                            "azimuth_step_deg: 45, elevations_deg: [0, 20], min_height: 1.0, ground_height: -1.5, "
                            "min_separation: 6.0, ray_subsample: 8, pitch_to_centre: true}"),
                 "frontier");
  const FrontierConfig c = FrontierConfig::fromConfig(r);
  EXPECT_NO_THROW(r.rejectUnknownKeys());
  EXPECT_EQ(c.region_margin, 3.0);
  EXPECT_EQ(c.sphere_radius_factor, 2.0);
  EXPECT_EQ(c.min_sphere_radius, 4.0);
  EXPECT_EQ(c.azimuth_step_deg, 45.0);
  EXPECT_EQ(c.elevations_deg, (std::vector<double>{0.0, 20.0}));
  EXPECT_EQ(c.min_height, 1.0);
  EXPECT_EQ(c.ground_height, -1.5);
  EXPECT_EQ(c.min_separation, 6.0);
  EXPECT_EQ(c.ray_subsample, 8);
  EXPECT_TRUE(c.pitch_to_centre);
  EXPECT_EQ(c.effectiveMinSeparation(10.0), 6.0);
  EXPECT_EQ(FrontierConfig{}.effectiveMinSeparation(10.0), 5.0);

  ConfigReader empty(YAML::Load("{}"), "frontier");
  EXPECT_EQ(FrontierConfig::fromConfig(empty).ray_subsample, 16);

  for (const char* bad : {"region_margin: -1", "sphere_radius_factor: 0", "min_sphere_radius: -2",
                          "azimuth_step_deg: 0", "azimuth_step_deg: 400", "elevations_deg: []",
                          "elevations_deg: [0, 90]", "elevations_deg: [-95]", "min_height: -0.5",
                          "ray_subsample: 0", "ray_subsample: 2.5", "pitch_to_centre: maybe",
                          "elevations_deg: 15", "region_margin: .nan"}) {
    ConfigReader b(YAML::Load(std::string("{") + bad + "}"), "frontier");
    EXPECT_THROW(FrontierConfig::fromConfig(b), InputError) << bad;
  }
  // Unknown keys are left for the caller.
  ConfigReader typo(YAML::Load("{ray_subsampel: 4}"), "frontier");
  EXPECT_NO_THROW(FrontierConfig::fromConfig(typo));
  EXPECT_THROW(typo.rejectUnknownKeys(), InputError);
}

TEST(FrontierScore, ScannedObjectTimingAndThreadSafety) {
  // A 20 x 10 x 8 m box-shaped object at 0.2 m, scanned from three positions on one side (hits on
  // the faces those positions see), then the view sphere scored with a 640 x 480, 80 m camera.
  const double res = 0.2;
  SceneOccupancy occ(res);
  const Eigen::Vector3d lo(-10, -5, 1), hi(10, 5, 9);
  PointCloud observed;
  for (const Eigen::Vector3d origin : {Eigen::Vector3d(-8, -20, 5), Eigen::Vector3d(8, -20, 5), Eigen::Vector3d(-25, -8, 7)}) {
    PointCloud hits;
    for (double x = lo.x(); x <= hi.x(); x += res)
      for (double z = lo.z(); z <= hi.z(); z += res) hits.emplace_back(x, lo.y(), z);  // face y = -5
    if (origin.x() < lo.x())
      for (double y = lo.y(); y <= hi.y(); y += res)
        for (double z = lo.z(); z <= hi.z(); z += res) hits.emplace_back(lo.x(), y, z);  // face x = -10
    occ.insertScan(origin, hits);
    observed.insert(observed.end(), hits.begin(), hits.end());
  }
  FrontierConfig c;
  const FrontierGeometry g = frontierGeometry(observed, c);
  const auto t0 = std::chrono::steady_clock::now();
  const auto frontiers = extractFrontierVoxels(occ, g.region);
  const auto t1 = std::chrono::steady_clock::now();
  const auto views = frontierCandidateViews(observed, c);
  ASSERT_FALSE(views.empty());
  const CameraModel cam = defaultCamera();
  Transform T_body_optical = Transform::Identity();
  T_body_optical.linear() = opticalToBodyRotation();

  std::vector<FrontierScore> serial(views.size()), parallel(views.size());
  const auto t2 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < views.size(); ++i)
    serial[i] = scoreFrontierView(occ, cam, views[i].pose() * T_body_optical, g.region, frontiers, c.ray_subsample);
  const auto t3 = std::chrono::steady_clock::now();
#pragma omp parallel for schedule(dynamic)
  for (int i = 0; i < static_cast<int>(views.size()); ++i)
    parallel[i] = scoreFrontierView(occ, cam, views[i].pose() * T_body_optical, g.region, frontiers, c.ray_subsample);
  const auto t4 = std::chrono::steady_clock::now();
  auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };

  std::size_t best = 0, with_gain = 0;
  for (std::size_t i = 0; i < views.size(); ++i) {
    EXPECT_EQ(serial[i].unknown_seen, parallel[i].unknown_seen) << i;
    EXPECT_EQ(serial[i].frontiers_in_view, parallel[i].frontiers_in_view) << i;
    best = std::max(best, serial[i].unknown_seen);
    with_gain += serial[i].unknown_seen > 0;
  }
  EXPECT_GT(best, 0u);
  EXPECT_FALSE(frontiers.empty());
  // The unseen far side (+y) is where the gain is: the best view is on that side.
  const auto order = rankFrontierCandidates(views, serial, {}, g.min_separation);
  ASSERT_FALSE(order.empty());
  EXPECT_GT(views[order[0]].position.y(), g.centre.y());
  std::printf("[ timing ] %zu octree leaves, region %.1f x %.1f x %.1f m at %.1f m, %zu frontiers in %.1f ms; "
              "%zu candidates (%zu with gain, best %zu unknown): %.2f ms per candidate serial, "
              "%.2f ms per candidate with OpenMP\n",
              occ.tree().getNumLeafNodes(), g.region.sizes().x(), g.region.sizes().y(), g.region.sizes().z(), res,
              frontiers.size(), ms(t0, t1), views.size(), with_gain, best, ms(t2, t3) / views.size(),
              ms(t3, t4) / views.size());
}
