// Completion-network support: normalisation, fixed-size resampling, .npy I/O.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <set>

#include "mapnbv/common/errors.h"
#include "mapnbv/completion/normalization.h"
#include "mapnbv/completion/npy_io.h"
#include "mapnbv/completion/point_sampling.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {
PointCloud randomCloud(int n, std::uint64_t seed, const Eigen::Vector3f& offset = Eigen::Vector3f::Zero(), float spread = 1.f) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-spread, spread);
  PointCloud c;
  for (int i = 0; i < n; ++i) c.emplace_back(Eigen::Vector3f(u(rng), 0.3f * u(rng), 2.f * u(rng)) + offset);
  return c;
}

// Largest distance from a cloud point to its nearest sample (smaller = better coverage).
float coverageRadius(const PointCloud& cloud, const PointCloud& samples) {
  float worst = 0.f;
  for (const auto& p : cloud) {
    float best = std::numeric_limits<float>::infinity();
    for (const auto& s : samples) best = std::min(best, (p - s).squaredNorm());
    worst = std::max(worst, best);
  }
  return std::sqrt(worst);
}

bool sameClouds(const PointCloud& a, const PointCloud& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return false;
  return true;
}

// Points of `out` identified by their index in `in` (clouds without duplicates).
std::set<std::size_t> indicesOf(const PointCloud& in, const PointCloud& out) {
  std::set<std::size_t> idx;
  for (const auto& p : out) {
    const auto it = std::find(in.begin(), in.end(), p);
    EXPECT_TRUE(it != in.end());
    idx.insert(static_cast<std::size_t>(it - in.begin()));
  }
  return idx;
}
// The plain O(n N) farthest point sampling the header specifies, without the blocked skipping.
PointCloud referenceFps(PointCloud in, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const auto less = [](float a, float b) { return (!std::isnan(a) && std::isnan(b)) || a < b; };
  std::sort(in.begin(), in.end(), [&less](const Point& a, const Point& b) {
    for (int k = 0; k < 3; ++k) {
      if (less(a[k], b[k])) return true;
      if (less(b[k], a[k])) return false;
    }
    return false;
  });
  std::vector<float> dist(in.size(), std::numeric_limits<float>::infinity());
  std::size_t current = static_cast<std::size_t>(rng() % in.size());
  PointCloud out;
  for (int k = 0; k < n; ++k) {
    const Point c = in[current];
    out.push_back(c);
    dist[current] = -1.f;
    float best_d = -std::numeric_limits<float>::infinity();
    for (std::size_t i = 0; i < in.size(); ++i) {
      if (dist[i] >= 0.f) dist[i] = std::min(dist[i], (in[i] - c).squaredNorm());
      if (dist[i] > best_d) best_d = dist[i], current = i;
    }
  }
  return out;
}
}  // namespace

TEST(Normalization, CentreIsBoxCentreAndScaleIsMaxDistance) {
  const PointCloud c = {{0, 0, 0}, {2, 0, 0}, {0, 4, 0}, {0, 0, 1}};
  const Normalization n = computeNormalization(c);
  EXPECT_TRUE(n.centre.isApprox(Eigen::Vector3f(1, 2, 0.5f)));
  // Farthest from (1, 2, 0.5): (0,0,0), (2,0,0), (0,4,0) or (2,4,...) all at sqrt(1 + 4 + 0.25).
  EXPECT_NEAR(n.scale, std::sqrt(5.25f), 1e-6);
}

TEST(Normalization, RoundTripAndUnitBall) {
  const PointCloud c = randomCloud(500, 3, Eigen::Vector3f(10.f, -4.f, 3.f), 7.f);
  const Normalization n = computeNormalization(c);
  const PointCloud nc = normalize(c, n);
  float max_norm = 0.f;
  for (const auto& p : nc) max_norm = std::max(max_norm, p.norm());
  EXPECT_NEAR(max_norm, 1.f, 1e-6);
  // The normalised cloud's box is centred at the origin.
  Eigen::AlignedBox3f box;
  for (const auto& p : nc) box.extend(p);
  EXPECT_LT(box.center().norm(), 1e-5);
  const PointCloud back = denormalize(nc, n);
  ASSERT_EQ(back.size(), c.size());
  for (std::size_t i = 0; i < c.size(); ++i) EXPECT_LT((back[i] - c[i]).norm(), 1e-5f * 10.f) << i;
  // A second cloud (e.g. the ground truth) maps with the same parameters and back.
  const PointCloud other = randomCloud(50, 4, Eigen::Vector3f(9.f, -4.f, 2.f), 9.f);
  const PointCloud other_back = denormalize(normalize(other, n), n);
  for (std::size_t i = 0; i < other.size(); ++i) EXPECT_LT((other_back[i] - other[i]).norm(), 1e-4f);
}

TEST(Normalization, BadPartialCloudsThrow) {
  EXPECT_THROW(computeNormalization({}), InputError);
  try {
    computeNormalization({});
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), "partial cloud");
  }
  EXPECT_THROW(computeNormalization({{1, 2, 3}, {1, 2, 3}}), InputError);
  EXPECT_THROW(computeNormalization({{1, 2, 3}, {NAN, 0, 0}}), InputError);
}

TEST(PointSampling, FpsReturnsDistinctPoints) {
  const PointCloud c = randomCloud(1000, 5);
  const PointCloud s = farthestPointSample(c, 200, 1);
  ASSERT_EQ(s.size(), 200u);
  EXPECT_EQ(indicesOf(c, s).size(), 200u);
  const PointCloud all = farthestPointSample(c, 1000, 1);
  EXPECT_EQ(indicesOf(c, all).size(), 1000u);
}

TEST(PointSampling, FpsCoversBetterThanFirstPoints) {
  // Cloud sorted along x: the first n points are all at one end.
  PointCloud c = randomCloud(2000, 6);
  std::sort(c.begin(), c.end(), [](const Point& a, const Point& b) { return a.x() < b.x(); });
  const int n = 128;
  const PointCloud first(c.begin(), c.begin() + n);
  const PointCloud fps = farthestPointSample(c, n, 7);
  const PointCloud rnd = randomSubset(c, n, 7);
  EXPECT_LT(coverageRadius(c, fps), 0.5f * coverageRadius(c, first));
  EXPECT_LT(coverageRadius(c, fps), coverageRadius(c, rnd));
}

TEST(PointSampling, FpsEqualsThePlainLoop) {
  // A curved surface (a sphere), a lattice (many exact ties: the lowest index must win), a thin
  // random slab, and clouds with non-finite points: the blocked skipping must not change a point.
  PointCloud sphere, lattice;
  std::mt19937_64 rng(3);
  std::normal_distribution<float> g(0.f, 1.f);
  for (int i = 0; i < 6000; ++i) sphere.push_back(Eigen::Vector3f(g(rng), g(rng), g(rng)).normalized() * 7.f);
  for (int x = 0; x < 20; ++x)
    for (int y = 0; y < 20; ++y)
      for (int z = 0; z < 6; ++z) lattice.emplace_back(0.5f * x, 0.5f * y, 0.5f * z);
  PointCloud with_nan = randomCloud(3000, 12);
  with_nan[17] = Point(std::nanf(""), 0.f, 0.f);
  with_nan[2000] = Point(1.f, std::numeric_limits<float>::infinity(), 0.f);
  const std::vector<PointCloud> clouds{sphere, lattice, randomCloud(5000, 11, {3.f, -2.f, 40.f}, 0.01f), with_nan};
  for (std::size_t c = 0; c < clouds.size(); ++c)
    for (int n : {1, 50, 700, 2000})
      for (std::uint64_t seed : {0ULL, 5ULL}) {
        const int m = std::min<int>(n, static_cast<int>(clouds[c].size()) - 1);
        const PointCloud fast = farthestPointSample(clouds[c], m, seed), plain = referenceFps(clouds[c], m, seed);
        ASSERT_EQ(fast.size(), plain.size());
        for (std::size_t i = 0; i < fast.size(); ++i)
          ASSERT_TRUE(fast[i] == plain[i] || (!fast[i].allFinite() && !plain[i].allFinite()))
              << "cloud " << c << ", n " << m << ", seed " << seed << ", sample " << i;
      }
}

TEST(PointSampling, DeterministicForSeed) {
  const PointCloud c = randomCloud(800, 8);
  EXPECT_TRUE(sameClouds(farthestPointSample(c, 100, 42), farthestPointSample(c, 100, 42)));
  EXPECT_FALSE(sameClouds(farthestPointSample(c, 100, 42), farthestPointSample(c, 100, 43)));
  EXPECT_TRUE(sameClouds(randomSubset(c, 100, 42), randomSubset(c, 100, 42)));
  EXPECT_FALSE(sameClouds(randomSubset(c, 100, 42), randomSubset(c, 100, 43)));
  EXPECT_TRUE(sameClouds(farthestPointSample(c, 1000, 9), farthestPointSample(c, 1000, 9)));
}

TEST(PointSampling, PadsSmallInputs) {
  const PointCloud c = randomCloud(10, 9);
  for (int which = 0; which < 2; ++which) {
    const PointCloud s = which ? randomSubset(c, 64, 3) : farthestPointSample(c, 64, 3);
    ASSERT_EQ(s.size(), 64u);
    for (std::size_t i = 0; i < c.size(); ++i) EXPECT_EQ(s[i], c[i]);  // every input point once
    for (const auto& p : s) EXPECT_NE(std::find(c.begin(), c.end(), p), c.end());
    EXPECT_TRUE(sameClouds(s, which ? randomSubset(c, 64, 3) : farthestPointSample(c, 64, 3)));
  }
  EXPECT_EQ(farthestPointSample({{1, 2, 3}}, 5, 0).size(), 5u);
  EXPECT_EQ(randomSubset(c, 5, 1).size(), 5u);
  EXPECT_EQ(indicesOf(c, randomSubset(c, 10, 1)).size(), 10u);
}

TEST(PointSampling, EmptyInputThrows) {
  EXPECT_THROW(farthestPointSample({}, 10, 1), InputError);
  EXPECT_THROW(randomSubset({}, 10, 1), InputError);
  EXPECT_THROW(farthestPointSample(randomCloud(5, 1), 0, 1), InputError);
}

TEST(NpyIo, RoundTripAndHeaderAlignment) {
  const std::string dir = test::tempDir("npy");
  for (const std::vector<std::size_t>& shape :
       std::vector<std::vector<std::size_t>>{{3, 5, 3}, {7}, {2, 2048, 3}, {1, 1}, {0, 3}}) {
    std::size_t count = 1;
    for (auto d : shape) count *= d;
    std::vector<float> data(count);
    for (std::size_t i = 0; i < count; ++i) data[i] = 0.25f * static_cast<float>(i) - 3.f + 1e-3f * std::sin(i);
    const std::string path = dir + "/a.npy";
    writeNpyFloat32(path, data, shape);

    std::ifstream f(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    ASSERT_GE(bytes.size(), 10u);
    EXPECT_EQ(bytes.substr(0, 6), "\x93NUMPY");
    EXPECT_EQ(bytes[6], 1);
    EXPECT_EQ(bytes[7], 0);
    const std::size_t hl = static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
    EXPECT_EQ((10 + hl) % 64, 0u);
    EXPECT_EQ(bytes[10 + hl - 1], '\n');
    EXPECT_NE(bytes.find("'descr': '<f4'"), std::string::npos);
    EXPECT_NE(bytes.find("'fortran_order': False"), std::string::npos);
    EXPECT_EQ(bytes.size(), 10 + hl + 4 * count);

    std::vector<std::size_t> read_shape;
    const std::vector<float> back = readNpyFloat32(path, &read_shape);
    EXPECT_EQ(read_shape, shape);
    EXPECT_EQ(back, data);
  }
}

TEST(NpyIo, ErrorsNameTheFile) {
  const std::string dir = test::tempDir("npy_err");
  try {
    writeNpyFloat32(dir + "/bad.npy", {1.f, 2.f}, {3});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), dir + "/bad.npy");
  }
  try {
    readNpyFloat32(dir + "/missing.npy", nullptr);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.input(), dir + "/missing.npy");
  }
  EXPECT_THROW(readNpyFloat32(test::writeFile(dir, "text.npy", "hello"), nullptr), InputError);
  // float64 array (as numpy.save writes by default) is rejected, not misread.
  std::string hdr = "{'descr': '<f8', 'fortran_order': False, 'shape': (1,), }";
  hdr.append(128 - 10 - hdr.size() - 1, ' ');
  hdr += '\n';
  std::string f8 = std::string("\x93NUMPY\x01\x00", 8) + static_cast<char>(hdr.size()) + '\0' + hdr + std::string(8, '\0');
  EXPECT_THROW(readNpyFloat32(test::writeFile(dir, "f8.npy", f8), nullptr), InputError);
  // Truncated data.
  writeNpyFloat32(dir + "/ok.npy", std::vector<float>(100, 1.f), {100});
  std::filesystem::resize_file(dir + "/ok.npy", 64 + 40);
  EXPECT_THROW(readNpyFloat32(dir + "/ok.npy", nullptr), InputError);
}

#include "mapnbv/completion/predictor.h"
#include "mapnbv/metrics/reconstruction_metrics.h"

TEST(Predictor, RegistryAndIdentity) {
  PredictorConfig c;
  const auto none = Predictor::create(c);
  const PointCloud obs{{1, 2, 3}, {4, 5, 6}};
  EXPECT_EQ(none->predict(obs).size(), 2u);
  EXPECT_THROW(none->predict({}), InputError);
  c.type = "oracle_of_delphi";
  EXPECT_THROW(Predictor::create(c), InputError);
}

TEST(Predictor, PrincipalSymmetryPredictsTheFarSideOfABox) {
  // An oblique view from (+x, -y) of a 4 x 1 x 1 box centred at the origin sees its -y long face
  // and its +x end; the prediction must put points on the unseen +y face and -x end.
  PointCloud obs;
  for (float x = -2; x <= 2.001f; x += 0.1f)
    for (float z = 0; z <= 1.001f; z += 0.1f) obs.emplace_back(x, -0.5f, z);
  for (float y = -0.5f; y <= 0.501f; y += 0.1f)
    for (float z = 0; z <= 1.001f; z += 0.1f) obs.emplace_back(2.f, y, z);
  PredictorConfig c;
  c.type = "principal_symmetry";
  c.filter.enabled = false;  // the raw reflections
  const PointCloud pred = Predictor::create(c)->predict(obs);
  EXPECT_EQ(pred.size(), 4 * obs.size());
  int far_face = 0, far_end = 0;
  for (const auto& p : pred) {
    far_face += std::abs(p.y() - 0.5f) < 0.02f && std::abs(p.x()) < 1.9f;
    far_end += std::abs(p.x() + 2.0f) < 0.02f && std::abs(p.y()) < 0.45f;
  }
  EXPECT_GT(far_face, 300);
  EXPECT_GT(far_end, 50);
  for (const auto& p : pred) EXPECT_LE(p.head<2>().cwiseAbs().maxCoeff(), 2.0f + 1e-3f);  // within the footprint
}

namespace {
// The -y long face and the +x end of a 4 x 1 x 1 box centred at the origin (an oblique view).
PointCloud obliqueBoxView() {
  PointCloud obs;
  for (float x = -2; x <= 2.001f; x += 0.1f)
    for (float z = 0; z <= 1.001f; z += 0.1f) obs.emplace_back(x, -0.5f, z);
  for (float y = -0.5f; y <= 0.501f; y += 0.1f)
    for (float z = 0; z <= 1.001f; z += 0.1f) obs.emplace_back(2.f, y, z);
  return obs;
}
}  // namespace

TEST(Predictor, FilteredPredictionKeepsTheObservationAndAddsOnlyTheMissing) {
  const PointCloud obs = obliqueBoxView();
  PredictorConfig c;
  c.type = "principal_symmetry";
  c.filter.voxel_size = 0.1;
  FilterStats stats;
  const PointCloud pred = Predictor::create(c)->predict(obs, &stats);
  // Every observed point is there, first and unchanged.
  ASSERT_GE(pred.size(), obs.size());
  for (std::size_t i = 0; i < obs.size(); ++i) EXPECT_EQ(pred[i], obs[i]);
  // The reflections that land on observed surface were dropped; the far face and end were kept.
  EXPECT_GT(stats.near_observed, 0u);
  EXPECT_EQ(stats.kept, pred.size() - obs.size());
  const NearestNeighbors seen(obs);
  int far_face = 0;
  for (std::size_t i = obs.size(); i < pred.size(); ++i) {
    EXPECT_GT(seen.squaredDistance(pred[i]), static_cast<float>(std::pow(1.5 * 0.1, 2)) - 1e-6f);
    far_face += std::abs(pred[i].y() - 0.5f) < 0.02f;
  }
  EXPECT_GT(far_face, 300);
}

TEST(Predictor, FilterSizeBoundKeepsTheBackOfAThinObservation) {
  // One face of a 4 x 4 x 3 m box seen face-on: the observation has no depth at all, yet the
  // box's back face 4 m behind it is on the object; a point 7 m behind cannot be (size 6 m).
  PointCloud obs;
  for (float y = -2; y <= 2.001f; y += 0.1f)
    for (float z = 0; z <= 3.001f; z += 0.1f) obs.emplace_back(2.f, y, z);
  PointCloud predicted;
  for (float y = -2; y <= 2.001f; y += 0.1f)
    for (float z = 0; z <= 3.001f; z += 0.1f) predicted.emplace_back(-2.f, y, z);
  const std::size_t back = predicted.size();
  predicted.emplace_back(-5.f, 0.f, 1.f);
  PredictionFilterConfig f;
  f.voxel_size = 0.1;
  f.object_size = 6.0;
  f.outlier_neighbours = 0;
  FilterStats s;
  filterPrediction(obs, predicted, nullptr, f, &s);
  EXPECT_EQ(s.kept, back);
  EXPECT_EQ(s.outside_extent, 1u);
  // A size smaller than what was observed never cuts into the observation's own extent.
  f.object_size = 1.0;
  PointCloud inside{{1.5f, 1.9f, 2.9f}, {2.5f, -1.9f, 0.1f}};
  filterPrediction(obs, inside, nullptr, f, &s);
  EXPECT_EQ(s.kept, 2u);
}

TEST(Predictor, FilterDropsPointsEnclosedByTheObservationOnly) {
  // A 4 m cube [-2, 2]^2 x [0, 4] observed on its four sides and top, not its bottom.
  PointCloud obs;
  for (float a = -2; a <= 2.001f; a += 0.1f)
    for (float b = 0; b <= 4.001f; b += 0.1f) {
      obs.emplace_back(-2.f, a, b);
      obs.emplace_back(2.f, a, b);
      obs.emplace_back(a, -2.f, b);
      obs.emplace_back(a, 2.f, b);
    }
  for (float x = -2; x <= 2.001f; x += 0.1f)
    for (float y = -2; y <= 2.001f; y += 0.1f) obs.emplace_back(x, y, 4.f);
  PointCloud bottom;  // the unseen bottom face: 9 of the 26 rays leave through it
  for (float x = -1.5f; x <= 1.501f; x += 0.2f)
    for (float y = -1.5f; y <= 1.501f; y += 0.2f) bottom.emplace_back(x, y, 0.f);
  PointCloud inside, low;  // layers inside the cube, 2 m and 0.5 m up
  for (float x = -1.f; x <= 1.001f; x += 0.2f)
    for (float y = -1.f; y <= 1.001f; y += 0.2f) {
      inside.emplace_back(x, y, 2.f);
      low.emplace_back(x, y, 0.5f);
    }
  PredictionFilterConfig f;
  f.voxel_size = 0.1;
  f.outlier_neighbours = 0;
  f.enclosed_max_open = 8;
  FilterStats s;
  filterPrediction(obs, bottom, nullptr, f, &s);
  EXPECT_EQ(s.enclosed, 0u);
  EXPECT_EQ(s.kept, bottom.size());
  // Just above the open face every downward ray leaves: kept.
  filterPrediction(obs, low, nullptr, f, &s);
  EXPECT_EQ(s.kept, low.size());
  // Halfway up, fewer than 9 rays find the opening: dropped, although a camera below could see
  // the layer. What the rays cannot tell from an inside; why missions keep the filter off
  // (a cooling tower's inner wall, seen through its open top, is dropped the same way).
  filterPrediction(obs, inside, nullptr, f, &s);
  EXPECT_EQ(s.enclosed, inside.size());
  // With the bottom observed as well, the layer is inside a closed surface: dropped.
  PointCloud closed = obs;
  for (float x = -2; x <= 2.001f; x += 0.1f)
    for (float y = -2; y <= 2.001f; y += 0.1f) closed.emplace_back(x, y, 0.f);
  filterPrediction(closed, inside, nullptr, f, &s);
  EXPECT_EQ(s.enclosed, inside.size());
  EXPECT_EQ(s.kept, 0u);
  // Off (the default): kept.
  f.enclosed_max_open = -1;
  filterPrediction(closed, inside, nullptr, f, &s);
  EXPECT_EQ(s.enclosed, 0u);
  EXPECT_EQ(s.kept, inside.size());
}

TEST(Predictor, FilterDropsStraysFarPointsAndUncertainPoints) {
  PointCloud obs;  // the -y long face of a 4 x 1 x 1 box (no object size given: 4 m, its longest side)
  for (float x = -2; x <= 2.001f; x += 0.1f)
    for (float z = 0; z <= 1.001f; z += 0.1f) obs.emplace_back(x, -0.5f, z);
  PointCloud predicted;
  for (float x = -2; x <= 2.001f; x += 0.1f)  // a plausible far face, dense
    for (float z = 0; z <= 1.001f; z += 0.1f) predicted.emplace_back(x, 0.5f, z);
  const std::size_t plausible = predicted.size();
  predicted.emplace_back(0.f, 1.2f, 0.5f);    // a stray 0.7 m off the far face, inside the bound
  predicted.emplace_back(0.f, 30.f, 0.5f);    // far outside the observed extent
  predicted.emplace_back(std::nanf(""), 0.f, 0.f);
  PredictionFilterConfig f;
  f.voxel_size = 0.1;
  FilterStats s;
  PointCloud out = filterPrediction(obs, predicted, nullptr, f, &s);
  EXPECT_EQ(s.outside_extent, 1u);
  EXPECT_EQ(s.outliers, 1u);
  EXPECT_EQ(s.kept, plausible);
  EXPECT_EQ(out.size(), obs.size() + plausible);
  // The network's own error estimate: points above max_error go.
  std::vector<float> errors(predicted.size(), 0.01f);
  for (std::size_t i = 0; i < plausible / 2; ++i) errors[i] = 0.5f;
  f.max_error = 0.1;
  out = filterPrediction(obs, predicted, &errors, f, &s);
  EXPECT_EQ(s.uncertain, plausible / 2);
  EXPECT_EQ(s.kept, plausible - plausible / 2);
  // Nothing predicted beyond the observation: the observation itself.
  EXPECT_EQ(filterPrediction(obs, obs, nullptr, f, &s).size(), obs.size());
  EXPECT_EQ(s.near_observed, obs.size());
}

TEST(Predictor, MirrorFillsTheUnseenPartOfASymmetricShape) {
  // A "T" symmetric about its (rotated) long axis: a strip |y| <= 0.6 along x in [0, 4] with a
  // head |y| <= 1.2 at x in [3, 4]. Unseen: the corner of the head at y < -0.6, x > 3.5. The
  // mirror about the symmetry plane (found by the search, not given) must fill it.
  const Eigen::Matrix3f R = Eigen::AngleAxisf(0.61f, Eigen::Vector3f::UnitZ()).toRotationMatrix();
  PointCloud seen, unseen;
  for (float x = 0; x <= 4.001f; x += 0.1f)
    for (float y = -1.2f; y <= 1.2001f; y += 0.1f) {
      if (std::abs(y) > 0.6001f && x < 2.999f) continue;
      (y < -0.6001f && x > 3.5001f ? unseen : seen).push_back(R * Point(x, y, 0.f));
    }
  PredictorConfig c;
  c.type = "mirror";
  c.filter.enabled = false;
  const PointCloud pred = Predictor::create(c)->predict(seen);
  ASSERT_EQ(pred.size(), 2 * seen.size());
  const NearestNeighbors nn(pred);
  double worst = 0;
  for (const auto& p : unseen) worst = std::max(worst, static_cast<double>(nn.squaredDistance(p)));
  EXPECT_LT(std::sqrt(worst), 0.15);
}
