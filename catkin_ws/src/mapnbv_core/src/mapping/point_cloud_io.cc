#include "mapnbv/mapping/point_cloud_io.h"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mapnbv/common/errors.h"

namespace mapnbv {

void writePly(const std::string& path, const PointCloud& points) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw InputError(path, "cannot open for writing");
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << points.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nend_header\n";
  for (const auto& p : points) out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(float));
  if (!out) throw InputError(path, "write failed");
}

void writePcd(const std::string& path, const PointCloud& points) {
  std::ofstream out(path);
  if (!out) throw InputError(path, "cannot open for writing");
  out << "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
      << "WIDTH " << points.size() << "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " << points.size()
      << "\nDATA ascii\n";
  out.precision(9);
  for (const auto& p : points) out << p.x() << " " << p.y() << " " << p.z() << "\n";
  if (!out) throw InputError(path, "write failed");
}

PointCloud readPointCloud(const std::string& path) {
  if (!std::filesystem::exists(path)) throw InputError(path, "point cloud file does not exist");
  std::ifstream in(path, std::ios::binary);
  std::string line;
  PointCloud pts;
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".ply") {
    std::size_t n = 0;
    bool binary = false;
    int props = 0;
    while (std::getline(in, line) && line != "end_header") {
      std::istringstream s(line);
      std::string w;
      s >> w;
      if (w == "format") binary = line.find("binary_little_endian") != std::string::npos;
      if (w == "element") {
        std::string what;
        s >> what >> n;
      }
      if (w == "property") ++props;
    }
    if (line != "end_header" || props != 3) throw InputError(path, "expected a PLY with only float x y z vertices");
    pts.resize(n);
    if (binary) {
      in.read(reinterpret_cast<char*>(pts.data()), static_cast<std::streamsize>(n * 3 * sizeof(float)));
    } else {
      for (auto& p : pts) in >> p.x() >> p.y() >> p.z();
    }
    if (!in) throw InputError(path, "PLY data is truncated");
    return pts;
  }
  if (ext == ".pcd") {
    std::size_t n = 0;
    while (std::getline(in, line)) {
      if (line.rfind("POINTS", 0) == 0) n = std::stoul(line.substr(7));
      if (line.rfind("DATA", 0) == 0) {
        if (line.find("ascii") == std::string::npos) throw InputError(path, "only ASCII PCD is supported");
        break;
      }
    }
    pts.resize(n);
    for (auto& p : pts) in >> p.x() >> p.y() >> p.z();
    if (!in) throw InputError(path, "PCD data is truncated");
    return pts;
  }
  throw InputError(path, "unknown point cloud format (expected .ply or .pcd)");
}

}  // namespace mapnbv
