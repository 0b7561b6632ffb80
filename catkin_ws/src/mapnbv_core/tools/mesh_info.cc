// Loads meshes as the simulator would and prints what it sees: triangles, placed size, surface
// area, and the fraction of surface samples reachable from outside (the ground truth kept).
//   mapnbv_mesh_info [--up-axis y] [--size 20] MESH...
// Exits non-zero if any mesh fails to load (the error names the file).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "mapnbv/common/command_line.h"
#include "mapnbv/common/errors.h"
#include "mapnbv/sim/mesh_io.h"
#include "mapnbv/sim/surface_sampling.h"

using namespace mapnbv;

namespace {
const char* kUsage =
    "usage: mapnbv_mesh_info [--up-axis x|y|z|-x|-y|-z] [--size METRES (20)] MESH...\n"
    "Loads meshes as the simulator would: triangles, placed size, area, exterior surface fraction.\n";
}  // namespace

int main(int argc, char** argv) {
  MeshPlacement placement;
  placement.size = 20.0;
  std::vector<std::string> files;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    if (p.flag() == "--up-axis") placement.up_axis = p.value();
    else if (p.flag() == "--size") placement.size = p.doubleIn(0.0, 1e6);
    else if (p.positional()) files.push_back(p.flag());
    else p.unknown();
  }
  if (files.empty()) p.fail("at least one MESH is required");
  int failures = 0;
  std::printf("%-60s %9s %24s %10s %9s\n", "mesh", "triangles", "size x/y/z (m)", "area m^2", "exterior");
  for (const auto& f : files) {
    try {
      TriangleMesh m = loadMesh(f);
      placeMesh(placement, f, &m);
      const Eigen::Vector3f s = m.bounds().sizes();
      RayCaster rc;
      rc.addMesh(m, Label::kTarget);
      rc.commit();
      const PointCloud samples = sampleSurface(m, 4000, 1);
      const PointCloud kept = keepExteriorSamples(samples, rc, 64, 4.f * s.maxCoeff());
      std::printf("%-60s %9zu %8.2f/%6.2f/%6.2f %10.1f %8.1f%%\n", f.c_str(), m.triangles.size(), s.x(), s.y(), s.z(),
                  m.surfaceArea(), 100.0 * kept.size() / samples.size());
    } catch (const InputError& e) {
      std::printf("%-60s ERROR %s\n", f.c_str(), e.what());
      ++failures;
    }
  }
  return failures ? 1 : 0;
}
