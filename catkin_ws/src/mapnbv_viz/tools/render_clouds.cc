// mapnbv_render_clouds: renders saved point clouds (PLY/PCD as mapnbv_core writes them: a
// mission's reconstruction.ply, robot_<i>_fused.ply, a benchmark run's final cloud) to PNG
// offline, each file in its own palette colour, from fixed views. For whole missions with views
// and paths, save a trace and use mapnbv_render_trace.
//   mapnbv_render_clouds FILE... --out OUT_DIR [--views iso,top] [--size 800x600]
//       [--ground HEIGHT] [--title TEXT]
// Writes clouds_<view>.png; prints one line per image.
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "mapnbv/common/errors.h"
#include "mapnbv/mapping/point_cloud_io.h"
#include "mapnbv_viz/colours.h"
#include "mapnbv_viz/image_io.h"
#include "mapnbv_viz/offscreen_renderer.h"

using namespace mapnbv;
using namespace mapnbv::viz;

namespace {
const char* kUsage =
    "usage: mapnbv_render_clouds FILE... --out OUT_DIR [--views iso,top] [--size 800x600] [--ground HEIGHT]\n"
    "  [--title TEXT]\n"
    "Draws PLY/PCD clouds offscreen (OSMesa), one palette colour each, to OUT_DIR/<view>.png.\n";

int usage(const std::string& what) {
  std::cerr << "mapnbv_render_clouds: " << what << "\n" << kUsage;
  return 2;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> files;
  std::string out, views = "iso,top", title;
  int width = 800, height = 600;
  bool ground = false;
  double ground_height = 0.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&](std::string* v) { return i + 1 < argc ? (*v = argv[++i], true) : false; };
    std::string v;
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--out") {
      if (!next(&out)) return usage("--out needs a folder");
    } else if (a == "--views") {
      if (!next(&views)) return usage("--views needs a list, e.g. iso,top");
    } else if (a == "--size") {
      if (!next(&v) || std::sscanf(v.c_str(), "%dx%d", &width, &height) != 2 || width < 16 || height < 16 ||
          width > 8192 || height > 8192)
        return usage("--size needs WxH, e.g. 800x600 (16..8192)");
    } else if (a == "--ground") {
      if (!next(&v)) return usage("--ground needs a height in metres");
      ground = true;
      ground_height = std::atof(v.c_str());
    } else if (a == "--title") {
      if (!next(&title)) return usage("--title needs a text");
    } else if (!a.empty() && a[0] == '-') {
      return usage("unknown option " + a);
    } else {
      files.push_back(a);
    }
  }
  if (files.empty()) return usage("no cloud files given");
  if (out.empty()) return usage("--out is required");
  try {
    std::vector<PointCloud> clouds;
    Eigen::AlignedBox3d box;
    for (const auto& f : files) {
      clouds.push_back(readPointCloud(f));
      if (clouds.back().empty()) throw InputError(f, "the cloud has no points");
      for (const auto& p : clouds.back()) box.extend(p.cast<double>());
    }
    std::filesystem::create_directories(out);
    std::stringstream list(views);
    std::string name;
    while (std::getline(list, name, ',')) {
      const ViewKind kind = parseViewKind(name);
      const RenderCamera cam = fitCamera(kind, box, width, height);
      OffscreenRenderer r(cam);
      r.clear();
      if (ground) r.drawGroundGrid(ground_height, 1.5 * box.diagonal().norm());
      for (size_t k = 0; k < clouds.size(); ++k) r.drawPoints(clouds[k], robotColour(static_cast<int>(k)), 2.f);
      cv::Mat img = r.image();
      std::vector<std::string> lines;
      if (!title.empty()) lines.push_back(title);
      for (size_t k = 0; k < files.size(); ++k)
        lines.push_back("colour " + std::to_string(k) + ": " + std::filesystem::path(files[k]).filename().string() + " (" +
                        std::to_string(clouds[k].size()) + " points)");
      drawTextLines(img, lines, cv::Point(8, 8), colours::kBlack, labelScale(width, height), true);
      const std::string path = out + "/clouds_" + viewKindName(kind) + ".png";
      writePng(path, img);
      std::cout << "wrote " << path << " (" << width << "x" << height << ")\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "mapnbv_render_clouds: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
