#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/mapping/scene_occupancy.h"
#include "mapnbv/planning/nbv_planner.h"
#include "mapnbv/sim/ray_caster.h"
#include "mapnbv/sim/surface_sampling.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {
// Fraction of `targets` that some view of `views` sees: in the camera's view and not occluded
// (exact ray casting against the mesh).
double fractionSeen(const RayCaster& rc, const CameraModel& cam, const NbvPlanner& planner,
                    const std::vector<CandidateView>& views, const PointCloud& targets) {
  std::vector<char> seen(targets.size(), 0);
  for (const auto& v : views) {
    const Transform T = planner.cameraPose(v);
    const Eigen::Vector3f c = T.translation().cast<float>();
    std::vector<Eigen::Vector3f> origins, dirs;
    std::vector<int> idx;
    for (size_t i = 0; i < targets.size(); ++i) {
      const Eigen::Vector3f local = (T.inverse() * targets[i].cast<double>()).cast<float>();
      if (!cam.inView(local)) continue;
      origins.push_back(c);
      dirs.push_back(targets[i] - c);
      idx.push_back(static_cast<int>(i));
    }
    std::vector<RayHit> hits;
    rc.castRays(origins, dirs, 1.0f, &hits);
    for (size_t k = 0; k < idx.size(); ++k)
      if (!(hits[k].distance < 0.999f)) seen[idx[k]] = 1;  // nothing in front of the target
  }
  return std::count(seen.begin(), seen.end(), 1) / static_cast<double>(targets.size());
}

CandidateViewConfig spaceOf(const std::string& type) {
  CandidateViewConfig c;
  c.type = type;
  return c;
}

// Surface samples of the box [lo, hi], each on a face moved 5 cm out of it, so that a face does
// not hide its own samples.
PointCloud samplesJustOutside(const TriangleMesh& box, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int n,
                              int seed) {
  PointCloud out;
  for (const auto& p : sampleSurface(box, n, seed)) {
    Eigen::Vector3f q = p;
    for (int i = 0; i < 3; ++i) {
      if (std::abs(p[i] - lo[i]) < 1e-3) q[i] -= 0.05f;
      if (std::abs(p[i] - hi[i]) < 1e-3) q[i] += 0.05f;
    }
    out.push_back(q);
  }
  return out;
}
}  // namespace

TEST(ViewSpaces, PitchedCameraProjectionRoundTrip) {
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.2, 80.0);
  NbvPlannerConfig pc;
  const NbvPlanner planner(pc);
  CandidateView v;
  v.position = Eigen::Vector3d(0, 0, 10);
  v.yaw = 0.3;
  v.pitch = 0.6;  // looking down
  const Transform T = planner.cameraPose(v);
  // The optical axis points along the view's yaw, tilted down by its pitch.
  const Eigen::Vector3d axis = T.linear().col(2);
  EXPECT_NEAR(std::asin(-axis.z()), 0.6, 1e-9);
  EXPECT_NEAR(std::atan2(axis.y(), axis.x()), 0.3, 1e-9);
  // World point -> pixel -> back-projection at its depth -> the same point.
  const Eigen::Vector3d p = v.position + 12.0 * axis + Eigen::Vector3d(1.0, -2.0, 0.5);
  const Eigen::Vector3f local = (T.inverse() * p).cast<float>();
  double u = 0, w = 0;
  ASSERT_TRUE(cam.project(local, &u, &w));
  const Eigen::Vector3d back = T * cam.backProject(u, w, local.z()).cast<double>();
  EXPECT_LT((back - p).norm(), 1e-4);
}

TEST(ViewSpaces, ACapSeesAFlatRoofThatThePaperRingsCannot) {
  // A flat-roofed hall; the roof is its top face.
  const TriangleMesh hall = test::box({-10, -5, 0}, {10, 5, 4});
  RayCaster rc;
  rc.addMesh(hall, Label::kTarget);
  rc.commit();
  const PointCloud surface = sampleSurface(hall, 6000, 3);
  PointCloud roof;
  for (const auto& p : surface)
    if (p.z() > 3.99f) roof.push_back(p + Eigen::Vector3f(0, 0, 0.01f));  // just above the face
  ASSERT_GT(roof.size(), 100u);
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.2, 80.0);
  const NbvPlanner planner{NbvPlannerConfig{}};
  const double paper = fractionSeen(rc, cam, planner, generateCandidateViews(surface, spaceOf("paper")), roof);
  const double cap = fractionSeen(rc, cam, planner, generateCandidateViews(surface, spaceOf("pitched_cap")), roof);
  const double ellipse = fractionSeen(rc, cam, planner, generateCandidateViews(surface, spaceOf("ellipse_cap")), roof);
  EXPECT_LT(paper, 0.05);  // horizontal views from below the roof line: only grazing edge samples
  EXPECT_GT(cap, 0.9);
  EXPECT_GT(ellipse, 0.9);
}

TEST(ViewSpaces, EllipseRingsKeepAConstantStandOffFromALongBox) {
  const TriangleMesh train = test::box({-20, -1.5, 0}, {20, 1.5, 4});
  const PointCloud surface = sampleSurface(train, 8000, 5);
  auto standoffs = [&](const std::string& type) {
    std::vector<double> d;
    for (const auto& v : generateCandidateViews(surface, spaceOf(type))) {
      if (v.pitch > 1.5) continue;  // the view straight above
      if (v.position.z() > 4.5) continue;  // cap ring: above the roof
      const double dx = std::max(0.0, std::abs(v.position.x()) - 20.0), dy = std::max(0.0, std::abs(v.position.y()) - 1.5);
      d.push_back(std::hypot(dx, dy));  // horizontal distance to the box
    }
    return d;
  };
  const auto paper = standoffs("paper"), ellipse = standoffs("ellipse_cap");
  ASSERT_FALSE(ellipse.empty());
  const auto [pmin, pmax] = std::minmax_element(paper.begin(), paper.end());
  const auto [emin, emax] = std::minmax_element(ellipse.begin(), ellipse.end());
  EXPECT_GT(*pmax / *pmin, 3.0);   // circles: far from the sides, close to the ends
  EXPECT_LT(*emax / *emin, 1.45);  // ellipses: about the same distance all along
  EXPECT_GT(*emin, 0.5 * 0.6 * 20.0);
}

TEST(ViewSpaces, ViewsBelowTheGroundOrTooCloseAreDiscarded) {
  const TriangleMesh hall = test::box({-10, -5, 0}, {10, 5, 4});
  const PointCloud surface = sampleSurface(hall, 4000, 7);
  CandidateViewConfig c = spaceOf("pitched_cap");
  const auto all = generateCandidateViews(surface, c);
  c.ground_height = 0.0;
  c.min_height = 1.5;  // the low ring sits at 2 - 0.25 * 4 = 1 m
  const auto above = generateCandidateViews(surface, c);
  EXPECT_LT(above.size(), all.size());
  for (const auto& v : above) EXPECT_GE(v.position.z(), 1.5);
  c.min_height = -1e9;
  c.safety_distance = 9.0;  // the closest ring views stand 1.2 * d_max minus the half-width off
  const auto safe = generateCandidateViews(surface, c);
  EXPECT_LT(safe.size(), all.size());
  EXPECT_GT(safe.size(), 0u);
  for (const auto& v : safe)
    for (const auto& p : surface) ASSERT_GE((p.cast<double>() - v.position).norm(), 9.0 - 1e-9);
}

TEST(ViewSpaces, ViewsInsideObstaclesAreDiscarded) {
  const TriangleMesh hall = test::box({-10, -5, 0}, {10, 5, 4});
  const PointCloud surface = sampleSurface(hall, 2000, 5);
  CandidateViewConfig c = spaceOf("paper");
  const auto all = generateCandidateViews(surface, c);
  ASSERT_EQ(all.size(), 36u);
  // A mast (a column of occupied cells) through the first view's position, seen from outside.
  SceneOccupancy scene(0.25);
  const Eigen::Vector3d mast = all.front().position;
  PointCloud column;
  for (double z = -1.0; z <= 1.0; z += 0.1) column.push_back((mast + Eigen::Vector3d(0.0, 0.0, z)).cast<float>());
  scene.insertScan(mast + Eigen::Vector3d(30.0, 0.0, 0.0), column);
  EXPECT_TRUE(scene.occupiedWithin(mast, 0.0));
  EXPECT_FALSE(scene.occupiedWithin(mast + Eigen::Vector3d(0.0, 3.0, 0.0), 1.0));
  EXPECT_TRUE(scene.occupiedWithin(mast + Eigen::Vector3d(0.0, 3.0, 0.0), 3.0));

  const auto kept = generateCandidateViews(surface, c, &scene);
  EXPECT_EQ(kept.size(), all.size() - 1);
  for (const auto& v : kept) EXPECT_GT((v.position - mast).norm(), 1e-6);
  // With a clearance the views near the mast go too, and only those.
  c.obstacle_clearance = 8.0;
  const auto clear = generateCandidateViews(surface, c, &scene);
  EXPECT_LT(clear.size(), kept.size());
  std::size_t near = 0;
  for (const auto& v : all) near += (v.position - mast).norm() < 8.0 + 1.0 ? 1 : 0;  // + the column's half-height
  EXPECT_GE(clear.size(), all.size() - near);
  for (const auto& v : clear) EXPECT_FALSE(scene.occupiedWithin(v.position, 8.0));
  // The free space the scan crossed is not an obstacle.
  EXPECT_FALSE(scene.occupiedWithin(mast + Eigen::Vector3d(15.0, 0.0, 0.0), 0.0));
}

TEST(ViewSpaces, PaperSpaceIsUnchangedAndTypesAreChecked) {
  const TriangleMesh hall = test::box({-10, -5, 0}, {10, 5, 4});
  const PointCloud surface = sampleSurface(hall, 2000, 9);
  const auto paper = generateCandidateViews(surface, spaceOf("paper"));
  ASSERT_EQ(paper.size(), 36u);
  for (const auto& v : paper) EXPECT_EQ(v.pitch, 0.0);
  const auto pitched = generateCandidateViews(surface, spaceOf("pitched"));
  ASSERT_EQ(pitched.size(), 36u);
  for (size_t k = 0; k < 36; ++k) EXPECT_LT((paper[k].position - pitched[k].position).norm(), 1e-9);
  EXPECT_TRUE(std::any_of(pitched.begin(), pitched.end(), [](const CandidateView& v) { return v.pitch > 0.05; }));
  EXPECT_THROW(generateCandidateViews(surface, spaceOf("pitched-cap")), InputError);
  const auto types = viewSpaceTypes();
  for (const char* t : {"paper", "pitched", "pitched_cap", "ellipse_cap", "standoff", "standoff_contour",
                        "pitched_cap_or_contour"})
    EXPECT_NE(std::find(types.begin(), types.end(), t), types.end()) << t;
}

// View spaces follow the team: at least 3 ring views per robot, on the same rings, evenly
// spaced; teams the default rings can serve keep the paper's 36 views exactly.
TEST(ViewSpaces, CandidatesGrowWithTheTeam) {
  PointCloud object;  // a sphere of radius 5 m around (0, 0, 6)
  for (int i = 0; i < 2000; ++i) {
    const double z = 1.0 - 2.0 * (i + 0.5) / 2000, r = std::sqrt(1.0 - z * z), phi = i * M_PI * (3.0 - std::sqrt(5.0));
    object.push_back(Eigen::Vector3f(5.0 * r * std::cos(phi), 5.0 * r * std::sin(phi), 6.0 + 5.0 * z));
  }
  CandidateViewConfig c;
  const auto paper = generateCandidateViews(object, c);
  ASSERT_EQ(paper.size(), 36u);
  for (int team : {2, 12}) {
    c.team_size = team;
    const auto same = generateCandidateViews(object, c);
    ASSERT_EQ(same.size(), 36u) << team;
    for (std::size_t k = 0; k < same.size(); ++k) EXPECT_EQ(same[k].position, paper[k].position);
  }
  for (int team : {13, 32}) {
    c.team_size = team;
    const auto views = generateCandidateViews(object, c);
    EXPECT_GE(static_cast<int>(views.size()), 3 * team) << team;
    EXPECT_LE(static_cast<int>(views.size()), 3 * team + 2) << team;  // rounded up per ring
    const int per_ring = static_cast<int>(views.size()) / 3;
    // Same rings (radius and height), evenly spaced azimuths.
    for (int ring = 0; ring < 3; ++ring) {
      const Eigen::Vector3d centre(0, 0, views[ring * per_ring].position.z());
      const double r = (views[ring * per_ring].position - centre).norm();
      EXPECT_NEAR(r, (paper[ring * 12].position - Eigen::Vector3d(0, 0, paper[ring * 12].position.z())).norm(), 1e-6);
      for (int k = 1; k < per_ring; ++k) {
        const Eigen::Vector3d a = views[ring * per_ring + k - 1].position, b = views[ring * per_ring + k].position;
        EXPECT_NEAR((a - b).norm(), 2.0 * r * std::sin(M_PI / per_ring), 1e-4);  // centre: float points
      }
    }
  }
  c.team_size = 32;
  c.min_views_per_robot = 0;  // off: the configured step
  EXPECT_EQ(generateCandidateViews(object, c).size(), 36u);
}

namespace {
// Horizontal distance of a point to an axis-aligned box's footprint.
double footprintDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  const double dx = std::max({0.0, lo.x() - p.x(), p.x() - hi.x()}), dy = std::max({0.0, lo.y() - p.y(), p.y() - hi.y()});
  return std::hypot(dx, dy);
}
}  // namespace

// A 250 m tower and an 80 m camera: the paper's rings stand 1.2-1.5 d_max (150-190 m) out and
// see nothing of it; the stand-off tiling keeps every view within range, stacks rings up its
// height and sees nearly all of its faces.
TEST(ViewSpaces, StandoffViewsSeeATallTowerFromWithinRange) {
  const Eigen::Vector3d lo(-12, -12, 0), hi(12, 12, 250);
  const TriangleMesh tower = test::box(lo.cast<float>(), hi.cast<float>());
  RayCaster rc;
  rc.addMesh(tower, Label::kTarget);
  rc.commit();
  PointCloud faces;
  for (const auto& q : samplesJustOutside(tower, lo, hi, 20000, 11))
    if (q.z() > 0.0f) faces.push_back(q);  // the bottom face lies on the ground
  const PointCloud surface = sampleSurface(tower, 8000, 12);
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.2, 80.0);
  NbvPlannerConfig pc;
  pc.camera.max_range = 80.0;
  const NbvPlanner planner(pc);
  CandidateViewConfig paper = spaceOf("paper"), standoff = spaceOf("standoff");
  paper.forCamera(pc.camera);
  standoff.forCamera(pc.camera);
  const auto paper_views = generateCandidateViews(surface, paper);
  const auto views = generateCandidateViews(surface, standoff);
  EXPECT_LT(fractionSeen(rc, cam, planner, paper_views, faces), 0.05);
  EXPECT_GT(fractionSeen(rc, cam, planner, views, faces), 0.95);
  // d_max is ~125 m: the stand-off is capped at half the range, 40 m.
  std::vector<double> heights;
  for (const auto& v : views) {
    if (v.pitch > 1.5) {  // straight down, 40 m above the top
      EXPECT_NEAR(v.position.z(), 250.0 + 40.0, 1.0);
      continue;
    }
    // (A square's principal axes may lie along its diagonals: the ellipse is then a little wider.)
    EXPECT_LE(footprintDistance(v.position, lo, hi), 1.15 * 40.0);
    EXPECT_GE(footprintDistance(v.position, lo, hi), 0.5 * 40.0);
    heights.push_back(std::round(v.position.z()));
  }
  std::sort(heights.begin(), heights.end());
  heights.erase(std::unique(heights.begin(), heights.end()), heights.end());
  // Image bands of 2 * 40 * tan(vfov / 2) * (1 - overlap) = 42 m: ceil(250 / 42) = 6 rings.
  EXPECT_EQ(heights.size(), 6u);
}

// A 300 m ship: one ring (it is low) with as many views as its perimeter needs, and a row of
// straight-down views along its deck; a large team gets more ring views.
TEST(ViewSpaces, StandoffViewsTileALongLowHullAndFollowTheTeam) {
  const Eigen::Vector3d lo(-150, -20, 0), hi(150, 20, 25);
  const TriangleMesh hull = test::box(lo.cast<float>(), hi.cast<float>());
  const PointCloud surface = sampleSurface(hull, 12000, 13);
  CandidateViewConfig c = spaceOf("standoff");
  CameraConfig camera;
  camera.max_range = 80.0;
  c.forCamera(camera);
  const auto views = generateCandidateViews(surface, c);
  int ring = 0, down = 0;
  for (const auto& v : views) {
    if (v.pitch > 1.5) {
      ++down;
      EXPECT_LE(std::abs(v.position.y()), 20.0 + 1e-6);
    } else {
      ++ring;
      EXPECT_NEAR(v.pitch, 0.0, 1e-9);
      EXPECT_LE(footprintDistance(v.position, lo, hi), 40.0 + 1.0);
    }
  }
  // Perimeter of the 190 x 60 m ellipse (839 m) over 56 m per view; 300 m of deck over 42 m.
  EXPECT_GE(ring, 15);
  EXPECT_EQ(down, 8);
  c.team_size = 32;
  int ring32 = 0;
  for (const auto& v : generateCandidateViews(surface, c)) ring32 += v.pitch > 1.5 ? 0 : 1;
  EXPECT_GE(ring32, 3 * 32);
  // A small object keeps its ring close: the stand-off is 0.6 d_max there, not the range.
  const TriangleMesh car = test::box({-2, -1, 0}, {2, 1, 1.5});
  for (const auto& v : generateCandidateViews(sampleSurface(car, 2000, 14), c))
    if (v.pitch < 1.5) EXPECT_LT(footprintDistance(v.position, Eigen::Vector3d(-2, -1, 0), Eigen::Vector3d(2, 1, 1.5)), 2.0);
}

// A 60 m hull under a 60 m wide, thin boom (the trawler's rigging), with a 25 m camera:
// `standoff` puts its ring on an ellipse 12.5 m outside the extents, 38 m from the hull's sides
// amidships; `standoff_contour` stands each view 12.5 m from the nearest surface of its band.
TEST(ViewSpaces, StandoffContourViewsStandOffTheSurfaceNotTheExtents) {
  const Eigen::Vector3f boxes[2][2] = {{{-30, -4, 0}, {30, 4, 6}}, {{-1, -30, 5}, {1, 30, 6}}};
  TriangleMesh ship = test::box(boxes[0][0], boxes[0][1]);
  ship.append(test::box(boxes[1][0], boxes[1][1]));
  RayCaster rc;
  rc.addMesh(ship, Label::kTarget);
  rc.commit();
  PointCloud sides;  // the hull's long sides away from the boom, just outside them
  for (const auto& p : sampleSurface(ship, 20000, 31))
    if (std::abs(std::abs(p.y()) - 4.0f) < 1e-3f && std::abs(p.x()) > 4.0f && p.z() < 5.0f)
      sides.push_back(p + Eigen::Vector3f(0, p.y() > 0 ? 0.05f : -0.05f, 0));
  ASSERT_GT(sides.size(), 500u);
  const PointCloud surface = sampleSurface(ship, 6000, 32);
  NbvPlannerConfig pc;
  pc.camera.max_range = 25.0;
  const NbvPlanner planner(pc);
  const CameraModel cam = CameraModel::fromHorizontalFov(640, 480, M_PI / 2, 0.2, 25.0);
  CandidateViewConfig ellipse = spaceOf("standoff"), contour = spaceOf("standoff_contour");
  ellipse.forCamera(pc.camera);
  contour.forCamera(pc.camera);
  const auto e_views = generateCandidateViews(surface, ellipse), c_views = generateCandidateViews(surface, contour);
  std::vector<CandidateView> e_ring, c_ring;  // the top views are alike
  for (const auto& v : e_views)
    if (v.pitch < 1.5) e_ring.push_back(v);
  for (const auto& v : c_views)
    if (v.pitch < 1.5) c_ring.push_back(v);
  ASSERT_GE(c_ring.size(), 8u);
  const double s = 12.5;
  for (const auto& v : c_ring) {
    EXPECT_NEAR(v.pitch, 0.0, 1e-9);
    double nearest = 1e9;  // horizontal distance to the surface of the view's band (one band: 6 m high)
    for (const auto& p : surface) nearest = std::min(nearest, (p.head<2>().cast<double>() - v.position.head<2>()).norm());
    EXPECT_NEAR(nearest, s, s / 4.0) << v.position.transpose();
  }
  const double seen_ellipse = fractionSeen(rc, cam, planner, e_ring, sides);
  const double seen_contour = fractionSeen(rc, cam, planner, c_ring, sides);
  // (The ellipse's views off the hull's ends see the sides obliquely: about half of them.)
  EXPECT_GT(seen_contour, seen_ellipse + 0.2) << "ellipse " << seen_ellipse << ", contour " << seen_contour;
  // Deterministic, and a large team gets more ring views.
  const auto again = generateCandidateViews(surface, contour);
  ASSERT_EQ(again.size(), c_views.size());
  for (std::size_t i = 0; i < again.size(); ++i) EXPECT_EQ(again[i].position, c_views[i].position);
  contour.team_size = 32;
  int ring32 = 0;
  for (const auto& v : generateCandidateViews(surface, contour)) ring32 += v.pitch > 1.5 ? 0 : 1;
  EXPECT_GE(ring32, 3 * 32);
  // A robot that has seen one voxel: d_max and the stand-off are 0, no contour: views anyway.
  EXPECT_FALSE(generateCandidateViews(PointCloud{Eigen::Vector3f(1, 2, 3)}, contour).empty());
}

// A 60 m tower of 8 x 8 m and a 25 m camera: the paper's rings (1.2-1.5 d_max, 37-46 m from the
// centre) put the faces out of range; within_range_of_range keeps the rings and the cap within
// 0.6 x 25 m of the footprint's radius and the top, and the views see more of the tower.
TEST(ViewSpaces, RingsAndCapStayWithinTheCamerasReach) {
  const Eigen::Vector3d lo(-4, -4, 0), hi(4, 4, 60);
  const TriangleMesh tower = test::box(lo.cast<float>(), hi.cast<float>());
  RayCaster rc;
  rc.addMesh(tower, Label::kTarget);
  rc.commit();
  PointCloud faces;  // the side faces
  for (const auto& q : samplesJustOutside(tower, lo, hi, 8000, 21))
    if (q.z() > 0.0f && q.z() < 60.0f) faces.push_back(q);
  const PointCloud surface = sampleSurface(tower, 4000, 22);
  NbvPlannerConfig pc;
  pc.camera.max_range = 25.0;
  const CameraModel cam = CameraModel::fromConfig(pc.camera);
  const NbvPlanner planner(pc);
  CandidateViewConfig unbounded = spaceOf("pitched_cap"), bounded = spaceOf("pitched_cap");
  unbounded.forCamera(pc.camera);
  bounded.forCamera(pc.camera);
  bounded.within_range_of_range = 0.6;
  const auto far = generateCandidateViews(surface, unbounded);
  const auto near = generateCandidateViews(surface, bounded);
  ASSERT_EQ(far.size(), near.size());
  const double r_horizontal = std::sqrt(32.0);  // the corners
  for (const auto& v : near) {
    EXPECT_LE(v.position.head<2>().norm(), r_horizontal + 15.0 + 0.5);
    EXPECT_LE(v.position.z(), 60.0 + 15.0 + 1e-6);
  }
  double far_out = 0.0;
  for (const auto& v : far) far_out = std::max(far_out, v.position.head<2>().norm());
  EXPECT_GT(far_out, 44.0);  // 1.5 d_max, d_max ~30.5 m
  EXPECT_GT(fractionSeen(rc, cam, planner, near, faces), fractionSeen(rc, cam, planner, far, faces) + 0.2);
}

// A 150 x 16 m hull with a 25 m camera: pitched_cap's rings, even within the reach bound, stand
// ~80 m off its sides, so pitched_cap_or_contour plans on the contour there and sees the sides;
// a 20 m object, or the same hull seen by a 200 m camera, keeps pitched_cap's views exactly.
TEST(ViewSpaces, PitchedCapOrContourTakesTheContourWhereTheRingsAreOutOfReach) {
  const Eigen::Vector3d lo(-75, -8, 0), hi(75, 8, 12);
  const TriangleMesh hull = test::box(lo.cast<float>(), hi.cast<float>());
  RayCaster rc;
  rc.addMesh(hull, Label::kTarget);
  rc.commit();
  PointCloud sides;  // the long sides
  for (const auto& q : samplesJustOutside(hull, lo, hi, 20000, 41))
    if (std::abs(std::abs(q.y()) - 8.05f) < 1e-3f && q.z() > 0.0f && q.z() < 12.0f) sides.push_back(q);
  ASSERT_GT(sides.size(), 1000u);
  const PointCloud surface = sampleSurface(hull, 6000, 42);
  auto space = [](const std::string& type, double range) {
    CameraConfig camera;
    camera.max_range = range;
    CandidateViewConfig c = spaceOf(type);
    c.within_range_of_range = 0.6;
    c.forCamera(camera);
    return c;
  };
  auto same = [](const std::vector<CandidateView>& a, const std::vector<CandidateView>& b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i].position != b[i].position || a[i].yaw != b[i].yaw || a[i].pitch != b[i].pitch) return false;
    return true;
  };
  std::string placed_by;
  const auto chosen = generateCandidateViews(surface, space("pitched_cap_or_contour", 25.0), nullptr, &placed_by);
  EXPECT_EQ(placed_by, "standoff_contour");
  const auto rings = generateCandidateViews(surface, space("pitched_cap", 25.0));
  EXPECT_TRUE(same(chosen, generateCandidateViews(surface, space("standoff_contour", 25.0))));
  EXPECT_FALSE(same(chosen, rings));
  NbvPlannerConfig pc;
  pc.camera.max_range = 25.0;
  const NbvPlanner planner(pc);
  const CameraModel cam = CameraModel::fromConfig(pc.camera);
  const double seen_rings = fractionSeen(rc, cam, planner, rings, sides);
  const double seen_chosen = fractionSeen(rc, cam, planner, chosen, sides);
  EXPECT_GT(seen_chosen, seen_rings + 0.3) << "rings " << seen_rings << ", chosen " << seen_chosen;
  // Within reach: pitched_cap's views, view for view.
  EXPECT_TRUE(same(generateCandidateViews(surface, space("pitched_cap_or_contour", 200.0), nullptr, &placed_by),
                   generateCandidateViews(surface, space("pitched_cap", 200.0))));
  EXPECT_EQ(placed_by, "pitched_cap_or_contour");
  // The planner says so: the decision's description names the view space that placed its views.
  for (double range : {25.0, 200.0}) {
    NbvPlannerConfig cfg;
    cfg.camera.max_range = range;
    cfg.distance = "euclidean";
    cfg.candidates = space("pitched_cap_or_contour", range);
    PointCloud observed;  // the bow
    for (const auto& p : surface)
      if (p.x() > 60.0f) observed.push_back(p);
    const NbvDecision d = NbvPlanner(cfg).decide(poseFromXYZYaw(Eigen::Vector3d(90, 0, 6), M_PI, 0.0), observed, surface,
                                                 nullptr, {});
    EXPECT_EQ(d.view_space_switched, range < 100.0) << range;
    EXPECT_EQ(d.describe().find("views on standoff_contour") != std::string::npos, range < 100.0) << d.describe();
  }
  // A cloud 1000 km long (stray or hostile): the tiling says what is wrong instead of placing
  // millions of views; pitched_cap_or_contour keeps its rings there.
  PointCloud huge = surface;
  for (int i = 0; i < 50; ++i) huge.emplace_back(-5.0e5f + 2.0e4f * i, 0.0f, 5.0f);
  huge.emplace_back(5.0e5f, 0.0f, 5.0f);
  EXPECT_THROW(generateCandidateViews(huge, space("standoff_contour", 25.0)), InputError);
  EXPECT_TRUE(same(generateCandidateViews(huge, space("pitched_cap_or_contour", 25.0), nullptr, &placed_by),
                   generateCandidateViews(huge, space("pitched_cap", 25.0))));
  EXPECT_EQ(placed_by, "pitched_cap_or_contour");
  const PointCloud small = sampleSurface(test::box({-10, -3, 0}, {10, 3, 5}), 3000, 43);
  EXPECT_TRUE(same(generateCandidateViews(small, space("pitched_cap_or_contour", 80.0)),
                   generateCandidateViews(small, space("pitched_cap", 80.0))));
}
