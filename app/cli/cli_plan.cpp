#include "app/cli/cli_plan.h"

#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QStringList>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/cli_common.h"
#include "core/cell/cell_description.h"
#include "core/kinematics/pass_variants.h"
#include "core/kinematics/reachability.h"
#include "core/mesh/mesh_loader.h"
#include "core/planning/plan_export.h"
#include "core/planning/scan_plan.h"

namespace specscan::app {
namespace {

constexpr double kDeg = M_PI / 180.0;

// Parses a number option; an Error naming the option when it is not a finite number.
core::Result<double> number(const QCommandLineParser& p, const QString& name) {
  bool ok = false;
  const double v = p.value(name).toDouble(&ok);
  if (!ok || !std::isfinite(v))
    return core::Error(
        core::ErrorCode::kInvalidArgument,
        "--" + name.toStdString() + " must be a number, not '" + p.value(name).toStdString() + "'");
  return v;
}

core::Result<core::PlanParams> planParams(const QCommandLineParser& p) {
  core::PlanParams params;
  auto take = [&](const char* name, auto apply) -> core::Result<void> {
    if (!p.isSet(name)) return {};
    auto v = number(p, name);
    if (!v) return v.error();
    apply(*v);
    return {};
  };
  std::vector<core::Result<void>> results;
  results.push_back(take("gamma", [&](double v) { params.segmentation.gammaRad = v * kDeg; }));
  results.push_back(take("beta", [&](double v) { params.patches.betaRad = v * kDeg; }));
  results.push_back(take("density", [&](double v) {
    params.sampling.densityPerMm2 = v;
    params.sampling.count = 0;
  }));
  results.push_back(
      take("working-distance", [&](double v) { params.patches.optics.workingDistanceM = v * 1e-3; }));
  results.push_back(take("f-number", [&](double v) { params.patches.optics.fNumber = v; }));
  results.push_back(take("focal-length", [&](double v) { params.patches.optics.focalLengthM = v * 1e-3; }));
  results.push_back(take("speed", [&](double v) { params.patches.speedMps = v; }));
  results.push_back(take("acceleration", [&](double v) { params.patches.accelerationMps2 = v; }));
  results.push_back(take("max-pass-length", [&](double v) { params.patches.maxScanLengthM = v * 1e-3; }));
  for (auto& r : results)
    if (!r) return r.error();
  if (p.isSet("samples") && p.isSet("density"))
    return core::Error(core::ErrorCode::kInvalidArgument, "give --samples or --density, not both");
  if (p.isSet("samples")) {
    bool ok = false;
    const qlonglong n = p.value("samples").toLongLong(&ok);
    if (!ok || n < 100)
      return core::Error(core::ErrorCode::kInvalidArgument, "--samples must be a whole number >= 100");
    params.sampling.count = static_cast<size_t>(n);
  }
  if (p.isSet("seed")) {
    bool ok = false;
    const qulonglong s = p.value("seed").toULongLong(&ok);
    if (!ok)
      return core::Error(core::ErrorCode::kInvalidArgument, "--seed must be a non-negative whole number");
    params.sampling.seed = s;
    params.segmentation.seed = s;
    params.exterior.seed = s;
  }
  if (p.isSet("coverage-rounds")) {
    bool ok = false;
    const int n = p.value("coverage-rounds").toInt(&ok);
    if (!ok || n < 1 || n > 20)
      return core::Error(core::ErrorCode::kInvalidArgument,
                         "--coverage-rounds must be a whole number in [1, 20]");
    params.coverageRounds = n;
  }
  if (p.isSet("strategy")) {
    const QString s = p.value("strategy");
    if (s == "paper")
      params.segmentation.strategy = core::SegmentationStrategy::kPaper;
    else if (s == "fast")
      params.segmentation.strategy = core::SegmentationStrategy::kFast;
    else
      return core::Error(core::ErrorCode::kInvalidArgument, "--strategy must be paper or fast");
  }
  if (p.isSet("exterior")) {
    const QString s = p.value("exterior");
    if (s == "paper")
      params.exterior.mode = core::ExteriorMode::kLineEjection;
    else if (s == "raycast")
      params.exterior.mode = core::ExteriorMode::kRayCast;
    else
      return core::Error(core::ErrorCode::kInvalidArgument, "--exterior must be paper or raycast");
  }
  if (p.isSet("normals")) {
    const QString s = p.value("normals");
    if (s == "mesh")
      params.normals = core::NormalSource::kMeshInterpolated;
    else if (s == "face")
      params.normals = core::NormalSource::kMeshFace;
    else if (s == "pcl")
      params.normals = core::NormalSource::kPcl;
    else
      return core::Error(core::ErrorCode::kInvalidArgument, "--normals must be mesh, face or pcl");
  }
  if (p.isSet("direction")) {
    const QString s = p.value("direction");
    if (s == "long")
      params.patches.direction = core::ScanDirection::kLongAxis;
    else if (s == "paper")
      params.patches.direction = core::ScanDirection::kPaperShortestEdge;
    else
      return core::Error(core::ErrorCode::kInvalidArgument, "--direction must be long or paper");
  }
  if (p.isSet("paper-split")) params.patches.paperUniformSplit = true;
  if (p.isSet("no-connectivity-split")) params.splitDisconnected = false;
  if (p.isSet("no-2opt")) params.tour.twoOpt = false;
  if (p.isSet("no-gap-fill")) params.gapFill = false;
  if (auto ok = params.validate(); !ok) return ok.error();
  return params;
}

// "x,y,z,yaw" in mm and degrees -> a transform (the part resting on the table, turned about +z).
core::Result<Eigen::Isometry3d> planarPose(const QString& text, const char* option) {
  const QStringList parts = text.split(',');
  if (parts.size() != 4)
    return core::Error(core::ErrorCode::kInvalidArgument,
                       std::string("--") + option + " takes x,y,z,yaw (mm, deg)");
  double v[4];
  for (int i = 0; i < 4; ++i) {
    bool ok = false;
    v[i] = parts[i].toDouble(&ok);
    if (!ok || !std::isfinite(v[i]))
      return core::Error(core::ErrorCode::kInvalidArgument,
                         std::string("--") + option + ": '" + parts[i].toStdString() + "' is not a number");
  }
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = Eigen::Vector3d(v[0], v[1], v[2]) * 1e-3;
  T.linear() = Eigen::AngleAxisd(v[3] * kDeg, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return T;
}

QJsonObject summaryJson(const core::ScanPlan& plan) {
  const auto& s = plan.stats;
  const auto& o = plan.params.patches.optics;
  QJsonObject j;
  j["part"] = QString::fromStdString(plan.partName);
  j["N_M"] = static_cast<double>(s.sampled);
  j["N_E"] = static_cast<double>(s.exterior);
  j["gamma"] = plan.params.segmentation.gammaRad / kDeg;
  j["beta"] = plan.params.patches.betaRad / kDeg;
  j["N_R"] = static_cast<double>(s.regions);
  j["N_R_before_split"] = static_cast<double>(s.regionsBeforeSplit);
  j["strategy"] = plan.params.segmentation.strategy == core::SegmentationStrategy::kPaper ? "paper" : "fast";
  j["patches"] = static_cast<double>(s.patches);
  const core::AreaCoverage& area = plan.coverage.area;
  j["coverage"] = s.coverage;
  j["exterior_area_mm2"] = area.exteriorAreaM2 * 1e6;
  j["uncovered_area_mm2"] = area.uncoveredAreaM2 * 1e6;
  j["uncovered_area_outside_mm2"] = area.outsideAreaM2 * 1e6;
  j["uncovered_area_out_of_focus_mm2"] = area.outOfFocusAreaM2 * 1e6;
  j["uncovered_area_too_oblique_mm2"] = area.tooObliqueAreaM2 * 1e6;
  j["uncovered_area_straddling_mm2"] = area.straddlingAreaM2 * 1e6;
  j["uncovered_area_not_visible_mm2"] = area.notVisibleAreaM2 * 1e6;
  j["uncovered_pieces"] = static_cast<double>(area.uncovered.size());
  j["coverage_pieces"] = static_cast<double>(area.pieces);
  j["coverage_resolution_mm"] = area.resolutionM * 1e3;
  j["sample_coverage"] = s.sampleCoverage;
  j["coverage_samples"] = static_cast<double>(plan.coverage.samples);
  j["uncovered_outside"] = static_cast<double>(plan.coverage.outsideEveryPass);
  j["uncovered_out_of_focus"] = static_cast<double>(plan.coverage.outOfFocus);
  j["uncovered_too_oblique"] = static_cast<double>(plan.coverage.tooOblique);
  j["uncovered_not_visible"] = static_cast<double>(plan.coverage.notVisible);
  j["coverage_of_coverable"] = s.coverageOfCoverable;
  j["coverage_rounds"] = s.coverageRounds;
  j["patches_before_gap_fill"] = static_cast<double>(s.patchesBeforeGapFill);
  j["gap_fill_patches"] = static_cast<double>(s.gapFillPatches);
  j["gap_fill_clusters"] = static_cast<double>(s.gapFillClusters);
  j["gap_fill_points"] = static_cast<double>(s.gapFillPoints);
  j["gap_fill_rounds"] = s.gapFillRounds;
  j["gap_fill_s"] = s.gapFillS;
  j["gap_fill_skipped"] = static_cast<double>(s.gapFillSkipped);
  j["on_table"] = static_cast<double>(s.onTable);
  j["sampling_s"] = s.samplingS;
  j["exterior_s"] = s.exteriorS;
  j["normals_s"] = s.normalsS;
  j["segmentation_s"] = s.segmentationS;
  j["patches_s"] = s.patchesS;
  j["tour_s"] = s.tourS;
  j["coverage_s"] = s.coverageS;
  j["plan_s"] = s.totalS;
  j["path_length_m"] = s.pathLengthM;
  j["nn_path_length_m"] = s.nearestNeighbourPathLengthM;
  j["scan_time_s"] = s.scanTimeS;
  j["field_of_view_mm"] = o.fieldOfViewM() * 1e3;
  j["depth_of_view_mm"] = o.depthOfViewM() * 1e3;
  j["line_rate_hz"] = o.lineRateHz(plan.params.patches.speedMps);
  j["max_line_rate_hz"] = o.maxLineRateHz;
  return j;
}

const std::vector<core::ReachFault> kReachFaults = {
    core::ReachFault::kNoIk,           core::ReachFault::kJointLimit,    core::ReachFault::kSingularity,
    core::ReachFault::kTableCollision, core::ReachFault::kSelfCollision, core::ReachFault::kJointFlip};

size_t faultCount(const core::ReachabilityReport& r, core::ReachFault f) {
  switch (f) {
    case core::ReachFault::kNoIk:
      return r.noIk;
    case core::ReachFault::kJointLimit:
      return r.jointLimit;
    case core::ReachFault::kSingularity:
      return r.singularity;
    case core::ReachFault::kTableCollision:
      return r.tableCollision;
    case core::ReachFault::kSelfCollision:
      return r.selfCollision;
    case core::ReachFault::kJointFlip:
      return r.jointFlip;
    case core::ReachFault::kNone:
      break;
  }
  return 0;
}

void addReachabilityJson(QJsonObject& j, const core::ReachabilityReport& r) {
  j["reachable_patches"] = static_cast<double>(r.reachable);
  j["unreachable_patches"] = static_cast<double>(r.unreachable);
  QJsonObject reasons;
  for (core::ReachFault f : kReachFaults)
    reasons[core::reachFaultName(f)] = static_cast<double>(faultCount(r, f));
  j["unreachable_reasons"] = reasons;
  j["reachable_fraction"] = r.reachableFraction();
  j["joint_space_scan_time_s"] = r.jointSpaceScanTimeS;
  j["joint_space_transfer_time_s"] = r.transferTimeS;
  j["reachability_s"] = r.checkS;
}

void addVariantsJson(QJsonObject& j, const core::PassVariantReport& v) {
  j["reachable_patches_before_variants"] = static_cast<double>(v.before.reachable);
  QJsonObject counts;
  counts["reversed"] = static_cast<double>(v.reversed);
  counts["tilted"] = static_cast<double>(v.tilted);
  counts["tilted_reversed"] = static_cast<double>(v.tiltedReversed);
  counts["as_planned"] = static_cast<double>(v.passes.size() - v.reversed - v.tilted - v.tiltedReversed);
  j["variant_counts"] = counts;
  j["variants_fixed"] = static_cast<double>(v.fixed);
  j["variants_lost"] = static_cast<double>(v.lost);
  j["pass_variants_s"] = v.seconds;
}

void printVariants(const core::PassVariantReport& v) {
  const QLocale c = QLocale::c();
  const QString out =
      QString(
          "  pass variants    %1 -> %2 passes reachable: %3 reversed, %4 tilted, %5 tilted and reversed "
          "(%6 fixed, %7 lost) in %8 s\n")
          .arg(v.before.reachable)
          .arg(v.after.reachable)
          .arg(v.reversed)
          .arg(v.tilted)
          .arg(v.tiltedReversed)
          .arg(v.fixed)
          .arg(v.lost)
          .arg(c.toString(v.seconds, 'f', 3));
  std::fputs(out.toLocal8Bit().constData(), stdout);
}

void printReachability(const core::ReachabilityReport& r, const std::string& cellName) {
  const QLocale c = QLocale::c();
  QString out;
  out += QString("  reachability     %1 of %2 passes reachable (%3 %) in %4\n")
             .arg(r.reachable)
             .arg(r.patches.size())
             .arg(c.toString(r.reachableFraction() * 100.0, 'f', 1), QString::fromStdString(cellName));
  if (r.unreachable > 0) {
    QStringList reasons;
    for (core::ReachFault f : kReachFaults)
      if (faultCount(r, f) > 0)
        reasons << QString("%1 %2").arg(core::reachFaultName(f)).arg(faultCount(r, f));
    out += QString("    unreachable    %1\n").arg(reasons.join(", "));
    int shown = 0;
    for (const auto& p : r.patches) {
      if (p.reachable) continue;
      if (shown++ == 3) {
        out += QString("    ... %1 more\n").arg(r.unreachable - 3);
        break;
      }
      out += QString("    %1: %2\n").arg(core::reachFaultName(p.fault), QString::fromStdString(p.message));
    }
  }
  out += QString(
             "  joint-space time %1 s over the reachable passes (moveJ transfers %2 s, passes %3 s); "
             "checked in %4 s\n")
             .arg(c.toString(r.jointSpaceScanTimeS, 'f', 1), c.toString(r.transferTimeS, 'f', 1),
                  c.toString(r.passTimeS, 'f', 1), c.toString(r.checkS, 'f', 3));
  std::fputs(out.toLocal8Bit().constData(), stdout);
}

void printSummary(const core::ScanPlan& plan) {
  const auto& s = plan.stats;
  const auto& o = plan.params.patches.optics;
  const QLocale c = QLocale::c();
  QString out;
  out += QString("plan of %1\n").arg(QString::fromStdString(plan.partName));
  out += QString("  %1 %2 %3 %4\n").arg("N_E", 8).arg("gamma", 8).arg("N_R", 8).arg("T(s)", 10);
  out += QString("  %1 %2 %3 %4\n")
             .arg(s.exterior, 8)
             .arg(c.toString(plan.params.segmentation.gammaRad / kDeg, 'f', 1), 8)
             .arg(s.regions, 8)
             .arg(c.toString(s.segmentationS, 'f', 4), 10);
  out += QString("  sampled          %1 points (%2 exterior)\n").arg(s.sampled).arg(s.exterior);
  out += QString("  regions          %1 (%2 before splitting disconnected pieces)\n")
             .arg(s.regions)
             .arg(s.regionsBeforeSplit);
  out += QString("  passes           %1 (beta %2 deg): %3 adaptive-ROI, %4 over coverage gaps (%5 rounds)\n")
             .arg(s.patches)
             .arg(c.toString(plan.params.patches.betaRad / kDeg, 'f', 1))
             .arg(s.patchesBeforeGapFill)
             .arg(s.gapFillPatches)
             .arg(s.gapFillRounds);
  out += QString("  optics           V_F %1 mm, V_D %2 mm, line rate %3 lines/s (max %4)\n")
             .arg(c.toString(o.fieldOfViewM() * 1e3, 'f', 3), c.toString(o.depthOfViewM() * 1e3, 'f', 4),
                  c.toString(o.lineRateHz(plan.params.patches.speedMps), 'f', 0),
                  c.toString(o.maxLineRateHz, 'f', 0));
  const core::AreaCoverage& area = plan.coverage.area;
  out += QString(
             "  coverage         %1 % of the exterior surface's %2 mm^2, judged on the mesh to %3 mm "
             "(%4 mm^2 not proven covered)\n")
             .arg(c.toString(s.coverage * 100.0, 'f', 4), c.toString(area.exteriorAreaM2 * 1e6, 'f', 0),
                  c.toString(area.resolutionM * 1e3, 'f', 3), c.toString(area.uncoveredAreaM2 * 1e6, 'f', 3));
  out += QString(
             "  coverable        %1 % covered (%2 mm^2 no camera can see at w; %3 samples on the table "
             "excluded)\n")
             .arg(c.toString(s.coverageOfCoverable * 100.0, 'f', 4),
                  c.toString(area.notVisibleAreaM2 * 1e6, 'f', 3))
             .arg(s.onTable);
  if (area.uncoveredAreaM2 > 0.0)
    out += QString(
               "    not covered    %1 mm^2 outside every pass, %2 out of focus, %3 too oblique, %4 across "
               "pass borders\n")
               .arg(c.toString(area.outsideAreaM2 * 1e6, 'f', 3),
                    c.toString(area.outOfFocusAreaM2 * 1e6, 'f', 3),
                    c.toString(area.tooObliqueAreaM2 * 1e6, 'f', 3),
                    c.toString(area.straddlingAreaM2 * 1e6, 'f', 3));
  out += QString(
             "  sample check     %1 % of %2 random surface points covered (%3 outside every pass, %4 out "
             "of focus, %5 too oblique)\n")
             .arg(c.toString(s.sampleCoverage * 100.0, 'f', 4))
             .arg(plan.coverage.samples)
             .arg(plan.coverage.outsideEveryPass)
             .arg(plan.coverage.outOfFocus)
             .arg(plan.coverage.tooOblique);
  out += QString("  path length      %1 m (nearest neighbour: %2 m)\n")
             .arg(c.toString(s.pathLengthM, 'f', 3), c.toString(s.nearestNeighbourPathLengthM, 'f', 3));
  out += QString("  scan time        %1 s at %2 m/s\n")
             .arg(c.toString(s.scanTimeS, 'f', 1), c.toString(plan.params.patches.speedMps, 'f', 3));
  out +=
      QString(
          "  planning time    %1 s (sampling %2, exterior %3, normals %4, segmentation %5, patches %6, tour "
          "%7, "
          "coverage %8)\n")
          .arg(c.toString(s.totalS, 'f', 3), c.toString(s.samplingS, 'f', 3), c.toString(s.exteriorS, 'f', 3),
               c.toString(s.normalsS, 'f', 3), c.toString(s.segmentationS, 'f', 3),
               c.toString(s.patchesS, 'f', 3), c.toString(s.tourS, 'f', 3), c.toString(s.coverageS, 'f', 3));
  std::fputs(out.toLocal8Bit().constData(), stdout);
}

}  // namespace

void addPlanOptions(QCommandLineParser& parser) {
  parser.addOption({"gamma", "Region angle threshold gamma in degrees, (0, 90); default 20.", "deg"});
  parser.addOption({"beta", "Pass normal similarity beta in degrees, (0, 90); default 10.", "deg"});
  parser.addOption({"samples", "Number of surface samples (>= 100); default 20000.", "N"});
  parser.addOption({"density", "Surface samples per mm^2 instead of --samples.", "D"});
  parser.addOption({"seed", "Random seed (the same seed gives the same plan); default 1.", "S"});
  parser.addOption(
      {"coverage-rounds",
       "At most N rounds of judging the coverage on the mesh and adding passes over what is left (they stop "
       "when nothing visible is left); 1 to 20, default " +
           QString::number(core::PlanParams{}.coverageRounds) + ".",
       "N"});
  parser.addOption(
      {"strategy", "Segmentation: paper (Algorithm 1 as written) or fast (default).", "paper|fast"});
  parser.addOption(
      {"exterior", "Exterior filter: paper (line ejection) or raycast (default, exact).", "mode"});
  parser.addOption({"normals", "Normals: mesh (interpolated, default), face or pcl (estimated).", "source"});
  parser.addOption(
      {"direction", "Travel direction: long (long axis, default) or paper (shortest hull edge).", "mode"});
  parser.addOption(
      {"paper-split", "Split regions uniformly along x as the paper does (adaptive split otherwise)."});
  parser.addOption({"no-connectivity-split", "Keep regions that are not connected as one region."});
  parser.addOption({"no-2opt", "Keep the paper's nearest-neighbour order."});
  parser.addOption(
      {"no-gap-fill",
       "Do not add passes over coverage gaps; re-plan with the uncovered check points instead."});
  parser.addOption({"working-distance", "Working distance w in mm; default 15.7.", "mm"});
  parser.addOption({"f-number", "Lens f-number (1.8 to 16); default 16.", "N"});
  parser.addOption({"focal-length", "Lens focal length in mm; default 16.", "mm"});
  parser.addOption({"speed", "Scan speed v in m/s; default 0.05.", "m/s"});
  parser.addOption({"acceleration", "Scan acceleration a in m/s^2; default 0.05.", "m/s^2"});
  parser.addOption({"max-pass-length", "Longest linear pass V_L in mm; default 250.", "mm"});
}

int runPlan(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Plan the scan of a part: regions, passes, poses and their order.");
  parser.addHelpOption();
  parser.addPositionalArgument("mesh", "Mesh or CAD file, or demo:mirror|mouse|bottle|ycb-bottle.");
  addMeshLoadOptions(parser);
  addPlanOptions(parser);
  parser.addOption({"out", "Write the plan as JSON (format specscan-plan, version 1).", "plan.json"});
  parser.addOption({"csv", "Write the passes' poses as CSV.", "FILE"});
  parser.addOption({"urscript", "Write a URScript program of the passes.", "FILE"});
  parser.addOption({"part-pose",
                    "Part on the table in the robot base frame for --urscript: x,y,z,yaw (mm, deg); "
                    "default 300,0,0,0.",
                    "x,y,z,yaw"});
  parser.addOption({"camera-mount",
                    "Camera frame on the robot flange for --urscript: offset along the flange z in mm; "
                    "default 100.",
                    "mm"});
  parser.addOption({"cell",
                    "Cell description file (format specscan-cell) for the reachability check; default: the "
                    "built-in default cell. With --cell, --urscript also uses its part pose and camera mount "
                    "unless --part-pose / --camera-mount are given.",
                    "FILE"});
  parser.addOption({"pass-variants",
                    "Replace each pass the arm cannot follow by the first variant it can (reversed, camera "
                    "tilted about the travel within beta and the depth of view); the written plan carries "
                    "it. Off by default: it takes several seconds and recovers about 1 % of the passes in "
                    "the default cell."});
  parser.addOption({"json", "Print one JSON object instead of the summary."});
  if (!parser.parse(QStringList{"specscan-cli plan"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  if (parser.positionalArguments().size() != 1)
    return reportUsageError("plan takes exactly one MESH argument (see --help)");
  auto loadOptions = meshLoadOptions(parser);
  if (!loadOptions) return reportError(loadOptions.error());
  auto params = planParams(parser);
  if (!params) return reportError(params.error());
  auto partPose =
      planarPose(parser.isSet("part-pose") ? parser.value("part-pose") : "300,0,0,0", "part-pose");
  if (!partPose) return reportError(partPose.error());
  Eigen::Isometry3d T_flange_camera = Eigen::Isometry3d::Identity();
  if (parser.isSet("camera-mount")) {
    auto mount = number(parser, "camera-mount");
    if (!mount) return reportError(mount.error());
    T_flange_camera.translation().z() = *mount * 1e-3;
  } else {
    T_flange_camera.translation().z() = 0.1;
  }

  // The cell for the reachability check: the file, or the default cell; --part-pose and --camera-mount
  // override its part pose and camera mount when given.
  core::CellDescription cell;
  std::string cellName = "the default cell";
  if (parser.isSet("cell")) {
    auto loadedCell = core::loadCellDescription(parser.value("cell").toStdString());
    if (!loadedCell) return reportError(loadedCell.error());
    cell = *loadedCell;
    cellName = parser.value("cell").toStdString();
    if (!parser.isSet("part-pose")) *partPose = cell.T_base_part;
    if (!parser.isSet("camera-mount")) T_flange_camera = cell.T_flange_camera;
  }
  if (parser.isSet("part-pose")) cell.T_base_part = *partPose;
  if (parser.isSet("camera-mount")) cell.T_flange_camera = T_flange_camera;

  auto loaded = core::loadMesh(parser.positionalArguments().front().toStdString(), *loadOptions);
  if (!loaded) return reportError(loaded.error());
  core::JobContext job;
  auto plan = core::planScan(loaded->mesh, *params, job);
  if (!plan) return reportError(plan.error());

  // With --pass-variants, unreachable passes get the first variant the arm can follow (changes the plan
  // written below); an empty plan has nothing to improve.
  std::optional<core::PassVariantReport> variants;
  core::ReachabilityReport reach;
  if (parser.isSet("pass-variants") && !plan->patches.empty()) {
    auto improved = core::improveReachability(*plan, cell, core::PassVariantParams{}, job);
    if (!improved) return reportError(improved.error());
    variants = std::move(*improved);
    reach = variants->after;
  } else {
    auto checked = core::checkReachability(*plan, cell, core::ReachabilityParams{}, job);
    if (!checked) return reportError(checked.error());
    reach = std::move(*checked);
  }

  if (parser.isSet("out")) {
    if (auto ok = core::writePlanJson(*plan, parser.value("out").toStdString()); !ok)
      return reportError(ok.error());
  }
  if (parser.isSet("csv")) {
    if (auto ok = core::writePlanCsv(*plan, parser.value("csv").toStdString()); !ok)
      return reportError(ok.error());
  }
  if (parser.isSet("urscript")) {
    if (auto ok = core::writePlanUrScript(*plan, *partPose, T_flange_camera,
                                          parser.value("urscript").toStdString());
        !ok)
      return reportError(ok.error());
  }
  if (parser.isSet("json")) {
    QJsonObject j = summaryJson(*plan);
    addReachabilityJson(j, reach);
    if (variants) addVariantsJson(j, *variants);
    std::printf("%s\n", QJsonDocument(j).toJson(QJsonDocument::Compact).constData());
  } else {
    printSummary(*plan);
    printReachability(reach, cellName);
    if (variants) printVariants(*variants);
  }
  return kExitOk;
}

}  // namespace specscan::app
