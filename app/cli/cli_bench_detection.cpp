#include "app/cli/cli_bench_detection.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "app/cli/cli_common.h"
#include "core/common/paths.h"
#include "core/inspection/defect_detector.h"
#include "core/inspection/evaluation.h"
#include "core/inspection/ground_truth.h"
#include "core/inspection/image.h"
#include "core/inspection/streaming_detector.h"

namespace specscan::app {
namespace {

using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

void emitLine(const QJsonObject& o) {
  std::printf("%s\n", QJsonDocument(o).toJson(QJsonDocument::Compact).constData());
  std::fflush(stdout);
}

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
    run.worstLatency = std::max(run.worstLatency, since(tLast));
    run.detections = static_cast<int>(dets->size());
  }
  run.seconds = since(t0);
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
  const double baseline = since(t0);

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
  emitLine(QJsonObject{{"case", "throughput"},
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
    const auto t0 = Clock::now();
    for (const auto& it : items) {
      auto dets = core::detectDefects(it.image.view(), params);
      if (!dets) return reportError(dets.error());
      c += core::evaluateImage(*dets, it.truth).counts;
    }
    emitLine(QJsonObject{{"case", "bsdata"},
                         {"strategy", core::strategyName(s)},
                         {"preset", "pitting"},
                         {"images", static_cast<int>(items.size())},
                         {"tp", c.tp},
                         {"fp", c.fp},
                         {"fn", c.fn},
                         {"precision", c.precision()},
                         {"recall", c.recall()},
                         {"f1", c.f1()},
                         {"mpx_s", mpx / since(t0)}});
  }
  return kExitOk;
}

}  // namespace

int runDetectionBench(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Detection benchmarks, one JSON object per line: throughput (streaming detector vs the paper's bare "
      "OpenCV "
      "pipeline on 2048-px Mono8 frames) and bsdata (precision/recall/F of both strategies on BSData "
      "pitting).");
  parser.addHelpOption();
  parser.addOption({"json", "JSON lines (the only output format; accepted for symmetry)."});
  parser.addOption({"case", "Run only this case: throughput or bsdata.", "NAME"});
  parser.addOption({"frames", "Throughput: frames to stream (default 6).", "N"});
  parser.addOption({"frame-height", "Throughput: lines per frame (default 16384).", "N"});
  parser.addOption({"quick", "Throughput: 2 frames of 8192 lines."});
  parser.addOption({"bsdata", "Folder of BSData pitting (label/ and data/).", "DIR"});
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
  if (!only.isEmpty() && only != "throughput" && only != "bsdata")
    return reportUsageError("--case must be throughput or bsdata (simulated and mapping need the simulator)");
  if (only.isEmpty() || only == "throughput") {
    if (int rc = throughput(frames, height); rc != kExitOk) return rc;
  }
  if (only.isEmpty() || only == "bsdata") {
    if (int rc = bsdata(parser); rc != kExitOk) return rc;
  }
  return kExitOk;
}

}  // namespace specscan::app
