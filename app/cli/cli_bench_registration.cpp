#include "app/cli/cli_bench_registration.h"

#include <QCommandLineParser>
#include <QDir>
#include <QFile>
#include <QJsonObject>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTextStream>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <random>

#include "app/cli/cli_common.h"
#include "app/cli/cli_localise.h"
#include "core/mesh/mesh_loader.h"
#include "core/registration/depth_io.h"

namespace specscan::app {
namespace {

constexpr double kPi = 3.14159265358979323846;

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (v[hi] - v[lo]) * (pos - static_cast<double>(lo));
}

double mean(const std::vector<double>& v) {
  if (v.empty()) return std::nan("");
  double s = 0;
  for (double x : v) s += x;
  return s / static_cast<double>(v.size());
}

QJsonValue num(double v) {
  return std::isfinite(v) ? QJsonValue(v) : QJsonValue();
}

// Runs CloudCompare's point-to-point ICP aligning data.ply onto model.ply; returns the matrix that moves
// the data onto the model, or an error.
core::Result<Eigen::Matrix4d> cloudCompareIcp(const QString& dir) {
  QDir d(dir);
  for (const QString& f : d.entryList({"*REGISTRATION_MATRIX*"}, QDir::Files)) d.remove(f);
  QProcess p;
  p.setWorkingDirectory(dir);
  p.start("xvfb-run", {"-a", "CloudCompare", "-SILENT", "-AUTO_SAVE", "OFF", "-O", d.filePath("data.ply"),
                       "-O", d.filePath("model.ply"), "-ICP"});
  if (!p.waitForFinished(120000)) {
    p.kill();
    p.waitForFinished(2000);
    return core::Error(core::ErrorCode::kTimeout, "CloudCompare ICP did not finish in 120 s");
  }
  const QStringList found = d.entryList({"*REGISTRATION_MATRIX*"}, QDir::Files);
  if (found.isEmpty())
    return core::Error(core::ErrorCode::kNotFound, "CloudCompare wrote no registration matrix (exit " +
                                                       std::to_string(p.exitCode()) + ")");
  QFile f(d.filePath(found.first()));
  if (!f.open(QIODevice::ReadOnly)) return core::Error(core::ErrorCode::kUnreadable, "cannot read CC matrix");
  QTextStream in(&f);
  Eigen::Matrix4d M;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) {
      double v = 0;
      in >> v;
      M(r, c) = v;
    }
  if (in.status() != QTextStream::Ok || !M.allFinite())
    return core::Error(core::ErrorCode::kCorruptData, "CloudCompare registration matrix is malformed");
  return M;
}

}  // namespace

int runRegistrationBench(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "Part localisation on simulated placements of the demo parts (offsets up to +/-30 mm, yaw up to +/-15 "
      "deg, Astra-like noise, clutter), against CloudCompare's ICP on the same boundary clouds.");
  parser.addHelpOption();
  parser.addOption({"json", "One JSON line per part."});
  parser.addOption({"placements", "Placements per part (default 100; --quick: 10).", "N"});
  parser.addOption(
      {"cloudcompare-placements", "Placements per part also run through CloudCompare (default 10).", "N"});
  parser.addOption({"quick", "Fewer placements (10) and CloudCompare on 3."});
  parser.addOption(
      {"part", "Only this part (repeatable; default demo:mirror, demo:mouse, demo:bottle).", "MESH"});
  parser.addOption({"seed", "Seed (default 1).", "N"});
  if (!parser.parse(QStringList{"specscan-cli bench registration"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  const bool quick = parser.isSet("quick");
  int placements = quick ? 10 : 100;
  int ccPlacements = quick ? 3 : 10;
  bool ok = true;
  if (parser.isSet("placements")) placements = parser.value("placements").toInt(&ok);
  if (!ok || placements < 1 || placements > 10000)
    return reportUsageError("--placements must be in [1, 10000]");
  if (parser.isSet("cloudcompare-placements"))
    ccPlacements = parser.value("cloudcompare-placements").toInt(&ok);
  if (!ok || ccPlacements < 0) return reportUsageError("--cloudcompare-placements must be >= 0");
  ccPlacements = std::min(ccPlacements, placements);
  uint64_t seed = 1;
  if (parser.isSet("seed")) seed = parser.value("seed").toULongLong(&ok);
  if (!ok) return reportUsageError("--seed must be a non-negative integer");
  QStringList parts = parser.values("part");
  if (parts.isEmpty()) parts = QStringList{"demo:mirror", "demo:mouse", "demo:bottle"};
  const bool json = parser.isSet("json");

  const bool haveCc = !QStandardPaths::findExecutable("CloudCompare").isEmpty() &&
                      !QStandardPaths::findExecutable("xvfb-run").isEmpty();
  QTemporaryDir tmp;
  const core::CellDescription cell;

  for (const QString& partName : parts) {
    auto loaded = core::loadMesh(partName.toStdString());
    if (!loaded) return reportError(loaded.error());
    SimLocaliseScene scene = makeSimScene(cell, loaded->mesh, 4, seed);
    auto camera = devices::SimDepthCamera::create(scene.config);
    if (!camera) return reportError(camera.error());
    core::LocaliseParams params = cellLocaliseParams(cell);
    params.projectorCentre = scene.config.t_camera_projector;
    params.seed = seed;
    core::DepthIntrinsics K = cell.depthIntrinsics;
    const auto& ki = scene.config.intrinsics;
    K.fx = ki.fx;
    K.fy = ki.fy;
    K.cx = ki.cx;
    K.cy = ki.cy;
    K.width = ki.width;
    K.height = ki.height;
    std::mt19937_64 rng(seed * 1000003 + static_cast<uint64_t>(qHash(partName)));
    std::uniform_real_distribution<double> uoff(-0.030, 0.030), uyaw(-15.0 * kPi / 180, 15.0 * kPi / 180);

    std::vector<double> tErr, rErr, secs, cpuSecs, ccT, ccR;
    std::map<std::string, int> verdicts;
    bool yawUnobservable = false;
    std::string ccNote;
    int ccDone = 0;
    for (int i = 0; i < placements; ++i) {
      const double dx = uoff(rng), dy = uoff(rng), yaw = uyaw(rng);
      const Eigen::Isometry3d T_base_true = offsetPartPose(cell.T_base_part, dx, dy, yaw);
      (*camera)->setPartPose(cell.T_world_base * T_base_true);
      const devices::SimDepthCapture cap = (*camera)->render(static_cast<uint64_t>(i));
      auto cloud = core::depthImageToCloud(cap.frame.depthM, cap.frame.width, cap.frame.height, K);
      if (!cloud) return reportError(cloud.error());
      core::JobContext job;
      const std::clock_t cpu0 = std::clock();
      auto loc = core::localisePart(*cloud, K, loaded->mesh, scene.T_depth_partNominal, params, job);
      cpuSecs.push_back(static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC);
      if (!loc) return reportError(loc.error());
      ++verdicts[core::localiseVerdictName(loc->verdict)];
      const Eigen::Isometry3d T_depth_true = cell.T_base_depth.inverse() * T_base_true;
      double t = 0, r = 0;
      poseError(loc->T_depth_part, T_depth_true, t, r);
      if (loc->verdict == core::LocaliseVerdict::kAmbiguous && loc->unobservable == "yaw") {
        // Yaw is not observable: score the tilt only (angle between the part z axes).
        yawUnobservable = true;
        r = std::acos(
            std::clamp((loc->T_depth_part.linear().col(2)).dot(T_depth_true.linear().col(2)), -1.0, 1.0));
      }
      tErr.push_back(t * 1000);
      rErr.push_back(r * 180 / kPi);
      secs.push_back(loc->seconds);

      if (haveCc && i < ccPlacements && tmp.isValid()) {
        const std::string dir = tmp.path().toStdString();
        if (core::savePointsPly(loc->measuredBoundary, dir + "/data.ply") &&
            core::savePointsPly(loc->modelBoundaryNominal, dir + "/model.ply")) {
          auto M = cloudCompareIcp(tmp.path());
          if (M) {
            Eigen::Isometry3d Mi;
            Mi.matrix() = *M;
            const Eigen::Isometry3d T_cc = Mi.inverse() * scene.T_depth_partNominal;
            double ct = 0, cr = 0;
            poseError(T_cc, T_depth_true, ct, cr);
            if (yawUnobservable)
              cr = std::acos(std::clamp(T_cc.linear().col(2).dot(T_depth_true.linear().col(2)), -1.0, 1.0));
            ccT.push_back(ct * 1000);
            ccR.push_back(cr * 180 / kPi);
            ++ccDone;
          } else {
            ccNote = M.error().message;
          }
        }
      }
    }
    QJsonObject o;
    o["bench"] = "registration";
    o["part"] = partName;
    o["placements"] = placements;
    o["mean_translation_mm"] = num(mean(tErr));
    o["median_translation_mm"] = num(percentile(tErr, 0.5));
    o["p95_translation_mm"] = num(percentile(tErr, 0.95));
    o["max_translation_mm"] = num(percentile(tErr, 1.0));
    o["mean_rotation_deg"] = num(mean(rErr));
    o["p95_rotation_deg"] = num(percentile(rErr, 0.95));
    o["rotation_scored"] = yawUnobservable ? "tilt only (yaw not observable)" : "full";
    o["seconds_per_registration"] = num(mean(secs));
    o["cpu_seconds_per_registration"] = num(mean(cpuSecs));
    o["max_seconds_per_registration"] = num(percentile(secs, 1.0));
    QJsonObject v;
    for (const auto& [name, count] : verdicts) v[QString::fromStdString(name)] = count;
    o["verdicts"] = v;
    o["cloudcompare_placements"] = ccDone;
    o["cloudcompare_mean_translation_mm"] = ccDone ? num(mean(ccT)) : QJsonValue();
    o["cloudcompare_mean_rotation_deg"] = ccDone ? num(mean(ccR)) : QJsonValue();
    o["specscan_mean_translation_mm_on_cloudcompare_subset"] =
        ccDone ? num(mean(std::vector<double>(tErr.begin(), tErr.begin() + ccDone))) : QJsonValue();
    if (!haveCc)
      o["note"] = "CloudCompare or xvfb-run not found: no yardstick";
    else if (!ccNote.empty())
      o["note"] = QString::fromStdString("CloudCompare: " + ccNote);
    if (json) {
      printJsonLine(o);
    } else {
      std::printf(
          "%s: %d placements, translation mean %.3f / median %.3f / p95 %.3f mm, rotation mean %.3f deg "
          "(%s), %.1f ms per registration; CloudCompare (%d): %.3f mm, %.3f deg\n",
          partName.toStdString().c_str(), placements, mean(tErr), percentile(tErr, 0.5),
          percentile(tErr, 0.95), mean(rErr), yawUnobservable ? "tilt only" : "full", mean(secs) * 1000,
          ccDone, ccDone ? mean(ccT) : std::nan(""), ccDone ? mean(ccR) : std::nan(""));
      std::fflush(stdout);
    }
  }
  return kExitOk;
}

}  // namespace specscan::app
