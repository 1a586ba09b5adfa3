#include "app/cli/cli_bench_detection.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "app/cli/cli_bench_sim.h"
#include "app/cli/cli_common.h"
#include "core/common/paths.h"
#include "core/geometry/ray_caster.h"
#include "core/inspection/defect_detector.h"
#include "core/inspection/defect_mapping.h"
#include "core/inspection/evaluation.h"
#include "core/inspection/ground_truth.h"
#include "core/inspection/image.h"
#include "core/inspection/streaming_detector.h"
#include "core/mesh/mesh_loader.h"
#include "core/planning/scan_plan.h"
#include "core/records/recipe.h"
#include "core/simulation/part_defects.h"
#include "devices/sim/sim_strobe.h"

namespace specscan::app {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kWidth = 2048;     // the raL2048-48gm's line
constexpr int kBlockRows = 512;  // lines per block from the camera driver
constexpr int kThreads = 2;

struct StreamRun {
  double seconds = 0.0;
  double worstLatency = 0.0;  // last block pushed -> finish() returned
  int detections = 0;
};

core::Result<StreamRun> streamFrames(const core::Image& frame, int frames,
                                     const core::DetectorParams& params) {
  StreamRun run;
  // One detector per camera, as in the cell; a first frame warms its threads and buffers.
  core::StreamingOptions o;
  o.threads = kThreads;
  auto sd = core::StreamingDetector::create(frame.width(), frame.format(), params, o);
  if (!sd) return sd.error();
  for (int y = 0; y < frame.height(); y += kBlockRows) {
    auto r = (*sd)->pushBlock(frame.view().rows(y, std::min(kBlockRows, frame.height() - y)));
    if (!r) return r.error();
  }
  if (auto w = (*sd)->finish(); !w) return w.error();
  const auto t0 = Clock::now();
  for (int f = 0; f < frames; ++f) {
    for (int y = 0; y < frame.height(); y += kBlockRows) {
      auto r = (*sd)->pushBlock(frame.view().rows(y, std::min(kBlockRows, frame.height() - y)));
      if (!r) return r.error();
    }
    const auto tLast = Clock::now();
    auto dets = (*sd)->finish();
    if (!dets) return dets.error();
    run.worstLatency = std::max(run.worstLatency, secondsSince(tLast));
    run.detections = static_cast<int>(dets->size());
  }
  run.seconds = secondsSince(t0);
  return run;
}

int throughput(int frames, int height) {
  core::SyntheticSceneOptions so;
  so.width = kWidth;
  so.height = height;
  so.scratches = height / 256;
  so.pits = height / 256;
  so.dust = height / 32;
  so.seed = 42;
  const core::SyntheticScene scene = core::makeSyntheticScene(so);
  const double mpx = static_cast<double>(kWidth) * height * frames / 1e6;

  // The bare OpenCV pipeline of the paper, on whole frames, OpenCV's own parallel loops on 2 threads.
  core::setImageProcessingThreads(kThreads);
  const core::DetectorParams paper =
      core::detectorPreset(core::DetectorPreset::kDarkField, core::DetectorStrategy::kPaper);
  auto warm = core::runPaperBaseline(scene.image.view(), paper);
  if (!warm) return reportError(warm.error());
  auto t0 = Clock::now();
  for (int f = 0; f < frames; ++f) {
    auto n = core::runPaperBaseline(scene.image.view(), paper);
    if (!n) return reportError(n.error());
  }
  const double baseline = secondsSince(t0);

  // The streaming detector: its own 2 workers, OpenCV single-threaded inside each to avoid oversubscription.
  core::setImageProcessingThreads(1);
  const core::DetectorParams def =
      core::detectorPreset(core::DetectorPreset::kDarkField, core::DetectorStrategy::kDefault);
  auto streamedDefault = streamFrames(scene.image, frames, def);
  if (!streamedDefault) return reportError(streamedDefault.error());
  auto streamedPaper = streamFrames(scene.image, frames, paper);
  if (!streamedPaper) return reportError(streamedPaper.error());
  core::setImageProcessingThreads(0);

  // Quality on the same frame, so a fast but blind detector cannot pass unnoticed.
  auto whole = core::detectDefects(scene.image.view(), def);
  if (!whole) return reportError(whole.error());
  const core::DetectionCounts c = core::evaluateImage(*whole, scene.truth).counts;

  const double mpxS = mpx / streamedDefault->seconds;
  const double baseS = mpx / baseline;
  printJsonLine(QJsonObject{{"case", "throughput"},
                            {"strategy", "default"},
                            {"mpx_s", mpxS},
                            {"paper_streaming_mpx_s", mpx / streamedPaper->seconds},
                            {"baseline_mpx_s", baseS},
                            {"ratio_to_baseline", mpxS / baseS},
                            {"threads", kThreads},
                            {"frame_width", kWidth},
                            {"frame_height", height},
                            {"block_rows", kBlockRows},
                            {"frames", frames},
                            {"megapixels", mpx},
                            {"finish_latency_ms", streamedDefault->worstLatency * 1e3},
                            {"detections_per_frame", streamedDefault->detections},
                            {"synthetic_f1", c.f1()}});
  return kExitOk;
}

// A crop around `focus` (margin 48 px, scaled down by an integer factor to at most maxSide px): on the left
// the frame as the detector saw it, on the right the same with the truth pixels (any defect, dust included)
// hatched and every detection's box outlined; the focus box is drawn dashed on both halves.
void dumpCrop(const core::Image& image, const std::vector<int32_t>& truthId, const core::PixelBox& focus,
              const std::vector<core::Detection>& dets, const std::string& path, int maxSide = 640) {
  const int W = image.width(), L = image.height();
  const int x0 = std::max(0, focus.x - 48), y0 = std::max(0, focus.y - 48);
  const int x1 = std::min(W, focus.right() + 48), y1 = std::min(L, focus.bottom() + 48);
  const int s = std::max(1, (std::max(x1 - x0, y1 - y0) + maxSide - 1) / maxSide);
  const int cw = (x1 - x0) / s, ch = (y1 - y0) / s;
  if (cw < 1 || ch < 1) return;
  // Grey range of the crop for the left half's contrast stretch.
  int lo = 255, hi = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      lo = std::min(lo, int(image.row(y)[x]));
      hi = std::max(hi, int(image.row(y)[x]));
    }
  const double gain = 255.0 / std::max(1, hi - lo);
  core::Image out(2 * cw + 4, ch);
  std::vector<std::uint8_t> boxes(static_cast<size_t>(cw) * ch, 0);
  auto outline = [&](const core::PixelBox& b, std::uint8_t v) {
    for (int y = b.y; y < b.bottom(); ++y)
      for (int x = b.x; x < b.right(); ++x) {
        if (y != b.y && y != b.bottom() - 1 && x != b.x && x != b.right() - 1) continue;
        const int cx = (x - x0) / s, cy = (y - y0) / s;
        if (cx < 0 || cy < 0 || cx >= cw || cy >= ch) continue;
        if (v == 2 && ((x + y) / 4) % 2) continue;
        boxes[static_cast<size_t>(cy) * cw + cx] = v;
      }
  };
  for (const auto& d : dets) outline(d.box, 1);
  outline(focus, 2);
  for (int cy = 0; cy < ch; ++cy) {
    std::uint8_t* row = out.row(cy);
    std::fill(row, row + out.width(), std::uint8_t{128});
    for (int cx = 0; cx < cw; ++cx) {
      const int x = x0 + cx * s, y = y0 + cy * s;
      int v = 0;
      bool truth = false;
      for (int dy = 0; dy < s && y + dy < L; ++dy)
        for (int dx = 0; dx < s && x + dx < W; ++dx) {
          v = std::max(v, int(image.row(y + dy)[x + dx]));
          truth = truth || truthId[static_cast<size_t>(y + dy) * W + x + dx] >= 0;
        }
      const std::uint8_t b = boxes[static_cast<size_t>(cy) * cw + cx];
      row[cx] = b == 2 ? 255 : static_cast<std::uint8_t>(std::lround((v - lo) * gain));
      std::uint8_t r = static_cast<std::uint8_t>(v);
      if (truth && (cx + cy) % 3 == 0) r = 200;
      if (b) r = b == 2 ? 255 : 180;
      row[cw + 4 + cx] = r;
    }
  }
  // Small crops are enlarged (nearest neighbour) so that a few pixels stay visible.
  const int z = std::clamp(400 / std::max(out.width(), out.height()), 1, 6);
  if (z == 1) {
    (void)core::saveImage(out.view(), path);
    return;
  }
  core::Image big(out.width() * z, out.height() * z);
  for (int y = 0; y < big.height(); ++y)
    for (int x = 0; x < big.width(); ++x) big.row(y)[x] = out.row(y / z)[x / z];
  (void)core::saveImage(big.view(), path);
}

QString bsdataDir(const QCommandLineParser& p) {
  QStringList candidates;
  if (p.isSet("bsdata")) return p.value("bsdata");
  if (const char* env = std::getenv("SPECSCAN_SHARED_DATA_DIR"))
    candidates << QString(env) + "/defects/bsdata_pitting";
  candidates << "../shared/data/defects/bsdata_pitting";
  // From the source tree's resources/data: <repo>/resources/data -> <repo>/../shared/data.
  for (const auto& d : core::dataDirectoryCandidates())
    candidates << QString::fromStdString(d) + "/../../../shared/data/defects/bsdata_pitting";
  for (const QString& c : candidates)
    if (QFileInfo(c + "/label").isDir()) return QDir(c).absolutePath();
  return QString();
}

int bsdata(const QCommandLineParser& p) {
  const QString root = bsdataDir(p);
  const QString dumpDir = p.value("dump");
  if (!dumpDir.isEmpty() && !QDir().mkpath(dumpDir))
    return reportUsageError("--dump: cannot create the folder " + dumpDir);
  if (root.isEmpty())
    return reportError(core::Error(core::ErrorCode::kNotFound,
                                   "BSData not found (pass --bsdata DIR or set SPECSCAN_SHARED_DATA_DIR)"));
  const QStringList labels = QDir(root + "/label").entryList({"*.json"}, QDir::Files, QDir::Name);
  struct Item {
    core::Image image;
    core::GroundTruth truth;
  };
  std::vector<Item> items;
  double mpx = 0.0;
  for (const QString& l : labels) {
    const QString base = QFileInfo(l).completeBaseName();
    auto img = core::loadImage((root + "/data/" + base + ".jpg").toStdString());  // RGB -> grey
    if (!img) return reportError(img.error());
    auto gt = core::loadLabelmeTruth((root + "/label/" + l).toStdString());
    if (!gt) return reportError(gt.error());
    mpx += static_cast<double>(img->width()) * img->height() / 1e6;
    items.push_back({std::move(*img), std::move(*gt)});
  }
  for (auto s : {core::DetectorStrategy::kPaper, core::DetectorStrategy::kDefault}) {
    const core::DetectorParams params = core::detectorPreset(core::DetectorPreset::kBrightFieldPitting, s);
    core::DetectionCounts c;
    int fpInside = 0, fpOutside = 0;
    const auto t0 = Clock::now();
    for (size_t n = 0; n < items.size(); ++n) {
      const Item& it = items[n];
      auto dets = core::detectDefects(it.image.view(), params);
      if (!dets) return reportError(dets.error());
      const core::ImageEvaluation ev = core::evaluateImage(*dets, it.truth);
      c += ev.counts;
      // Where the errors lie: false positives centred inside a (matched) truth polygon are fragments of a
      // labelled pit cluster; the rest lie on unlabelled surface.
      for (size_t i = 0; i < dets->size(); ++i) {
        if (ev.truthOfDetection[i] >= 0) continue;
        const core::PixelBox& b = (*dets)[i].box;
        const core::PointF centre{b.x + b.width / 2.0, b.y + b.height / 2.0};
        bool inside = false;
        for (const auto& r : it.truth.regions) inside = inside || r.contains(centre);
        (inside ? fpInside : fpOutside)++;
      }
      if (!dumpDir.isEmpty()) {
        // Truth pixels from the polygons, then the whole image with every detection outlined.
        const int W = it.image.width(), H = it.image.height();
        std::vector<int32_t> tid(static_cast<size_t>(W) * H, -1);
        for (size_t r = 0; r < it.truth.regions.size(); ++r) {
          const core::BoxF& b = it.truth.regions[r].box;
          for (int y = std::max(0, int(b.y0)); y < std::min(H, int(b.y1) + 1); ++y)
            for (int x = std::max(0, int(b.x0)); x < std::min(W, int(b.x1) + 1); ++x)
              if (it.truth.regions[r].contains(core::PointF{x + 0.5, y + 0.5}))
                tid[static_cast<size_t>(y) * W + x] = static_cast<int32_t>(r);
        }
        const std::string name = (dumpDir + "/bsdata_" + core::strategyName(s) + "_" +
                                  QFileInfo(labels[static_cast<int>(n)]).completeBaseName() + ".png")
                                     .toStdString();
        dumpCrop(it.image, tid, core::PixelBox{48, 48, W - 96, H - 96}, *dets, name, 1600);
        printJsonLine(QJsonObject{{"case", "bsdata_image"},
                                  {"strategy", core::strategyName(s)},
                                  {"image", labels[static_cast<int>(n)]},
                                  {"tp", ev.counts.tp},
                                  {"fp", ev.counts.fp},
                                  {"fn", ev.counts.fn},
                                  {"png", QString::fromStdString(name)}});
      }
    }
    printJsonLine(QJsonObject{{"case", "bsdata"},
                              {"strategy", core::strategyName(s)},
                              {"preset", "pitting"},
                              {"images", static_cast<int>(items.size())},
                              {"tp", c.tp},
                              {"fp", c.fp},
                              {"fn", c.fn},
                              {"precision", c.precision()},
                              {"recall", c.recall()},
                              {"f1", c.f1()},
                              {"fp_inside_truth", fpInside},
                              {"fp_on_surface", fpOutside},
                              {"mpx_s", mpx / secondsSince(t0)}});
  }
  return kExitOk;
}

// ---- simulated scans: detection quality per plan region, and pixel -> 3D mapping error ----------------

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

// Distance (m) of a mapped point to where the defect truly is: a scratch's centre line (a pass sees only part
// of a long scratch, so its midpoint is not the target), a dent's or a dust particle's centre.
// One `simulated` line's counts: part, region ("all" for the part), strategy, TP / FP / FN, P / R / F.
QJsonObject countsJson(const QString& part, const QJsonValue& region, core::DetectorStrategy s,
                       const core::DetectionCounts& c) {
  return QJsonObject{
      {"case", "simulated"},  {"part", part}, {"region", region}, {"strategy", core::strategyName(s)},
      {"tp", c.tp},           {"fp", c.fp},   {"fn", c.fn},       {"precision", c.precision()},
      {"recall", c.recall()}, {"f1", c.f1()}};
}

double truthDistance(const core::PartDefect& d, const Eigen::Vector3d& p) {
  if (d.type != core::DefectType::kScratch || d.points.size() < 2) return (p - d.centre).norm();
  double best = std::numeric_limits<double>::infinity();
  for (size_t s = 1; s < d.points.size(); ++s) {
    const Eigen::Vector3d ab = d.points[s] - d.points[s - 1];
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - d.points[s - 1]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (d.points[s - 1] + t * ab)).norm());
  }
  return best;
}

struct SimOptions {
  bool quick = false;
  bool printSimulated = true;
  bool printMapping = true;
  bool diagnose = false;       ///< one line per false positive / false negative of the default strategy
  QString dumpDir;             ///< with diagnose: a PNG crop per error (and its frame) here
  QString part;                ///< only this demo part ("mirror", "mouse", "bottle"); empty = all
  std::vector<size_t> passes;  ///< only these tour indices (of the selected ones); empty = all
  /// Defect layout and camera noise. The default strategy was tuned on seed 7; other seeds are held out.
  uint64_t seed = 7;
  /// The default strategy's parameters (the dark-field preset, or a recipe's detection section).
  core::DetectorParams defaultParams =
      core::detectorPreset(core::DetectorPreset::kDarkField, core::DetectorStrategy::kDefault);
};

// One image of a pass (a long pass is cut into frames of at most kSimFrameLines lines).
constexpr int kSimFrameLines = 16384;
// Every this-many-th pass of the tour is rendered even when no defect lies near it: defect-free surface,
// where every detection is a false positive.
constexpr size_t kCleanPassStride = 50;

int simulatedScans(const SimOptions& opt) {
  const char* parts[] = {"demo:mirror", "demo:mouse", "demo:bottle"};
  const core::DetectorStrategy strategies[] = {core::DetectorStrategy::kPaper,
                                               core::DetectorStrategy::kDefault};
  std::vector<double> allExact, allPaper, allDent, allDentBox, allDentSize, allDentBoxSize;
  for (const char* part : parts) {
    if (!opt.part.isEmpty() && QString(part).mid(5) != opt.part) continue;
    const auto t0 = Clock::now();
    auto loaded = core::loadMesh(part);
    if (!loaded) return reportError(loaded.error());
    const core::Mesh& mesh = loaded->mesh;
    core::PlanParams pp;
    pp.coverageRounds = 1;
    core::JobContext job;
    auto plan = core::planScan(mesh, pp, job);
    if (!plan) return reportError(plan.error());
    core::DefectCounts counts;
    counts.scratches = 12;
    counts.dents = 8;
    counts.dust = 20;
    auto defects = core::generateRandomDefects(mesh, counts, core::DefectSizeRanges{}, opt.seed);
    if (!defects) return reportError(defects.error());
    auto caster = core::RayCaster::build(mesh);
    if (!caster) return reportError(caster.error());
    auto strobe = std::make_shared<devices::SimStrobe>();
    if (auto r = strobe->connect(); !r) return reportError(r.error());
    if (auto r = strobe->setEnabled(true); !r) return reportError(r.error());
    devices::SimLineCameraParams cp;
    cp.optics = pp.patches.optics;
    cp.limits.sensorWidthPx = cp.optics.pixels;
    cp.seed = opt.seed;
    cp.threads = kThreads;
    cp.truthPoints = false;  // scoring needs the defect ids only
    auto camera = devices::SimLineCamera::create("line camera", mesh, *defects, cp, strobe);
    if (!camera) return reportError(camera.error());
    devices::SimLineCamera& cam = **camera;

    // Passes to render: those whose scan box (generously: +-5 mm in depth, the defect's size around it) holds
    // a defect, and every kCleanPassStride-th pass.
    const std::vector<core::Patch>& patches = plan->patches;
    const core::Tour& tour = plan->tour;
    const double halfField = 0.5 * cp.optics.fieldOfViewM();
    std::vector<size_t> selected;
    for (size_t k = 0; k < tour.order.size(); ++k) {
      const core::Patch& p = patches[tour.order[k]];
      bool near = k % kCleanPassStride == 0;
      for (const core::PartDefect& d : defects->defects) {
        if (near) break;
        const Eigen::Vector3d q = p.T_part_patch.inverse() * d.boundingCentre();
        const double r = d.boundingRadius();
        near = q.x() >= -r && q.x() <= p.lengthM + r && std::abs(q.y()) <= halfField + r &&
               std::abs(q.z()) <= 5e-3;
      }
      if (near) selected.push_back(k);
    }
    if (opt.quick && selected.size() > 20) selected.resize(20);
    if (!opt.passes.empty())
      selected.erase(std::remove_if(selected.begin(), selected.end(),
                                    [&](size_t k) {
                                      return std::find(opt.passes.begin(), opt.passes.end(), k) ==
                                             opt.passes.end();
                                    }),
                     selected.end());

    std::map<std::pair<int, int>, core::DetectionCounts> byRegion;  // (strategy, region)
    std::map<int, core::DetectionCounts> total;                     // strategy
    std::map<int, int> dustDetections;
    // Diagnostics: false positives centred on a true defect (fragments, second detections) and misses whose
    // peak is less than the default strategy's minimum contrast above the frame's background.
    std::map<int, int> fpOnDefect, fnFaint;
    // The class of each matched detection against its true defect's type (scratch -> scratch, dent -> pit).
    std::map<int, int> classRight, classMatched, dentsAsScratch, scratchesAsPit;
    int truthInvisible = 0;
    std::vector<double> exactErr, paperErr;
    std::vector<core::MappedDefect> mapped;  // every matched detection, for the merge across passes
    std::vector<int> mappedTruth;            // its true defect
    std::map<core::DefectType, std::vector<double>> exactByType, boxByType;
    std::vector<double> dentSizeErr, dentBoxSizeErr;
    int exactMisses = 0;
    double mpx = 0.0;
    std::vector<double> times;
    const double speed = pp.patches.speedMps;
    const core::MatchOptions match;
    for (size_t k : selected) {
      const core::Patch& p = patches[tour.order[k]];
      if (p.lines <= 0) continue;
      devices::LineCameraConfig cfg = simPassCameraConfig(p, cp.limits);
      cfg.linesPerFrame = std::min(p.lines, kSimFrameLines);
      if (auto r = cam.configure(cfg); !r) return reportError(r.error());
      const Eigen::Isometry3d T0 = core::tourStartPose(patches, tour, k);
      cam.setPoseSource(simPassPose(T0, speed, cfg.exposureS));
      core::PassGeometry geometry{cp.optics, cfg.offsetXPx, core::constantSpeedPass(T0, speed, p.lineRateHz)};
      for (int j0 = 0; j0 < p.lines; j0 += kSimFrameLines) {
        const int n = std::min(kSimFrameLines, p.lines - j0);
        times.resize(static_cast<size_t>(n));
        for (int j = 0; j < n; ++j) times[j] = (j0 + j) / p.lineRateHz;
        auto frame = cam.renderFrameAt(times, k);
        if (!frame) return reportError(frame.error());
        const int W = frame->width, L = frame->lines;
        mpx += 1e-6 * W * L;
        core::Image image(W, L);
        for (int y = 0; y < L; ++y) {
          std::uint8_t* row = image.row(y);
          const uint16_t* src = frame->data.data() + static_cast<size_t>(y) * W;
          for (int x = 0; x < W; ++x) row[x] = static_cast<std::uint8_t>(std::min<uint16_t>(255, src[x]));
        }
        // Truth: one mask region per scratch or dent the frame sees with at least the detector's minimum
        // area; dust is no defect (a detection on it is a false positive); slivers below the minimum area
        // are "don't care" (a detection centred on one is neither counted nor missed).
        struct Box {
          int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;
          long long n = 0;
        };
        std::map<int, Box> boxes;
        for (int y = 0; y < L; ++y)
          for (int x = 0; x < W; ++x) {
            const int id = frame->truthDefectId[static_cast<size_t>(y) * W + x];
            if (id < 0) continue;
            Box& b = boxes[id];
            b.x0 = std::min(b.x0, x);
            b.y0 = std::min(b.y0, y);
            b.x1 = std::max(b.x1, x);
            b.y1 = std::max(b.y1, y);
            ++b.n;
          }
        const double minArea =
            core::detectorPreset(core::DetectorPreset::kDarkField, core::DetectorStrategy::kDefault)
                .minAreaPx;
        double bgSum = 0.0;
        long long bgN = 0;
        for (size_t i = 0; i < frame->data.size(); i += 7)
          if (frame->truthDefectId[i] < 0) {
            bgSum += std::min<uint16_t>(255, frame->data[i]);
            ++bgN;
          }
        const double background = bgN ? bgSum / bgN : 0.0;
        std::vector<int> regionPeak;
        core::GroundTruth truth;
        truth.width = W;
        truth.height = L;
        std::vector<int> regionDefect;
        const double minContrast =
            core::detectorPreset(core::DetectorPreset::kDarkField, core::DetectorStrategy::kDefault)
                .minContrast;
        int invisible = 0;
        for (const auto& [id, b] : boxes) {
          const core::PartDefect& d = defects->defects[id];
          if (d.type == core::DefectType::kDust || static_cast<double>(b.n) < minArea) continue;
          // A defect the light does not reach in this frame (outside the lit line, or a face turned away:
          // n.l ~ 0) scatters nothing into the lens: its pixels are no brighter than the surface around
          // them, and no detector can find it here (another pass sees it lit). Such regions are "don't
          // care" like slivers: the brightest of its pixels must rise minContrast above the mean of the
          // defect-free pixels within 16 px of its box.
          {
            double sum = 0.0;
            long long cnt = 0;
            int pk = 0;
            for (int y = std::max(0, b.y0 - 16); y <= std::min(L - 1, b.y1 + 16); ++y)
              for (int x = std::max(0, b.x0 - 16); x <= std::min(W - 1, b.x1 + 16); ++x) {
                const int tid = frame->truthDefectId[static_cast<size_t>(y) * W + x];
                if (tid == id) pk = std::max(pk, int(image.row(y)[x]));
                if (tid >= 0) continue;
                sum += image.row(y)[x];
                ++cnt;
              }
            const double localBg = cnt ? sum / cnt : background;
            if (pk < localBg + minContrast) {
              ++invisible;
              continue;
            }
          }
          core::Image mask(b.x1 - b.x0 + 1, b.y1 - b.y0 + 1);
          int peak = 0;
          for (int y = b.y0; y <= b.y1; ++y) {
            std::uint8_t* mrow = mask.row(y - b.y0);
            for (int x = b.x0; x <= b.x1; ++x) {
              const bool in = frame->truthDefectId[static_cast<size_t>(y) * W + x] == id;
              mrow[x - b.x0] = in ? 255 : 0;
              if (in) peak = std::max(peak, int(image.row(y)[x]));
            }
          }
          regionPeak.push_back(peak);
          truth.regions.push_back(
              core::TruthRegion::fromMask(std::move(mask), b.x0, b.y0, core::defectTypeName(d.type)));
          regionDefect.push_back(id);
        }
        truthInvisible += invisible;
        auto idAt = [&](const core::Detection& det) {
          const int cx = std::clamp(det.box.x + det.box.width / 2, 0, W - 1);
          const int cy = std::clamp(det.box.y + det.box.height / 2, 0, L - 1);
          return frame->truthDefectId[static_cast<size_t>(cy) * W + cx];
        };
        for (auto s : strategies) {
          auto dets = core::detectDefects(image.view(),
                                          s == core::DetectorStrategy::kDefault
                                              ? opt.defaultParams
                                              : core::detectorPreset(core::DetectorPreset::kDarkField, s));
          if (!dets) return reportError(dets.error());
          std::vector<core::Detection> kept;
          for (const core::Detection& det : *dets) {
            const int id = idAt(det);
            const bool dontCare =
                id >= 0 && defects->defects[id].type != core::DefectType::kDust &&
                std::find(regionDefect.begin(), regionDefect.end(), id) == regionDefect.end();
            if (dontCare) continue;
            if (id >= 0 && defects->defects[id].type == core::DefectType::kDust) ++dustDetections[int(s)];
            kept.push_back(det);
          }
          const core::ImageEvaluation ev = core::evaluateImage(kept, truth, match);
          for (size_t i = 0; i < kept.size(); ++i) {
            const int id = idAt(kept[i]);
            if (ev.truthOfDetection[i] < 0 && id >= 0 &&
                std::find(regionDefect.begin(), regionDefect.end(), id) != regionDefect.end())
              ++fpOnDefect[int(s)];
            if (ev.truthOfDetection[i] < 0) continue;
            const core::DefectType t = defects->defects[regionDefect[ev.truthOfDetection[i]]].type;
            const core::DefectClass c = kept[i].defectClass;
            ++classMatched[int(s)];
            if ((t == core::DefectType::kScratch && c == core::DefectClass::kScratch) ||
                (t == core::DefectType::kDent && c == core::DefectClass::kPit))
              ++classRight[int(s)];
            if (t == core::DefectType::kDent && c == core::DefectClass::kScratch) ++dentsAsScratch[int(s)];
            if (t == core::DefectType::kScratch && c == core::DefectClass::kPit) ++scratchesAsPit[int(s)];
          }
          for (size_t r = 0; r < truth.regions.size(); ++r)
            if (ev.detectionOfTruth[r] < 0 && regionPeak[r] < background + 12.0) ++fnFaint[int(s)];
          auto dumpName = [&](const char* kind, const core::PixelBox& b) {
            if (opt.dumpDir.isEmpty()) return QString();
            return QString("%1/%2_%3_p%4_f%5_%6_%7_%8.png")
                .arg(opt.dumpDir, QString(part).mid(5), kind)
                .arg(k)
                .arg(j0)
                .arg(core::strategyName(s))
                .arg(b.x)
                .arg(b.y);
          };
          if (opt.diagnose) {
            for (size_t i = 0; i < kept.size(); ++i) {
              if (ev.truthOfDetection[i] >= 0) continue;
              const core::Detection& det = kept[i];
              const int id = idAt(det);
              // Which truth region the box overlaps, if any (a second fragment or a split detection).
              int overlapped = -1;
              for (size_t r = 0; r < truth.regions.size(); ++r)
                if (core::boxIou(det.box, truth.regions[r].box) > 0.0) overlapped = regionDefect[r];
              printJsonLine(QJsonObject{
                  {"case", "diag"},
                  {"strategy", core::strategyName(s)},
                  {"part", part},
                  {"pass", static_cast<int>(k)},
                  {"kind", "fp"},
                  {"centre_id", id},
                  {"centre_type", id >= 0 ? core::defectTypeName(defects->defects[id].type) : "none"},
                  {"overlaps_defect", overlapped},
                  {"class", core::defectClassName(det.defectClass)},
                  {"x", det.box.x},
                  {"y", det.box.y},
                  {"w", det.box.width},
                  {"h", det.box.height},
                  {"area", det.areaPx},
                  {"contrast", det.contrast},
                  {"elongation", det.elongation},
                  {"solidity", det.solidity},
                  {"edge_sharpness", det.edgeSharpness},
                  {"peak_ratio", det.peakRatio},
                  {"peak_ratio_across", det.peakRatioAcross},
                  {"mean", det.meanIntensity},
                  {"max", det.maxIntensity},
                  {"png", dumpName("fp", det.box)}});
              if (!opt.dumpDir.isEmpty())
                dumpCrop(image, frame->truthDefectId, det.box, kept, dumpName("fp", det.box).toStdString());
            }
            for (size_t i = 0; i < kept.size(); ++i) {
              if (ev.truthOfDetection[i] < 0) continue;
              const core::Detection& det = kept[i];
              printJsonLine(QJsonObject{{"case", "diag"},
                                        {"strategy", core::strategyName(s)},
                                        {"part", part},
                                        {"pass", static_cast<int>(k)},
                                        {"kind", "tp"},
                                        {"type", truth.regions[ev.truthOfDetection[i]].label.c_str()},
                                        {"id", regionDefect[static_cast<size_t>(ev.truthOfDetection[i])]},
                                        {"x", det.box.x},
                                        {"y", det.box.y},
                                        {"w", det.box.width},
                                        {"h", det.box.height},
                                        {"area", det.areaPx},
                                        {"contrast", det.contrast},
                                        {"elongation", det.elongation},
                                        {"edge_sharpness", det.edgeSharpness},
                                        {"peak_ratio", det.peakRatio}});
            }
            for (size_t r = 0; r < truth.regions.size(); ++r) {
              if (ev.detectionOfTruth[r] >= 0) continue;
              const core::BoxF& b = truth.regions[r].box;
              int overlapping = 0;
              const core::PixelBox tb{int(b.x0), int(b.y0), int(b.x1 - b.x0), int(b.y1 - b.y0)};
              for (const core::Detection& det : kept)
                if (core::boxIou(det.box, b) > 0.0) ++overlapping;
              printJsonLine(QJsonObject{{"case", "diag"},
                                        {"strategy", core::strategyName(s)},
                                        {"part", part},
                                        {"pass", static_cast<int>(k)},
                                        {"kind", "fn"},
                                        {"id", regionDefect[r]},
                                        {"type", truth.regions[r].label.c_str()},
                                        {"x", b.x0},
                                        {"y", b.y0},
                                        {"w", b.x1 - b.x0},
                                        {"h", b.y1 - b.y0},
                                        {"peak_above_bg", regionPeak[r] - background},
                                        {"dets_overlapping", overlapping},
                                        {"png", dumpName("fn", tb)}});
              if (!opt.dumpDir.isEmpty())
                dumpCrop(image, frame->truthDefectId, tb, kept, dumpName("fn", tb).toStdString());
            }
            // The whole frame of a pass with an error, for the context the crops cut off, and the frame
            // as the camera gave it (to run `specscan-cli detect` on).
            if (!opt.dumpDir.isEmpty() && (ev.counts.fp > 0 || ev.counts.fn > 0)) {
              dumpCrop(image, frame->truthDefectId, core::PixelBox{0, 0, W, L}, kept,
                       dumpName("frame", core::PixelBox{}).toStdString(), 1024);
              (void)core::saveImage(image.view(), dumpName("raw", core::PixelBox{}).toStdString());
            }
          }
          byRegion[{int(s), p.region}] += ev.counts;
          total[int(s)] += ev.counts;
          if (s != core::DetectorStrategy::kDefault) continue;
          // The product's mapping (mapDetection) on this frame's lines, beside the box's centre and eq. 18.
          core::PassGeometry frameGeometry = geometry;
          frameGeometry.T_part_camera = [&geometry, j0](double line) {
            return geometry.T_part_camera(j0 + line);
          };
          for (size_t i = 0; i < kept.size(); ++i) {
            const int r = ev.truthOfDetection[i];
            if (r < 0) continue;
            const core::PartDefect& d = defects->defects[regionDefect[r]];
            core::Detection byBox = kept[i];
            byBox.circleRadiusPx = 0.0;
            auto exact = core::mapDetection(frameGeometry, *caster, mesh, kept[i], static_cast<int>(k), 0);
            auto box = core::mapDetection(frameGeometry, *caster, mesh, byBox, static_cast<int>(k), 0);
            if (exact && box) {
              exactErr.push_back(truthDistance(d, exact->position));
              mapped.push_back(*exact);
              mapped.back().detections = {static_cast<int>(mapped.size()) - 1};
              mappedTruth.push_back(regionDefect[r]);
              exactByType[d.type].push_back(exactErr.back());
              boxByType[d.type].push_back(truthDistance(d, box->position));
              if (d.type == core::DefectType::kDent) {
                dentSizeErr.push_back(std::abs(exact->sizeM - 2.0 * d.radius));
                dentBoxSizeErr.push_back(std::abs(box->sizeM - 2.0 * d.radius));
              }
            } else
              ++exactMisses;
            // Box centre in continuous pixel coordinates -> the mapping's pixel index coordinates.
            const double col = kept[i].box.x + 0.5 * kept[i].box.width - 0.5;
            const double line = j0 + kept[i].box.y + 0.5 * kept[i].box.height - 0.5;
            paperErr.push_back(truthDistance(d, core::mapPixelPaper(geometry, col, line)));
          }
        }
        cam.recycleFrame(std::move(*frame));
      }
    }
    const double seconds = secondsSince(t0);
    if (opt.printSimulated) {
      for (auto s : strategies) {
        for (const auto& [key, c] : byRegion) {
          if (key.first != int(s) || c.tp + c.fp + c.fn == 0) continue;
          printJsonLine(countsJson(part, key.second, s, c));
        }
        const core::DetectionCounts& c = total[int(s)];
        QJsonObject all = countsJson(part, "all", s, c);
        const QJsonObject extra{
            {"dust_detections", dustDetections[int(s)]},
            {"fp_on_defect", fpOnDefect[int(s)]},
            {"class_agreement",
             classMatched[int(s)] > 0 ? double(classRight[int(s)]) / classMatched[int(s)] : 0.0},
            {"dents_as_scratch", dentsAsScratch[int(s)]},
            {"scratches_as_pit", scratchesAsPit[int(s)]},
            {"fn_faint", fnFaint[int(s)]},
            {"truth_unlit", truthInvisible},
            {"defects", static_cast<int>(defects->size())},
            {"seed", static_cast<qint64>(opt.seed)},
            {"passes_rendered", static_cast<int>(selected.size())},
            {"passes", static_cast<int>(tour.order.size())},
            {"megapixels", mpx},
            {"seconds", seconds}};
        for (auto it = extra.begin(); it != extra.end(); ++it) all.insert(it.key(), it.value());
        printJsonLine(all);
      }
    }
    // The run's merge across passes (ScanRun's distance): a true defect should be one merged defect. Beside
    // it, the merge by positions alone (the axes' ends set to the positions), as before scratches merged
    // by their axes.
    struct MergeStats {
      int seen = 0, merged = 0, split = 0, splitScratches = 0, joined = 0;
    };
    auto mergeStats = [&](const std::vector<core::MappedDefect>& in, bool diagnose) {
      const auto merged = core::mergeDefects(in, 0.002);
      MergeStats st;
      st.merged = static_cast<int>(merged.size());
      std::map<int, std::set<size_t>> groupsOfTruth;
      for (size_t g = 0; g < merged.size(); ++g) {
        std::set<int> truths;
        for (int i : merged[g].detections) {
          truths.insert(mappedTruth[static_cast<size_t>(i)]);
          groupsOfTruth[mappedTruth[static_cast<size_t>(i)]].insert(g);
        }
        if (truths.size() < 2) continue;
        ++st.joined;
        if (!diagnose) continue;
        QJsonArray ids, types;
        for (int id : truths) {
          ids.append(id);
          types.append(core::defectTypeName(defects->defects[static_cast<size_t>(id)].type));
        }
        printJsonLine(QJsonObject{{"case", "diag"},
                                  {"part", part},
                                  {"kind", "joined"},
                                  {"ids", ids},
                                  {"types", types},
                                  {"detections", static_cast<int>(merged[g].detections.size())}});
      }
      st.seen = static_cast<int>(groupsOfTruth.size());
      for (const auto& [id, groups] : groupsOfTruth) {
        if (groups.size() < 2) continue;
        const core::PartDefect& d = defects->defects[static_cast<size_t>(id)];
        ++st.split;
        if (d.type == core::DefectType::kScratch) ++st.splitScratches;
        if (!diagnose) continue;
        QJsonArray sizes;
        for (size_t g : groups) sizes.append(static_cast<int>(merged[g].detections.size()));
        printJsonLine(QJsonObject{{"case", "diag"},
                                  {"part", part},
                                  {"kind", "split"},
                                  {"id", id},
                                  {"type", core::defectTypeName(d.type)},
                                  {"length_mm", d.length() * 1e3},
                                  {"detections_per_piece", sizes}});
      }
      return st;
    };
    const MergeStats byAxes = mergeStats(mapped, opt.diagnose);
    std::vector<core::MappedDefect> pointsOnly = mapped;
    for (auto& m : pointsOnly) m.endA = m.endB = m.position;
    const MergeStats byPositions = mergeStats(pointsOnly, false);
    if (opt.printMapping) {
      printJsonLine(
          QJsonObject{{"case", "mapping"},
                      {"true_defects_seen", byAxes.seen},
                      {"merged_defects", byAxes.merged},
                      {"split_defects", byAxes.split},
                      {"split_scratches", byAxes.splitScratches},
                      {"joined_defects", byAxes.joined},
                      {"merged_defects_by_position", byPositions.merged},
                      {"split_defects_by_position", byPositions.split},
                      {"joined_defects_by_position", byPositions.joined},
                      {"part", part},
                      {"strategy", "default"},
                      {"detections", static_cast<int>(paperErr.size())},
                      {"exact_misses", exactMisses},
                      {"median_error_mm", median(exactErr) * 1e3},
                      {"p90_error_mm", percentile(exactErr, 0.9) * 1e3},
                      {"paper_median_error_mm", median(paperErr) * 1e3},
                      {"paper_p90_error_mm", percentile(paperErr, 0.9) * 1e3},
                      {"scratches", static_cast<int>(exactByType[core::DefectType::kScratch].size())},
                      {"scratch_median_error_mm", median(exactByType[core::DefectType::kScratch]) * 1e3},
                      {"dents", static_cast<int>(exactByType[core::DefectType::kDent].size())},
                      {"dent_median_error_mm", median(exactByType[core::DefectType::kDent]) * 1e3},
                      {"dent_p90_error_mm", percentile(exactByType[core::DefectType::kDent], 0.9) * 1e3},
                      {"dent_box_centre_median_error_mm", median(boxByType[core::DefectType::kDent]) * 1e3},
                      {"dent_size_median_error_mm", median(dentSizeErr) * 1e3},
                      {"dent_box_size_median_error_mm", median(dentBoxSizeErr) * 1e3},
                      {"truth", "scratch centre line, dent centre"},
                      {"seed", static_cast<qint64>(opt.seed)}});
    }
    allExact.insert(allExact.end(), exactErr.begin(), exactErr.end());
    allPaper.insert(allPaper.end(), paperErr.begin(), paperErr.end());
    const std::vector<double>& dents = exactByType[core::DefectType::kDent];
    allDent.insert(allDent.end(), dents.begin(), dents.end());
    const std::vector<double>& dentBoxes = boxByType[core::DefectType::kDent];
    allDentBox.insert(allDentBox.end(), dentBoxes.begin(), dentBoxes.end());
    allDentSize.insert(allDentSize.end(), dentSizeErr.begin(), dentSizeErr.end());
    allDentBoxSize.insert(allDentBoxSize.end(), dentBoxSizeErr.begin(), dentBoxSizeErr.end());
    if (opt.quick) break;
  }
  if (opt.printMapping)
    printJsonLine(QJsonObject{{"case", "mapping"},
                              {"part", "all"},
                              {"strategy", "default"},
                              {"detections", static_cast<int>(allPaper.size())},
                              {"median_error_mm", median(allExact) * 1e3},
                              {"paper_median_error_mm", median(allPaper) * 1e3},
                              {"dents", static_cast<int>(allDent.size())},
                              {"dent_median_error_mm", median(allDent) * 1e3},
                              {"dent_box_centre_median_error_mm", median(allDentBox) * 1e3},
                              {"dent_size_median_error_mm", median(allDentSize) * 1e3},
                              {"dent_box_size_median_error_mm", median(allDentBoxSize) * 1e3}});
  return kExitOk;
}

}  // namespace

int runDetectionBench(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Detection benchmarks, one JSON object per line: throughput (streaming detector vs the paper's bare "
      "OpenCV pipeline on 2048-px Mono8 frames), simulated (precision/recall/F of both strategies per plan "
      "region on simulated scans of the demo parts), mapping (pixel -> 3D error on those scans) and bsdata "
      "(precision/recall/F of both strategies on BSData pitting).");
  parser.addHelpOption();
  parser.addOption({"json", "JSON lines (the only output format; accepted for symmetry)."});
  parser.addOption({"case", "Run only this case: throughput, simulated, bsdata or mapping.", "NAME"});
  parser.addOption({"frames", "Throughput: frames to stream (default 6).", "N"});
  parser.addOption({"frame-height", "Throughput: lines per frame (default 16384).", "N"});
  parser.addOption(
      {"quick", "Throughput: 2 frames of 8192 lines; simulated / mapping: one part, 20 passes."});
  parser.addOption({"diagnose", "Simulated: also one line per false positive / negative of each strategy."});
  parser.addOption({"dump",
                    "Simulated, with --diagnose: a PNG crop per false positive / negative in DIR and the "
                    "whole frame of each pass with one (also as the camera gave it); bsdata: each image "
                    "with its truth and detections.",
                    "DIR"});
  parser.addOption({"bsdata", "Folder of BSData pitting (label/ and data/).", "DIR"});
  parser.addOption({"recipe",
                    "Simulated / mapping: the default strategy's parameters from this recipe's detection "
                    "section instead of the dark-field preset (to measure a changed recipe).",
                    "FILE"});
  parser.addOption({"part", "Simulated / mapping: only this demo part (mirror, mouse or bottle).", "NAME"});
  parser.addOption({"passes",
                    "Simulated / mapping: only these tour indices (comma-separated), to reproduce one "
                    "diagnosed error quickly.",
                    "LIST"});
  parser.addOption({"seed",
                    "Simulated / mapping: seed of the random defects and the camera noise (default 7, the "
                    "seed the default strategy was tuned on; others are held out).",
                    "N"});
  if (!parser.parse(QStringList{"specscan-cli bench detection"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  int frames = parser.isSet("quick") ? 2 : 6;
  int height = parser.isSet("quick") ? 8192 : 16384;
  if (parser.isSet("frames")) {
    bool ok = false;
    frames = parser.value("frames").toInt(&ok);
    if (!ok || frames < 1 || frames > 1000) return reportUsageError("--frames must be in [1, 1000]");
  }
  if (parser.isSet("frame-height")) {
    bool ok = false;
    height = parser.value("frame-height").toInt(&ok);
    if (!ok || height < 512 || height > 1 << 20)
      return reportUsageError("--frame-height must be in [512, 1048576]");
  }
  const QString only = parser.value("case");
  if (!only.isEmpty() && only != "throughput" && only != "bsdata" && only != "simulated" && only != "mapping")
    return reportUsageError("--case must be throughput, simulated, bsdata or mapping");
  if (only.isEmpty() || only == "throughput") {
    if (int rc = throughput(frames, height); rc != kExitOk) return rc;
  }
  if (only.isEmpty() || only == "simulated" || only == "mapping") {
    // One set of rendered scans serves both cases.
    SimOptions so;
    so.quick = parser.isSet("quick");
    so.diagnose = parser.isSet("diagnose");
    so.dumpDir = parser.value("dump");
    so.part = parser.value("part");
    if (!so.part.isEmpty() && so.part != "mirror" && so.part != "mouse" && so.part != "bottle")
      return reportUsageError("--part must be mirror, mouse or bottle");
    if (parser.isSet("passes")) {
      for (const QString& t : parser.value("passes").split(',', Qt::SkipEmptyParts)) {
        bool ok = false;
        const int k = t.trimmed().toInt(&ok);
        if (!ok || k < 0) return reportUsageError("--passes: '" + t + "' is not a tour index >= 0");
        so.passes.push_back(static_cast<size_t>(k));
      }
    }
    if (parser.isSet("seed")) {
      bool ok = false;
      const qlonglong seed = parser.value("seed").toLongLong(&ok);
      if (!ok || seed < 0) return reportUsageError("--seed must be an integer >= 0");
      so.seed = static_cast<uint64_t>(seed);
    }
    if (parser.isSet("recipe")) {
      auto r = core::loadRecipe(parser.value("recipe").toStdString());
      if (!r) return reportError(r.error());
      if (r->recipe.detection.strategy != core::DetectorStrategy::kDefault)
        return reportUsageError(
            "--recipe: its detection strategy must be 'default' (the paper's runs beside it)");
      so.defaultParams = r->recipe.detection;
    }
    if (!so.dumpDir.isEmpty() && !QDir().mkpath(so.dumpDir))
      return reportUsageError("--dump: cannot create the folder " + so.dumpDir);
    so.printSimulated = only.isEmpty() || only == "simulated";
    so.printMapping = only.isEmpty() || only == "mapping";
    if (int rc = simulatedScans(so); rc != kExitOk) return rc;
  }
  if (only.isEmpty() || only == "bsdata") {
    if (int rc = bsdata(parser); rc != kExitOk) return rc;
  }
  return kExitOk;
}

}  // namespace specscan::app
