#include <gtest/gtest.h>

#include "mapnbv/common/errors.h"
#include "mapnbv/sim/mesh_io.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {
const char* kTetraObj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";

void expectInputError(const std::string& path, const std::string& fragment) {
  try {
    loadMesh(path);
    FAIL() << "expected InputError for " << path;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();  // names the file
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}
}  // namespace

TEST(MeshIo, LoadsCommonFormats) {
  const std::string dir = test::tempDir("meshio");
  const std::string obj = test::writeFile(dir, "t.obj", kTetraObj);
  const std::string off = test::writeFile(dir, "t.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const std::string ply = test::writeFile(dir, "t.ply",
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
      "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  const std::string stl = test::writeFile(dir, "t.stl",
      "solid t\nfacet normal 0 0 -1\nouter loop\nvertex 0 0 0\nvertex 0 1 0\nvertex 1 0 0\nendloop\nendfacet\n"
      "facet normal 0 -1 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 0 1\nendloop\nendfacet\nendsolid t\n");
  for (const auto& p : {obj, off, ply}) {
    const TriangleMesh m = loadMesh(p);
    EXPECT_EQ(m.triangles.size(), 4u) << p;
    EXPECT_NEAR(m.surfaceArea(), 1.5 + std::sqrt(3.0) / 2, 1e-5) << p;
  }
  EXPECT_EQ(loadMesh(stl).triangles.size(), 2u);
}

TEST(MeshIo, DropsNamedHelperObjects) {
  const std::string dir = test::tempDir("meshio_drop");
  const std::string obj = test::writeFile(dir, "parts.obj",
      "o Body\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\no PropellerDisc\nv 0 0 1\nv 1 0 1\nv 0 1 1\nf 4 5 6\n");
  EXPECT_EQ(loadMesh(obj).triangles.size(), 2u);
  MeshLoadOptions opt;
  opt.drop_objects = {"propeller*"};
  EXPECT_EQ(loadMesh(obj, opt).triangles.size(), 1u);
}

TEST(MeshIo, BadFilesGiveClearErrors) {
  const std::string dir = test::tempDir("meshio_bad");
  expectInputError(dir + "/missing.obj", "does not exist");
  expectInputError(test::writeFile(dir, "empty.obj", ""), "empty");
  expectInputError(test::writeFile(dir, "mesh.unknownfmt", "abc"), "unknown mesh format");
  expectInputError(test::writeFile(dir, "flat.obj", "v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n"), "zero surface area");
  expectInputError(test::writeFile(dir, "nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"), "n");
  expectInputError(test::writeFile(dir, "corrupt.ply",
      "ply\nformat binary_little_endian 1.0\nelement vertex 1000\nproperty float x\nproperty float y\n"
      "property float z\nelement face 10\nproperty list uchar int vertex_indices\nend_header\n\x01\x02"), "");
  expectInputError(test::writeFile(dir, "text.obj", "this is not a mesh\n"), "");
}

TEST(MeshPlacement, YUpScaleAndAnchor) {
  // Y-up file: a 4 m tall (along y), 1 m wide box.
  TriangleMesh m = test::box({-0.5f, 0.f, -0.5f}, {0.5f, 4.f, 0.5f});
  MeshPlacement p;
  p.up_axis = "y";
  p.size = 2.0;  // longest side -> 2 m
  p.position = Eigen::Vector3d(10, 0, 1);
  placeMesh(p, "box", &m);
  const Eigen::AlignedBox3f b = m.bounds();
  EXPECT_NEAR(b.sizes().z(), 2.0f, 1e-5);  // was y: now up
  EXPECT_NEAR(b.sizes().x(), 0.5f, 1e-5);
  EXPECT_NEAR(b.min().z(), 1.0f, 1e-5);    // bottom at position z
  EXPECT_NEAR(b.center().x(), 10.0f, 1e-5);
}

TEST(MeshPlacement, UnknownUpAxisIsAnError) {
  TriangleMesh m = test::box({0, 0, 0}, {1, 1, 1});
  MeshPlacement p;
  p.up_axis = "w";
  EXPECT_THROW(placeMesh(p, "target", &m), InputError);
}

TEST(MeshPlacement, StretchChangesProportionsBeforeTheSize) {
  TriangleMesh m = test::box(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  MeshPlacement p;
  p.stretch = Eigen::Vector3d(2.0, 1.0, 0.5);
  p.size = 4.0;
  placeMesh(p, "box", &m);
  const Eigen::Vector3f s = m.bounds().sizes();
  EXPECT_NEAR(s.x(), 4.0f, 1e-5);  // the longest side is `size` after the stretch
  EXPECT_NEAR(s.y(), 2.0f, 1e-5);
  EXPECT_NEAR(s.z(), 1.0f, 1e-5);
  TriangleMesh bad = test::box(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 1, 1));
  p.stretch = Eigen::Vector3d(1.0, 0.0, 1.0);
  try {
    placeMesh(p, "box", &bad);
    FAIL() << "a zero stretch must be an error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("box:stretch"), std::string::npos) << e.what();
  }
}

#include "mapnbv/sim/surface_distance.h"

TEST(SurfaceDistance, ExactDistancesToABox) {
  const SurfaceDistance d(test::box(Eigen::Vector3f(0, 0, 0), Eigen::Vector3f(1, 2, 3)));
  const PointCloud q{{0.5f, 1.0f, 1.5f},    // inside: 0.5 from the x faces
                     {0.5f, 1.0f, 3.0f},    // on the top face
                     {2.0f, 1.0f, 1.5f},    // 1 outside +x
                     {2.0f, 3.0f, 4.0f}};   // off a corner: (1, 1, 1)
  const std::vector<float> d2 = d.squaredDistances(q);
  ASSERT_EQ(d2.size(), 4u);
  EXPECT_NEAR(d2[0], 0.25f, 1e-5);
  EXPECT_NEAR(d2[1], 0.0f, 1e-6);
  EXPECT_NEAR(d2[2], 1.0f, 1e-5);
  EXPECT_NEAR(d2[3], 3.0f, 1e-5);
  EXPECT_THROW(SurfaceDistance(TriangleMesh{}), InputError);
}

TEST(SurfaceDistance, ClosestPointOnTriangleRegions) {
  const Eigen::Vector3f a(0, 0, 0), b(1, 0, 0), c(0, 1, 0);
  EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3f(-1, -1, 0), a, b, c).isApprox(a));
  EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3f(2, -0.5f, 0), a, b, c).isApprox(b));
  EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3f(0.5f, -1, 0), a, b, c).isApprox(Eigen::Vector3f(0.5f, 0, 0)));
  EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3f(1, 1, 0), a, b, c).isApprox(Eigen::Vector3f(0.5f, 0.5f, 0)));
  EXPECT_TRUE(closestPointOnTriangle(Eigen::Vector3f(0.2f, 0.2f, 5), a, b, c).isApprox(Eigen::Vector3f(0.2f, 0.2f, 0)));
}
