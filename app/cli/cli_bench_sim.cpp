#include "app/cli/cli_bench_sim.h"

#include <QCommandLineParser>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/cli_common.h"
#include "core/common/job_context.h"
#include "core/mesh/mesh_loader.h"
#include "core/planning/scan_plan.h"
#include "core/simulation/part_defects.h"
#include "devices/run/scan_run.h"
#include "devices/sim/sim_line_camera.h"
#include "devices/sim/sim_strobe.h"

namespace specscan::app {
namespace {

using Clock = std::chrono::steady_clock;

// Frames are rendered in chunks of this many lines (a pass can be longer than the camera's frame limit) and
// handed back to the camera for reuse.
constexpr int kChunkLines = 4096;
// Above this many megapixels a part renders every s-th pass only (s fixed by the plan, not by timing, so the
// subset is deterministic) and scales the time by pixels: rendering cost is linear in lines x pixels.
constexpr double kMaxRenderedMpx = 300.0;
constexpr uint64_t kSeed = 1;

struct SimCase {
  const char* part;
};

int runCase(const std::string& part, bool quick, const std::string& truthMode) {
  const auto tLoad = Clock::now();
  auto loaded = core::loadMesh(part);
  if (!loaded) return reportError(loaded.error());
  core::PlanParams params;
  params.coverageRounds = 1;
  core::JobContext job;
  auto plan = core::planScan(loaded->mesh, params, job);
  if (!plan) return reportError(plan.error());
  const double planS = secondsSince(tLoad);
  auto defects =
      core::generateRandomDefects(loaded->mesh, core::DefectCounts{}, core::DefectSizeRanges{}, kSeed);
  if (!defects) return reportError(defects.error());

  auto strobe = std::make_shared<devices::SimStrobe>();
  if (auto r = strobe->connect(); !r) return reportError(r.error());
  if (auto r = strobe->setEnabled(true); !r) return reportError(r.error());
  devices::SimLineCameraParams cp;
  cp.optics = params.patches.optics;
  cp.limits.sensorWidthPx = cp.optics.pixels;
  cp.seed = kSeed;
  cp.threads = 2;
  cp.groundTruth = truthMode != "none";
  cp.truthPoints = truthMode == "full";
  auto camera = devices::SimLineCamera::create("line camera", loaded->mesh, *defects, cp, strobe);
  if (!camera) return reportError(camera.error());
  devices::SimLineCamera& cam = **camera;

  const std::vector<core::Patch>& patches = plan->patches;
  const core::Tour& tour = plan->tour;
  const size_t passes = tour.order.size();
  double totalMpx = 0.0;
  long long totalLines = 0;
  double passTimeS = 0.0;
  for (int idx : tour.order) {
    totalMpx += 1e-6 * patches[idx].lines * simPassCameraConfig(patches[idx], cp.limits).widthPx;
    totalLines += patches[idx].lines;
    passTimeS += patches[idx].lines / patches[idx].lineRateHz;
  }
  // Deterministic subset: every stride-th pass of the tour.
  size_t stride = 1;
  if (quick)
    stride = std::max<size_t>(1, passes / 3);
  else if (totalMpx > kMaxRenderedMpx)
    stride = static_cast<size_t>(std::ceil(totalMpx / kMaxRenderedMpx));

  const double speed = params.patches.speedMps;
  size_t rendered = 0;
  double renderedMpx = 0.0, renderS = 0.0;
  long long truthPixels = 0;
  uint64_t frameId = 0;
  std::vector<double> times;
  for (size_t k = 0; k < passes; k += stride) {
    if (quick && rendered == 3) break;
    const core::Patch& p = patches[tour.order[k]];
    if (p.lines <= 0 || p.roiWidthPx <= 0) continue;
    devices::LineCameraConfig cfg = simPassCameraConfig(p, cp.limits);
    cfg.linesPerFrame = std::min(kChunkLines, p.lines);
    if (auto r = cam.configure(cfg); !r)
      return reportError(core::Error(r.error()).withContext("pass " + std::to_string(k) + " of " + part));
    cam.setPoseSource(simPassPose(core::tourStartPose(patches, tour, k), speed, cfg.exposureS));
    // Timed: rendering only (pose set-up and truth counting are outside the simulated camera).
    for (int j0 = 0; j0 < p.lines; j0 += kChunkLines) {
      const int n = std::min(kChunkLines, p.lines - j0);
      times.resize(static_cast<size_t>(n));
      for (int j = 0; j < n; ++j) times[j] = (j0 + j) / p.lineRateHz;
      const auto t0 = Clock::now();
      auto frame = cam.renderFrameAt(times, frameId++);
      renderS += secondsSince(t0);
      if (!frame) return reportError(frame.error());
      for (int32_t id : frame->truthDefectId) truthPixels += id >= 0;
      cam.recycleFrame(std::move(*frame));
    }
    ++rendered;
    renderedMpx += 1e-6 * p.lines * cfg.widthPx;
  }
  const bool scaled = rendered < passes;
  const double simulatedS = renderedMpx > 0.0 ? renderS * totalMpx / renderedMpx : 0.0;

  QJsonObject o;
  o["case"] = "sim";
  o["part"] = QString::fromStdString(part);
  o["patches"] = static_cast<double>(patches.size());
  o["lines"] = static_cast<double>(totalLines);
  o["megapixels"] = totalMpx;
  o["cycle_time_s"] = plan->stats.scanTimeS;
  o["pass_time_s"] = passTimeS;  // the camera's acquisition time alone (lines / line rate)
  o["simulated_s"] = simulatedS;
  o["speedup"] = simulatedS > 0.0 ? plan->stats.scanTimeS / simulatedS : 0.0;
  o["passes_rendered"] = static_cast<double>(rendered);
  o["megapixels_rendered"] = renderedMpx;
  o["rendered_s"] = renderS;
  o["scaled"] = scaled;  // simulated_s = rendered_s x megapixels / megapixels_rendered
  o["mpx_s"] = renderS > 0.0 ? renderedMpx / renderS : 0.0;
  o["threads"] = cp.threads;
  o["truth"] = QString::fromStdString(truthMode);
  o["defects"] = static_cast<double>(defects->size());
  o["truth_defect_pixels"] = static_cast<double>(truthPixels);
  o["plan_s"] = planS;
  printJsonLine(o);
  return kExitOk;
}

}  // namespace

devices::LineCameraConfig simPassCameraConfig(const core::Patch& p, const devices::LineCameraLimits& lim) {
  // The scan run's camera set-up with a 100 us exposure cap; callers choose their own frame length.
  return devices::passCameraConfig(p, lim, 100.0e-6);
}

devices::SimLineCamera::PoseFn simPassPose(const Eigen::Isometry3d& T_part_cameraStart, double speedMps,
                                           double exposureS) {
  return [T_part_cameraStart, speedMps, exposureS](double t) {
    Eigen::Isometry3d T = T_part_cameraStart;
    T.translation() += T_part_cameraStart.linear().col(0) * (speedMps * (t - 0.5 * exposureS));
    return T;
  };
}

int runSimBench(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Simulated scans of the demo parts (plan, random defects, every pass rendered with the simulated line "
      "camera) against the real cycle time; one JSON object per line.");
  parser.addHelpOption();
  parser.addOption({"json", "JSON lines (the only output format; accepted for symmetry)."});
  parser.addOption({"quick", "One part, three passes (scaled to the whole tour)."});
  parser.addOption({"truth",
                    "Ground truth the camera renders: full (defect ids and points, the default), "
                    "ids or none.",
                    "mode", "full"});
  if (!parser.parse(QStringList{"specscan-cli bench sim"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  if (!parser.positionalArguments().isEmpty()) return reportUsageError("bench sim takes no arguments");
  const std::string truth = parser.value("truth").toStdString();
  if (truth != "full" && truth != "ids" && truth != "none")
    return reportUsageError("--truth must be full, ids or none");
  const bool quick = parser.isSet("quick");
  const char* parts[] = {"demo:mirror", "demo:mouse", "demo:bottle"};
  for (const char* part : parts) {
    if (int rc = runCase(part, quick, truth); rc != kExitOk) return rc;
    if (quick) break;
  }
  return kExitOk;
}

}  // namespace specscan::app
