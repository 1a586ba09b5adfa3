#include "app/cli/cli_scan.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>

#include "app/cli/cli_common.h"
#include "app/cli/cli_localise.h"
#include "core/common/job_context.h"
#include "core/mesh/mesh_loader.h"
#include "core/planning/scan_plan.h"
#include "core/records/recipe.h"
#include "core/records/record_store.h"
#include "core/registration/depth_io.h"
#include "core/registration/part_localiser.h"
#include "core/simulation/part_defects.h"
#include "core/version.h"
#include "devices/run/scan_run.h"
#include "devices/run/sim_cell.h"

namespace specscan::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

QJsonObject timingsJson(const devices::RunTimings& t) {
  QJsonObject j;
  j["plan_s"] = t.planS;
  j["move_s"] = t.moveS;
  j["camera_setup_s"] = t.cameraSetupS;
  j["acquire_s"] = t.acquireS;
  j["detect_s"] = t.detectS;
  j["pass_end_s"] = t.passEndS;
  j["map_s"] = t.mapS;
  j["encode_s"] = t.encodeS;
  j["store_s"] = t.storeS;
  j["image_mb"] = t.imageBytes * 1e-6;
  j["megapixels"] = t.megapixels;
  return j;
}

// The localiser of the simulated cell: depth frame -> organised cloud -> localisePart with the cell's
// expected table. A footprint whose yaw is not observable (a round bottle) is accepted with the nominal yaw:
// its scan does not depend on it.
devices::LocaliserFn makeLocaliser(const core::CellDescription& cell, std::shared_ptr<const core::Mesh> part,
                                   uint64_t seed) {
  return [cell, part, seed](const devices::DepthFrame& f) -> core::Result<devices::PartPose> {
    core::DepthIntrinsics K = cell.depthIntrinsics;
    K.width = f.width;
    K.height = f.height;
    auto cloud = core::depthImageToCloud(f.depthM, f.width, f.height, K);
    if (!cloud) return core::Error(cloud.error()).withContext("back-projecting the depth frame");
    core::LocaliseParams params = cellLocaliseParams(cell);
    params.seed = seed;
    params.keepBoundaries = false;
    core::JobContext job;
    auto loc =
        core::localisePart(*cloud, K, *part, cell.T_base_depth.inverse() * cell.T_base_part, params, job);
    if (!loc) return loc.error();
    devices::PartPose pose;
    pose.T_base_part = loc->T_base_part;
    pose.rmsM = std::isfinite(loc->rmsM) ? loc->rmsM : 0.0;
    pose.verdict = core::localiseVerdictName(loc->verdict);
    if (loc->verdict == core::LocaliseVerdict::kAmbiguous && loc->unobservable == "yaw") {
      pose.unobservable = "yaw";
      pose.message = loc->message +
                     "; scanned with the nominal yaw (the footprint is symmetric, so the scan "
                     "does not depend on it)";
      return pose;
    }
    if (auto r = core::requireLocalised(*loc); !r)
      return core::Error(r.error()).withContext(std::string("localisation verdict ") +
                                                core::localiseVerdictName(loc->verdict));
    pose.message = loc->message;
    return pose;
  };
}

QJsonObject outcomeJson(const devices::RunOutcome& o, const QString& db) {
  QJsonObject j;
  j["result_id"] = QString::fromStdString(o.resultId);
  j["state"] = devices::runStageName(o.stage);
  j["patches"] = o.patches;
  j["patches_done"] = o.patchesDone;
  j["patches_failed"] = o.patchesFailed;
  j["patches_skipped"] = o.patchesSkipped;
  // The passes not inspected because the robot cannot follow them where the part lies (skipped patches).
  QJsonArray unreachable;
  for (const devices::UnreachablePass& u : o.unreachable) {
    QJsonObject e;
    e["tour_index"] = u.tourIndex;
    e["patch"] = u.patch;
    e["fault"] = QString::fromStdString(u.fault);
    e["message"] = QString::fromStdString(u.message);
    unreachable.append(e);
  }
  j["unreachable"] = unreachable;
  j["defects"] = o.defects;
  j["verdict"] = core::verdictName(o.verdict);
  j["cycle_time_s"] = o.cycleTimeS;
  j["localisation"] = QString::fromStdString(o.localisation);
  if (o.localisation == "localised") {
    j["localisation_verdict"] = QString::fromStdString(o.localised.verdict);
    j["localisation_rms_mm"] = o.localised.rmsM * 1e3;
    j["unobservable"] = QString::fromStdString(o.localised.unobservable);
  }
  j["model_scan_time_s"] = o.modelScanTimeS;
  j["plan_passes"] = o.planPasses;
  j["plan_scan_time_s"] = o.planScanTimeS;
  j["simulated"] = true;
  j["db"] = db;
  if (o.error) j["error"] = QString::fromStdString(o.error->toString());
  return j;
}

}  // namespace

QString defaultRecordsDb() {
  return QString::fromStdString(core::defaultRecordsPath());
}

QJsonObject simSetupToJson(const SimScanSetup& setup) {
  QJsonObject sim;
  sim["seed"] = QString::number(setup.seed);
  sim["max_patches"] = setup.maxPatches;
  sim["localise"] = setup.localise;
  sim["place"] = QJsonArray{setup.placeXM, setup.placeYM, setup.placeYawRad};
  sim["defects"] = QJsonDocument::fromJson(QByteArray::fromStdString(setup.defectsJson)).object();
  sim["image_format"] = QString::fromStdString(setup.imageFormat);
  sim["frame_lines"] = setup.frameLines;
  sim["skip_unreachable"] = setup.skipUnreachable;
  return sim;
}

SimScanSetup simSetupFromJson(const QJsonObject& sim, const QJsonObject& cell) {
  SimScanSetup setup;
  if (sim.contains("seed")) setup.seed = sim["seed"].toString().toULongLong();
  setup.maxPatches = sim["max_patches"].toInt(setup.maxPatches);
  setup.localise = sim["localise"].toBool(setup.localise);
  const QJsonArray place = sim["place"].toArray();
  if (place.size() == 3) {
    setup.placeXM = place[0].toDouble();
    setup.placeYM = place[1].toDouble();
    setup.placeYawRad = place[2].toDouble();
  }
  setup.defectsJson = QJsonDocument(sim["defects"].toObject()).toJson(QJsonDocument::Compact).toStdString();
  setup.imageFormat = sim["image_format"].toString(QString::fromStdString(setup.imageFormat)).toStdString();
  setup.frameLines = sim["frame_lines"].toInt(setup.frameLines);
  setup.skipUnreachable = sim["skip_unreachable"].toBool(setup.skipUnreachable);
  setup.cellJson = QJsonDocument(cell).toJson(QJsonDocument::Compact).toStdString();
  return setup;
}

int executeSimScan(const std::string& recipeJson, const SimScanSetup& setup, const std::string& serial,
                   const QString& dbPath, const std::string& resumeResultId, const QStringList& injects,
                   const ScanOutput& output) {
  const bool json = output.json || output.bench;
  const auto tStart = std::chrono::steady_clock::now();
  auto loaded = core::parseRecipe(recipeJson);
  if (!loaded) return reportError(loaded.error());
  core::Recipe recipe = loaded->recipe;
  auto cell = core::cellFromJson(setup.cellJson);
  if (!cell) return reportError(core::Error(cell.error()).withContext("reading the cell description"));
  auto defects = core::partDefectsFromJson(setup.defectsJson);
  if (!defects) return reportError(defects.error());
  devices::SimCellOptions simOptions;
  simOptions.seed = setup.seed;
  simOptions.robotTimeScale = setup.robotTimeScale;
  simOptions.robotFastForward = setup.robotFastForward;
  for (const QString& inj : injects) {
    auto f = devices::parseSimFault(inj.toStdString());
    if (!f) return reportError(f.error());
    simOptions.faults.push_back(*f);
  }

  auto mesh = core::loadMesh(recipe.cad.reference);
  if (!mesh) return reportError(core::Error(mesh.error()).withContext("loading the part of the recipe"));
  auto part = std::make_shared<core::Mesh>(std::move(mesh->mesh));
  core::JobContext job;
  const auto tPlan = std::chrono::steady_clock::now();
  auto plan = core::planScan(*part, recipe.plan, job);
  if (!plan) return reportError(core::Error(plan.error()).withContext("planning the scan"));
  const double planS = secondsSince(tPlan);
  const bool placed = setup.placeXM != 0 || setup.placeYM != 0 || setup.placeYawRad != 0;
  const Eigen::Isometry3d T_base_partTrue =
      offsetPartPose(cell->T_base_part, setup.placeXM, setup.placeYM, setup.placeYawRad);
  if (placed) simOptions.T_base_partActual = T_base_partTrue;

  const QFileInfo dbInfo(dbPath);
  QDir().mkpath(dbInfo.absolutePath());
  auto store = core::RecordStore::open(dbPath.toStdString());
  if (!store) return reportError(core::Error(store.error()).withContext("opening the records database"));

  auto sim = devices::SimCell::create(*cell, *part, *defects, recipe.plan.patches.optics, simOptions);
  if (!sim) return reportError(sim.error());

  devices::ScanRunConfig config;
  config.recipe = recipe;
  config.part = part;
  config.plan = std::make_shared<core::ScanPlan>(std::move(*plan));
  config.planHash = devices::computePlanHash(recipe, *cell);
  config.cell = *cell;
  config.store = std::shared_ptr<core::RecordStore>(std::move(*store));
  config.maxPatches = setup.maxPatches;
  config.imageFormat = setup.imageFormat;
  config.frameLines = setup.frameLines;
  if (setup.localise) config.localiser = makeLocaliser(*cell, part, setup.seed);
  config.resumeResultId = resumeResultId;
  config.skipUnreachable = setup.skipUnreachable;
  config.runInfo.operatorName = setup.operatorName;
  config.runInfo.part.serialNumber = serial;
  config.runInfo.part.productId = recipe.partNumber;
  config.runInfo.recipe = {recipe.partNumber, recipe.version, core::recipeContentHash(recipe),
                           core::recipeToJson(recipe)};
  config.runInfo.softwareVersion = core::versionString();
  config.runInfo.simulated = true;
  QJsonObject serials;
  serials["robot"] = "sim";
  serials["line_camera"] = "sim";
  serials["strobe"] = "sim";
  serials["depth_camera"] = "sim";
  serials["sim"] = simSetupToJson(setup);
  serials["cell"] = QJsonDocument::fromJson(QByteArray::fromStdString(setup.cellJson)).object();
  config.runInfo.deviceSerialsJson = QJsonDocument(serials).toJson(QJsonDocument::Compact).toStdString();
  config.onEvent = [json](const devices::RunEvent& e) {
    if (!json && e.level >= core::EventLevel::kWarning)
      std::fprintf(stderr, "specscan-cli: %s: %s\n", e.kind.c_str(), e.message.c_str());
  };
  (*sim)->attach(config);

  // Faults the simulator injects are cleared here as an operator would: a protective stop is unlocked after
  // the run reports it (the test-only --inject options exist to show that path).
  devices::ScanRun run((*sim)->devices(), config);
  devices::SimRobot* robot = (*sim)->robot.get();
  devices::ScanRun* runPtr = &run;
  std::shared_ptr<std::thread> operatorThread;
  std::atomic<bool> done{false};
  if (!injects.isEmpty()) {
    operatorThread = std::make_shared<std::thread>([&done, robot, runPtr] {
      while (!done) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (runPtr->stage() == devices::RunStage::kPaused) {
          (void)robot->unlockProtectiveStop();
          (void)runPtr->resume();
        }
      }
    });
  }
  if (auto r = run.start(); !r) return reportError(r.error());
  devices::RunOutcome outcome = run.wait();
  done = true;
  if (operatorThread) operatorThread->join();
  outcome.timings.planS = planS;
  const double wallS = secondsSince(tStart);
  // The localisation error against the simulator's truth (where the part really lies).
  double poseErrM = 0, poseErrRad = 0;
  poseError(outcome.T_base_part, T_base_partTrue, poseErrM, poseErrRad);
  const bool haveLocalisation = outcome.localisation == "localised" || outcome.localisation == "nominal";

  if (json) {
    QJsonObject j = outcomeJson(outcome, dbPath);
    if (haveLocalisation) {
      j["pose_error_mm"] = poseErrM * 1e3;
      j["pose_error_deg"] = poseErrRad * 180 / kPi;
    }
    if (placed)
      j["place"] = QJsonArray{setup.placeXM * 1e3, setup.placeYM * 1e3, setup.placeYawRad * 180 / kPi};
    j["simulated_s"] = outcome.cycleTimeS;
    j["wall_s"] = wallS;
    j["speedup"] = outcome.cycleTimeS > 0 ? outcome.modelScanTimeS / outcome.cycleTimeS : 0.0;
    j["timings"] = timingsJson(outcome.timings);
    printJsonLine(j);
  } else {
    std::printf(
        "result %s: %s, verdict %s, %d of %d patches done (%d failed, %d unreachable), %d defects, %.1f s\n",
        outcome.resultId.c_str(), devices::runStageName(outcome.stage), core::verdictName(outcome.verdict),
        outcome.patchesDone, outcome.patches, outcome.patchesFailed, outcome.patchesSkipped, outcome.defects,
        outcome.cycleTimeS);
    for (const devices::UnreachablePass& u : outcome.unreachable)
      std::printf("not inspected: tour position %d (patch %d), %s: %s\n", u.tourIndex, u.patch,
                  u.fault.c_str(), u.message.c_str());
    if (haveLocalisation) {
      std::printf("part pose: %s", outcome.localisation.c_str());
      if (outcome.localisation == "localised")
        std::printf(" (%s, rms %.2f mm%s)", outcome.localised.verdict.c_str(), outcome.localised.rmsM * 1e3,
                    outcome.localised.unobservable.empty()
                        ? ""
                        : (", " + outcome.localised.unobservable + " not observable: nominal").c_str());
      std::printf(", %.2f mm / %.2f deg from where the simulated part lies\n", poseErrM * 1e3,
                  poseErrRad * 180 / kPi);
    }
    std::printf("simulated in %.1f s; the cell's kinematic scan time for these passes is %.1f s (%.1fx)\n",
                outcome.cycleTimeS, outcome.modelScanTimeS,
                outcome.cycleTimeS > 0 ? outcome.modelScanTimeS / outcome.cycleTimeS : 0.0);
    if (output.verbose) {
      const devices::RunTimings& t = outcome.timings;
      std::printf(
          "timings (wall s): plan %.2f, moves %.2f, camera set-up %.2f, acquisition/render %.2f, detection "
          "%.2f, pass end %.2f, mapping %.2f, image encoding %.2f, store %.2f; %.1f Mpx, %.1f MB of images\n",
          t.planS, t.moveS, t.cameraSetupS, t.acquireS, t.detectS, t.passEndS, t.mapS, t.encodeS, t.storeS,
          t.megapixels, t.imageBytes * 1e-6);
    }
    std::printf("database: %s\n", dbPath.toLocal8Bit().constData());
  }
  if (outcome.stage != devices::RunStage::kCompleted) {
    core::Error e = outcome.error
                        ? *outcome.error
                        : core::makeError(core::ErrorCode::kInternal, "the scan ended without a result");
    return reportError(e);
  }
  if (outcome.verdict == core::Verdict::kPass) return kExitOk;
  if (outcome.verdict == core::Verdict::kFail) return kExitFail;
  return reportError(core::makeError(
      core::ErrorCode::kDeviceError,
      std::to_string(outcome.patchesFailed + outcome.patchesSkipped) + " patches could not be inspected (" +
          std::to_string(outcome.patchesFailed) + " failed, " + std::to_string(outcome.patchesSkipped) +
          " unreachable where the part lies): no verdict (see the run's events)"));
}

int runScan(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Inspects one part on the simulated cell and records the result.");
  parser.addHelpOption();
  parser.addOption({"recipe", "Recipe file (specscan-recipe JSON).", "file"});
  parser.addOption({"part", "Part mesh or demo name (demo:mirror) when no recipe is given.", "mesh"});
  parser.addOption({"serial", "Serial number of the part.", "serial"});
  parser.addOption({"sim", "Use the simulated cell (the only cell available in this build; the default)."});
  parser.addOption({"cell", "Cell description file (default: the nominal simulated cell).", "file"});
  parser.addOption({"defects", "Defects on the simulated part (specscan-defects JSON).", "file"});
  parser.addOption({"random-defects", "Place N random defects on the simulated part.", "N"});
  parser.addOption({"seed", "Seed of the random defects and the camera noise.", "N", "1"});
  parser.addOption({"db", "Records database (default: " + defaultRecordsDb() + ").", "path"});
  parser.addOption({"max-patches", "Scan only the first N passes of the tour (a partial record).", "N", "0"});
  const QString defaultRounds = QString::number(core::PlanParams{}.coverageRounds);
  parser.addOption({"coverage-rounds",
                    "Planning rounds (plan, measure coverage, gap-fill passes) when no recipe is given "
                    "(default " +
                        defaultRounds + ", as specscan-cli plan).",
                    "N", defaultRounds});
  parser.addOption({"operator", "Who starts the run, stored with it (default: the login name).", "name"});
  parser.addOption({"unreachable",
                    "Passes the robot cannot follow where the part lies: skip (record them as skipped, the "
                    "default) or fail (refuse the run in preflight).",
                    "skip|fail", "skip"});
  parser.addOption({"robot-paced",
                    "Simulated cell: pace every robot move in (scaled) real time instead of fast-forwarding "
                    "the moves the run waits for."});
  parser.addOption({"inject",
                    "Test only: inject a simulated fault (protective-stop@patchN, camera-loss@patchN, "
                    "robot-disconnect@patchN, packet-loss@patchN, depth-missing). Repeatable.",
                    "fault"});
  parser.addOption({"no-localise",
                    "Scan with the cell's nominal part pose instead of localising the part with the depth "
                    "camera (the default)."});
  parser.addOption({"place",
                    "Simulated cell: put the part at this offset from its nominal pose, x,y in mm and yaw in "
                    "deg about the table normal, so that localisation has something to find.",
                    "X,Y,YAW"});
  parser.addOption(
      {"image-format", "Pass images in the record: png (lossless, default) or pgm.", "fmt", "png"});
  parser.addOption({"frame-lines", "Longest camera frame in lines (default 256).", "N", "256"});
  parser.addOption({"robot-time-scale", "Simulated robot seconds per wall second (default 50).", "X", "50"});
  parser.addOption({"json", "Print the summary as one JSON object."});
  parser.addOption({"bench", "Print the summary with the timing breakdown as one JSON object (as --json)."});
  parser.addOption({"verbose", "Print where the wall time went (plan, moves, render, detection, store)."});
  if (!parser.parse(QStringList{"specscan-cli scan"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  if (!parser.positionalArguments().isEmpty()) return reportUsageError("scan takes no positional arguments");
  if (parser.isSet("recipe") == parser.isSet("part"))
    return reportUsageError("give either --recipe or --part");
  if (parser.isSet("defects") && parser.isSet("random-defects"))
    return reportUsageError("give either --defects or --random-defects, not both");
  bool ok = false;
  SimScanSetup setup;
  setup.seed = parser.value("seed").toULongLong(&ok);
  if (!ok) return reportUsageError("--seed must be a non-negative integer");
  setup.maxPatches = parser.value("max-patches").toInt(&ok);
  if (!ok || setup.maxPatches < 0) return reportUsageError("--max-patches must be a non-negative integer");
  setup.localise = !parser.isSet("no-localise");
  if (parser.isSet("place")) {
    const QStringList parts = parser.value("place").split(',');
    std::vector<double> v;
    for (const QString& p : parts) {
      bool good = false;
      const double x = p.trimmed().toDouble(&good);
      if (!good || !std::isfinite(x)) break;
      v.push_back(x);
    }
    if (parts.size() != 3 || v.size() != 3)
      return reportUsageError("--place must be x,y,yaw (mm, mm, deg), got '" + parser.value("place") + "'");
    if (std::abs(v[0]) > 100 || std::abs(v[1]) > 100 || std::abs(v[2]) > 45)
      return reportUsageError("--place " + parser.value("place") +
                              ": the part must stay within 100 mm and 45 deg of its nominal pose");
    setup.placeXM = v[0] * 1e-3;
    setup.placeYM = v[1] * 1e-3;
    setup.placeYawRad = v[2] * kPi / 180;
  }
  setup.imageFormat = parser.value("image-format").toStdString();
  if (setup.imageFormat != "png" && setup.imageFormat != "pgm")
    return reportUsageError("--image-format must be png or pgm");
  setup.frameLines = parser.value("frame-lines").toInt(&ok);
  if (!ok || setup.frameLines < 16 || setup.frameLines > 65536)
    return reportUsageError("--frame-lines must be an integer in [16, 65536]");
  setup.robotTimeScale = parser.value("robot-time-scale").toDouble(&ok);
  if (!ok || !(setup.robotTimeScale >= 1 && setup.robotTimeScale <= 1e6))
    return reportUsageError("--robot-time-scale must be a number in [1, 1e6]");
  const QString unreachable = parser.value("unreachable");
  if (unreachable != "skip" && unreachable != "fail")
    return reportUsageError("--unreachable must be skip or fail");
  setup.skipUnreachable = unreachable == "skip";
  setup.robotFastForward = !parser.isSet("robot-paced");
  setup.operatorName = parser.isSet("operator") ? parser.value("operator").trimmed().toStdString()
                                                : qEnvironmentVariable("USER").toStdString();
  if (parser.isSet("operator") && setup.operatorName.empty())
    return reportUsageError("--operator needs a name");
  const int rounds = parser.value("coverage-rounds").toInt(&ok);
  if (!ok || rounds < 1 || rounds > 20)
    return reportUsageError("--coverage-rounds must be a whole number in [1, 20]");

  core::Recipe recipe;
  if (parser.isSet("recipe")) {
    auto r = core::loadRecipe(parser.value("recipe").toStdString());
    if (!r) return reportError(r.error());
    recipe = r->recipe;
  } else {
    recipe.partNumber = parser.value("part").toStdString();
    recipe.cad.reference = recipe.partNumber;
    recipe.plan.coverageRounds = rounds;
    recipe.detection =
        core::detectorPreset(core::DetectorPreset::kDarkField, core::DetectorStrategy::kDefault);
    recipe.camera.exposureS = 100e-6;  // the simulator's reference exposure
    if (auto v = core::validateRecipe(recipe); !v) return reportError(v.error());
  }

  core::CellDescription cell;
  if (parser.isSet("cell")) {
    auto c = core::loadCellDescription(parser.value("cell").toStdString());
    if (!c) return reportError(c.error());
    cell = *c;
  }
  setup.cellJson = core::toJson(cell);

  core::PartDefects defects;
  if (parser.isSet("defects")) {
    auto d = core::loadPartDefects(parser.value("defects").toStdString());
    if (!d) return reportError(d.error());
    defects = *d;
  } else {
    core::DefectCounts counts;
    if (parser.isSet("random-defects")) {
      const int n = parser.value("random-defects").toInt(&ok);
      if (!ok || n < 0) return reportUsageError("--random-defects must be a non-negative integer");
      counts.scratches = (n + 2) / 3;
      counts.dents = (n + 1) / 3;
      counts.dust = n / 3;
    }
    auto mesh = core::loadMesh(recipe.cad.reference);
    if (!mesh) return reportError(mesh.error());
    auto d = core::generateRandomDefects(mesh->mesh, counts, core::DefectSizeRanges{}, setup.seed);
    if (!d) return reportError(d.error());
    defects = *d;
  }
  setup.defectsJson = core::partDefectsToJson(defects);
  const QString db = parser.isSet("db") ? parser.value("db") : defaultRecordsDb();
  ScanOutput output;
  output.json = parser.isSet("json");
  output.bench = parser.isSet("bench");
  output.verbose = parser.isSet("verbose");
  return executeSimScan(core::recipeToJson(recipe), setup, parser.value("serial").toStdString(), db, {},
                        parser.values("inject"), output);
}

}  // namespace specscan::app
