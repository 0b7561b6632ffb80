// mapnbv_render_trace: draws a saved mission trace (mapnbv_core's mission_trace.h folder format)
// into PNG images offline (OSMesa; no display needed). See the package README.
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>

#include "mapnbv/common/errors.h"
#include "mapnbv_viz/trace.h"

namespace {

const char* kUsage =
    "usage: mapnbv_render_trace TRACE_DIR --out OUT_DIR [--rounds 0,1,last] [--views iso,top]\n"
    "                           [--size 800x600] [--no-ground-truth] [--title TEXT]\n"
    "\n"
    "Renders the mission trace in TRACE_DIR (written by mapnbv_run_mission --trace DIR or\n"
    "mapnbv_evaluate --trace) into OUT_DIR (created when missing):\n"
    "  round_<t>_<view>.png  state when round t is decided: captures of rounds < t (robot colours),\n"
    "                        round t's predictions (grey), candidate views (arrows coloured by gain,\n"
    "                        grey = unreachable), chosen views (bold, robot colour), paths so far\n"
    "  final_<view>.png      all captures and paths\n"
    "  strip_<view>.png      the selected rounds side by side plus the final state\n"
    "  paths_top.png         top-down flight paths over the final observed cloud\n"
    "options:\n"
    "  --rounds LIST   round numbers, 'last' and/or 'all' (default 0,1,last: those that exist)\n"
    "  --views LIST    iso, front, side, top (default iso,top)\n"
    "  --size WxH      pixels per image / strip panel (default 800x600)\n"
    "  --no-ground-truth  leave out the faint ground-truth points\n"
    "  --title TEXT    first line of every image's label\n";

int usageError(const std::string& what) {
  std::cerr << "mapnbv_render_trace: " << what << "\n\n" << kUsage;
  return 2;
}

bool parseSize(const std::string& s, int* w, int* h) {
  const auto x = s.find_first_of("xX");
  if (x == std::string::npos) return false;
  try {
    std::size_t a = 0, b = 0;
    *w = std::stoi(s.substr(0, x), &a);
    *h = std::stoi(s.substr(x + 1), &b);
    return a == x && b == s.size() - x - 1 && *w >= 16 && *h >= 16 && *w <= 8192 && *h <= 8192;
  } catch (const std::exception&) {
    return false;
  }
}

}  // namespace

int main(int argc, char** argv) {
  using namespace mapnbv::viz;
  std::string trace_dir, out_dir, rounds_spec, views_spec = "iso,top", title;
  bool rounds_given = false, ground_truth = true;
  int width = 800, height = 600;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](std::string* v) {
      if (i + 1 >= argc) return false;
      *v = argv[++i];
      return true;
    };
    if (a == "-h" || a == "--help") {
      std::cout << kUsage;
      return 0;
    } else if (a == "--out") {
      if (!value(&out_dir)) return usageError("--out needs a folder");
    } else if (a == "--rounds") {
      if (!value(&rounds_spec)) return usageError("--rounds needs a list, e.g. 0,1,last");
      rounds_given = true;
    } else if (a == "--views") {
      if (!value(&views_spec)) return usageError("--views needs a list, e.g. iso,top");
    } else if (a == "--size") {
      std::string s;
      if (!value(&s) || !parseSize(s, &width, &height)) return usageError("--size needs WxH, e.g. 800x600 (16..8192)");
    } else if (a == "--no-ground-truth") {
      ground_truth = false;
    } else if (a == "--title") {
      if (!value(&title)) return usageError("--title needs a text");
    } else if (!a.empty() && a[0] == '-') {
      return usageError("unknown option " + a);
    } else if (trace_dir.empty()) {
      trace_dir = a;
    } else {
      return usageError("more than one TRACE_DIR (" + trace_dir + ", " + a + ")");
    }
  }
  if (trace_dir.empty()) return usageError("no TRACE_DIR given");
  if (out_dir.empty()) return usageError("--out OUT_DIR is required");

  try {
    const MissionTrace trace = readMissionTrace(trace_dir, ground_truth);
    TraceRenderOptions o;
    o.out_dir = out_dir;
    o.width = width;
    o.height = height;
    try {
      o.views = parseViews(views_spec);
      o.rounds = rounds_given ? parseRounds(rounds_spec, trace.rounds) : parseRounds("0,1,last", trace.rounds, true);
    } catch (const std::invalid_argument& e) {
      return usageError(e.what());
    }
    o.style.ground_truth = ground_truth;
    o.style.title = title;
    renderTraceImages(trace, o, &std::cout);
  } catch (const mapnbv::InputError& e) {
    std::cerr << "mapnbv_render_trace: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "mapnbv_render_trace: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
