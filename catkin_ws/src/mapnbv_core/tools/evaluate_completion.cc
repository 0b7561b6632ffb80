// Completion on objects the network has never seen, measured the way the planner meets it: for
// every object of the manifests (placed as in a mission, longest side --size metres), the
// paper's ring views around the true object (candidate_views.h, type paper); per view pattern
// (1 view, 2 adjacent, 2 opposite, 3 spread, 4-8 views) and sample, the simulator's captures
// are segmented and fused exactly as in a mission (ObservationFusion, config/*.yaml), then each
// method predicts, and the prediction the planner would use (the predictor's output with its
// filter, minus points in known-free OctoMap space) is scored against the ground truth:
//   CD-l2 both ways (ground truth -> cloud: what is missing; cloud -> ground truth: what is
//   wrong) and their sum, F-score at 1% of the object size, and the mean squared distance of the
//   added points to the mesh surface (exact point-to-triangle distance).
//
//   mapnbv_evaluate_completion --manifest data/flightgear/manifest.yaml [--manifest ...]
//       [--split val|train|all] [--methods none,mirror,principal_symmetry,network_raw,network]
//       [--model models_onnx/completion.onnx] [--samples 2] [--size 20] [--noise 0.01]
//       [--seed 1] [--per-class N] [--out DIR] [--config-dir config] [--scene config/default_scene.yaml]
//
// Writes DIR/samples.csv (one row per object, pattern, sample and method) and DIR/summary.md
// (medians over objects of the relative change against the observation alone, objects better,
// and the means of every metric). Exit status: 0 ok, 1 no object could be evaluated, 2 bad
// command line or input.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "mapnbv/common/command_line.h"
#include "mapnbv/common/errors.h"
#include "mapnbv/common/random.h"
#include "mapnbv/completion/partial_views.h"
#include "mapnbv/completion/predictor.h"
#include "mapnbv/evaluation/mission_runner.h"
#include "mapnbv/evaluation/object_manifest.h"
#include "mapnbv/metrics/reconstruction_metrics.h"
#include "mapnbv/sim/simulator.h"
#include "mapnbv/sim/surface_distance.h"

using namespace mapnbv;
namespace fs = std::filesystem;

namespace {

const char* kUsage =
    "usage: mapnbv_evaluate_completion --manifest FILE [--manifest FILE ...]\n"
    "  [--split val|train|all (default all)] [--source NAME] [--per-class N]\n"
    "  [--methods none,mirror,principal_symmetry,network_raw,network] [--model FILE.onnx]\n"
    "  [--samples K=2 per pattern] [--size 20 (m)] [--noise 0.01 (m, depth stddev)] [--seed 1]\n"
    "  [--split-seed 1 --val-fraction 0.15 (as mapnbv_make_completion_data)]\n"
    "  [--config-dir config] [--profile NAME] [--scene config/default_scene.yaml] [--out DIR]\n"
    "Methods: none (the observation), mirror, principal_symmetry, network_raw (the network's output\n"
    "alone), network (as the planner uses it); each with the filter of config/prediction.yaml, and\n"
    "every prediction minus its points in known-free space. A method may change its filter, e.g.\n"
    "network:max_error=0.05:extent_margin=0.3 (keys of prediction.yaml's filter); predictions of one\n"
    "type are made once per sample and filtered for each such method. See models_onnx/MODEL.md.\n";

// One column of the tables: a predictor type, and changes to its filter.
struct Method {
  std::string label, type;
  bool raw = false;  // network_raw: the network's output alone
  std::vector<std::pair<std::string, double>> filter;
};

Method parseMethod(const std::string& spec, cli::Parser& p) {
  static const std::vector<std::string> known = {"none", "mirror", "principal_symmetry", "network_raw", "network"};
  static const std::vector<std::string> keys = {"observed_radius", "max_error", "outlier_neighbours", "outlier_factor",
                                                "extent_margin", "enclosed_max_open"};
  Method m;
  m.label = spec;
  std::stringstream ss(spec);
  std::string item;
  std::getline(ss, m.type, ':');
  if (std::find(known.begin(), known.end(), m.type) == known.end())
    p.fail("--methods: unknown method '" + m.type + "' (none, mirror, principal_symmetry, network_raw, network)");
  m.raw = m.type == "network_raw";
  if (m.raw) m.type = "network";
  while (std::getline(ss, item, ':')) {
    const auto eq = item.find('=');
    const std::string key = item.substr(0, eq);
    if (eq == std::string::npos || std::find(keys.begin(), keys.end(), key) == keys.end())
      p.fail("--methods: '" + item + "' in '" + spec + "': expected KEY=VALUE with KEY one of observed_radius, "
             "max_error, outlier_neighbours, outlier_factor, extent_margin, enclosed_max_open");
    char* end = nullptr;
    const double v = std::strtod(item.c_str() + eq + 1, &end);
    if (*end || !std::isfinite(v)) p.fail("--methods: '" + item + "': expected a number");
    m.filter.push_back({key, v});
  }
  return m;
}

void applyFilter(const Method& m, PredictionFilterConfig* f) {
  if (m.raw) f->enabled = false;
  for (const auto& [k, v] : m.filter) {
    if (k == "observed_radius") f->observed_radius = v;
    else if (k == "max_error") f->max_error = v;
    else if (k == "outlier_neighbours") f->outlier_neighbours = static_cast<int>(v);
    else if (k == "outlier_factor") f->outlier_factor = v;
    else if (k == "extent_margin") f->extent_margin = v;
    else if (k == "enclosed_max_open") f->enclosed_max_open = static_cast<int>(v);
  }
}

struct Options {
  std::vector<std::string> manifests;
  std::string split = "all", source, out = "completion_eval", model, profile;
  std::string config_dir = MAPNBV_CONFIG_DIR, scene = std::string(MAPNBV_CONFIG_DIR) + "/default_scene.yaml";
  std::vector<Method> methods;
  int samples = 2, per_class = 0;
  double size = 20.0, noise = 0.01, val_fraction = 0.15;
  std::uint64_t seed = 1, split_seed = 1;
};

Options parseArgs(int argc, char** argv) {
  Options o;
  o.model = MAPNBV_DEFAULT_MODEL;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    const std::string& a = p.flag();
    if (a == "--manifest") o.manifests.push_back(p.value());
    else if (a == "--split") o.split = p.value();
    else if (a == "--source") o.source = p.value();
    else if (a == "--per-class") o.per_class = p.intIn(0, 1000000);
    else if (a == "--methods") {
      o.methods.clear();
      for (const auto& m : cli::splitList(p.value())) o.methods.push_back(parseMethod(m, p));
    }
    else if (a == "--model") o.model = p.value();
    else if (a == "--samples") o.samples = p.intIn(1, 1000);
    else if (a == "--size") o.size = p.doubleIn(0.01, 10000.0);
    else if (a == "--noise") o.noise = p.doubleIn(0.0, 10.0);
    else if (a == "--seed") o.seed = static_cast<std::uint64_t>(p.intIn(0, 2000000000));
    else if (a == "--split-seed") o.split_seed = static_cast<std::uint64_t>(p.intIn(0, 2000000000));
    else if (a == "--val-fraction") o.val_fraction = p.doubleIn(0.0, 0.99);
    else if (a == "--config-dir") o.config_dir = p.value();
    else if (a == "--profile") o.profile = p.value();
    else if (a == "--scene") o.scene = p.value();
    else if (a == "--out") o.out = p.value();
    else p.unknown();
  }
  if (o.manifests.empty()) p.fail("at least one --manifest FILE is required");
  if (o.split != "val" && o.split != "train" && o.split != "all") p.fail("--split: expected val, train or all");
  if (o.methods.empty())
    for (const char* m : {"none", "mirror", "principal_symmetry", "network_raw", "network"}) o.methods.push_back(parseMethod(m, p));
  if (std::none_of(o.methods.begin(), o.methods.end(), [](const Method& m) { return m.label == "none"; }))
    o.methods.insert(o.methods.begin(), parseMethod("none", p));
  return o;
}

struct Score {
  double gt_to_cloud = 0, cloud_to_gt = 0, fscore = 0, precision = 0, recall = 0, added_msd = 0;
  std::size_t points = 0, added = 0;
  double sym() const { return gt_to_cloud + cloud_to_gt; }
};

// Scores `cloud` against the ground truth samples and the mesh surface.
Score score(const PointCloud& cloud, const PointCloud& observed, const PointCloud& gt, const SurfaceDistance& surface,
            double tau) {
  Score s;
  s.points = cloud.size();
  double dummy = 0;
  directionalChamfer(gt, cloud, &s.gt_to_cloud, &dummy);
  directionalChamfer(cloud, gt, &s.cloud_to_gt, &dummy);
  const FScore f = fScore(gt, cloud, tau);
  s.fscore = f.fscore, s.precision = f.precision, s.recall = f.recall;
  // The points the prediction added (not within half a millimetre of an observed point).
  NearestNeighbors obs(observed);
  PointCloud added;
  for (const auto& p : cloud)
    if (obs.squaredDistance(p) > 2.5e-7f) added.push_back(p);
  s.added = added.size();
  if (!added.empty()) {
    const std::vector<float> d2 = surface.squaredDistances(added);
    double sum = 0;
    for (float d : d2) sum += d;
    s.added_msd = sum / d2.size();
  }
  return s;
}

double median(std::vector<double> v) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}


struct Acc {
  double sym = 0, g2c = 0, c2g = 0, f = 0, prec = 0, rec = 0, msd = 0, obs_msd = 0, ms = 0;
  int n = 0, n_added = 0;
};
using AccMap = std::map<std::tuple<int, std::string, std::string>, Acc>;  // (pattern, method, object)

// Per view pattern, one table row per method: medians over objects of the change against the
// observation alone (each object's mean over its samples first), and the means.
void writeSummary(const Options& opt, const AccMap& acc, int objects, int argc, char** argv) {
  std::ostringstream s;
  s << "# Completion as the planner uses it\n\n`";
  for (int i = 0; i < argc; ++i) s << (i ? " " : "") << argv[i];
  s << "`\n\n" << objects << " objects, " << opt.samples << " samples per view pattern, size " << opt.size
    << " m, depth noise " << opt.noise << " m. CD-l2 in m^2 (ground truth -> cloud: missing; cloud -> ground truth: "
    << "wrong). Change: the median over objects of 1 - CD_sym(method) / CD_sym(observation alone) (+ = better), "
    << "with the number of objects where the method is better. F-score at " << 0.01 * opt.size
    << " m (1% of the object size). Added MSD: mean squared distance to the mesh surface of the points the "
    << "method added to the observation, against the observation's own points.\n";
  const auto patterns = allViewPatterns();
  for (std::size_t pi = 0; pi < patterns.size(); ++pi) {
    s << "\n## " << viewPatternName(patterns[pi]) << "\n\n"
      << "| method | objects | change in CD_sym | better | CD gt->cloud | CD cloud->gt | F-score | F better | precision | recall "
         "| added MSD | observation MSD | added / observation MSD | ms |\n"
      << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& method : opt.methods) {
      const std::string& m = method.label;
      std::vector<double> change, ratio;
      int better = 0, f_better = 0, n = 0;
      double g2c = 0, c2g = 0, f = 0, prec = 0, rec = 0, msd = 0, obs = 0, ms = 0;
      int n_msd = 0;
      for (const auto& kv : acc) {
        if (std::get<0>(kv.first) != static_cast<int>(pi) || std::get<1>(kv.first) != m) continue;
        const auto base = acc.find({static_cast<int>(pi), "none", std::get<2>(kv.first)});
        if (base == acc.end() || base->second.n == 0 || kv.second.n == 0) continue;
        const Acc& a = kv.second;
        const Acc& b = base->second;
        const double c = 1.0 - (a.sym / a.n) / (b.sym / b.n);
        change.push_back(c);
        better += c > 0;
        f_better += a.f / a.n > b.f / b.n;
        ++n;
        g2c += a.g2c / a.n, c2g += a.c2g / a.n, f += a.f / a.n, prec += a.prec / a.n, rec += a.rec / a.n;
        obs += a.obs_msd / a.n, ms += a.ms / a.n;
        if (a.n_added) {
          msd += a.msd / a.n_added, ++n_msd;
          ratio.push_back((a.msd / a.n_added) / (a.obs_msd / a.n));
        }
      }
      if (!n) continue;
      char row[512];
      std::snprintf(row, sizeof(row), "| %s | %d | %+.0f%% | %d | %.4f | %.4f | %.3f | %d | %.3f | %.3f | %s | %.5f | %s | %.0f |\n",
                    m.c_str(), n, 100 * median(change), better, g2c / n, c2g / n, f / n, f_better, prec / n, rec / n,
                    n_msd ? std::to_string(msd / n_msd).c_str() : "-", obs / n,
                    ratio.empty() ? "-" : (std::to_string(median(ratio)).substr(0, 5) + " (median)").c_str(), ms / n);
      s << row;
    }
  }
  std::ofstream(opt.out + "/summary.md") << s.str();
  std::fputs(s.str().c_str(), stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const Options opt = parseArgs(argc, argv);
  std::vector<ManifestObject> objects;
  MissionConfig mc;
  try {
    for (const auto& m : opt.manifests) {
      auto e = readManifest(m);
      objects.insert(objects.end(), e.begin(), e.end());
    }
    assignSplits(&objects, opt.val_fraction, opt.split_seed);
    mc = MissionConfig::fromConfigDir(opt.scene, opt.config_dir, opt.profile);
  } catch (const InputError& e) {
    std::fprintf(stderr, "mapnbv_evaluate_completion: %s\n", e.what());
    return 2;
  }
  std::vector<ManifestObject> kept;
  std::map<std::string, int> per_class;
  for (const auto& o : objects) {
    if (opt.split != "all" && o.split != opt.split) continue;
    if (!opt.source.empty() && o.source != opt.source) continue;
    if (opt.per_class > 0 && per_class[o.cls] >= opt.per_class) continue;
    ++per_class[o.cls];
    kept.push_back(o);
  }
  if (kept.empty()) {
    std::fprintf(stderr, "mapnbv_evaluate_completion: no objects left after --split/--source/--per-class\n");
    return 2;
  }
  mc.sim.num_robots = 1;
  mc.sim.motion_mode = "teleport";
  mc.sim.initial_poses.clear();
  mc.sim.camera.noise_stddev = opt.noise;
  FusionConfig fc = mc.fusion;
  fc.object_size = opt.size;
  const double voxel = fc.effectiveVoxelSize();
  std::map<std::string, std::unique_ptr<Predictor>> predictors;  // by type: one raw prediction per sample
  std::map<std::string, PredictionFilterConfig> filters;         // by method label
  try {
    for (const auto& m : opt.methods) {
      PredictorConfig pc = mc.strategy.predictor;
      pc.type = m.type;
      if (pc.type == "network") pc.model_path = opt.model;
      pc.filter.voxel_size = voxel;
      pc.filter.object_size = opt.size;
      applyFilter(m, &pc.filter);
      filters[m.label] = pc.filter;
      if (!predictors.count(m.type)) predictors[m.type] = Predictor::create(pc);
    }
  } catch (const InputError& e) {
    std::fprintf(stderr, "mapnbv_evaluate_completion: %s\n", e.what());
    return 2;
  }
  fs::create_directories(opt.out);
  std::ofstream csv(opt.out + "/samples.csv");
  csv << "object,class,source,split,pattern,sample,views,method,observed_points,points,added_points,cd_gt_to_cloud,"
         "cd_cloud_to_gt,cd_sym,fscore,precision,recall,added_msd,observed_msd,predict_ms\n";
  AccMap acc;  // sums over samples
  const double tau = 0.01 * opt.size;
  const auto t0 = std::chrono::steady_clock::now();
  int done_objects = 0;
  for (std::size_t oi = 0; oi < kept.size(); ++oi) {
    const ManifestObject& o = kept[oi];
    SimulatorConfig sc = mc.sim;
    sc.scene.target.mesh = o.file;
    sc.scene.target.placement.up_axis = o.up_axis;
    sc.scene.target.placement.size = opt.size;
    sc.scene.target.load.drop_objects = o.drop_objects;
    std::unique_ptr<Simulator> sim;
    try {
      sim = std::make_unique<Simulator>(sc);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "mapnbv_evaluate_completion: skipping %s: %s\n", o.id.c_str(), e.what());
      continue;
    }
    const PointCloud& gt = sim->scene().groundTruth();
    const SurfaceDistance surface(sim->scene().target());
    const std::vector<CandidateView> ring_views = generateCandidateViews(gt, CandidateViewConfig{});
    const CameraModel camera = CameraModel::fromConfig(sc.camera);
    const auto patterns = allViewPatterns();
    for (std::size_t pi = 0; pi < patterns.size(); ++pi) {
      for (int k = 0; k < opt.samples; ++k) {
        Rng rng(mix(opt.seed, mix(fnv1a(o.id), 1000 * pi + k)));
        const std::vector<int> idx = pickViews(ring_views, patterns[pi], rng);
        ObservationFusion fusion(fc);
        for (int i : idx) {
          const CandidateView& v = ring_views[i];
          sim->goToView(0, Waypoint{v.position, v.yaw, v.pitch});
          const Capture c = sim->capture(0);
          const SegmentedFrame f = segmentDepth(camera, c.depth, &c.labels, c.T_world_camera, mc.segmentation);
          Observation obs;
          obs.sequence = c.sequence;
          obs.sensor_origin = f.sensor_origin;
          obs.object_points = f.object_points;
          obs.scene_points = f.scene_points;
          obs.free_ray_ends = f.free_rays_end;
          fusion.integrate(obs);
        }
        const PointCloud observed = fusion.objectCloud().points();
        if (observed.empty()) continue;
        double obs_msd = 0;
        for (float d : surface.squaredDistances(observed)) obs_msd += d;
        obs_msd /= observed.size();
        std::map<std::string, std::pair<RawPrediction, double>> raw;  // by type: prediction, ms
        for (const auto& method : opt.methods) {
          const std::string& m = method.label;
          if (!raw.count(method.type)) {
            const auto p0 = std::chrono::steady_clock::now();
            try {
              raw[method.type].first = predictors[method.type]->predictRaw(observed);
            } catch (const InputError& e) {
              std::fprintf(stderr, "mapnbv_evaluate_completion: %s %s: %s\n", o.id.c_str(), method.type.c_str(), e.what());
              continue;
            }
            raw[method.type].second = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - p0).count();
          }
          const RawPrediction& r = raw[method.type].first;
          const PredictionFilterConfig& fc_m = filters[m];
          const auto f0 = std::chrono::steady_clock::now();
          PointCloud cloud = fc_m.enabled ? filterPrediction(observed, r.points, r.errors.empty() ? nullptr : &r.errors, fc_m)
                                          : r.points;
          const double ms = raw[method.type].second +
                            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - f0).count();
          // As the planner uses it: without the points its OctoMap knows to be free.
          if (!method.raw) cloud = notKnownFree(cloud, fusion.occupancy());
          if (cloud.empty()) continue;
          const Score s = score(cloud, method.raw ? PointCloud{} : observed, gt, surface, tau);
          csv << o.id << ',' << o.cls << ',' << o.source << ',' << o.split << ',' << viewPatternName(patterns[pi]) << ','
              << k << ',' << idx.size() << ',' << m << ',' << observed.size() << ',' << s.points << ',' << s.added << ','
              << s.gt_to_cloud << ',' << s.cloud_to_gt << ',' << s.sym() << ',' << s.fscore << ',' << s.precision << ','
              << s.recall << ',' << s.added_msd << ',' << obs_msd << ',' << ms << '\n';
          Acc& a = acc[{static_cast<int>(pi), m, o.id}];
          a.sym += s.sym(), a.g2c += s.gt_to_cloud, a.c2g += s.cloud_to_gt, a.f += s.fscore, a.prec += s.precision;
          a.rec += s.recall, a.obs_msd += obs_msd, a.ms += ms, ++a.n;
          if (s.added) a.msd += s.added_msd, ++a.n_added;
        }
      }
    }
    ++done_objects;
    const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "[%zu/%zu] %s (%s, %s) done; elapsed %.0f s, ETA %.0f s\n", oi + 1, kept.size(), o.id.c_str(),
                 o.cls.c_str(), o.source.c_str(), el, el / (oi + 1) * (kept.size() - oi - 1));
  }
  if (done_objects == 0) {
    std::fprintf(stderr, "mapnbv_evaluate_completion: no object could be evaluated\n");
    return 1;
  }
  writeSummary(opt, acc, done_objects, argc, argv);
  return 0;
}
