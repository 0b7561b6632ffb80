// Training data for the point-cloud completion network: for every object of one or more mesh
// manifests, simulate a team's fused partial cloud (1..4 depth views from robots that start close
// together), pair it with the object's full ground-truth surface cloud, normalise both with the
// partial's normalisation (mapnbv/completion/normalization.h, the same code the ROS prediction
// node uses) and write fixed-size float32 .npy shards plus CSV metadata.
//
//   mapnbv_make_completion_data --manifest data/procedural/manifest.yaml
//       --manifest data/flightgear/manifest.yaml --out data/completion --seed 1
//
// Output (DIR = --out): <split>_<shard:03d>_partial.npy [S, N, 3], <split>_<shard:03d>_gt.npy
// [S, M, 3], <split>_<shard:03d>_meta.csv, objects.csv, summary.txt (split = train | val).
// Deterministic for a seed, independent of --threads. Exit status: 0 ok, 1 no object succeeded,
// 2 bad command line or manifest.
#include <omp.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <random>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/transforms.h"
#include "mapnbv/completion/normalization.h"
#include "mapnbv/completion/npy_io.h"
#include "mapnbv/completion/point_sampling.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/sensing/camera_model.h"
#include "mapnbv/sensing/depth_segmentation.h"
#include "mapnbv/sim/scene.h"

using namespace mapnbv;
namespace fs = std::filesystem;

namespace {

// ---------------------------------------------------------------------------------------------
// Options
// ---------------------------------------------------------------------------------------------
struct Options {
  std::vector<std::string> manifests;
  std::string out;
  int samples_per_object = 64;
  int input_points = 2048;
  int gt_points = 2048;
  int views_min = 1;
  int views_max = 4;
  double val_fraction = 0.15;
  std::uint64_t seed = 1;
  double noise_stddev = 0.003;    // * object size, on depth
  double distance_margin = 0.1;   // * object size, added to the view distance
  double independent_prob = 0.3;  // probability that view azimuths are independent (not team-like)
  int image_width = 160;
  int image_height = 120;
  double hfov_deg = 90.0;
  int shard_size = 2048;
  int threads = 0;
  int min_partial_points = 64;
  int max_tries = 10;
};

const char* kUsage =
    "usage: mapnbv_make_completion_data --manifest FILE [--manifest FILE ...] --out DIR\n"
    "  [--samples-per-object K=64] [--input-points N=2048] [--gt-points M=2048]\n"
    "  [--views-min 1] [--views-max 4] [--val-fraction 0.15] [--seed S=1]\n"
    "  [--noise-stddev 0.003 (x object size)] [--distance-margin 0.1 (x object size)]\n"
    "  [--independent-prob 0.3] [--image-width 160] [--image-height 120] [--hfov-deg 90]\n"
    "  [--shard-size 2048] [--threads T (0 = all cores)]\n"
    "Manifest: YAML with a top-level list, or objects: [...], of {file (relative to the manifest's\n"
    "folder), class, up_axis (default z), drop_objects: [...], id}; an optional top-level\n"
    "drop_objects: [...] applies to every entry.\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

double parseDouble(const std::string& flag, const std::string& v) {
  std::size_t used = 0;
  double d = 0;
  try {
    d = std::stod(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || v.empty() || !std::isfinite(d)) throw UsageError(flag + ": expected a number, got '" + v + "'");
  return d;
}

long long parseInt(const std::string& flag, const std::string& v) {
  std::size_t used = 0;
  long long i = 0;
  try {
    i = std::stoll(v, &used);
  } catch (...) {
    used = 0;
  }
  if (used != v.size() || v.empty()) throw UsageError(flag + ": expected an integer, got '" + v + "'");
  return i;
}

int intIn(const std::string& flag, const std::string& v, long long lo, long long hi) {
  const long long i = parseInt(flag, v);
  if (i < lo || i > hi)
    throw UsageError(flag + ": expected an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " + v);
  return static_cast<int>(i);
}

Options parseArgs(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    }
    if (a.rfind("--", 0) != 0) throw UsageError("unexpected argument '" + a + "'");
    if (i + 1 >= argc) throw UsageError(a + ": missing value");
    const std::string v = argv[++i];
    if (a == "--manifest") o.manifests.push_back(v);
    else if (a == "--out") o.out = v;
    else if (a == "--samples-per-object") o.samples_per_object = intIn(a, v, 1, 1000000);
    else if (a == "--input-points") o.input_points = intIn(a, v, 1, 1000000);
    else if (a == "--gt-points") o.gt_points = intIn(a, v, 1, 1000000);
    else if (a == "--views-min") o.views_min = intIn(a, v, 1, 64);
    else if (a == "--views-max") o.views_max = intIn(a, v, 1, 64);
    else if (a == "--val-fraction") o.val_fraction = parseDouble(a, v);
    else if (a == "--seed") {
      const long long s = parseInt(a, v);
      if (s < 0) throw UsageError("--seed: expected a non-negative integer, got " + v);
      o.seed = static_cast<std::uint64_t>(s);
    } else if (a == "--noise-stddev") o.noise_stddev = parseDouble(a, v);
    else if (a == "--distance-margin") o.distance_margin = parseDouble(a, v);
    else if (a == "--independent-prob") o.independent_prob = parseDouble(a, v);
    else if (a == "--image-width") o.image_width = intIn(a, v, 8, 8192);
    else if (a == "--image-height") o.image_height = intIn(a, v, 8, 8192);
    else if (a == "--hfov-deg") o.hfov_deg = parseDouble(a, v);
    else if (a == "--shard-size") o.shard_size = intIn(a, v, 1, 10000000);
    else if (a == "--threads") o.threads = intIn(a, v, 0, 1024);
    else throw UsageError("unknown option '" + a + "'");
  }
  if (o.manifests.empty()) throw UsageError("at least one --manifest FILE is required");
  if (o.out.empty()) throw UsageError("--out DIR is required");
  if (o.views_max < o.views_min) throw UsageError("--views-max must be >= --views-min");
  if (!(o.val_fraction >= 0.0 && o.val_fraction < 1.0)) throw UsageError("--val-fraction: expected a value in [0, 1)");
  if (!(o.noise_stddev >= 0.0 && o.noise_stddev <= 0.1)) throw UsageError("--noise-stddev: expected a value in [0, 0.1]");
  if (!(o.distance_margin >= 0.0 && o.distance_margin <= 10.0)) throw UsageError("--distance-margin: expected a value in [0, 10]");
  if (!(o.independent_prob >= 0.0 && o.independent_prob <= 1.0)) throw UsageError("--independent-prob: expected a value in [0, 1]");
  if (!(o.hfov_deg > 1.0 && o.hfov_deg < 179.0)) throw UsageError("--hfov-deg: expected a value in (1, 179)");
  if (o.threads == 0) o.threads = std::max(1u, std::thread::hardware_concurrency());
  return o;
}

// ---------------------------------------------------------------------------------------------
// Deterministic random numbers: std::mt19937_64 output is fully specified by the standard; the
// distributions are our own so the data does not depend on the standard library.
// ---------------------------------------------------------------------------------------------
std::uint64_t splitmix(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}
std::uint64_t mix(std::uint64_t a, std::uint64_t b) { return splitmix(a ^ splitmix(b + 0x632be59bd9b4e019ULL)); }

std::uint64_t fnv1a(const std::string& s) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ULL;
  return h;
}

struct Rng {
  std::mt19937_64 eng;
  explicit Rng(std::uint64_t seed) : eng(seed) {}
  double uniform() { return static_cast<double>(eng() >> 11) * (1.0 / 9007199254740992.0); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  int integer(int lo, int hi) { return lo + static_cast<int>(eng() % static_cast<std::uint64_t>(hi - lo + 1)); }
  double normal() {  // Box-Muller
    const double u1 = 1.0 - uniform(), u2 = uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
  }
};

// ---------------------------------------------------------------------------------------------
// Manifests
// ---------------------------------------------------------------------------------------------
struct ObjectEntry {
  std::string id;
  std::string cls;
  std::string file;      // resolved path
  std::string file_rel;  // as written in the manifest
  std::string up_axis = "z";
  std::vector<std::string> drop_objects;
  std::string manifest;
  std::string split;
};

std::vector<std::string> stringList(const YAML::Node& n, const std::string& where) {
  if (!n || n.IsNull()) return {};
  if (!n.IsSequence()) throw InputError(where, "expected a list of strings");
  std::vector<std::string> out;
  for (const auto& x : n) {
    if (!x.IsScalar()) throw InputError(where, "expected a list of strings");
    out.push_back(x.as<std::string>());
  }
  return out;
}

std::string scalar(const YAML::Node& n, const std::string& where) {
  if (!n.IsScalar()) throw InputError(where, "expected a string");
  return n.as<std::string>();
}

std::vector<ObjectEntry> readManifest(const std::string& path) {
  if (!fs::exists(path)) throw InputError(path, "manifest does not exist");
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw InputError(path, std::string("not valid YAML: ") + e.what());
  }
  const std::string base = fs::absolute(path).parent_path().string();
  YAML::Node list;
  std::vector<std::string> common_drop;
  if (root.IsSequence()) {
    list = root;
  } else if (root.IsMap()) {
    if (!root["objects"]) throw InputError(path, "expected a top-level list or an 'objects:' list");
    list = root["objects"];
    common_drop = stringList(root["drop_objects"], path + ":drop_objects");
  } else {
    throw InputError(path, "expected a top-level list or an 'objects:' list");
  }
  if (!list.IsSequence()) throw InputError(path + ":objects", "expected a list of objects");
  std::vector<ObjectEntry> out;
  static const std::set<std::string> kAxes = {"x", "y", "z", "-x", "-y", "-z"};
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node e = list[i];
    const std::string where = path + ":objects[" + std::to_string(i) + "]";
    if (!e.IsMap()) throw InputError(where, "expected a map with file and class");
    if (!e["file"]) throw InputError(where + ":file", "required key is missing");
    if (!e["class"]) throw InputError(where + ":class", "required key is missing");
    ObjectEntry o;
    o.file_rel = scalar(e["file"], where + ":file");
    o.file = fs::path(o.file_rel).is_absolute() ? o.file_rel : (fs::path(base) / o.file_rel).lexically_normal().string();
    o.cls = scalar(e["class"], where + ":class");
    if (e["up_axis"]) o.up_axis = scalar(e["up_axis"], where + ":up_axis");
    if (!kAxes.count(o.up_axis)) throw InputError(where + ":up_axis", "expected one of x, y, z, -x, -y, -z, got '" + o.up_axis + "'");
    o.drop_objects = common_drop;
    for (auto& d : stringList(e["drop_objects"], where + ":drop_objects")) o.drop_objects.push_back(d);
    o.id = e["id"] ? scalar(e["id"], where + ":id") : fs::path(o.file_rel).stem().string();
    if (o.id.empty() || o.cls.empty()) throw InputError(where, "id and class must not be empty");
    if (o.id.find_first_of(",\"\n") != std::string::npos || o.cls.find_first_of(",\"\n") != std::string::npos)
      throw InputError(where, "id and class must not contain commas, quotes or newlines (CSV output)");
    o.manifest = path;
    out.push_back(o);
  }
  return out;
}

// Train/val split by object: per class, objects are ranked by a hash of (seed, id); the lowest
// round(val_fraction * n) are val, at least one when the class has >= 3 objects (and val_fraction
// > 0), never all of them. Independent of manifest order and of other classes.
void assignSplits(std::vector<ObjectEntry>* objects, double val_fraction, std::uint64_t seed) {
  std::map<std::string, std::vector<std::size_t>> by_class;
  for (std::size_t i = 0; i < objects->size(); ++i) by_class[(*objects)[i].cls].push_back(i);
  for (auto& kv : by_class) {
    auto& idx = kv.second;
    std::vector<std::pair<std::uint64_t, std::size_t>> ranked;
    for (auto i : idx) ranked.push_back({mix(seed, fnv1a((*objects)[i].id)), i});
    std::sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
      return a.first != b.first ? a.first < b.first : (*objects)[a.second].id < (*objects)[b.second].id;
    });
    const int n = static_cast<int>(idx.size());
    int n_val = static_cast<int>(std::lround(val_fraction * n));
    if (val_fraction > 0.0 && n >= 3) n_val = std::max(n_val, 1);
    if (n >= 2) n_val = std::min(n_val, n - 1);
    else n_val = 0;
    for (int k = 0; k < n; ++k) (*objects)[ranked[k].second].split = k < n_val ? "val" : "train";
  }
}

// ---------------------------------------------------------------------------------------------
// Per-object generation
// ---------------------------------------------------------------------------------------------
struct Sample {
  std::vector<float> partial;  // N * 3, normalised
  std::vector<float> gt;       // M * 3, normalised with the partial's normalisation
  int num_views = 0;
  int raw_points = 0;
  int sample_in_object = 0;
  Normalization norm;
  double yaw = 0.0;
};

struct ObjectResult {
  bool ok = false;
  std::string error;
  std::size_t triangles = 0;
  std::size_t gt_pool = 0;
  int skipped = 0;
  int tries = 0;
  std::vector<Sample> samples;
};

std::vector<float> flatten(const PointCloud& c) {
  std::vector<float> v;
  v.reserve(c.size() * 3);
  for (const auto& p : c) v.insert(v.end(), {p.x(), p.y(), p.z()});
  return v;
}

// One simulated team capture: fused object-only cloud in the world frame.
PointCloud simulateViews(const Scene& scene, const CameraModel& camera, const Options& opt, Rng& rng, int num_views) {
  const Eigen::AlignedBox3f& b = scene.targetBounds();
  const double size = scene.targetSize();
  const Eigen::Vector3d centre = b.center().cast<double>();
  // Stand-off from the 3-D half-diagonal (like the planner's d_max): a horizontal rule puts the
  // cameras so close to tall, thin objects that they see only a band of them.
  const double half_diag = 0.5 * b.sizes().cast<double>().norm();
  const bool independent = rng.uniform() < opt.independent_prob;
  const double base = rng.uniform(-M_PI, M_PI);
  Transform T_base_camera = Transform::Identity();
  T_base_camera.linear() = opticalToBodyRotation();
  SegmentationConfig seg;
  seg.use_labels = true;
  VoxelCloud fused(0.005 * size);
  const float noise = static_cast<float>(opt.noise_stddev * size);
  DepthImage depth;
  LabelImage labels;
  for (int v = 0; v < num_views; ++v) {
    const double az = independent ? rng.uniform(-M_PI, M_PI) : base + rng.uniform(-M_PI / 3.0, M_PI / 3.0);
    const double dist = rng.uniform(1.2, 2.0) * half_diag + opt.distance_margin * size;
    Eigen::Vector3d p = centre + dist * Eigen::Vector3d(std::cos(az), std::sin(az), 0.0);
    p.z() = rng.uniform(b.min().z(), b.max().z());
    const Transform T_world_camera = poseFromXYZYaw(p, yawFacing(p, centre)) * T_base_camera;
    scene.rayCaster().render(camera, T_world_camera, &depth, &labels, 1);
    if (noise > 0.f)
      for (auto& z : depth.data)
        if (std::isfinite(z)) z += static_cast<float>(noise * rng.normal());
    fused.insert(segmentDepth(camera, depth, &labels, T_world_camera, seg).object_points);
  }
  return fused.points();
}

ObjectResult processObject(const ObjectEntry& obj, std::size_t index, const Options& opt) {
  ObjectResult res;
  const std::uint64_t obj_seed = mix(opt.seed, 0x0b1ec7ULL + index);
  std::unique_ptr<Scene> scene;
  try {
    SceneConfig sc;
    sc.target.mesh = obj.file;
    sc.target.placement.up_axis = obj.up_axis;
    sc.target.placement.size = 1.0;
    sc.target.placement.anchor = "bottom_center";
    sc.target.load.drop_objects = obj.drop_objects;
    sc.ground_plane.enabled = false;
    sc.ground_truth.samples = 4 * opt.gt_points;
    sc.ground_truth.exterior_only = true;
    scene.reset(new Scene(sc, obj_seed));
    if (scene->groundTruth().empty()) throw InputError(obj.file, "no exterior ground-truth samples");
  } catch (const std::exception& e) {
    res.error = e.what();
    return res;
  }
  res.triangles = scene->target().triangles.size();
  res.gt_pool = scene->groundTruth().size();
  const CameraModel camera =
      CameraModel::fromHorizontalFov(opt.image_width, opt.image_height, opt.hfov_deg * M_PI / 180.0, 0.05, 100.0);

  for (int s = 0; s < opt.samples_per_object; ++s) {
    Rng rng(mix(obj_seed, static_cast<std::uint64_t>(s)));
    PointCloud partial;
    int num_views = 0;
    for (int t = 0; t < opt.max_tries; ++t) {
      ++res.tries;
      num_views = rng.integer(opt.views_min, opt.views_max);
      partial = simulateViews(*scene, camera, opt, rng, num_views);
      if (static_cast<int>(partial.size()) >= opt.min_partial_points) break;
    }
    if (static_cast<int>(partial.size()) < opt.min_partial_points) {
      ++res.skipped;
      continue;
    }
    // Yaw-only augmentation about the vertical axis through the origin (the object's bottom centre).
    const double yaw = rng.uniform(-M_PI, M_PI);
    const Eigen::Matrix3f R = Eigen::AngleAxisf(static_cast<float>(yaw), Eigen::Vector3f::UnitZ()).toRotationMatrix();
    const std::uint64_t fps_partial_seed = rng.eng(), fps_gt_seed = rng.eng();
    PointCloud gt = farthestPointSample(scene->groundTruth(), opt.gt_points, fps_gt_seed);
    for (auto& p : partial) p = R * p;
    for (auto& p : gt) p = R * p;
    Sample out;
    out.norm = computeNormalization(partial);
    out.partial = flatten(farthestPointSample(normalize(partial, out.norm), opt.input_points, fps_partial_seed));
    out.gt = flatten(normalize(gt, out.norm));
    out.num_views = num_views;
    out.raw_points = static_cast<int>(partial.size());
    out.sample_in_object = s;
    out.yaw = yaw;
    res.samples.push_back(std::move(out));
  }
  res.ok = true;
  return res;
}

// ---------------------------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------------------------
class ShardWriter {
 public:
  ShardWriter(std::string dir, std::string split, const Options& opt) : dir_(std::move(dir)), split_(std::move(split)), opt_(opt) {}

  void add(const Sample& s, const ObjectEntry& obj) {
    partial_.insert(partial_.end(), s.partial.begin(), s.partial.end());
    gt_.insert(gt_.end(), s.gt.begin(), s.gt.end());
    char line[512];
    std::snprintf(line, sizeof(line), "%d,%lld,%s,%s,%d,%d,%d,%.7g,%.7g,%.7g,%.7g,%.7g\n", count_, total_, obj.id.c_str(),
                  obj.cls.c_str(), s.sample_in_object, s.num_views, s.raw_points, s.norm.centre.x(), s.norm.centre.y(),
                  s.norm.centre.z(), s.norm.scale, s.yaw);
    meta_ += line;
    ++count_;
    ++total_;
    if (count_ == opt_.shard_size) flush();
  }

  void flush() {
    if (count_ == 0) return;
    char stem[64];
    std::snprintf(stem, sizeof(stem), "%s_%03d", split_.c_str(), shard_);
    const std::string base = dir_ + "/" + stem;
    const std::size_t S = static_cast<std::size_t>(count_);
    writeNpyFloat32(base + "_partial.npy", partial_, {S, static_cast<std::size_t>(opt_.input_points), 3});
    writeNpyFloat32(base + "_gt.npy", gt_, {S, static_cast<std::size_t>(opt_.gt_points), 3});
    std::ofstream m(base + "_meta.csv");
    m << "row,sample,object_id,class,sample_in_object,num_views,raw_partial_points,centre_x,centre_y,centre_z,scale,yaw_rad\n"
      << meta_;
    if (!m) throw InputError(base + "_meta.csv", "write failed");
    files_.push_back(std::string(stem));
    partial_.clear();
    gt_.clear();
    meta_.clear();
    count_ = 0;
    ++shard_;
  }

  long long total() const { return total_; }
  const std::vector<std::string>& shards() const { return files_; }

 private:
  std::string dir_, split_;
  const Options& opt_;
  std::vector<float> partial_, gt_;
  std::string meta_;
  int count_ = 0;
  int shard_ = 0;
  long long total_ = 0;
  std::vector<std::string> files_;
};

// Remove shards of an earlier run so they do not mix with this one.
void removeOldShards(const std::string& dir) {
  static const std::regex shard(R"((train|val)_\d{3,}_(partial\.npy|gt\.npy|meta\.csv))");
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), shard)) fs::remove(e.path());
}

std::string fmtTime(double s) {
  char b[32];
  if (s < 120) std::snprintf(b, sizeof(b), "%.0fs", s);
  else std::snprintf(b, sizeof(b), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  Options opt;
  try {
    opt = parseArgs(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "mapnbv_make_completion_data: %s\n%s", e.what(), kUsage);
    return 2;
  }

  std::vector<ObjectEntry> objects;
  try {
    for (const auto& m : opt.manifests) {
      auto entries = readManifest(m);
      objects.insert(objects.end(), entries.begin(), entries.end());
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "mapnbv_make_completion_data: bad manifest: %s\n", e.what());
    return 2;
  }
  {
    std::map<std::string, std::string> seen;
    for (const auto& o : objects) {
      auto it = seen.find(o.id);
      if (it != seen.end()) {
        std::fprintf(stderr, "mapnbv_make_completion_data: object id '%s' appears twice (%s and %s); give entries unique 'id:'s\n",
                     o.id.c_str(), it->second.c_str(), o.manifest.c_str());
        return 2;
      }
      seen[o.id] = o.manifest;
    }
  }
  if (objects.empty()) {
    std::fprintf(stderr, "mapnbv_make_completion_data: the manifests list no objects\n");
    return 2;
  }
  assignSplits(&objects, opt.val_fraction, opt.seed);

  try {
    fs::create_directories(opt.out);
    removeOldShards(opt.out);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mapnbv_make_completion_data: --out %s: %s\n", opt.out.c_str(), e.what());
    return 2;
  }

  const std::size_t n_obj = objects.size();
  const int n_threads = static_cast<int>(std::min<std::size_t>(opt.threads, n_obj));
  std::fprintf(stderr, "mapnbv_make_completion_data: %zu objects, %d samples each, %d threads -> %s\n", n_obj,
               opt.samples_per_object, n_threads, opt.out.c_str());

  // Workers take objects in order; the main thread writes finished objects in object order (so the
  // output does not depend on thread timing), holding at most `window` finished objects in memory.
  std::vector<std::unique_ptr<ObjectResult>> results(n_obj);
  std::mutex mu;
  std::condition_variable cv;
  std::size_t next = 0, written = 0;
  const std::size_t window = 2 * static_cast<std::size_t>(n_threads) + 2;
  std::vector<std::thread> workers;
  for (int t = 0; t < n_threads; ++t) {
    workers.emplace_back([&] {
      omp_set_num_threads(1);  // ray casting inside uses OpenMP; we parallelise over objects
      for (;;) {
        std::size_t i;
        {
          std::unique_lock<std::mutex> lock(mu);
          cv.wait(lock, [&] { return next >= n_obj || next < written + window; });
          if (next >= n_obj) return;
          i = next++;
        }
        std::unique_ptr<ObjectResult> r(new ObjectResult);
        try {
          *r = processObject(objects[i], i, opt);
        } catch (const std::exception& e) {  // never lose the run to one object
          r.reset(new ObjectResult);
          r->error = e.what();
        }
        {
          std::lock_guard<std::mutex> lock(mu);
          results[i] = std::move(r);
        }
        cv.notify_all();
      }
    });
  }

  ShardWriter train(opt.out, "train", opt), val(opt.out, "val", opt);
  std::vector<ObjectResult> done_info(n_obj);
  const auto t0 = std::chrono::steady_clock::now();
  int ok_objects = 0, failed = 0;
  long long skipped = 0, total_tries = 0;
  std::string failures;
  bool write_error = false;
  std::string write_error_msg;
  for (std::size_t i = 0; i < n_obj; ++i) {
    std::unique_ptr<ObjectResult> r;
    {
      std::unique_lock<std::mutex> lock(mu);
      cv.wait(lock, [&] { return results[i] != nullptr; });
      r = std::move(results[i]);
    }
    const ObjectEntry& o = objects[i];
    if (r->ok) {
      ++ok_objects;
      skipped += r->skipped;
      total_tries += r->tries;
      try {
        for (const auto& s : r->samples) (o.split == "val" ? val : train).add(s, o);
      } catch (const InputError& e) {
        write_error = true;
        write_error_msg = e.what();
      }
    } else {
      ++failed;
      failures += "  " + o.id + " (" + o.file + "): " + r->error + "\n";
      std::fprintf(stderr, "mapnbv_make_completion_data: skipping object %s: %s\n", o.id.c_str(), r->error.c_str());
    }
    done_info[i].ok = r->ok;
    done_info[i].error = r->error;
    done_info[i].triangles = r->triangles;
    done_info[i].gt_pool = r->gt_pool;
    done_info[i].skipped = r->skipped;
    done_info[i].tries = static_cast<int>(r->samples.size());  // reused: samples written
    r.reset();
    {
      std::lock_guard<std::mutex> lock(mu);
      written = i + 1;
    }
    cv.notify_all();
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long long total = train.total() + val.total();
    char what[64];
    if (done_info[i].ok) std::snprintf(what, sizeof(what), "%3d samples (%d skipped)", done_info[i].tries, done_info[i].skipped);
    else std::snprintf(what, sizeof(what), "FAILED (see above)");
    std::fprintf(stderr, "[%zu/%zu] %-28s %-10s %-5s %s | %lld samples, %.1f samples/s, elapsed %s, ETA %s\n",
                 i + 1, n_obj, o.id.c_str(), o.cls.c_str(), o.split.c_str(), what, total,
                 el > 0 ? total / el : 0.0, fmtTime(el).c_str(), fmtTime(el / (i + 1) * (n_obj - i - 1)).c_str());
    if (write_error) break;
  }
  if (write_error) {
    {
      std::lock_guard<std::mutex> lock(mu);
      next = n_obj;  // stop workers
    }
    cv.notify_all();
  }
  for (auto& w : workers) w.join();
  if (write_error) {
    std::fprintf(stderr, "mapnbv_make_completion_data: %s\n", write_error_msg.c_str());
    return 1;
  }
  try {
    train.flush();
    val.flush();
  } catch (const InputError& e) {
    std::fprintf(stderr, "mapnbv_make_completion_data: %s\n", e.what());
    return 1;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  {
    std::ofstream f(opt.out + "/objects.csv");
    f << "object_id,class,file,split,triangles,status,samples,skipped_samples,gt_pool_points\n";
    for (std::size_t i = 0; i < n_obj; ++i) {
      const auto& o = objects[i];
      const auto& d = done_info[i];
      f << o.id << ',' << o.cls << ',' << o.file << ',' << o.split << ',' << d.triangles << ','
        << (d.ok ? "ok" : "failed") << ',' << d.tries << ',' << d.skipped << ',' << d.gt_pool << '\n';
    }
  }
  {
    std::ofstream f(opt.out + "/summary.txt");
    f << "mapnbv_make_completion_data summary\ncommand:";
    for (int i = 0; i < argc; ++i) f << ' ' << argv[i];
    f << "\nseed: " << opt.seed << "\nmanifests:";
    for (const auto& m : opt.manifests) f << ' ' << m;
    f << "\nobjects: " << n_obj << " (ok " << ok_objects << ", failed " << failed << ")\n";
    std::map<std::string, std::pair<int, int>> per_class;  // train, val objects (ok only)
    for (std::size_t i = 0; i < n_obj; ++i)
      if (done_info[i].ok) (objects[i].split == "val" ? per_class[objects[i].cls].second : per_class[objects[i].cls].first)++;
    f << "objects per class (train/val):";
    for (const auto& kv : per_class) f << ' ' << kv.first << '=' << kv.second.first << '/' << kv.second.second;
    f << "\nsamples: train " << train.total() << ", val " << val.total() << ", skipped " << skipped
      << " (partial < " << opt.min_partial_points << " points after " << opt.max_tries << " view draws)\n";
    f << "view draws: " << total_tries << "\n";
    f << "shards: train";
    for (const auto& s : train.shards()) f << ' ' << s;
    f << "; val";
    for (const auto& s : val.shards()) f << ' ' << s;
    f << "\ninput_points: " << opt.input_points << "\ngt_points: " << opt.gt_points << "\nviews: " << opt.views_min << ".."
      << opt.views_max << "\nimage: " << opt.image_width << "x" << opt.image_height << " hfov " << opt.hfov_deg
      << " deg\nnoise_stddev: " << opt.noise_stddev << " x object size\ndistance_margin: " << opt.distance_margin
      << " x object size\nindependent_prob: " << opt.independent_prob << "\nval_fraction: " << opt.val_fraction
      << "\nthreads: " << n_threads << "\nelapsed_s: " << elapsed << "\nsamples_per_s: "
      << (elapsed > 0 ? (train.total() + val.total()) / elapsed : 0.0) << "\n";
    if (failed) f << "failed objects:\n" << failures;
  }
  std::fprintf(stderr, "mapnbv_make_completion_data: %d/%zu objects ok, %lld train + %lld val samples (%lld skipped) in %s (%.1f samples/s)\n",
               ok_objects, n_obj, train.total(), val.total(), skipped, fmtTime(elapsed).c_str(),
               elapsed > 0 ? (train.total() + val.total()) / elapsed : 0.0);
  if (ok_objects == 0) {
    std::fprintf(stderr, "mapnbv_make_completion_data: no object succeeded\n");
    return 1;
  }
  return 0;
}
