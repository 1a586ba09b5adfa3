#include "devices/run/scan_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "core/planning/plan_export.h"
#include "core/planning/tour_planner.h"

namespace specscan::devices {
namespace {

double wallNow() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Lines per camera frame: frames stream to the detector while the pass runs (GigE cameras deliver ~1k-line
// frames); the pass image is assembled from them.
constexpr int kFrameLines = 1024;

// A move the robot refuses before moving (no inverse kinematics, a joint jump or singularity on the line):
// a problem of this pass's path, not a device fault; the patch is failed and the run goes on.
bool isRefusedPath(const core::Error& e) {
  return e.code == core::ErrorCode::kInvalidArgument || e.code == core::ErrorCode::kNotFound;
}

bool isSafetyStop(SafetyMode m) {
  return m == SafetyMode::kProtectiveStop || m == SafetyMode::kSafeguardStop ||
         m == SafetyMode::kAutomaticModeSafeguardStop || m == SafetyMode::kSystemThreePositionEnablingStop;
}

// Binary PGM (P5): 8-bit for Mono8, 16-bit big-endian for Mono12 (maxval 4095). Written in one pass into a
// buffer of the final size.
std::vector<uint8_t> encodePgm(const std::vector<uint16_t>& px, int width, int lines, LinePixelFormat f) {
  const int maxv = linePixelFormatMax(f);
  const std::string header =
      "P5\n" + std::to_string(width) + " " + std::to_string(lines) + "\n" + std::to_string(maxv) + "\n";
  const size_t bpp = maxv > 255 ? 2 : 1;
  const size_t n = std::min(px.size(), static_cast<size_t>(width) * static_cast<size_t>(lines));
  std::vector<uint8_t> out(header.size() + n * bpp);
  std::memcpy(out.data(), header.data(), header.size());
  uint8_t* o = out.data() + header.size();
  if (bpp == 2) {
    for (size_t i = 0; i < n; ++i) {
      o[2 * i] = static_cast<uint8_t>(px[i] >> 8);
      o[2 * i + 1] = static_cast<uint8_t>(px[i] & 0xff);
    }
  } else {
    for (size_t i = 0; i < n; ++i) o[i] = static_cast<uint8_t>(px[i]);
  }
  return out;
}

// Lossless PNG (OpenCV / zlib, run-length strategy: dark-field images are mostly background, and RLE
// deflates them several times faster than the default strategy at a similar size): 8-bit for Mono8, 16-bit
// for Mono12 (values 0..4095 as they are). Empty on an encoder failure (the caller falls back to PGM).
std::vector<uint8_t> encodePng(const std::vector<uint16_t>& px, int width, int lines, LinePixelFormat f,
                               int level) {
  const size_t n = static_cast<size_t>(width) * static_cast<size_t>(lines);
  if (px.size() < n || width <= 0 || lines <= 0) return {};
  cv::Mat img;
  if (linePixelFormatMax(f) > 255) {
    img = cv::Mat(lines, width, CV_16UC1, const_cast<uint16_t*>(px.data())).clone();
  } else {
    img.create(lines, width, CV_8UC1);
    uint8_t* d = img.ptr<uint8_t>();
    for (size_t i = 0; i < n; ++i) d[i] = static_cast<uint8_t>(px[i]);
  }
  std::vector<uint8_t> out;
  try {
    if (!cv::imencode(".png", img, out,
                      {cv::IMWRITE_PNG_COMPRESSION, std::clamp(level, 0, 9), cv::IMWRITE_PNG_STRATEGY,
                       cv::IMWRITE_PNG_STRATEGY_RLE}))
      return {};
  } catch (const cv::Exception&) {
    return {};
  }
  return out;
}

std::string matrixJson(const Eigen::Isometry3d& T) {
  std::ostringstream s;
  s.precision(17);
  s << "[";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) s << (r || c ? "," : "") << T.matrix()(r, c);
  s << "]";
  return s.str();
}

Eigen::Isometry3d shiftAlongX(const Eigen::Isometry3d& T, double d) {
  Eigen::Isometry3d out = T;
  out.translation() += T.linear().col(0) * d;
  return out;
}

core::DefectClass parseClass(const std::string& name) {
  for (core::DefectClass c : {core::DefectClass::kScratch, core::DefectClass::kPit, core::DefectClass::kDust})
    if (name == core::defectClassName(c)) return c;
  return core::DefectClass::kOther;
}

}  // namespace

const char* runStageName(RunStage s) {
  switch (s) {
    case RunStage::kIdle:
      return "idle";
    case RunStage::kPreflight:
      return "preflight";
    case RunStage::kLocalise:
      return "localise";
    case RunStage::kScanning:
      return "scanning";
    case RunStage::kPaused:
      return "paused";
    case RunStage::kReconnecting:
      return "reconnecting";
    case RunStage::kFinishing:
      return "finishing";
    case RunStage::kCompleted:
      return "completed";
    case RunStage::kAborted:
      return "aborted";
    case RunStage::kFailed:
      return "failed";
  }
  return "unknown";
}

std::string computePlanHash(const core::Recipe& recipe, const core::CellDescription& cell) {
  return core::sha256Hex(core::recipePlanHash(recipe) + "\n" + core::toJson(cell));
}

LineCameraConfig passCameraConfig(const core::Patch& p, const LineCameraLimits& lim, double exposureS,
                                  int frameLines) {
  const int inc = std::max(1, lim.widthIncrementPx);
  int x0 = std::max(0, p.roiOffsetPx / inc * inc);
  int x1 = std::min(lim.sensorWidthPx, (p.roiOffsetPx + p.roiWidthPx + inc - 1) / inc * inc);
  if (x1 - x0 < lim.minWidthPx) {
    x1 = std::min(lim.sensorWidthPx, x0 + lim.minWidthPx);
    x0 = std::max(0, x1 - lim.minWidthPx);
  }
  LineCameraConfig cfg;
  cfg.offsetXPx = x0;
  cfg.widthPx = x1 - x0;
  cfg.lineRateHz = p.lineRateHz;
  cfg.exposureS = p.lineRateHz > 0 ? std::min(exposureS, 0.8 / p.lineRateHz) : exposureS;
  const int maxLines =
      std::max(1, std::min({lim.maxLinesPerFrame, frameLines > 0 ? frameLines : kFrameLines}));
  const int lines = std::max(1, p.lines);
  const int frames = (lines + maxLines - 1) / maxLines;
  cfg.linesPerFrame = std::max(1, std::min(maxLines, (lines + frames - 1) / frames));
  return cfg;
}

ScanRun::ScanRun(ScanRunDevices devices, ScanRunConfig config)
    : devices_(std::move(devices)), config_(std::move(config)) {}

ScanRun::~ScanRun() {
  if (thread_.joinable()) {
    abort();
    thread_.join();
  }
}

core::Result<void> ScanRun::start() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (started_) return core::makeError(core::ErrorCode::kInvalidArgument, "the scan run was already started");
  if (!config_.plan || !config_.part || !config_.store)
    return core::makeError(core::ErrorCode::kInvalidArgument,
                           "the scan run needs a plan, the part mesh and a record store");
  started_ = true;
  startWall_ = wallNow();
  thread_ = std::thread([this] { run(); });
  return {};
}

RunOutcome ScanRun::wait() {
  if (thread_.joinable()) thread_.join();
  std::lock_guard<std::mutex> lock(mutex_);
  return outcome_;
}

void ScanRun::pause() {
  std::lock_guard<std::mutex> lock(mutex_);
  pauseRequested_ = true;
}

core::Result<void> ScanRun::resume() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!paused_ && !pauseRequested_)
    return core::makeError(core::ErrorCode::kInvalidArgument, "the scan run is not paused");
  if (devices_.robot) {
    auto st = devices_.robot->latestState();
    if (st && !safetyModeAllowsMotion(st->safetyMode))
      return core::makeError(core::ErrorCode::kDeviceError,
                             std::string("the robot is still in ") + safetyModeName(st->safetyMode) +
                                 ": remove the cause and unlock the protective stop on the pendant first");
  }
  pauseRequested_ = false;
  paused_ = false;
  stopRequested_ = false;
  cv_.notify_all();
  return {};
}

void ScanRun::stop() {
  stopRequested_ = true;
  if (devices_.robot) devices_.robot->stop();
  std::lock_guard<std::mutex> lock(mutex_);
  pauseRequested_ = true;
}

void ScanRun::abort() {
  abort_ = true;
  if (devices_.robot) devices_.robot->stop();
  std::lock_guard<std::mutex> lock(mutex_);
  cv_.notify_all();
}

RunStage ScanRun::stage() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stage_;
}

RunProgress ScanRun::progress() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return progress_;
}

void ScanRun::setStage(RunStage stage, const std::string& message) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stage_ = stage;
    progress_.stage = stage;
  }
  emitEvent(core::EventLevel::kInfo, "state",
            std::string(runStageName(stage)) + (message.empty() ? "" : ": " + message));
  reportProgress(message);
}

void ScanRun::emitEvent(core::EventLevel level, const std::string& kind, const std::string& message) {
  std::string id;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    id = outcome_.resultId;
  }
  if (!id.empty()) (void)config_.store->appendEvent(id, level, kind, message);
  if (config_.onEvent) config_.onEvent(RunEvent{level, kind, message});
}

void ScanRun::reportProgress(const std::string& message) {
  RunProgress p;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    progress_.elapsedS = wallNow() - startWall_;
    progress_.message = message;
    p = progress_;
  }
  if (config_.onProgress) config_.onProgress(p);
}

Eigen::Isometry3d ScanRun::poseInBase(const Eigen::Isometry3d& T_part_camera) const {
  return T_base_part_ * T_part_camera;  // eq. 15: ^B T_C = ^B T_O ^O T_C
}

bool ScanRun::waitWhilePaused() {
  std::unique_lock<std::mutex> lock(mutex_);
  if (!pauseRequested_ && !paused_) return !abort_;
  paused_ = true;
  pauseRequested_ = false;
  stageBeforePause_ = stage_ == RunStage::kPaused ? stageBeforePause_ : stage_;
  stage_ = RunStage::kPaused;
  progress_.stage = RunStage::kPaused;
  lock.unlock();
  emitEvent(core::EventLevel::kWarning, "state", "paused: waiting for resume()");
  reportProgress("paused");
  lock.lock();
  // A pause may last long (a protective stop waiting for someone): keep the run's heartbeat fresh so that
  // it is not taken for an abandoned run.
  const auto beat = std::chrono::duration<double>(std::max(0.01, config_.pausedHeartbeatS));
  while (!cv_.wait_for(lock, beat, [this] { return !paused_ || abort_; })) {
    const std::string id = outcome_.resultId;
    lock.unlock();
    if (!id.empty()) (void)config_.store->heartbeat(id);
    lock.lock();
  }
  if (abort_) return false;
  stage_ = stageBeforePause_;
  progress_.stage = stage_;
  lock.unlock();
  emitEvent(core::EventLevel::kInfo, "state", "resumed");
  return true;
}

std::vector<PreflightItem> ScanRun::preflight() {
  std::vector<PreflightItem> items;
  auto add = [&](std::string check, bool ok, std::string message, std::string action) {
    items.push_back({std::move(check), ok, ok ? std::string() : std::move(message),
                     ok ? std::string() : std::move(action)});
  };
  auto deviceCheck = [&](const char* key, Device* d, const char* what) {
    if (!d) {
      add(std::string(key) + ".connected", false, std::string("no ") + what + " in the cell",
          std::string("configure the ") + what + " in the cell file");
      return false;
    }
    if (d->status().state != ConnectionState::kConnected) (void)d->connect();
    const DeviceStatus st = d->status();
    const bool ok = st.state == ConnectionState::kConnected;
    add(std::string(key) + ".connected", ok,
        d->name() + " is " + connectionStateName(st.state) + (st.reason.empty() ? "" : ": " + st.reason),
        st.nextStep.empty() ? std::string("check the ") + what + "'s power and cable" : st.nextStep);
    return ok;
  };
  const bool robotOk = deviceCheck("robot", devices_.robot.get(), "robot");
  const bool cameraOk = deviceCheck("line_camera", devices_.camera.get(), "line camera");
  const bool strobeOk = deviceCheck("strobe", devices_.strobe.get(), "strobe");
  deviceCheck("depth_camera", devices_.depth.get(), "depth camera");

  JointVector q = JointVector::Zero();
  if (robotOk) {
    auto st = devices_.robot->latestState();
    if (!st) {
      add("robot.state", false, st.error().message, "check the robot connection");
    } else {
      q = st->q;
      add("robot.safety", safetyModeAllowsMotion(st->safetyMode) && !isSafetyStop(st->safetyMode),
          std::string("robot safety mode is ") + safetyModeName(st->safetyMode),
          "clear the stop on the pendant and unlock the protective stop");
      add("robot.remote_control", st->remoteControl, "the robot is not in remote control",
          "switch the pendant to remote control");
      auto tcp = devices_.robot->setTcp(config_.cell.T_flange_camera);
      add("robot.tcp", static_cast<bool>(tcp), tcp ? "" : tcp.error().message,
          "check the cell's camera mount");
    }
  }

  const core::ScanPlan& plan = *config_.plan;
  const int runPatches = runPatchCount();
  add("plan.valid", !plan.tour.order.empty() && plan.tour.reversed.size() == plan.tour.order.size(),
      "the plan has no passes", "plan the part again");
  const std::string hash = computePlanHash(config_.recipe, config_.cell);
  add("plan.fresh", hash == config_.planHash,
      "the plan was made for another recipe, part or cell (plan hash " + config_.planHash.substr(0, 12) +
          ", now " + hash.substr(0, 12) + ")",
      "plan the part again with the current recipe and cell");

  // Reachability of every pass of the run, followed in joint space along the whole linear move
  // (core::checkReachability), with the cell's nominal part pose; re-checked with the localised pose in
  // run().
  if (robotOk && items.back().ok && !plan.tour.order.empty()) {
    if (auto r = checkPasses(config_.cell.T_base_part, q); !r) {
      add("plan.reachable", false, r.error().toString(), "check the cell description and the plan");
    } else {
      const std::vector<UnreachablePass> bad = unreachablePasses();
      const bool none = static_cast<int>(bad.size()) == runPatchCount();
      const bool ok = bad.empty() || (config_.skipUnreachable && !none);
      PreflightItem it{"plan.reachable", ok, bad.empty() ? std::string() : describeUnreachable(bad), ""};
      if (!bad.empty())
        it.action =
            ok ? "they are recorded as skipped (not inspected); to inspect them re-place the part "
                 "(the cell's part pose) or re-plan it"
               : "re-place the part nearer the robot or turned (the cell's part pose), or re-plan it "
                 "for this cell" +
                     std::string(none ? "" : "; or allow skipping unreachable passes (partial record)");
      items.push_back(std::move(it));
    }
  }
  if (cameraOk) {
    const LineCameraLimits lim = devices_.camera->limits();
    std::string bad;
    for (int k = 0; k < runPatches && bad.empty(); ++k) {
      const core::Patch& p = plan.patches[static_cast<size_t>(plan.tour.order[static_cast<size_t>(k)])];
      auto r = validateLineCameraConfig(
          passCameraConfig(p, lim, config_.recipe.camera.exposureS, config_.frameLines), lim);
      if (!r) bad = "pass " + std::to_string(k) + ": " + r.error().message;
    }
    add("line_camera.config", bad.empty(), bad,
        "lower the scan speed in the recipe (line rate = pixels x speed / field of view)");
  }
  if (strobeOk) {
    StrobeConfig sc;
    sc.mode = config_.recipe.strobe.mode == "pulse" ? StrobeMode::kPulse : StrobeMode::kContinuous;
    sc.brightnessPercent = std::max(1.0, config_.recipe.strobe.brightnessPercent);
    sc.pulseWidthS = config_.recipe.strobe.pulseWidthS;
    auto c = devices_.strobe->configure(sc);
    auto e = c ? devices_.strobe->setEnabled(true) : c;
    const StrobeHealth h = devices_.strobe->health();
    std::string why = !e ? e.error().message : (h.errors.empty() ? "the light is not lit" : h.errors.front());
    add("strobe.armed", e && h.lit && h.errors.empty(), why, "check the strobe controller and the light");
  }
  return items;
}

int ScanRun::runPatchCount() const {
  const int total = static_cast<int>(config_.plan->tour.order.size());
  return config_.maxPatches > 0 ? std::min(total, config_.maxPatches) : total;
}

core::Result<void> ScanRun::checkPasses(const Eigen::Isometry3d& T_base_part, const JointVector& home) {
  reach_.clear();
  const core::ScanPlan& plan = *config_.plan;
  const size_t n = static_cast<size_t>(runPatchCount());
  if (plan.tour.reversed.size() < n)
    return core::makeError(core::ErrorCode::kInvalidArgument, "the plan's tour lacks its pass directions");
  // Only what the check reads: the passes of this run, their patches, the speeds and the stats.
  core::ScanPlan passes;
  passes.params = plan.params;
  passes.patches = plan.patches;
  passes.stats = plan.stats;
  passes.tour = plan.tour;
  passes.tour.order.resize(n);
  passes.tour.reversed.resize(n);
  core::CellDescription cell = config_.cell;
  cell.T_base_part = T_base_part;
  core::ReachabilityParams params = config_.reachability;
  params.home = home;
  params.keepJointPaths = true;
  core::JobContext job;
  auto report = core::checkReachability(passes, cell, params, job);
  if (!report) return core::Error(report.error()).withContext("checking the reachability of the passes");
  reach_ = std::move(report->patches);
  return {};
}

std::vector<UnreachablePass> ScanRun::unreachablePasses() const {
  std::vector<UnreachablePass> out;
  for (const core::PatchReachability& r : reach_)
    if (!r.reachable) out.push_back({r.tourIndex, r.patch, core::reachFaultName(r.fault), r.message});
  return out;
}

std::string ScanRun::describeUnreachable(const std::vector<UnreachablePass>& bad) const {
  std::string names;
  for (size_t i = 0; i < bad.size() && i < 20; ++i)
    names += (i ? ", " : "") + std::to_string(bad[i].tourIndex);
  if (bad.size() > 20) names += ", ...";
  std::string text = std::to_string(bad.size()) + " of " + std::to_string(reach_.size()) +
                     " passes are out of the robot's reach or cannot be followed where the part lies (tour "
                     "positions " +
                     names + ")";
  for (size_t i = 0; i < bad.size() && i < 3; ++i) text += "; " + bad[i].fault + ": " + bad[i].message;
  if (bad.size() > 3) text += "; ...";
  return text;
}

core::Result<void> ScanRun::localise() {
  T_base_part_ = config_.cell.T_base_part;
  if (!devices_.depth)
    return core::makeError(core::ErrorCode::kDeviceError,
                           "no depth camera in the cell: the part cannot be localised");
  auto frame = devices_.depth->capture(5.0);
  if (!frame)
    return core::Error(frame.error())
        .withContext("capturing a depth frame of the part with " + devices_.depth->name());
  if (!config_.localiser) {
    outcome_.localisation = "nominal";
    outcome_.T_base_part = T_base_part_;
    // The record's localisation entry (event "localisation", JSON): how the pose was obtained and the pose.
    emitEvent(core::EventLevel::kWarning, "localisation",
              "{\"localisation\":\"nominal\",\"T_base_part\":" + matrixJson(T_base_part_) +
                  ",\"note\":\"nominal part pose from the cell file used (localisation off)\"}");
    return {};
  }
  auto pose = config_.localiser(*frame);
  if (!pose) return core::Error(pose.error()).withContext("localising the part");
  T_base_part_ = pose->T_base_part;
  outcome_.localisation = "localised";
  outcome_.localised = *pose;
  outcome_.T_base_part = T_base_part_;
  std::ostringstream rms;
  rms.precision(4);
  rms << pose->rmsM * 1e3;
  std::string note = pose->message;
  for (char& c : note)
    if (c == '"' || c == '\\' || static_cast<unsigned char>(c) < 0x20) c = ' ';
  emitEvent(core::EventLevel::kInfo, "localisation",
            "{\"localisation\":\"localised\",\"verdict\":\"" + pose->verdict + "\",\"rms_mm\":" + rms.str() +
                ",\"unobservable\":\"" + pose->unobservable +
                "\",\"T_base_part\":" + matrixJson(T_base_part_) + ",\"note\":\"" + note + "\"}");
  return {};
}

core::Result<void> ScanRun::moveTo(const Eigen::Isometry3d& T_base_tool, double v, double a, bool joint,
                                   const JointVector* seed) {
  Robot& robot = *devices_.robot;
  if (joint) {
    auto st = robot.latestState();
    if (!st) return st.error();
    core::UrKinematics kin(robot.model(), robot.tcp());
    auto ik = kin.nearestInverseTool(T_base_tool, seed ? *seed : st->q);
    if (!ik) return ik.error();
    if (auto r = robot.moveJ(ik->q, v, a); !r) return r;
  } else {
    if (auto r = robot.moveL(T_base_tool, v, a); !r) return r;
  }
  return robot.waitForMotion(config_.motionTimeoutS);
}

core::Result<void> ScanRun::reconnect(Device& device) {
  setStage(RunStage::kReconnecting, device.name() + " lost");
  const double t0 = wallNow();
  double delay = 0.1;
  std::string why = device.status().reason;
  while (!abort_) {
    device.disconnect();
    auto r = device.connect();
    if (r) {
      emitEvent(core::EventLevel::kWarning, "reconnect",
                device.name() + " reconnected after " + std::to_string(wallNow() - t0) + " s");
      if (devices_.robot && &device == devices_.robot.get())
        (void)devices_.robot->setTcp(config_.cell.T_flange_camera);
      setStage(RunStage::kScanning);
      return {};
    }
    why = r.error().message;
    if (wallNow() - t0 + delay > config_.reconnectTimeoutS) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    delay = std::min(2.0, delay * 2);
  }
  return core::makeError(core::ErrorCode::kDeviceError,
                         "gave up reconnecting " + device.name() + " after " +
                             std::to_string(static_cast<int>(config_.reconnectTimeoutS)) + " s (" + why +
                             "); check its power and cable, then resume the run");
}

core::Result<void> ScanRun::recover(const core::Error& error) {
  if (abort_) return core::makeError(core::ErrorCode::kCancelled, "aborted by the operator");
  Robot& robot = *devices_.robot;
  if (robot.status().state != ConnectionState::kConnected || !robot.latestState()) {
    emitEvent(core::EventLevel::kError, "disconnect", robot.name() + " disconnected: " + error.message);
    return reconnect(robot);
  }
  auto st = robot.latestState();
  if (isSafetyStop(st->safetyMode) || !safetyModeAllowsMotion(st->safetyMode)) {
    emitEvent(core::EventLevel::kError, "protective_stop",
              std::string(safetyModeName(st->safetyMode)) + ": " +
                  (st->stopMessage.empty() ? error.message : st->stopMessage) +
                  "; nothing is reset automatically: remove the cause, unlock the stop, then resume");
    {
      std::lock_guard<std::mutex> lock(mutex_);
      pauseRequested_ = true;
    }
    if (!waitWhilePaused()) return core::makeError(core::ErrorCode::kCancelled, "aborted by the operator");
    return {};
  }
  if (stopRequested_) {
    emitEvent(core::EventLevel::kWarning, "stop", "motion stopped by the operator");
    if (!waitWhilePaused()) return core::makeError(core::ErrorCode::kCancelled, "aborted by the operator");
    return {};
  }
  for (Device* d :
       {static_cast<Device*>(devices_.camera.get()), static_cast<Device*>(devices_.strobe.get())}) {
    if (d->status().state != ConnectionState::kConnected) {
      emitEvent(core::EventLevel::kError, "disconnect", d->name() + " lost: " + error.message);
      if (auto r = reconnect(*d); !r) return r;
      if (d == devices_.strobe.get()) {
        if (auto e = devices_.strobe->setEnabled(true); !e) return e;
      }
      return {};
    }
  }
  return error;
}

ScanRun::PassResult ScanRun::scanPatch(int k, int attempt, core::PatchRecord& record,
                                       std::vector<core::ImageBlob>& images,
                                       std::vector<core::DefectRecord>& defects,
                                       std::vector<core::MappedDefect>& mapped, std::string& why) {
  const core::ScanPlan& plan = *config_.plan;
  const int patchIndex = plan.tour.order[static_cast<size_t>(k)];
  const core::Patch& patch = plan.patches[static_cast<size_t>(patchIndex)];
  const double v = plan.params.patches.speedMps, a = plan.params.patches.accelerationMps2;
  const double runUp = v * v / (2 * a);
  const Eigen::Isometry3d start = core::tourStartPose(plan.patches, plan.tour, static_cast<size_t>(k));
  const Eigen::Isometry3d end = core::tourEndPose(plan.patches, plan.tour, static_cast<size_t>(k));
  const Eigen::Isometry3d runUpStart = shiftAlongX(start, -runUp), runOutEnd = shiftAlongX(end, runUp);
  Eigen::Isometry3d approach = runUpStart;
  approach.translation() -= runUpStart.linear().col(2) * config_.approachClearanceM;
  const double tv = plan.params.transferSpeedMps, ta = plan.params.transferAccelerationMps2;

  images.clear();
  defects.clear();
  mapped.clear();
  record.startTimeUtc = core::utcNowIso();
  RunTimings& tm = outcome_.timings;
  const double tMove = wallNow();
  // The joint configuration the reachability check followed this pass from: the approach is taken on
  // its IK branch, so the linear moves start there and the controller's IK follows the checked path.
  const JointVector* seed =
      static_cast<size_t>(k) < reach_.size() && !reach_[static_cast<size_t>(k)].joints.empty()
          ? &reach_[static_cast<size_t>(k)].joints.front()
          : nullptr;
  // Approach from behind the run-up start, then down to it; when that is refused before moving (the approach
  // pose out of reach or on another IK branch), a joint move straight to the checked configuration.
  auto approachPass = [&]() -> core::Result<void> {
    auto r = moveTo(poseInBase(approach), 1.0, 1.4, true, seed);
    if (r) r = moveTo(poseInBase(runUpStart), tv, ta, false);
    if (r || !seed || !isRefusedPath(r.error())) return r;
    if (auto m = devices_.robot->moveJ(*seed, 1.0, 1.4); !m) return m;
    return devices_.robot->waitForMotion(config_.motionTimeoutS);
  };
  if (auto r = approachPass(); !r) {
    why = r.error().message;
    lastError_ = r.error();
    return isRefusedPath(r.error()) ? PassResult::kFailed : PassResult::kInterrupted;
  }
  const double tSetup = wallNow();
  tm.moveS += tSetup - tMove;
  LineScanCamera& cam = *devices_.camera;
  PassSetup setup{
      k,           patchIndex,
      attempt,     start,
      v,           passCameraConfig(patch, cam.limits(), config_.recipe.camera.exposureS, config_.frameLines),
      T_base_part_};
  if (config_.recipe.camera.pixelFormat != "Mono8") setup.camera.pixelFormat = LinePixelFormat::kMono12;
  if (auto r = cam.configure(setup.camera); !r) {
    why = r.error().message;
    return PassResult::kFailed;
  }
  if (config_.beforePass) config_.beforePass(setup);
  (void)config_.store->setPatchStatus(outcome_.resultId, k, core::PatchStatus::kScanning);
  const double tAcq = wallNow();
  if (auto r = cam.start(); !r) {
    why = r.error().message;
    lastError_ = r.error();
    return PassResult::kInterrupted;
  }
  tm.cameraSetupS += wallNow() - tSetup;
  // The detector for this pass (kept warm between passes of the same ROI width and format).
  const int width = setup.camera.widthPx, lines = patch.lines;
  const bool mono8 = setup.camera.pixelFormat == LinePixelFormat::kMono8;
  const core::PixelFormat fmt = mono8 ? core::PixelFormat::kMono8 : core::PixelFormat::kMono16;
  if (!detector_ || detectorWidth_ != width || detectorFormat_ != fmt) {
    auto d = core::StreamingDetector::create(width, fmt, config_.recipe.detection);
    if (!d) {
      cam.stop();
      why = d.error().message;
      return PassResult::kFailed;
    }
    detector_ = std::move(*d);
    detectorWidth_ = width;
    detectorFormat_ = fmt;
  }
  const double tStream = wallNow();
  auto moved = devices_.robot->moveL(poseInBase(runOutEnd), v, a);
  if (moved && config_.passStarted) config_.passStarted(setup);
  // Frames arrive while the robot moves: each goes to the detector as it comes (streamed), and into the
  // pass image for the record. ceil(lines / linesPerFrame) frames; the last one is cut to the pass.
  const int frames = (lines + setup.camera.linesPerFrame - 1) / setup.camera.linesPerFrame;
  std::vector<uint16_t> pixels;
  pixels.reserve(static_cast<size_t>(width) * lines);
  std::vector<uint8_t> block;
  long long missing = 0;
  int pushed = 0;
  core::Result<void> camOk;
  std::string detectError;
  double detectS = 0;
  for (int f = 0; f < frames && moved; ++f) {
    auto frame = cam.popFrame(10.0);
    if (!frame) {
      camOk = frame.error();
      break;
    }
    const int take = std::min(frame->lines, lines - pushed);
    pixels.insert(pixels.end(), frame->data.begin(), frame->data.begin() + static_cast<size_t>(take) * width);
    missing += std::min(frame->missingLines, take);
    if (take > 0 && detectError.empty()) {
      const double td = wallNow();
      block.resize(static_cast<size_t>(take) * width * (mono8 ? 1 : 2));
      if (mono8)
        for (size_t i = 0; i < static_cast<size_t>(take) * width; ++i)
          block[i] = static_cast<uint8_t>(frame->data[i]);
      else
        std::memcpy(block.data(), frame->data.data(), block.size());
      const core::ImageView view{block.data(), width, take, static_cast<size_t>(width) * (mono8 ? 1 : 2),
                                 fmt};
      if (auto r = detector_->pushBlock(view); !r) detectError = r.error().message;
      detectS += wallNow() - td;
    }
    pushed += take;
  }
  const double tLoopEnd = wallNow();
  tm.acquireS += tLoopEnd - tStream - detectS;
  tm.megapixels += 1e-6 * static_cast<double>(pushed) * width;
  cam.stop();
  while (cam.popFrame(0.0)) {
  }
  if (moved) moved = devices_.robot->waitForMotion(config_.motionTimeoutS);
  tm.passEndS += wallNow() - tLoopEnd;
  record.acquisitionS = wallNow() - tAcq - detectS;
  const double tFinish = wallNow();
  auto dets = pushed > 0 ? detector_->finish()
                         : core::Result<std::vector<core::Detection>>(std::vector<core::Detection>{});
  detectS += wallNow() - tFinish;
  tm.detectS += detectS;
  if (!moved) {
    why = moved.error().message;
    lastError_ = moved.error();
    return isRefusedPath(moved.error()) ? PassResult::kFailed : PassResult::kInterrupted;
  }
  if (!camOk || cam.status().state != ConnectionState::kConnected) {
    why = camOk ? cam.name() + " lost during the pass" : camOk.error().message;
    lastError_ = camOk ? core::makeError(core::ErrorCode::kDeviceError, why) : camOk.error();
    if (cam.status().state != ConnectionState::kConnected) return PassResult::kInterrupted;
    return PassResult::kRetry;
  }
  record.lines = pushed;
  record.missingLines = missing + (lines - record.lines);
  if (record.missingLines > config_.maxMissingLineFraction * lines) {
    why = std::to_string(record.missingLines) + " of " + std::to_string(lines) +
          " lines lost in transport (limit " + std::to_string(config_.maxMissingLineFraction * 100) + " %)";
    return PassResult::kRetry;
  }
  if (!detectError.empty()) {
    why = detectError;
    return PassResult::kFailed;
  }
  const double tDet = wallNow();
  if (!dets) {
    why = dets.error().message;
    return PassResult::kFailed;
  }
  core::PassGeometry geo;
  geo.optics = plan.params.patches.optics;
  geo.roiOffsetPx = setup.camera.offsetXPx;
  geo.T_part_camera = core::constantSpeedPass(start, v, setup.camera.lineRateHz);
  for (size_t i = 0; i < dets->size(); ++i) {
    const core::Detection& d = (*dets)[i];
    core::DefectRecord rec;
    rec.imageIndex = config_.storeImages ? 0 : -1;
    rec.boxX = d.box.x;
    rec.boxY = d.box.y;
    rec.boxWidth = d.box.width;
    rec.boxHeight = d.box.height;
    rec.defectClass = core::defectClassName(d.defectClass);
    rec.score = d.score;
    auto m = core::mapDetection(geo, *caster_, *config_.part, d, k, static_cast<int>(i));
    if (m) {
      rec.hasPosition = true;
      rec.position = m->position;
      rec.normal = m->normal;
      rec.sizeMm = m->sizeM * 1e3;
      rec.hasAxis = m->endA != m->endB;  // a scratch's (see MappedDefect)
      rec.axisA = m->endA;
      rec.axisB = m->endB;
      mapped.push_back(*m);
    }
    rec.autoVerdict = core::defectCounts(config_.recipe.verdict, {rec.defectClass, rec.sizeMm, rec.score})
                          ? core::Verdict::kFail
                          : core::Verdict::kPass;
    defects.push_back(rec);
  }
  record.detectionS = detectS + wallNow() - tDet;
  const double tEncode = wallNow();
  tm.mapS += tEncode - tDet;
  if (config_.storeImages) {
    core::ImageBlob img;
    img.format = "pgm";
    if (config_.imageFormat == "png") {
      img.bytes = encodePng(pixels, width, static_cast<int>(record.lines), setup.camera.pixelFormat,
                            config_.pngCompression);
      if (!img.bytes.empty()) img.format = "png";
    }
    if (img.bytes.empty())
      img.bytes = encodePgm(pixels, width, static_cast<int>(record.lines), setup.camera.pixelFormat);
    tm.imageBytes += static_cast<double>(img.bytes.size());
    img.width = width;
    img.height = static_cast<int>(record.lines);
    img.poseJson = "{\"T_part_camera_start\":" + matrixJson(start) + ",\"speed_mps\":" + std::to_string(v) +
                   ",\"line_rate_hz\":" + std::to_string(setup.camera.lineRateHz) +
                   ",\"roi_offset_px\":" + std::to_string(setup.camera.offsetXPx) + "}";
    images.push_back(std::move(img));
  }
  tm.encodeS += wallNow() - tEncode;
  record.endTimeUtc = core::utcNowIso();
  return PassResult::kDone;
}

void ScanRun::run() {
  const core::ScanPlan& plan = *config_.plan;
  core::RecordStore& store = *config_.store;
  const int total = static_cast<int>(plan.tour.order.size());
  outcome_.patches = config_.maxPatches > 0 ? std::min(total, config_.maxPatches) : total;
  progress_.patches = outcome_.patches;
  std::vector<core::PatchStatus> status(static_cast<size_t>(total), core::PatchStatus::kPending);
  auto countPatches = [&] {
    outcome_.patchesDone = outcome_.patchesFailed = outcome_.patchesSkipped = 0;
    for (int k = 0; k < outcome_.patches; ++k) {
      outcome_.patchesDone += status[static_cast<size_t>(k)] == core::PatchStatus::kDone;
      outcome_.patchesFailed += status[static_cast<size_t>(k)] == core::PatchStatus::kFailed;
      outcome_.patchesSkipped += status[static_cast<size_t>(k)] == core::PatchStatus::kSkipped;
    }
  };
  auto fail = [&](const core::Error& e, RunStage endStage) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      outcome_.error = e;
    }
    countPatches();
    if (!outcome_.resultId.empty()) {
      emitEvent(core::EventLevel::kError, "error", e.toString());
      if (endStage == RunStage::kAborted)
        (void)store.finishRun(outcome_.resultId, core::RunState::kAborted, core::Verdict::kUndecided,
                              wallNow() - startWall_, true);
    }
    if (devices_.robot) devices_.robot->stop();
    setStage(endStage, e.message);
    outcome_.stage = endStage;
    outcome_.cycleTimeS = wallNow() - startWall_;
  };

  // A records write that failed (disk full, read-only, I/O): the patch's transaction rolled back; the
  // message names the database and what to do.
  auto storeError = [&](const core::Error& e, int k) {
    core::Error out = e;
    if (e.code == core::ErrorCode::kIoError)
      out.message += "; free space on the disk holding " + store.path() +
                     " (or make it writable), then resume the run: the patches stored so far are kept";
    return out.withContext("storing patch " + std::to_string(k) + " in " + store.path());
  };

  // Record: a new run or the interrupted one.
  std::vector<core::MappedDefect> allMapped;
  if (config_.resumeResultId.empty()) {
    core::RunInfo info = config_.runInfo;
    info.patchCount = total;
    info.planHash = config_.planHash;
    auto id = store.beginRun(info);
    if (!id)
      return fail(core::Error(id.error()).withContext("starting the inspection record"), RunStage::kFailed);
    outcome_.resultId = *id;
  } else {
    outcome_.resultId = config_.resumeResultId;
    auto detail = store.loadRun(outcome_.resultId);
    if (!detail) return fail(detail.error(), RunStage::kFailed);
    if (detail->summary.planHash != config_.planHash) {
      const std::string id = outcome_.resultId;
      outcome_.resultId.clear();
      return fail(core::makeError(core::ErrorCode::kInvalidArgument,
                                  "run " + id +
                                      " was scanned with another plan (recipe, part or cell changed); "
                                      "it cannot be resumed"),
                  RunStage::kFailed);
    }
    if (auto c = store.claimRun(outcome_.resultId); !c) {
      const std::string id = outcome_.resultId;
      outcome_.resultId.clear();
      return fail(core::Error(c.error()).withContext("resuming run " + id), RunStage::kFailed);
    }
    for (const core::PatchRow& p : detail->patches)
      if (p.index >= 0 && p.index < total) status[static_cast<size_t>(p.index)] = p.status;
    for (const core::DefectRow& d : detail->defects) {
      if (!d.defect.hasPosition) continue;
      core::MappedDefect m;
      m.position = d.defect.position;
      // A scratch recorded with its axis merges with new pieces by it; others (and records made before the
      // axis was stored) by position.
      m.endA = d.defect.hasAxis ? d.defect.axisA : m.position;
      m.endB = d.defect.hasAxis ? d.defect.axisB : m.position;
      m.normal = d.defect.normal;
      m.sizeM = d.defect.sizeMm * 1e-3;
      m.defectClass = parseClass(d.defect.defectClass);
      m.score = d.defect.score;
      m.passes = {d.patchIndex};
      allMapped.push_back(m);
    }
  }

  // 1. Preflight.
  const double t0 = wallNow();
  setStage(RunStage::kPreflight);
  T_base_part_ = config_.cell.T_base_part;
  outcome_.preflight = preflight();
  outcome_.unreachable = unreachablePasses();
  std::string failed;
  for (const PreflightItem& it : outcome_.preflight)
    if (!it.ok)
      failed += (failed.empty() ? "" : "; ") + it.check + ": " + it.message + " (" + it.action + ")";
  progress_.preflightS = wallNow() - t0;
  if (!failed.empty())
    return fail(core::makeError(core::ErrorCode::kDeviceError, "preflight failed: " + failed),
                RunStage::kAborted);

  // 2. Localise.
  const double t1 = wallNow();
  setStage(RunStage::kLocalise);
  if (auto r = localise(); !r) return fail(r.error(), RunStage::kAborted);
  progress_.localiseS = wallNow() - t1;
  // The passes again with the pose the run scans with (a localised part may lie where other passes are out
  // of reach); the robot has not moved since preflight.
  if (!T_base_part_.isApprox(config_.cell.T_base_part, 1e-12)) {
    auto st = devices_.robot->latestState();
    if (!st) return fail(core::Error(st.error()).withContext("checking reachability"), RunStage::kFailed);
    if (auto r = checkPasses(T_base_part_, st->q); !r) return fail(r.error(), RunStage::kAborted);
    const std::vector<UnreachablePass> bad = unreachablePasses();
    outcome_.unreachable = bad;
    if (!bad.empty()) {
      const bool none = static_cast<int>(bad.size()) == outcome_.patches;
      if (!config_.skipUnreachable || none)
        return fail(
            core::makeError(core::ErrorCode::kDeviceError,
                            "plan.reachable with the localised part pose: " + describeUnreachable(bad) +
                                " (re-place the part nearer its nominal pose, or re-plan it)"),
            RunStage::kAborted);
      emitEvent(core::EventLevel::kWarning, "reachability",
                "with the localised part pose " + describeUnreachable(bad) + "; they are skipped");
    }
  }
  auto caster = core::RayCaster::build(*config_.part);
  if (!caster) return fail(caster.error(), RunStage::kFailed);
  caster_.emplace(std::move(*caster));

  // 3. Patches in tour order.
  const double t2 = wallNow();
  setStage(RunStage::kScanning);
  const double modelPerPatch = total > 0 ? plan.stats.scanTimeS / total : 0.0;
  outcome_.modelScanTimeS = modelPerPatch * outcome_.patches;
  outcome_.planPasses = total;
  outcome_.planScanTimeS = plan.stats.scanTimeS;
  int scannedNow = 0;
  for (int k = 0; k < outcome_.patches; ++k) {
    const core::PatchStatus s = status[static_cast<size_t>(k)];
    if (s == core::PatchStatus::kDone || s == core::PatchStatus::kFailed || s == core::PatchStatus::kSkipped)
      continue;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      progress_.patch = k;
      int finished = 0;
      for (int j = 0; j < outcome_.patches; ++j)
        finished += status[static_cast<size_t>(j)] != core::PatchStatus::kPending &&
                    status[static_cast<size_t>(j)] != core::PatchStatus::kScanning;
      progress_.patchesDone = finished;
      const double ratio =
          scannedNow > 0 && modelPerPatch > 0 ? (wallNow() - t2) / (scannedNow * modelPerPatch) : 1.0;
      progress_.etaS = (outcome_.patches - finished) * modelPerPatch * ratio;
      progress_.scanS = wallNow() - t2;
    }
    reportProgress("patch " + std::to_string(k + 1) + " of " + std::to_string(outcome_.patches));
    if (static_cast<size_t>(k) < reach_.size() && !reach_[static_cast<size_t>(k)].reachable) {
      // Not inspected: a skipped patch whose message says why, in the record like any finished patch.
      const core::PatchReachability& rr = reach_[static_cast<size_t>(k)];
      core::PatchRecord skipped;
      skipped.resultId = outcome_.resultId;
      skipped.index = k;
      skipped.status = core::PatchStatus::kSkipped;
      skipped.message = std::string("unreachable (") + core::reachFaultName(rr.fault) + "): " + rr.message +
                        "; not inspected";
      skipped.startTimeUtc = skipped.endTimeUtc = core::utcNowIso();
      if (auto w = store.recordPatch(skipped, {}, {}); !w)
        return fail(storeError(w.error(), k), RunStage::kFailed);
      status[static_cast<size_t>(k)] = core::PatchStatus::kSkipped;
      emitEvent(core::EventLevel::kWarning, "unreachable",
                "patch " + std::to_string(k) + " skipped: " + skipped.message);
      continue;
    }
    int attempt = 0;
    core::PatchRecord record;
    std::vector<core::ImageBlob> images;
    std::vector<core::DefectRecord> defects;
    std::vector<core::MappedDefect> mapped;
    while (true) {
      if (!waitWhilePaused())
        return fail(core::makeError(core::ErrorCode::kCancelled, "aborted by the operator"),
                    RunStage::kAborted);
      record = core::PatchRecord{};
      record.resultId = outcome_.resultId;
      record.index = k;
      std::string why;
      const PassResult r = scanPatch(k, attempt, record, images, defects, mapped, why);
      if (abort_)
        return fail(core::makeError(core::ErrorCode::kCancelled, "aborted by the operator"),
                    RunStage::kAborted);
      if (r == PassResult::kDone) break;
      if (r == PassResult::kInterrupted) {
        if (auto rec = recover(lastError_); !rec)
          return fail(
              core::Error(rec.error()).withContext("patch " + std::to_string(k)),
              rec.error().code == core::ErrorCode::kCancelled ? RunStage::kAborted : RunStage::kFailed);
        emitEvent(core::EventLevel::kInfo, "rescan", "patch " + std::to_string(k) + " is scanned again");
        continue;
      }
      if (r == PassResult::kRetry && attempt < config_.maxRetries) {
        ++attempt;
        emitEvent(core::EventLevel::kWarning, "retry",
                  "patch " + std::to_string(k) + " rescanned (attempt " + std::to_string(attempt + 1) +
                      "): " + why);
        continue;
      }
      record.status = core::PatchStatus::kFailed;
      record.message = why;
      images.clear();
      defects.clear();
      mapped.clear();
      emitEvent(core::EventLevel::kError, "patch_failed", "patch " + std::to_string(k) + " failed: " + why);
      break;
    }
    record.retries = attempt;
    // One transaction: image + defects + patch row, only now that they are complete.
    const double tStore = wallNow();
    if (auto w = store.recordPatch(record, images, defects); !w)
      return fail(storeError(w.error(), k), RunStage::kFailed);
    status[static_cast<size_t>(k)] = record.status;
    allMapped.insert(allMapped.end(), mapped.begin(), mapped.end());
    ++scannedNow;  // recordPatch refreshed the run's heartbeat in the same transaction
    outcome_.timings.storeS += wallNow() - tStore;
  }
  progress_.scanS = wallNow() - t2;

  // 4. Finish: merge across patches, verdict, close.
  const double t3 = wallNow();
  setStage(RunStage::kFinishing);
  outcome_.mergedDefects = core::mergeDefects(allMapped, config_.mergeDistanceM);
  std::vector<core::VerdictDefect> vd;
  for (const core::MappedDefect& m : outcome_.mergedDefects)
    vd.push_back({core::defectClassName(m.defectClass), m.sizeM * 1e3, m.score});
  countPatches();
  // The kinematic model's time of the passes inspected (skipped ones take no robot time).
  outcome_.modelScanTimeS = modelPerPatch * (outcome_.patches - outcome_.patchesSkipped);
  outcome_.defects = static_cast<int>(outcome_.mergedDefects.size());
  outcome_.verdict =
      core::partPasses(config_.recipe.verdict, vd) ? core::Verdict::kPass : core::Verdict::kFail;
  // A part with unscanned surface cannot pass.
  const bool partial = outcome_.patchesDone < total;
  if (partial && outcome_.verdict == core::Verdict::kPass &&
      (outcome_.patchesFailed > 0 || outcome_.patchesSkipped > 0))
    outcome_.verdict = core::Verdict::kUndecided;
  outcome_.cycleTimeS = wallNow() - startWall_;
  emitEvent(core::EventLevel::kInfo, "verdict",
            std::string(core::verdictName(outcome_.verdict)) + ": " + std::to_string(outcome_.defects) +
                " defects after merging " + std::to_string(allMapped.size()) + " detections");
  if (auto f = store.finishRun(outcome_.resultId, core::RunState::kCompleted, outcome_.verdict,
                               outcome_.cycleTimeS, partial);
      !f)
    return fail(core::Error(f.error()).withContext("closing the inspection record"), RunStage::kFailed);
  progress_.finishS = wallNow() - t3;
  progress_.patchesDone = outcome_.patches;
  outcome_.stage = RunStage::kCompleted;
  setStage(RunStage::kCompleted);
}

}  // namespace specscan::devices
