// The inspection run on the simulated cell: full scans, faults, recovery and the record it leaves.
#include <QTemporaryDir>
#include <QtTest>

#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>

#include "core/kinematics/reachability.h"
#include "core/mesh/mesh_loader.h"
#include "core/planning/scan_plan.h"
#include "core/records/record_store.h"
#include "core/registration/depth_io.h"
#include "core/registration/part_localiser.h"
#include "core/simulation/part_defects.h"
#include "devices/run/scan_run.h"
#include "devices/run/sim_cell.h"

using namespace specscan;

namespace {

struct PartData {
  std::shared_ptr<core::Mesh> mesh;
  std::shared_ptr<core::ScanPlan> plan;
  core::PartDefects defects;
  core::Recipe recipe;
};

// Plans are deterministic and slow to make: one per part for the whole test.
const PartData& partData(const std::string& name) {
  static std::map<std::string, PartData> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  PartData d;
  auto loaded = core::loadMesh(name);
  if (!loaded) qFatal("%s", loaded.error().toString().c_str());
  d.mesh = std::make_shared<core::Mesh>(loaded->mesh);
  d.recipe.partNumber = name;
  d.recipe.cad.reference = name;
  d.recipe.plan.coverageRounds = 1;
  d.recipe.plan.sampling.count = 20000;
  d.recipe.detection =
      core::detectorPreset(core::DetectorPreset::kDarkField, core::DetectorStrategy::kDefault);
  d.recipe.camera.exposureS = 100e-6;
  core::JobContext job;
  auto plan = core::planScan(*d.mesh, d.recipe.plan, job);
  if (!plan) qFatal("%s", plan.error().toString().c_str());
  d.plan = std::make_shared<core::ScanPlan>(std::move(*plan));
  auto defects = core::generateRandomDefects(*d.mesh, core::DefectCounts{}, core::DefectSizeRanges{}, 1);
  if (!defects) qFatal("%s", defects.error().toString().c_str());
  d.defects = *defects;
  return cache.emplace(name, std::move(d)).first->second;
}

struct Harness {
  QTemporaryDir dir;
  std::unique_ptr<devices::SimCell> sim;
  devices::ScanRunConfig config;
  std::shared_ptr<core::RecordStore> store;
  std::mutex eventsMutex;
  std::vector<devices::RunEvent> events;

  bool hasEvent(const std::string& kind) {
    std::lock_guard<std::mutex> lock(eventsMutex);
    for (const auto& e : events)
      if (e.kind == kind) return true;
    return false;
  }
};

// The localiser of the simulated cell: the depth frame as an organised cloud, localisePart with the cell's
// expected table plane.
devices::LocaliserFn cellLocaliser(const core::CellDescription& cell,
                                   std::shared_ptr<const core::Mesh> mesh) {
  return [cell, mesh](const devices::DepthFrame& f) -> core::Result<devices::PartPose> {
    core::DepthIntrinsics K = cell.depthIntrinsics;
    auto cloud = core::depthImageToCloud(f.depthM, f.width, f.height, K);
    if (!cloud) return cloud.error();
    core::LocaliseParams params;
    const Eigen::Isometry3d T_depth_base = cell.T_base_depth.inverse();
    const Eigen::Vector3d n = (T_depth_base.linear() * cell.tableNormal_base).normalized();
    params.expectTable = true;
    params.expectedNormal = n;
    params.expectedD = -n.dot(T_depth_base * cell.tablePoint_base);
    params.T_base_depth = cell.T_base_depth;
    core::JobContext job;
    auto loc = core::localisePart(*cloud, K, *mesh, T_depth_base * cell.T_base_part, params, job);
    if (!loc) return loc.error();
    if (auto r = core::requireLocalised(*loc); !r) return r.error();
    devices::PartPose p;
    p.T_base_part = loc->T_base_part;
    p.rmsM = loc->rmsM;
    return p;
  };
}

std::unique_ptr<Harness> makeHarness(const std::string& part, int maxPatches,
                                     std::vector<devices::SimFault> faults = {},
                                     core::OpenMode mode = core::OpenMode::kReadWrite,
                                     std::optional<Eigen::Isometry3d> T_base_partActual = {}) {
  auto h = std::make_unique<Harness>();
  const PartData& d = partData(part);
  core::CellDescription cell;
  devices::SimCellOptions so;
  so.faults = std::move(faults);
  so.T_base_partActual = T_base_partActual;
  auto sim = devices::SimCell::create(cell, *d.mesh, d.defects, d.recipe.plan.patches.optics, so);
  if (!sim) qFatal("%s", sim.error().toString().c_str());
  h->sim = std::move(*sim);
  const std::string db = h->dir.filePath("records.db").toStdString();
  if (mode == core::OpenMode::kReadOnly) (void)core::RecordStore::open(db);  // create it first
  auto store = core::RecordStore::open(db, mode);
  if (!store) qFatal("%s", store.error().toString().c_str());
  h->store = std::shared_ptr<core::RecordStore>(std::move(*store));
  auto& c = h->config;
  c.recipe = d.recipe;
  c.part = d.mesh;
  c.plan = d.plan;
  c.cell = cell;
  c.planHash = devices::computePlanHash(d.recipe, cell);
  c.store = h->store;
  c.maxPatches = maxPatches;
  c.runInfo.part.serialNumber = "T-1";
  c.runInfo.part.productId = part;
  c.runInfo.recipe = {part, 1, "0", ""};
  c.runInfo.simulated = true;
  c.reconnectTimeoutS = 3;
  Harness* raw = h.get();
  c.onEvent = [raw](const devices::RunEvent& e) {
    std::lock_guard<std::mutex> lock(raw->eventsMutex);
    raw->events.push_back(e);
  };
  h->sim->attach(c);
  return h;
}

// Reachability settings under which some, but not all, of the first `n` passes count as unreachable (a
// stricter joint-flip step than the cell's): found on the plan itself, so the test does not depend on how
// the planner lays out the passes.
/// Reachability parameters under which some but not all of the first n passes of the tour are unreachable
/// (a stricter joint-flip limit splits them); n is the smallest of a few window sizes that allows it, so the
/// search holds whatever the planner puts first.
std::optional<core::ReachabilityParams> paramsWithSomeUnreachable(const PartData& d, int& n,
                                                                  int& unreachable) {
  core::CellDescription cell;
  for (int window : {6, 10, 16, 24}) {
    if (static_cast<size_t>(window) > d.plan->tour.order.size()) break;
    core::ScanPlan first;
    first.params = d.plan->params;
    first.patches = d.plan->patches;
    first.stats = d.plan->stats;
    first.tour = d.plan->tour;
    first.tour.order.resize(static_cast<size_t>(window));
    first.tour.reversed.resize(static_cast<size_t>(window));
    for (double step = 0.05; step > 1e-4; step *= 0.7) {
      core::ReachabilityParams p;
      p.home = devices::SimRobotOptions{}.qInitial;
      p.maxJointStepRad = step;
      core::JobContext job;
      auto r = core::checkReachability(first, cell, p, job);
      if (!r) return std::nullopt;
      if (r->unreachable > 0 && r->reachable > 0) {
        unreachable = static_cast<int>(r->unreachable);
        n = window;
        return p;
      }
    }
  }
  return std::nullopt;
}

void verifyRecord(Harness& h, const devices::RunOutcome& o) {
  auto integrity = h.store->checkIntegrity();
  QVERIFY(integrity);
  QVERIFY(integrity->ok());
  auto images = h.store->verifyImages(o.resultId);
  QVERIFY(images);
  QVERIFY(images->ok());
  QCOMPARE(images->checked, o.patchesDone);
}

}  // namespace

class TestScanRun : public QObject {
  Q_OBJECT

 private slots:
  void scansEachDemoPart_data() {
    QTest::addColumn<QString>("part");
    QTest::newRow("mirror") << "demo:mirror";
    QTest::newRow("mouse") << "demo:mouse";
    QTest::newRow("bottle") << "demo:bottle";
  }
  void scansEachDemoPart() {
    QFETCH(QString, part);
    auto h = makeHarness(part.toStdString(), 3);
    std::atomic<int> progressCalls{0};
    std::atomic<bool> sawEta{false};
    h->config.onProgress = [&](const devices::RunProgress& p) {
      ++progressCalls;
      if (p.stage == devices::RunStage::kScanning && p.etaS > 0) sawEta = true;
    };
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    QVERIFY(!run.start());  // only once
    const auto o = run.wait();
    QVERIFY2(o.stage == devices::RunStage::kCompleted, o.error ? o.error->toString().c_str() : "");
    QCOMPARE(o.patches, 3);
    // Passes the arm cannot reach where the part lies are recorded as skipped (the record is partial).
    QCOMPARE(o.patchesDone + o.patchesSkipped, 3);
    QVERIFY(o.patchesDone >= 1);
    QCOMPARE(o.localisation, std::string("nominal"));
    if (o.patchesSkipped == 0) QVERIFY(o.verdict != core::Verdict::kUndecided);
    QVERIFY(progressCalls > 3);
    QVERIFY(sawEta);
    for (const auto& item : o.preflight) QVERIFY2(item.ok, item.check.c_str());
    verifyRecord(*h, o);
    auto detail = h->store->loadRun(o.resultId);
    QVERIFY(detail);
    QCOMPARE(detail->summary.state, core::RunState::kCompleted);
    QVERIFY(detail->summary.partial);  // 3 of the tour's patches
    QCOMPARE(detail->summary.patchesDone, o.patchesDone);
  }

  void longerScanOfEachDemoPartCompletes_data() {
    QTest::addColumn<QString>("part");
    QTest::newRow("mirror") << "demo:mirror";
    QTest::newRow("mouse") << "demo:mouse";
    QTest::newRow("bottle") << "demo:bottle";
  }
  void longerScanOfEachDemoPartCompletes() {
    // The whole tour passes preflight (every pass followed in joint space with the nominal pose; the
    // unreachable ones are named and will be skipped), and the first passes are scanned with the robot
    // agreeing with the check: every pass is done or skipped as unreachable, none refused mid-run.
    QFETCH(QString, part);
    auto whole = makeHarness(part.toStdString(), 0);
    devices::ScanRun check(whole->sim->devices(), whole->config);
    int unreachable = -1;
    for (const auto& item : check.preflight()) {
      QVERIFY2(item.ok, (item.check + ": " + item.message).c_str());
      if (item.check == "plan.reachable") {
        unreachable = item.message.empty() ? 0 : std::stoi(item.message);
      }
    }
    const size_t passes = partData(part.toStdString()).plan->tour.order.size();
    qInfo("%s: %d of %zu passes unreachable in the default cell", qPrintable(part), unreachable, passes);
    QVERIFY(unreachable >= 0);
    QVERIFY(unreachable < static_cast<int>(passes));

    auto h = makeHarness(part.toStdString(), 12);
    h->config.localiser = cellLocaliser(h->config.cell, h->config.part);
    if (part == "demo:bottle") h->config.localiser = {};  // round: its yaw is not observable (app/cli)
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QVERIFY2(o.stage == devices::RunStage::kCompleted, o.error ? o.error->toString().c_str() : "");
    QCOMPARE(o.patchesDone + o.patchesFailed + o.patchesSkipped, 12);
    QCOMPARE(o.patchesFailed, 0);
    QVERIFY(o.patchesDone >= 1);
    QCOMPARE(static_cast<int>(o.unreachable.size()), o.patchesSkipped);
    if (o.patchesSkipped > 0) QCOMPARE(o.verdict == core::Verdict::kPass, false);
    verifyRecord(*h, o);
  }

  void unreachablePassesAreSkippedAndRecorded() {
    const PartData& d = partData("demo:mirror");
    int expected = 0;
    int n = 0;
    auto params = paramsWithSomeUnreachable(d, n, expected);
    QVERIFY2(params, "no joint-flip step splits the first passes");
    auto h = makeHarness("demo:mirror", n);
    h->config.reachability = *params;
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QVERIFY2(o.stage == devices::RunStage::kCompleted, o.error ? o.error->toString().c_str() : "");
    QCOMPARE(o.patchesSkipped, expected);
    QCOMPARE(static_cast<int>(o.unreachable.size()), expected);
    QCOMPARE(o.patchesDone, n - expected);
    QVERIFY(o.verdict != core::Verdict::kPass);  // areas not inspected: the part cannot pass
    QVERIFY(h->hasEvent("unreachable"));
    bool warned = false;
    for (const auto& item : o.preflight)
      if (item.check == "plan.reachable") {
        QVERIFY(item.ok);  // a warning: the rest is scanned
        warned = item.message.find("tour positions") != std::string::npos;
      }
    QVERIFY(warned);
    auto detail = h->store->loadRun(o.resultId);
    QVERIFY(detail);
    QVERIFY(detail->summary.partial);
    int skipped = 0;
    for (const auto& p : detail->patches)
      if (p.status == core::PatchStatus::kSkipped) {
        ++skipped;
        QVERIFY2(p.message.find("unreachable (") != std::string::npos, p.message.c_str());
      }
    QCOMPARE(skipped, expected);
    verifyRecord(*h, o);

    // Not allowed to skip: preflight fails naming the passes and what to do; nothing moves.
    auto strict = makeHarness("demo:mirror", n);
    strict->config.reachability = *params;
    strict->config.skipUnreachable = false;
    devices::ScanRun refused(strict->sim->devices(), strict->config);
    QVERIFY(refused.start());
    const auto r = refused.wait();
    QCOMPARE(r.stage, devices::RunStage::kAborted);
    QVERIFY(r.error);
    QVERIFY2(r.error->message.find("plan.reachable") != std::string::npos, r.error->message.c_str());
    QVERIFY(r.error->message.find("joint_flip") != std::string::npos);
    QVERIFY(r.error->message.find("re-place the part") != std::string::npos);
  }

  void databaseFullFailsCleanlyAndResumes() {
    // The records disk "fills up" after two patches (the database capped at its size then): the run fails
    // naming it, nothing stored is damaged or lost, and after space is freed the run resumes to the end.
    constexpr int kPatches = 30;
    auto h = makeHarness("demo:mirror", kPatches);
    std::atomic<bool> capped{false};
    auto store = h->store;
    std::string resultId;
    h->config.onProgress = [&capped, &resultId, store](const devices::RunProgress& p) {
      if (p.stage != devices::RunStage::kScanning || p.patchesDone < 2 || capped.exchange(true)) return;
      (void)store->setMaxPageCount(1);  // SQLite keeps the current size: no page more
      // Another writer takes what room is left in the pages (as a disk fills up).
      auto runs = store->listRuns();
      if (!runs || runs->empty()) return;
      resultId = runs->front().resultId;
      for (size_t len : {2000, 200, 20})
        while (store->appendEvent(resultId, core::EventLevel::kInfo, "fill", std::string(len, 'x')))
          ;
    };
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QVERIFY(capped);
    QCOMPARE(o.stage, devices::RunStage::kFailed);
    QVERIFY(o.error);
    QVERIFY2(o.error->message.find("full") != std::string::npos, o.error->toString().c_str());
    QCOMPARE(o.error->code, core::ErrorCode::kIoError);
    qInfo("%s", o.error->toString().c_str());
    auto integrity = h->store->checkIntegrity();
    QVERIFY(integrity);
    QVERIFY2(integrity->ok(),
             integrity->integrityErrors.empty() ? "" : integrity->integrityErrors[0].c_str());
    auto detail = h->store->loadRun(o.resultId);
    QVERIFY(detail);
    QCOMPARE(detail->summary.state, core::RunState::kProcessing);  // resumable
    int done = 0;
    for (const auto& p : detail->patches) done += p.status == core::PatchStatus::kDone;
    QVERIFY2(done >= 2 && done < kPatches, std::to_string(done).c_str());
    auto images = h->store->verifyImages(o.resultId);
    QVERIFY(images);
    QVERIFY(images->ok());
    QCOMPARE(images->checked, done);

    QVERIFY(h->store->setMaxPageCount(1LL << 30));  // space freed
    auto h2 = makeHarness("demo:mirror", kPatches);
    h2->config.store = h->store;
    h2->config.resumeResultId = o.resultId;
    devices::ScanRun again(h2->sim->devices(), h2->config);
    QVERIFY(again.start());
    const auto o2 = again.wait();
    QVERIFY2(o2.stage == devices::RunStage::kCompleted, o2.error ? o2.error->toString().c_str() : "");
    QCOMPARE(o2.patchesDone + o2.patchesSkipped, kPatches);
    QCOMPARE(o2.patchesFailed, 0);
    auto after = h->store->loadRun(o.resultId);
    QVERIFY(after);
    QCOMPARE(after->summary.state, core::RunState::kCompleted);
    verifyRecord(*h, o2);
    // Scratches are stored with their axes (through the position) and the resumed run merges the stored
    // ones by them: a scratch seen only before the failure keeps its length.
    std::set<int> before;
    for (const auto& p : detail->patches)
      if (p.status == core::PatchStatus::kDone) before.insert(p.index);
    int storedScratches = 0;
    for (const auto& d : after->defects) {
      const core::DefectRecord& x = d.defect;
      if (!x.hasPosition) continue;
      QCOMPARE(x.hasAxis, x.defectClass == "scratch");
      if (!x.hasAxis) continue;
      storedScratches += before.count(d.patchIndex) ? 1 : 0;
      const Eigen::Vector3d u = x.axisB - x.axisA;
      QVERIFY(u.norm() > 0.0);
      const double t = std::clamp((x.position - x.axisA).dot(u) / u.squaredNorm(), 0.0, 1.0);
      QVERIFY2((x.axisA + t * u - x.position).norm() < 1e-3, std::to_string(d.id).c_str());
    }
    QVERIFY(storedScratches > 0);
    int oldOnly = 0;
    for (const core::MappedDefect& m : o2.mergedDefects) {
      if (m.defectClass != core::DefectClass::kScratch) continue;
      if (!std::all_of(m.passes.begin(), m.passes.end(), [&](int k) { return before.count(k) > 0; }))
        continue;
      ++oldOnly;
      QVERIFY(m.endA != m.endB);
    }
    QVERIFY(oldOnly > 0);
  }

  void reconnectGiveUpFailsAndResumes() {
    // The line camera is lost on pass 1 and stays off past the reconnect timeout: the run ends failed with
    // the cause, the finished pass is kept, and the run resumes once the camera is back.
    auto h = makeHarness("demo:mirror", 3, {{devices::SimFault::Kind::kCameraLoss, 1}});
    h->config.reconnectTimeoutS = 1.0;
    auto hook = h->config.passStarted;
    auto camera = h->sim->camera;
    h->config.passStarted = [hook, camera](const devices::PassSetup& s) {
      if (s.tourIndex == 1) camera->setConnectFailure(true);  // the cable stays unplugged
      hook(s);
    };
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QCOMPARE(o.stage, devices::RunStage::kFailed);
    QVERIFY(o.error);
    QVERIFY2(o.error->message.find("gave up reconnecting line camera") != std::string::npos,
             o.error->toString().c_str());
    QVERIFY(h->hasEvent("disconnect"));
    auto detail = h->store->loadRun(o.resultId);
    QVERIFY(detail);
    QCOMPARE(detail->summary.state, core::RunState::kProcessing);
    bool recorded = false;
    for (const auto& e : detail->events)
      recorded |= e.kind == "error" && e.message.find("gave up reconnecting") != std::string::npos;
    QVERIFY(recorded);
    QCOMPARE(detail->patches[0].status, core::PatchStatus::kDone);
    QVERIFY(detail->patches[1].status == core::PatchStatus::kPending ||
            detail->patches[1].status == core::PatchStatus::kScanning);
    QCOMPARE(o.patchesDone, 1);
    verifyRecord(*h, o);

    camera->setConnectFailure(false);
    auto h2 = makeHarness("demo:mirror", 3);
    h2->config.store = h->store;
    h2->config.resumeResultId = o.resultId;
    devices::ScanRun again(h2->sim->devices(), h2->config);
    QVERIFY(again.start());
    const auto o2 = again.wait();
    QVERIFY2(o2.stage == devices::RunStage::kCompleted, o2.error ? o2.error->toString().c_str() : "");
    QCOMPARE(o2.patchesDone, 3);
    verifyRecord(*h, o2);
  }

  void protectiveStopPausesAndRescans() {
    auto h = makeHarness("demo:mirror", 3, {{devices::SimFault::Kind::kProtectiveStop, 1}});
    devices::ScanRun run(h->sim->devices(), h->config);
    std::atomic<bool> refusedWhileStopped{false};
    std::atomic<bool> done{false};
    std::thread op([&] {
      while (!done) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (run.stage() != devices::RunStage::kPaused) continue;
        // Nothing is reset automatically: resume is refused until the operator unlocks the stop.
        auto r = run.resume();
        if (!r && r.error().code == core::ErrorCode::kDeviceError) refusedWhileStopped = true;
        QVERIFY(h->sim->robot->unlockProtectiveStop());
        (void)run.resume();
      }
    });
    QVERIFY(run.start());
    const auto o = run.wait();
    done = true;
    op.join();
    QVERIFY2(o.stage == devices::RunStage::kCompleted, o.error ? o.error->toString().c_str() : "");
    QVERIFY(refusedWhileStopped);
    QVERIFY(h->hasEvent("protective_stop"));
    QVERIFY(h->hasEvent("rescan"));
    QCOMPARE(o.patchesDone, 3);
    verifyRecord(*h, o);
  }

  void pausedRunKeepsItsHeartbeat() {
    // A long protective stop must not make a live run look abandoned: the heartbeat moves while paused.
    auto h = makeHarness("demo:mirror", 2, {{devices::SimFault::Kind::kProtectiveStop, 1}});
    h->config.pausedHeartbeatS = 0.05;
    devices::ScanRun run(h->sim->devices(), h->config);
    std::atomic<bool> done{false};
    std::atomic<int> beatsSeen{0};
    std::thread op([&] {
      std::string last;
      while (!done) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
        if (run.stage() != devices::RunStage::kPaused) continue;
        // Stay paused for a while and watch the stored heartbeat.
        for (int i = 0; i < 15; ++i) {
          std::this_thread::sleep_for(std::chrono::milliseconds(40));
          auto runs = h->config.store->listRuns();
          if (!runs || runs->empty()) continue;
          const std::string beat = runs->front().heartbeatTimeUtc;
          if (!last.empty() && beat != last) ++beatsSeen;
          last = beat;
          QVERIFY(!runs->front().interrupted);
        }
        QVERIFY(h->sim->robot->unlockProtectiveStop());
        (void)run.resume();
      }
    });
    QVERIFY(run.start());
    const auto o = run.wait();
    done = true;
    op.join();
    QVERIFY2(o.stage == devices::RunStage::kCompleted, o.error ? o.error->toString().c_str() : "");
    QVERIFY2(beatsSeen >= 3,
             qPrintable(QString("heartbeat changed %1 times while paused").arg(beatsSeen.load())));
    verifyRecord(*h, o);
  }

  void packetLossRescansThenFails() {
    auto h = makeHarness("demo:mirror", 2, {{devices::SimFault::Kind::kPacketLoss, 0, 0.3}});
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QCOMPARE(o.stage, devices::RunStage::kCompleted);
    QCOMPARE(o.patchesFailed, 1);
    QCOMPARE(o.patchesDone, 1);
    QVERIFY(h->hasEvent("retry"));
    QVERIFY(h->hasEvent("patch_failed"));
    auto detail = h->store->loadRun(o.resultId);
    QVERIFY(detail);
    QCOMPARE(detail->patches[0].status, core::PatchStatus::kFailed);
    QCOMPARE(detail->patches[0].retries, 2);
    QVERIFY(!detail->patches[0].message.empty());
    QVERIFY(o.verdict != core::Verdict::kPass);  // unscanned surface cannot pass
    verifyRecord(*h, o);
  }

  void cameraLossReconnects() {
    auto h = makeHarness("demo:mirror", 2, {{devices::SimFault::Kind::kCameraLoss, 1}});
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QVERIFY2(o.stage == devices::RunStage::kCompleted, o.error ? o.error->toString().c_str() : "");
    QCOMPARE(o.patchesDone, 2);
    QVERIFY(h->hasEvent("reconnect"));
    verifyRecord(*h, o);
  }

  void robotDisconnectReconnects() {
    auto h = makeHarness("demo:mirror", 2, {{devices::SimFault::Kind::kRobotDisconnect, 0}});
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QVERIFY2(o.stage == devices::RunStage::kCompleted, o.error ? o.error->toString().c_str() : "");
    QCOMPARE(o.patchesDone, 2);
    QVERIFY(h->hasEvent("disconnect"));
    QVERIFY(h->hasEvent("reconnect"));
    verifyRecord(*h, o);
  }

  void depthCameraMissingNamedInPreflight() {
    auto h = makeHarness("demo:mirror", 1, {{devices::SimFault::Kind::kDepthMissing, 0}});
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QCOMPARE(o.stage, devices::RunStage::kAborted);
    QVERIFY(o.error);
    QVERIFY2(o.error->message.find("depth camera") != std::string::npos, o.error->message.c_str());
    bool named = false;
    for (const auto& item : o.preflight) named |= item.check == "depth_camera.connected" && !item.ok;
    QVERIFY(named);
    auto detail = h->store->loadRun(o.resultId);
    QVERIFY(detail);
    QCOMPARE(detail->summary.state, core::RunState::kAborted);
  }

  void stalePlanRefused() {
    auto h = makeHarness("demo:mirror", 1);
    h->config.planHash = "0000";
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QCOMPARE(o.stage, devices::RunStage::kAborted);
    QVERIFY(o.error->message.find("plan.fresh") != std::string::npos);
  }

  void unreachablePartNamed() {
    auto h = makeHarness("demo:mirror", 2);
    h->config.cell.T_base_part.translation() = Eigen::Vector3d(0, -2.0, 0);
    h->config.planHash = devices::computePlanHash(h->config.recipe, h->config.cell);
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QCOMPARE(o.stage, devices::RunStage::kAborted);
    QVERIFY2(o.error->message.find("plan.reachable") != std::string::npos, o.error->message.c_str());
    QVERIFY(o.error->message.find("tour positions 0, 1") != std::string::npos);
  }

  void readOnlyDatabaseFailsCleanly() {
    auto h = makeHarness("demo:mirror", 1, {}, core::OpenMode::kReadOnly);
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QCOMPARE(o.stage, devices::RunStage::kFailed);
    QVERIFY(o.error);
    QVERIFY(o.resultId.empty());
    auto runs = h->store->listRuns();
    QVERIFY(runs);
    QVERIFY(runs->empty());  // no partial record
  }

  void abortClosesTheRecord() {
    auto h = makeHarness("demo:mirror", 4);
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    while (run.progress().patch < 1 && run.stage() != devices::RunStage::kCompleted)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    run.abort();
    const auto o = run.wait();
    QVERIFY(o.stage == devices::RunStage::kAborted || o.stage == devices::RunStage::kCompleted);
    verifyRecord(*h, o);
  }

  void placedPartIsLocalisedAndScannedThere() {
    // The part lies 6 mm / -4 mm / 2 deg off its nominal pose: the run finds it and commands every pass
    // there.
    core::CellDescription cell;
    Eigen::Isometry3d actual = cell.T_base_part;
    actual.linear() =
        Eigen::AngleAxisd(2.0 * 3.14159265358979323846 / 180, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        actual.linear();
    actual.translation() += Eigen::Vector3d(0.006, -0.004, 0);
    auto h = makeHarness("demo:mirror", 2, {}, core::OpenMode::kReadWrite, actual);
    h->config.localiser = cellLocaliser(h->config.cell, h->config.part);
    std::vector<Eigen::Isometry3d> commanded;
    auto hook = h->config.beforePass;
    h->config.beforePass = [&commanded, hook](const devices::PassSetup& s) {
      commanded.push_back(s.T_base_part);
      hook(s);
    };
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QVERIFY2(o.stage == devices::RunStage::kCompleted, o.error ? o.error->toString().c_str() : "");
    QCOMPARE(o.localisation, std::string("localised"));
    const double errM = (o.T_base_part.translation() - actual.translation()).norm();
    QVERIFY2(errM < 1e-3, std::to_string(errM).c_str());
    QVERIFY(Eigen::AngleAxisd(o.T_base_part.linear().transpose() * actual.linear()).angle() <
            0.2 * 3.14159265358979323846 / 180);
    QCOMPARE(commanded.size(), size_t(2));
    for (const auto& T : commanded) QVERIFY(T.isApprox(o.T_base_part));
    auto detail = h->store->loadRun(o.resultId);
    QVERIFY(detail);
    bool recorded = false;
    for (const auto& e : detail->events)
      recorded |= e.kind == "localisation" && e.message.find("\"localised\"") != std::string::npos &&
                  e.message.find("rms_mm") != std::string::npos;
    QVERIFY(recorded);
    verifyRecord(*h, o);
  }

  void withoutLocaliserTheNominalPoseIsRecorded() {
    auto h = makeHarness("demo:mirror", 1);
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QCOMPARE(o.stage, devices::RunStage::kCompleted);
    QCOMPARE(o.localisation, std::string("nominal"));
    QVERIFY(o.T_base_part.isApprox(h->config.cell.T_base_part));
    auto detail = h->store->loadRun(o.resultId);
    QVERIFY(detail);
    bool recorded = false;
    for (const auto& e : detail->events)
      recorded |= e.kind == "localisation" && e.message.find("\"nominal\"") != std::string::npos;
    QVERIFY(recorded);
  }

  void failedLocalisationAbortsNamingIt() {
    auto h = makeHarness("demo:mirror", 1);
    h->config.localiser = [](const devices::DepthFrame&) -> core::Result<devices::PartPose> {
      return core::makeError(core::ErrorCode::kNotFound, "no hole where the part should be");
    };
    devices::ScanRun run(h->sim->devices(), h->config);
    QVERIFY(run.start());
    const auto o = run.wait();
    QCOMPARE(o.stage, devices::RunStage::kAborted);
    QVERIFY(o.error);
    QVERIFY2(o.error->toString().find("localising the part") != std::string::npos,
             o.error->toString().c_str());
  }

  void passFramesAddUpToThePass() {
    core::Patch p;
    p.lines = 2100;
    p.lineRateHz = 5000;
    p.roiWidthPx = 500;
    devices::LineCameraLimits lim;
    const auto cfg = devices::passCameraConfig(p, lim, 100e-6, 1024);
    QCOMPARE(cfg.linesPerFrame, 700);  // 3 frames of 700, not 1024 + 1024 + 52 (and 972 lines wasted)
    QCOMPARE(devices::passCameraConfig(p, lim, 100e-6, 256).linesPerFrame, 234);  // 9 frames
  }

  void resumeRefusesAFinishedRunOrAnotherPlan() {
    // Resuming a killed process's run is covered by app.CliScan (SIGKILL); here the refusals.
    auto h = makeHarness("demo:mirror", 1);
    devices::ScanRun first(h->sim->devices(), h->config);
    QVERIFY(first.start());
    const auto done = first.wait();
    QCOMPARE(done.stage, devices::RunStage::kCompleted);
    auto h2 = makeHarness("demo:mirror", 1);
    h2->config.store = h->store;
    h2->config.resumeResultId = done.resultId;
    devices::ScanRun again(h2->sim->devices(), h2->config);
    QVERIFY(again.start());
    const auto o = again.wait();
    QCOMPARE(o.stage, devices::RunStage::kFailed);
    QVERIFY(o.error);
    auto h3 = makeHarness("demo:mirror", 1);
    h3->config.store = h->store;
    h3->config.resumeResultId = done.resultId;
    h3->config.cell.T_base_part.translation().x() += 0.01;
    h3->config.planHash = devices::computePlanHash(h3->config.recipe, h3->config.cell);
    devices::ScanRun other(h3->sim->devices(), h3->config);
    QVERIFY(other.start());
    const auto o3 = other.wait();
    QCOMPARE(o3.stage, devices::RunStage::kFailed);
    QVERIFY2(o3.error->message.find("another plan") != std::string::npos, o3.error->message.c_str());
  }
};

QTEST_GUILESS_MAIN(TestScanRun)
#include "tst_scan_run.moc"
