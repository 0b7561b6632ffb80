// Simulated partial observations for the completion network's data and its evaluation
// (completion/partial_views.h), and the mesh manifests they come from (evaluation/object_manifest.h).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/completion/partial_views.h"
#include "mapnbv/evaluation/object_manifest.h"
#include "mapnbv/sim/mesh_io.h"
#include "mapnbv/sim/surface_distance.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {

std::unique_ptr<Scene> boxScene(const std::string& name) {
  const std::string dir = test::tempDir(name);
  writeObj(dir + "/box.obj", test::box({-2, -1, 0}, {2, 1, 2}));
  SceneConfig c;
  c.target.mesh = dir + "/box.obj";
  c.target.placement.anchor = "origin";
  c.ground_truth.samples = 1000;
  return std::make_unique<Scene>(c, 1);
}

double azimuthOf(const CandidateView& v) { return std::atan2(v.position.y(), v.position.x()); }

}  // namespace

TEST(PartialViews, PatternsPickViewsOnTheRings) {
  PointCloud object;  // a 4 x 2 x 2 box's corners: rings around the origin
  for (int i = 0; i < 8; ++i) object.emplace_back(i & 1 ? 2.f : -2.f, i & 2 ? 1.f : -1.f, i & 4 ? 1.f : -1.f);
  const std::vector<CandidateView> ring = generateCandidateViews(object, CandidateViewConfig{});
  ASSERT_EQ(ring.size(), 36u);
  for (int seed = 0; seed < 20; ++seed) {
    Rng rng(seed);
    EXPECT_EQ(pickViews(ring, ViewPattern::kOne, rng).size(), 1u);
    const auto adjacent = pickViews(ring, ViewPattern::kAdjacent, rng);
    ASSERT_EQ(adjacent.size(), 2u);
    EXPECT_NEAR(ring[adjacent[0]].position.z(), ring[adjacent[1]].position.z(), 1e-9);
    EXPECT_NEAR(std::abs(wrapAngle(azimuthOf(ring[adjacent[0]]) - azimuthOf(ring[adjacent[1]]))), M_PI / 6, 1e-6);
    const auto opposite = pickViews(ring, ViewPattern::kOpposite, rng);
    ASSERT_EQ(opposite.size(), 2u);
    EXPECT_NEAR(std::abs(wrapAngle(azimuthOf(ring[opposite[0]]) - azimuthOf(ring[opposite[1]]))), M_PI, 1e-6);
    const auto spread = pickViews(ring, ViewPattern::kSpread3, rng);
    ASSERT_EQ(spread.size(), 3u);
    for (int k = 1; k < 3; ++k)
      EXPECT_NEAR(std::abs(wrapAngle(azimuthOf(ring[spread[0]]) - azimuthOf(ring[spread[k]]))), 2 * M_PI / 3, 1e-6);
    const auto many = pickViews(ring, ViewPattern::kMany, rng);
    EXPECT_GE(many.size(), 4u);
    EXPECT_LE(many.size(), 8u);
    EXPECT_EQ(std::set<int>(many.begin(), many.end()).size(), many.size());
  }
  Rng rng(1);
  EXPECT_THROW(pickViews({}, ViewPattern::kOne, rng), InputError);
}

TEST(PartialViews, TrainingViewsLookAtTheObjectFromAnywhere) {
  const Eigen::AlignedBox3f box(Eigen::Vector3f(-2, -1, 0), Eigen::Vector3f(2, 1, 2));
  TrainingViewConfig c;
  std::set<std::string> patterns;
  int above = 0, total = 0;
  for (int seed = 0; seed < 200; ++seed) {
    Rng rng(seed);
    std::string pattern;
    const auto cams = sampleTrainingViews(box, c, rng, &pattern);
    patterns.insert(pattern);
    ASSERT_GE(static_cast<int>(cams.size()), c.views_min);
    ASSERT_LE(static_cast<int>(cams.size()), c.views_max);
    for (const auto& T : cams) {
      // The optical axis (z) points at the object's centre (within the image).
      const Eigen::Vector3d to = (box.center().cast<double>() - T.translation()).normalized();
      EXPECT_GT(to.dot(T.linear().col(2)), 0.7);
      above += T.translation().z() > box.max().z() + 0.1;
      ++total;
    }
  }
  EXPECT_EQ(patterns, (std::set<std::string>{"clustered", "opposite", "spread", "random"}));
  EXPECT_GT(above, total / 20);  // cap views exist
}

TEST(PartialViews, DepthFaultsLosePointsAndAddNoise) {
  const auto scene = boxScene("partial_views");
  const CameraModel camera = CameraModel::fromHorizontalFov(120, 90, M_PI / 2, 0.05, 100.0);
  const std::vector<Transform> cams = {cameraPose(Eigen::Vector3d(-8, 0, 1), 0.0, 0.0)};
  const SurfaceDistance surface(scene->target());
  auto observe = [&](const DepthFaults& f, double* rms) {
    Rng rng(3);
    const auto frames = observeViews(*scene, camera, cams, f, 4.0, rng);
    const PointCloud& pts = frames.at(0).object_points;
    double s = 0;
    for (float d : surface.squaredDistances(pts)) s += d;
    *rms = std::sqrt(s / std::max<std::size_t>(1, pts.size()));
    return pts.size();
  };
  double rms_clean, rms_noisy, rms;
  DepthFaults clean;
  clean.noise_stddev = 0.0;
  const std::size_t n_clean = observe(clean, &rms_clean);
  ASSERT_GT(n_clean, 200u);
  EXPECT_LT(rms_clean, 1e-3);  // exact ray casting: on the surface
  DepthFaults noisy = clean;
  noisy.noise_stddev = 0.005;  // x 4 m object: 2 cm
  EXPECT_EQ(observe(noisy, &rms_noisy), n_clean);
  EXPECT_GT(rms_noisy, 0.01);
  DepthFaults dropout = clean;
  dropout.dropout = 0.5;
  const std::size_t n_drop = observe(dropout, &rms);
  EXPECT_NEAR(static_cast<double>(n_drop) / n_clean, 0.5, 0.1);
  DepthFaults occluded = clean;
  occluded.occluder_prob = 1.0;
  EXPECT_LT(observe(occluded, &rms), n_clean);
  Rng rng(1);
  EXPECT_THROW(observeViews(*scene, camera, cams, clean, 0.0, rng), InputError);
}

TEST(ObjectManifest, ReadsEntriesAndSplitsByObject) {
  const std::string dir = test::tempDir("manifest");
  std::string yaml = "drop_objects: [Wake*]\nobjects:\n";
  for (int i = 0; i < 10; ++i) yaml += "  - {file: m" + std::to_string(i) + ".obj, class: " + (i < 5 ? "a" : "b") + "}\n";
  yaml += "  - {file: sub/y.ac, class: a, up_axis: y, id: special, drop_objects: [Hose]}\n";
  const std::string path = test::writeFile(dir, "manifest.yaml", yaml);
  auto objects = readManifest(path);
  ASSERT_EQ(objects.size(), 11u);
  EXPECT_EQ(objects[10].id, "special");
  EXPECT_EQ(objects[10].up_axis, "y");
  EXPECT_EQ(objects[10].drop_objects, (std::vector<std::string>{"Wake*", "Hose"}));
  EXPECT_EQ(objects[0].id, "m0");
  EXPECT_EQ(objects[0].source, std::filesystem::path(dir).filename().string());
  assignSplits(&objects, 0.3, 1);
  int val_a = 0, val_b = 0;
  for (const auto& o : objects) {
    ASSERT_TRUE(o.split == "train" || o.split == "val");
    if (o.split == "val") ++(o.cls == "a" ? val_a : val_b);
  }
  EXPECT_EQ(val_a, 2);  // round(0.3 * 6)
  EXPECT_EQ(val_b, 2);  // round(0.3 * 5) = 2 (1.5 rounds up)
  // The same seed, another order: the same split.
  auto reversed = readManifest(path);
  std::reverse(reversed.begin(), reversed.end());
  assignSplits(&reversed, 0.3, 1);
  for (const auto& o : reversed)
    for (const auto& p : objects)
      if (p.id == o.id) EXPECT_EQ(p.split, o.split) << o.id;
  // Errors name the file and the entry.
  const std::string bad = test::writeFile(dir, "bad.yaml", "objects:\n  - {file: x.obj}\n");
  try {
    readManifest(bad);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.yaml:objects[0]:class"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readManifest(dir + "/absent.yaml"), InputError);
}
