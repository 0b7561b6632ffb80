// Training data for the point-cloud completion network: for every object of one or more mesh
// manifests, simulate what a team has fused after some views (1 to many, from anywhere on the
// view spaces: a team that starts together, opposite sides, spread out, from above; with depth
// noise that grows with range, dropped pixels and occluders), pair it with the object's full
// ground-truth surface cloud, normalise both with the partial's normalisation
// (mapnbv/completion/normalization.h, the same code the prediction node uses) and write
// fixed-size float32 .npy shards plus CSV metadata. Each object also appears stretched
// (anisotropic scale), so proportions vary beyond the meshes we have.
//
//   mapnbv_make_completion_data --manifest data/procedural/manifest.yaml
//       --manifest data/flightgear/manifest.yaml --out data/completion --seed 1
//
// Output (DIR = --out): <split>_<shard:03d>_partial.npy [S, N, 3], <split>_<shard:03d>_gt.npy
// [S, M, 3], <split>_<shard:03d>_meta.csv, objects.csv, summary.txt (split = train | val).
// Deterministic for a seed, independent of --threads. Exit status: 0 ok, 1 no object succeeded,
// 2 bad command line or manifest.
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "mapnbv/common/errors.h"
#include "mapnbv/common/random.h"
#include "mapnbv/completion/normalization.h"
#include "mapnbv/completion/npy_io.h"
#include "mapnbv/completion/partial_views.h"
#include "mapnbv/completion/point_sampling.h"
#include "mapnbv/evaluation/object_manifest.h"
#include "mapnbv/mapping/voxel_cloud.h"
#include "mapnbv/sim/scene.h"
#include "mapnbv/common/command_line.h"

using namespace mapnbv;
namespace fs = std::filesystem;

namespace {

struct Options {
  std::vector<std::string> manifests;
  std::string out;
  int samples_per_object = 32;
  int input_points = 1024;
  int gt_points = 2048;
  TrainingViewConfig views;
  int stretch_variants = 4;     // the object as it is, plus stretched copies
  double stretch_max = 1.5;     // per-axis factor in [1/s, s]
  double noise_max = 0.004;     // per sample: noise_stddev ~ U(0, max) x object size
  double noise_quadratic_max = 0.003;
  double dropout_max = 0.1;
  double occluder_prob = 0.25;
  double voxel_ratio = 0.01;    // fused cloud voxel x object size (fusion.yaml's default)
  double val_fraction = 0.15;
  std::uint64_t seed = 1;
  int image_width = 240;
  int image_height = 180;
  double hfov_deg = 90.0;
  int shard_size = 2048;
  int threads = 0;
  int min_partial_points = 64;
  int max_tries = 10;
};

const char* kUsage =
    "usage: mapnbv_make_completion_data --manifest FILE [--manifest FILE ...] --out DIR\n"
    "  [--samples-per-object K=32] [--input-points N=1024] [--gt-points M=2048]\n"
    "  [--views-min 1] [--views-max 8] [--cap-prob 0.15] [--pitched-prob 0.5]\n"
    "  [--stretch-variants 4] [--stretch-max 1.5] [--noise-max 0.004 (x object size)]\n"
    "  [--noise-quadratic-max 0.003] [--dropout-max 0.1] [--occluder-prob 0.25] [--voxel-ratio 0.01]\n"
    "  [--val-fraction 0.15] [--seed S=1] [--distance-margin 0.1 (x object size)]\n"
    "  [--image-width 240] [--image-height 180] [--hfov-deg 90] [--shard-size 2048] [--threads T (0 = all cores)]\n"
    "Manifest: YAML with a top-level list, or objects: [...], of {file (relative to the manifest's\n"
    "folder), class, up_axis (default z), drop_objects: [...], id}; an optional top-level\n"
    "drop_objects: [...] applies to every entry. See models_onnx/DATA.md.\n";

Options parseArgs(int argc, char** argv) {
  Options o;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    const std::string& a = p.flag();
    if (a == "--manifest") o.manifests.push_back(p.value());
    else if (a == "--out") o.out = p.value();
    else if (a == "--samples-per-object") o.samples_per_object = p.intIn(1, 1000000);
    else if (a == "--input-points") o.input_points = p.intIn(1, 1000000);
    else if (a == "--gt-points") o.gt_points = p.intIn(1, 1000000);
    else if (a == "--views-min") o.views.views_min = p.intIn(1, 64);
    else if (a == "--views-max") o.views.views_max = p.intIn(1, 64);
    else if (a == "--cap-prob") o.views.cap_prob = p.doubleIn(0.0, 1.0);
    else if (a == "--pitched-prob") o.views.pitched_prob = p.doubleIn(0.0, 1.0);
    else if (a == "--distance-margin") o.views.distance_margin = p.doubleIn(0.0, 10.0);
    else if (a == "--stretch-variants") o.stretch_variants = p.intIn(1, 64);
    else if (a == "--stretch-max") o.stretch_max = p.doubleIn(1.0, 4.0);
    else if (a == "--noise-max") o.noise_max = p.doubleIn(0.0, 0.1);
    else if (a == "--noise-quadratic-max") o.noise_quadratic_max = p.doubleIn(0.0, 0.1);
    else if (a == "--dropout-max") o.dropout_max = p.doubleIn(0.0, 0.9);
    else if (a == "--occluder-prob") o.occluder_prob = p.doubleIn(0.0, 1.0);
    else if (a == "--voxel-ratio") o.voxel_ratio = p.doubleIn(1e-4, 0.2);
    else if (a == "--val-fraction") o.val_fraction = p.doubleIn(0.0, 0.99);
    else if (a == "--seed") o.seed = static_cast<std::uint64_t>(p.intIn(0, 2000000000));
    else if (a == "--image-width") o.image_width = p.intIn(8, 8192);
    else if (a == "--image-height") o.image_height = p.intIn(8, 8192);
    else if (a == "--hfov-deg") o.hfov_deg = p.doubleIn(1.0, 179.0);
    else if (a == "--shard-size") o.shard_size = p.intIn(1, 10000000);
    else if (a == "--threads") o.threads = p.intIn(0, 1024);
    else p.unknown();
  }
  if (o.manifests.empty()) p.fail("at least one --manifest FILE is required");
  if (o.out.empty()) p.fail("--out DIR is required");
  if (o.views.views_max < o.views.views_min) p.fail("--views-max must be >= --views-min");
  if (o.threads == 0) o.threads = std::max(1u, std::thread::hardware_concurrency());
  return o;
}

// ---------------------------------------------------------------------------------------------
// Per-object generation
// ---------------------------------------------------------------------------------------------
struct Sample {
  std::vector<float> partial;  // N * 3, normalised
  std::vector<float> gt;       // M * 3, normalised with the partial's normalisation
  int num_views = 0, raw_points = 0, sample_in_object = 0, variant = 0;
  std::string pattern;
  Normalization norm;
  double yaw = 0.0;
  Eigen::Vector3d stretch = Eigen::Vector3d::Ones();
};

struct ObjectResult {
  bool ok = false;
  std::string error;
  std::size_t triangles = 0, gt_pool = 0;
  int skipped = 0, tries = 0;
  std::vector<Sample> samples;
};

std::vector<float> flatten(const PointCloud& c) {
  std::vector<float> v;
  v.reserve(c.size() * 3);
  for (const auto& p : c) v.insert(v.end(), {p.x(), p.y(), p.z()});
  return v;
}

std::unique_ptr<Scene> placeObject(const ManifestObject& obj, const Eigen::Vector3d& stretch, const Options& opt,
                                   std::uint64_t seed) {
  SceneConfig sc;
  sc.target.mesh = obj.file;
  sc.target.placement.up_axis = obj.up_axis;
  sc.target.placement.stretch = stretch;
  sc.target.placement.size = 1.0;
  sc.target.placement.anchor = "bottom_center";
  sc.target.load.drop_objects = obj.drop_objects;
  sc.ground_plane.enabled = false;
  sc.ground_truth.samples = 4 * opt.gt_points;
  sc.ground_truth.exterior_only = true;
  auto scene = std::make_unique<Scene>(sc, seed);
  if (scene->groundTruth().empty()) throw InputError(obj.file, "no exterior ground-truth samples");
  return scene;
}

ObjectResult processObject(const ManifestObject& obj, std::size_t index, const Options& opt) {
  ObjectResult res;
  const std::uint64_t obj_seed = mix(opt.seed, 0x0b1ec7ULL + index);
  const CameraModel camera =
      CameraModel::fromHorizontalFov(opt.image_width, opt.image_height, opt.hfov_deg * M_PI / 180.0, 0.01, 100.0);
  for (int variant = 0; variant < opt.stretch_variants; ++variant) {
    Rng vr(mix(obj_seed, 0x57e7c4ULL + variant));
    Eigen::Vector3d stretch = Eigen::Vector3d::Ones();
    if (variant > 0)
      for (int k = 0; k < 3; ++k) stretch[k] = std::exp(vr.uniform(-1.0, 1.0) * std::log(opt.stretch_max));
    std::unique_ptr<Scene> scene;
    try {
      scene = placeObject(obj, stretch, opt, mix(obj_seed, variant));
    } catch (const std::exception& e) {
      if (variant == 0) {
        res.error = e.what();
        return res;
      }
      continue;  // a stretched copy that fails (e.g. degenerate) loses only its samples
    }
    if (variant == 0) res.triangles = scene->target().triangles.size(), res.gt_pool = scene->groundTruth().size();
    const double size = scene->targetSize();
    // Samples of this variant: an even share of samples_per_object.
    const int first = variant * opt.samples_per_object / opt.stretch_variants;
    const int last = (variant + 1) * opt.samples_per_object / opt.stretch_variants;
    for (int s = first; s < last; ++s) {
      Rng rng(mix(obj_seed, static_cast<std::uint64_t>(s)));
      DepthFaults faults;
      faults.noise_stddev = rng.uniform(0.0, opt.noise_max);
      faults.noise_quadratic = rng.uniform(0.0, opt.noise_quadratic_max);
      faults.dropout = rng.uniform(0.0, opt.dropout_max);
      faults.occluder_prob = opt.occluder_prob;
      PointCloud partial;
      std::string pattern;
      int num_views = 0;
      for (int t = 0; t < opt.max_tries; ++t) {
        ++res.tries;
        const std::vector<Transform> cams = sampleTrainingViews(scene->targetBounds(), opt.views, rng, &pattern);
        num_views = static_cast<int>(cams.size());
        VoxelCloud fused(opt.voxel_ratio * size);
        for (const auto& f : observeViews(*scene, camera, cams, faults, size, rng)) fused.insert(f.object_points);
        partial = fused.points();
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
      out.pattern = pattern;
      out.raw_points = static_cast<int>(partial.size());
      out.sample_in_object = s;
      out.variant = variant;
      out.yaw = yaw;
      out.stretch = stretch;
      res.samples.push_back(std::move(out));
    }
  }
  res.ok = true;
  return res;
}

// ---------------------------------------------------------------------------------------------
// Output
// ---------------------------------------------------------------------------------------------
const char* kMetaHeader =
    "row,sample,object_id,class,source,variant,sample_in_object,num_views,pattern,raw_partial_points,centre_x,"
    "centre_y,centre_z,scale,yaw_rad,stretch_x,stretch_y,stretch_z\n";

class ShardWriter {
 public:
  ShardWriter(std::string dir, std::string split, const Options& opt) : dir_(std::move(dir)), split_(std::move(split)), opt_(opt) {}

  void add(const Sample& s, const ManifestObject& obj) {
    partial_.insert(partial_.end(), s.partial.begin(), s.partial.end());
    gt_.insert(gt_.end(), s.gt.begin(), s.gt.end());
    char line[768];
    std::snprintf(line, sizeof(line), "%d,%lld,%s,%s,%s,%d,%d,%d,%s,%d,%.7g,%.7g,%.7g,%.7g,%.7g,%.5g,%.5g,%.5g\n", count_,
                  total_, obj.id.c_str(), obj.cls.c_str(), obj.source.c_str(), s.variant, s.sample_in_object, s.num_views,
                  s.pattern.c_str(), s.raw_points, s.norm.centre.x(), s.norm.centre.y(), s.norm.centre.z(), s.norm.scale,
                  s.yaw, s.stretch.x(), s.stretch.y(), s.stretch.z());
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
    m << kMetaHeader << meta_;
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
  int count_ = 0, shard_ = 0;
  long long total_ = 0;
  std::vector<std::string> files_;
};

// Remove shards of an earlier run so they do not mix with this one.
void removeOldShards(const std::string& dir) {
  static const std::regex shard(R"((train|val)_\d{3,}_(partial\.npy|gt\.npy|meta\.csv))");
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && std::regex_match(e.path().filename().string(), shard)) fs::remove(e.path());
}

void writeSummary(const Options& opt, int argc, char** argv, const std::vector<ManifestObject>& objects,
                  const std::vector<ObjectResult>& info, const ShardWriter& train, const ShardWriter& val,
                  long long skipped, long long tries, int threads, double elapsed) {
  std::ofstream f(opt.out + "/objects.csv");
  f << "object_id,class,source,file,split,triangles,status,samples,skipped_samples,gt_pool_points\n";
  int ok = 0;
  std::string failures;
  std::map<std::string, std::pair<int, int>> per_class;  // train, val objects (ok only)
  for (std::size_t i = 0; i < objects.size(); ++i) {
    const auto& o = objects[i];
    const auto& d = info[i];
    f << o.id << ',' << o.cls << ',' << o.source << ',' << o.file << ',' << o.split << ',' << d.triangles << ','
      << (d.ok ? "ok" : "failed") << ',' << d.samples.size() << ',' << d.skipped << ',' << d.gt_pool << '\n';
    if (d.ok) {
      ++ok;
      (o.split == "val" ? per_class[o.cls].second : per_class[o.cls].first)++;
    } else {
      failures += "  " + o.id + " (" + o.file + "): " + d.error + "\n";
    }
  }
  std::ofstream s(opt.out + "/summary.txt");
  s << "mapnbv_make_completion_data summary\ncommand:";
  for (int i = 0; i < argc; ++i) s << ' ' << argv[i];
  s << "\nseed: " << opt.seed << "\nobjects: " << objects.size() << " (ok " << ok << ", failed " << objects.size() - ok
    << ")\nobjects per class (train/val):";
  for (const auto& kv : per_class) s << ' ' << kv.first << '=' << kv.second.first << '/' << kv.second.second;
  s << "\nsamples: train " << train.total() << ", val " << val.total() << ", skipped " << skipped << " (partial < "
    << opt.min_partial_points << " points after " << opt.max_tries << " view draws)\nview draws: " << tries
    << "\nshards: train";
  for (const auto& x : train.shards()) s << ' ' << x;
  s << "; val";
  for (const auto& x : val.shards()) s << ' ' << x;
  s << "\ninput_points: " << opt.input_points << "\ngt_points: " << opt.gt_points << "\nviews: " << opt.views.views_min
    << ".." << opt.views.views_max << "\nimage: " << opt.image_width << "x" << opt.image_height << " hfov " << opt.hfov_deg
    << " deg\nstretch: " << opt.stretch_variants << " variants, factors in [1/" << opt.stretch_max << ", " << opt.stretch_max
    << "]\nfaults: noise <= " << opt.noise_max << " + " << opt.noise_quadratic_max << " (range/size)^2, dropout <= "
    << opt.dropout_max << ", occluders p " << opt.occluder_prob << "\nvoxel_ratio: " << opt.voxel_ratio
    << "\nval_fraction: " << opt.val_fraction << "\nthreads: " << threads << "\nelapsed_s: " << elapsed
    << "\nsamples_per_s: " << (elapsed > 0 ? (train.total() + val.total()) / elapsed : 0.0) << "\n";
  if (!failures.empty()) s << "failed objects:\n" << failures;
}

std::string fmtTime(double s) {
  char b[32];
  if (s < 120) std::snprintf(b, sizeof(b), "%.0fs", s);
  else std::snprintf(b, sizeof(b), "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return b;
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parseArgs(argc, argv);
  std::vector<ManifestObject> objects;
  try {
    for (const auto& m : opt.manifests) {
      auto entries = readManifest(m);
      objects.insert(objects.end(), entries.begin(), entries.end());
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "mapnbv_make_completion_data: bad manifest: %s\n", e.what());
    return 2;
  }
  std::map<std::string, std::string> seen;
  for (const auto& o : objects) {
    if (seen.count(o.id)) {
      std::fprintf(stderr, "mapnbv_make_completion_data: object id '%s' appears twice (%s and %s); give entries unique 'id:'s\n",
                   o.id.c_str(), seen[o.id].c_str(), o.manifest.c_str());
      return 2;
    }
    seen[o.id] = o.manifest;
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
        auto r = std::make_unique<ObjectResult>();
        try {
          *r = processObject(objects[i], i, opt);
        } catch (const std::exception& e) {  // never lose the run to one object
          r = std::make_unique<ObjectResult>();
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
  std::vector<ObjectResult> info(n_obj);  // samples dropped after writing: only counts kept
  const auto t0 = std::chrono::steady_clock::now();
  long long skipped = 0, tries = 0;
  std::string write_error;
  for (std::size_t i = 0; i < n_obj && write_error.empty(); ++i) {
    std::unique_ptr<ObjectResult> r;
    {
      std::unique_lock<std::mutex> lock(mu);
      cv.wait(lock, [&] { return results[i] != nullptr; });
      r = std::move(results[i]);
    }
    const ManifestObject& o = objects[i];
    if (r->ok) {
      skipped += r->skipped;
      tries += r->tries;
      try {
        for (const auto& s : r->samples) (o.split == "val" ? val : train).add(s, o);
      } catch (const InputError& e) {
        write_error = e.what();
      }
    } else {
      std::fprintf(stderr, "mapnbv_make_completion_data: skipping object %s: %s\n", o.id.c_str(), r->error.c_str());
    }
    const std::size_t n_samples = r->samples.size();
    r->samples.clear();
    r->samples.resize(n_samples);  // keep the count for objects.csv, not the data
    info[i] = std::move(*r);
    {
      std::lock_guard<std::mutex> lock(mu);
      written = i + 1;
    }
    cv.notify_all();
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const long long total = train.total() + val.total();
    std::fprintf(stderr, "[%zu/%zu] %-28s %-10s %-5s %s | %lld samples, %.1f samples/s, elapsed %s, ETA %s\n", i + 1, n_obj,
                 o.id.c_str(), o.cls.c_str(), o.split.c_str(),
                 info[i].ok ? (std::to_string(n_samples) + " samples (" + std::to_string(info[i].skipped) + " skipped)").c_str()
                            : "FAILED (see above)",
                 total, el > 0 ? total / el : 0.0, fmtTime(el).c_str(), fmtTime(el / (i + 1) * (n_obj - i - 1)).c_str());
  }
  if (!write_error.empty()) {
    {
      std::lock_guard<std::mutex> lock(mu);
      next = n_obj;  // stop workers
    }
    cv.notify_all();
  }
  for (auto& w : workers) w.join();
  try {
    if (!write_error.empty()) throw InputError(opt.out, write_error);
    train.flush();
    val.flush();
  } catch (const InputError& e) {
    std::fprintf(stderr, "mapnbv_make_completion_data: %s\n", e.what());
    return 1;
  }
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  writeSummary(opt, argc, argv, objects, info, train, val, skipped, tries, n_threads, elapsed);
  const int ok = static_cast<int>(std::count_if(info.begin(), info.end(), [](const ObjectResult& r) { return r.ok; }));
  std::fprintf(stderr, "mapnbv_make_completion_data: %d/%zu objects ok, %lld train + %lld val samples (%lld skipped) in %s (%.1f samples/s)\n",
               ok, n_obj, train.total(), val.total(), skipped, fmtTime(elapsed).c_str(),
               elapsed > 0 ? (train.total() + val.total()) / elapsed : 0.0);
  if (ok == 0) {
    std::fprintf(stderr, "mapnbv_make_completion_data: no object succeeded\n");
    return 1;
  }
  return 0;
}
