// The inspection run: one part in, one durable record out. Drives the robot, line camera, strobe and depth
// camera through their interfaces, detects defects pass by pass and writes each finished patch to the record
// store in one transaction, so a crash or a fault at any moment loses nothing that was stored.
//
// Stages: preflight -> localise -> scan (per patch, tour order) -> finish (merge, verdict, close the record).
// Reachability: every pass of the run is followed in joint space by core::checkReachability (preflight with
// the nominal part pose, again after localisation with the localised one); unreachable passes are recorded as
// skipped patches with the reason (or fail preflight, ScanRunConfig::skipUnreachable), and each reachable
// pass is approached in the joint configuration the check followed, so the controller stays on that IK
// branch. Frames: the plan is in the part frame; T_base_camera = T_base_part x T_part_camera (paper eq. 15)
// with the robot's TCP set to the camera (T_flange_camera of the cell). Metres, radians, seconds.
//
// Thread-safety: ScanRun runs on its own std::thread; pause(), resume(), stop(), abort(), stage() and
// progress() may be called from any thread. The callbacks (onProgress, onEvent, beforePass, passStarted) run
// on the run's thread: keep them short.
#pragma once

#include <Eigen/Geometry>
#include <atomic>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/cell/cell_description.h"
#include "core/common/result.h"
#include "core/inspection/defect_detector.h"
#include "core/inspection/defect_mapping.h"
#include "core/inspection/streaming_detector.h"
#include "core/kinematics/reachability.h"
#include "core/mesh/mesh.h"
#include "core/planning/scan_plan.h"
#include "core/records/recipe.h"
#include "core/records/record_store.h"
#include "devices/depth_camera.h"
#include "devices/line_scan_camera.h"
#include "devices/robot.h"
#include "devices/strobe.h"

namespace specscan::devices {

/// Where the run is.
enum class RunStage {
  kIdle,
  kPreflight,
  kLocalise,
  kScanning,
  kPaused,  ///< waiting for the operator (protective stop, stop(), pause()); resume() continues
  kReconnecting,
  kFinishing,
  kCompleted,  ///< every patch done or failed, record closed with a verdict
  kAborted,    ///< abort() or the operator gave up; record closed as aborted (partial)
  kFailed,     ///< an error ended the run (preflight, store, device gone beyond the timeout)
};
/// "idle", "preflight", "localise", "scanning", "paused", "reconnecting", "finishing", "completed",
/// "aborted", "failed".
const char* runStageName(RunStage stage);

/// One preflight check: what was checked, whether it passed, and when not, why and what to do.
struct PreflightItem {
  std::string check;  ///< "robot.connected", "plan.reachable", ...
  bool ok = true;
  std::string message;
  std::string action;
};

/// Progress report (onProgress): stage, patch k of N, times.
struct RunProgress {
  RunStage stage = RunStage::kIdle;
  int patch = 0;        ///< tour index of the patch being scanned (0-based)
  int patches = 0;      ///< patches this run scans
  int patchesDone = 0;  ///< done or failed (finished) so far, resumed ones included
  double elapsedS = 0;  ///< wall-clock seconds since start()
  double etaS = 0;      ///< remaining, from the kinematic model (plan's per-pass times) scaled by progress
  double preflightS = 0, localiseS = 0, scanS = 0, finishS = 0;  ///< wall seconds per stage
  std::string message;
};

/// A reported event (also appended to the record's events).
struct RunEvent {
  core::EventLevel level = core::EventLevel::kInfo;
  std::string kind;  ///< "state", "protective_stop", "retry", "patch_failed", "reconnect", ...
  std::string message;
};

/// The devices of the cell. All required (a missing one fails preflight naming it).
struct ScanRunDevices {
  std::shared_ptr<Robot> robot;
  std::shared_ptr<LineScanCamera> camera;
  std::shared_ptr<Strobe> strobe;
  std::shared_ptr<DepthCamera> depth;
};

/// What a pass is about to do (beforePass / passStarted hooks: the simulated cell sets its camera's pose
/// source here; tests inject faults).
struct PassSetup {
  int tourIndex = 0;
  int patchIndex = 0;
  int attempt = 0;                                                       ///< 0 for the first try
  Eigen::Isometry3d T_part_cameraStart = Eigen::Isometry3d::Identity();  ///< first line, as scanned
  double speedMps = 0;
  LineCameraConfig camera;
  /// The part pose the run scans with (localised or nominal): the pass is commanded at
  /// T_base_part x T_part_cameraStart (eq. 15).
  Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();
};

/// What a localiser found: the pose to scan with and how good it is (stored in the record).
struct PartPose {
  Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();
  double rmsM = 0;             ///< RMS of the registration residuals, metres
  std::string verdict = "ok";  ///< the localiser's verdict name ("ok", "ambiguous")
  std::string unobservable;    ///< degrees of freedom kept at their nominal value ("yaw"), empty when none
  std::string message;         ///< the localiser's note (why a degree of freedom is not observable)
};

/// Localises the part from one depth frame; returns the pose or an Error naming why (verdict message).
using LocaliserFn = std::function<core::Result<PartPose>(const DepthFrame& frame)>;

struct ScanRunConfig {
  core::Recipe recipe;                         ///< detection params, verdict rule, strobe, camera exposure
  std::shared_ptr<const core::Mesh> part;      ///< the CAD mesh (part frame, m) for exact mapping
  std::shared_ptr<const core::ScanPlan> plan;  ///< in the part frame
  std::string planHash;                        ///< computePlanHash() of the inputs the plan was made from
  core::CellDescription cell;                  ///< T_flange_camera, nominal T_base_part
  std::shared_ptr<core::RecordStore> store;    ///< required
  core::RunInfo runInfo;                       ///< part, software version, serials; patchCount is set here
  std::string resumeResultId;                  ///< non-empty: continue this interrupted run
  /// Localisation: with a localiser, the depth frame is localised; without, the cell's nominal T_base_part is
  /// used and recorded as "nominal" (a depth frame is still captured to check the camera works).
  LocaliserFn localiser;
  int maxPatches = 0;  ///< scan only the first N patches of the tour (0 = all); partial
  /// Passes the robot cannot follow where the part lies (core::checkReachability over this run's passes:
  /// inverse kinematics along the whole linear move with run-up and run-out, joint limits, singularities,
  /// joint flips, link collisions with the table and each other).
  /// true: each is stored as a kSkipped patch whose message names the reason (event "unreachable"), the
  /// reachable passes are scanned, the record is partial and the part cannot pass (undecided, unless its
  /// defects fail it); preflight's plan.reachable lists them as a warning and fails only when no pass is
  /// reachable. false: plan.reachable fails naming them (re-place the part or re-plan). Default true: the
  /// record says exactly which areas were not inspected, and a part with uninspected areas never passes.
  bool skipUnreachable = true;
  /// The reachability check's settings (sampling step, joint-flip step, clearances, link volumes). `home` is
  /// replaced by the robot's joints when the check runs, so the first pass's IK branch is the one nearest
  /// the robot.
  core::ReachabilityParams reachability;
  int maxRetries = 2;                     ///< camera rescans of a patch before it is marked failed
  double maxMissingLineFraction = 0.001;  ///< lost lines above this fraction of a frame -> rescan
  double reconnectTimeoutS = 10;          ///< wall seconds of reconnect attempts before giving up
  double approachClearanceM = 0.02;       ///< approach from this far behind the run-up start along -z
  double mergeDistanceM = 0.002;          ///< detections of one defect in overlapping passes merge within
  double motionTimeoutS = 120;            ///< wall seconds a single move may take
  int frameLines = 1024;                  ///< longest camera frame (passCameraConfig)
  bool storeImages = true;                ///< the image of every pass in the record
  /// While paused (a protective stop may wait long for someone) the run refreshes its heartbeat this often
  /// (s), so that the record is not judged abandoned (RecordStore::kHeartbeatTimeoutS).
  double pausedHeartbeatS = core::RecordStore::kHeartbeatTimeoutS / 4;
  /// "png" (lossless, OpenCV, zlib level pngCompression: 1 = fast) or "pgm" (binary PGM, uncompressed).
  std::string imageFormat = "png";
  int pngCompression = 1;
  std::function<void(const PassSetup&)> beforePass;   ///< before the camera starts
  std::function<void(const PassSetup&)> passStarted;  ///< after the pass's moveL was accepted
  std::function<void(const RunProgress&)> onProgress;
  std::function<void(const RunEvent&)> onEvent;
};

/// Wall seconds spent per step of the scan stage, summed over the patches of this run (profiling: what a
/// simulated scan costs; on a real cell the motion and acquisition terms are the robot's and camera's time).
struct RunTimings {
  double planS = 0;         ///< set by the caller (planning is not part of ScanRun)
  double moveS = 0;         ///< approach and run-up moves (commanded, awaited)
  double cameraSetupS = 0;  ///< camera configure, beforePass hook, patch marked scanning, camera start
  double acquireS = 0;      ///< waiting for frames (the simulator renders them here), detection excluded
  double detectS = 0;       ///< streaming detector (blocks and finish)
  double passEndS = 0;      ///< waiting for the pass's motion to end after the last frame
  double mapS = 0;          ///< mapping detections onto the mesh, automatic verdicts
  double encodeS = 0;       ///< encoding the pass image (PNG / PGM)
  double storeS = 0;        ///< RecordStore::recordPatch (image files, fsync, SQLite commit, heartbeat)
  double imageBytes = 0;    ///< bytes of all stored images
  double megapixels = 0;    ///< pixels acquired, millions
};

/// A pass of the run the robot cannot follow where the part lies (ScanRunConfig::skipUnreachable).
struct UnreachablePass {
  int tourIndex = 0;
  int patch = 0;      ///< index into plan.patches
  std::string fault;  ///< core::reachFaultName(): "no_ik", "joint_flip", "table_collision", ...
  std::string message;
};

/// The end of a run.
struct RunOutcome {
  std::string resultId;
  RunStage stage = RunStage::kIdle;
  core::Verdict verdict = core::Verdict::kUndecided;
  int patches = 0;      ///< in this run (maxPatches applied)
  int patchesDone = 0;  ///< status done
  int patchesFailed = 0;
  int patchesSkipped = 0;  ///< status skipped (unreachable where the part lies)
  int defects = 0;         ///< after merging across patches
  double cycleTimeS = 0;
  std::string localisation;                                       ///< "nominal", "localised"
  Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();  ///< the pose the run scanned with
  PartPose localised;  ///< the localiser's result (localisation == "localised")
  /// The kinematic model's time of the patches of this run (the plan's scan time per pass x patches, the
  /// skipped unreachable ones not counted once the run has finished).
  double modelScanTimeS = 0;
  int planPasses = 0;        ///< passes of the whole tour
  double planScanTimeS = 0;  ///< the kinematic model's time of the whole tour
  RunTimings timings;
  std::vector<PreflightItem> preflight;
  /// Passes of this run found unreachable (with the pose scanned with); skipped or, with skipUnreachable
  /// false, the reason preflight failed.
  std::vector<UnreachablePass> unreachable;
  std::optional<core::Error> error;  ///< why kFailed / kAborted
  std::vector<core::MappedDefect> mergedDefects;
};

/// SHA-256 of what a plan depends on: recipePlanHash(recipe) and the cell (robot, mount, part pose).
std::string computePlanHash(const core::Recipe& recipe, const core::CellDescription& cell);

/// The camera config of a pass: ROI widened to what the camera accepts (multiples of widthIncrementPx, at
/// least minWidthPx), the patch's line rate, exposure = min(recipe exposure, 80 % of the line period), and
/// frames of equal size that add up to the pass: n = ceil(lines / min(maxLinesPerFrame, frameLines))
/// frames of ceil(lines / n) lines, so the last frame is not mostly beyond the pass (frames stream to the
/// detector during the pass; lines past the pass's end are acquired for nothing). Pure.
LineCameraConfig passCameraConfig(const core::Patch& patch, const LineCameraLimits& limits, double exposureS,
                                  int frameLines = 1024);

class ScanRun {
 public:
  ScanRun(ScanRunDevices devices, ScanRunConfig config);
  /// Aborts a running run and joins its thread.
  ~ScanRun();
  ScanRun(const ScanRun&) = delete;
  ScanRun& operator=(const ScanRun&) = delete;

  /// Starts the run thread. kInvalidArgument when already started or the config lacks plan/part/store.
  core::Result<void> start();
  /// Blocks until the run has ended (completed, aborted or failed) and returns the outcome.
  RunOutcome wait();

  /// Pauses at the next patch boundary (the current pass completes).
  void pause();
  /// Continues after pause(), stop() or a protective / safeguard stop. kDeviceError when the robot is still
  /// in a safety stop (the operator unlocks it first); kInvalidArgument when not paused.
  core::Result<void> resume();
  /// Halts motion at once (Robot::stop, not an e-stop) and pauses; the interrupted patch is scanned again.
  void stop();
  /// Halts motion and ends the run as aborted (the record is closed, partial).
  void abort();

  RunStage stage() const;
  RunProgress progress() const;

  /// The preflight checks alone (devices, safety, plan freshness and reachability, line rates, strobe).
  std::vector<PreflightItem> preflight();

 private:
  void run();
  core::Result<void> localise();
  enum class PassResult { kDone, kRetry, kFailed, kInterrupted };
  PassResult scanPatch(int k, int attempt, core::PatchRecord& record, std::vector<core::ImageBlob>& images,
                       std::vector<core::DefectRecord>& defects, std::vector<core::MappedDefect>& mapped,
                       std::string& why);
  /// joint: moveJ to the IK solution nearest `seed` (the robot's joints when null).
  core::Result<void> moveTo(const Eigen::Isometry3d& T_base_tool, double v, double a, bool joint,
                            const JointVector* seed = nullptr);
  /// core::checkReachability over the passes of this run with the part at T_base_part, starting from the
  /// robot's joints `home`; fills reach_ (one entry per tour position of the run).
  core::Result<void> checkPasses(const Eigen::Isometry3d& T_base_part, const JointVector& home);
  /// The unreachable passes of reach_ as outcome entries, and one text naming them (for messages).
  std::vector<UnreachablePass> unreachablePasses() const;
  std::string describeUnreachable(const std::vector<UnreachablePass>& passes) const;
  int runPatchCount() const;
  /// After a motion / device error: pauses for safety stops, reconnects lost devices. OK = try again.
  core::Result<void> recover(const core::Error& error);
  core::Result<void> reconnect(Device& device);
  bool waitWhilePaused();  ///< false when aborted
  void setStage(RunStage stage, const std::string& message = {});
  void emitEvent(core::EventLevel level, const std::string& kind, const std::string& message);
  void reportProgress(const std::string& message = {});
  Eigen::Isometry3d poseInBase(const Eigen::Isometry3d& T_part_camera) const;

  ScanRunDevices devices_;
  ScanRunConfig config_;
  std::thread thread_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  RunStage stage_ = RunStage::kIdle;
  RunStage stageBeforePause_ = RunStage::kIdle;
  bool pauseRequested_ = false;
  bool paused_ = false;
  bool started_ = false;
  bool ended_ = false;
  std::atomic<bool> abort_{false};
  std::atomic<bool> stopRequested_{false};
  RunProgress progress_;
  RunOutcome outcome_;
  Eigen::Isometry3d T_base_part_ = Eigen::Isometry3d::Identity();
  std::vector<double> passTimesS_;              ///< kinematic model per tour position
  std::vector<core::PatchReachability> reach_;  ///< per tour position of the run (empty: not checked)
  double startWall_ = 0;
  core::Error lastError_;
  std::optional<core::RayCaster> caster_;
  std::unique_ptr<core::StreamingDetector> detector_;  ///< kept warm between passes of the same width
  int detectorWidth_ = 0;
  core::PixelFormat detectorFormat_ = core::PixelFormat::kMono8;
};

}  // namespace specscan::devices
