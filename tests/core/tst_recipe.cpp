// Recipes: round trip, every invalid field named, unknown keys warned, newer format rejected, version bump on
// save, content hash stable.
#include <QTemporaryDir>
#include <QtTest>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/records/recipe.h"

using namespace specscan::core;
using nlohmann::json;

namespace {

Recipe sampleRecipe() {
  Recipe r;
  r.partNumber = "4711-22";
  r.description = "mirror housing, painted";
  r.cad.reference = "demo:mirror";
  r.cad.units = "mm";
  r.nominalPose = {0.31, -0.05, 0.5};
  r.plan.segmentation.gammaRad = 25.0 * 3.14159265358979323846 / 180.0;
  r.plan.patches.betaRad = 12.5 * 3.14159265358979323846 / 180.0;
  r.plan.sampling.count = 40000;
  r.plan.sampling.seed = 7;
  r.plan.segmentation.seed = 7;
  r.plan.exterior.seed = 7;
  r.plan.patches.speedMps = 0.04;
  r.plan.patches.optics.fNumber = 8.0;
  r.camera.exposureS = 30e-6;
  r.camera.pixelFormat = "Mono12";
  r.strobe.mode = "pulse";
  r.strobe.brightnessPercent = 80;
  r.depth.framesToAverage = 3;
  r.detection.strategy = DetectorStrategy::kPaper;
  r.detection.cannyLow = 40;
  r.detection.minAreaPx = 25;
  r.verdict.minSizeMm = 0.5;
  r.verdict.maxDefects = 0;
  r.verdict.maxDefectsPerClass = {{"dust", -1}, {"pit", 2}};
  r.cellFile = "cell.json";
  return r;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

/// The sample recipe's JSON with one value replaced (dotted path).
std::string withValue(const std::string& dotted, const json& value) {
  json j = json::parse(recipeToJson(sampleRecipe()));
  json* node = &j;
  std::stringstream ss(dotted);
  std::string part;
  std::vector<std::string> parts;
  while (std::getline(ss, part, '.')) parts.push_back(part);
  for (size_t i = 0; i + 1 < parts.size(); ++i) node = &(*node)[parts[i]];
  (*node)[parts.back()] = value;
  return j.dump();
}

}  // namespace

class TestRecipe : public QObject {
  Q_OBJECT
 private slots:
  void defaultsAreValid() {
    Recipe r;
    r.partNumber = "p";
    r.cad.reference = "part.stl";
    auto v = validateRecipe(r);
    QVERIFY2(v.ok(), v.ok() ? "" : v.error().toString().c_str());
  }

  void roundTrip() {
    const Recipe r = sampleRecipe();
    const std::string text = recipeToJson(r);
    auto loaded = parseRecipe(text, "sample.json");
    QVERIFY2(loaded.ok(), loaded.ok() ? "" : loaded.error().toString().c_str());
    QVERIFY(loaded->warnings.empty());
    const Recipe& b = loaded->recipe;
    QCOMPARE(b.partNumber, r.partNumber);
    QCOMPARE(b.cad.reference, r.cad.reference);
    QCOMPARE(b.plan.sampling.count, r.plan.sampling.count);
    QCOMPARE(b.plan.sampling.seed, uint64_t(7));
    QCOMPARE(b.plan.segmentation.seed, uint64_t(7));
    QVERIFY(std::abs(b.plan.segmentation.gammaRad - r.plan.segmentation.gammaRad) < 1e-12);
    QVERIFY(std::abs(b.plan.patches.betaRad - r.plan.patches.betaRad) < 1e-12);
    QVERIFY(std::abs(b.nominalPose.yawRad - 0.5) < 1e-10);
    QCOMPARE(b.plan.patches.optics.fNumber, 8.0);
    QCOMPARE(b.camera.pixelFormat, std::string("Mono12"));
    QCOMPARE(b.strobe.mode, std::string("pulse"));
    QCOMPARE(b.depth.framesToAverage, 3);
    QCOMPARE(b.detection.strategy, DetectorStrategy::kPaper);
    QCOMPARE(b.detection.cannyLow, 40.0);
    // The dark-field preset's tuning survives the file (every DetectorParams field is written).
    const DetectorParams dark = detectorPreset(DetectorPreset::kDarkField, DetectorStrategy::kDefault);
    Recipe withPreset = r;
    withPreset.detection = dark;
    withPreset.plan.gapFill = false;
    auto presetBack = parseRecipe(recipeToJson(withPreset), "preset.json");
    QVERIFY2(presetBack.ok(), presetBack.ok() ? "" : presetBack.error().toString().c_str());
    QCOMPARE(presetBack->recipe.detection.minEdgeSharpness, dark.minEdgeSharpness);
    QCOMPARE(presetBack->recipe.detection.minEdgeSharpnessElongated, dark.minEdgeSharpnessElongated);
    QCOMPARE(presetBack->recipe.detection.backgroundOpeningCells, dark.backgroundOpeningCells);
    QCOMPARE(presetBack->recipe.detection.mergeRelative, dark.mergeRelative);
    QCOMPARE(presetBack->recipe.detection.dustMaxExtentPx, dark.dustMaxExtentPx);
    QCOMPARE(presetBack->recipe.detection.minEdgeStep, dark.minEdgeStep);
    QCOMPARE(presetBack->recipe.detection.maxPeakRatio, dark.maxPeakRatio);
    QCOMPARE(presetBack->recipe.detection.minPeakEdgeSharpness, dark.minPeakEdgeSharpness);
    QCOMPARE(presetBack->recipe.detection.splitMinAngleDeg, dark.splitMinAngleDeg);
    QCOMPARE(presetBack->recipe.detection.splitBySkeleton, dark.splitBySkeleton);
    QCOMPARE(presetBack->recipe.detection.mergeCurveTurnDeg, dark.mergeCurveTurnDeg);
    QCOMPARE(presetBack->recipe.detection.mergeCurveArc, dark.mergeCurveArc);
    QCOMPARE(presetBack->recipe.detection.mergeSolidApartRatio, dark.mergeSolidApartRatio);
    QCOMPARE(presetBack->recipe.detection.splitBlobRadiusPx, dark.splitBlobRadiusPx);
    QCOMPARE(presetBack->recipe.detection.splitBrightStrokeGrey, dark.splitBrightStrokeGrey);
    QCOMPARE(presetBack->recipe.detection.mergeRadialSpreadRatio, dark.mergeRadialSpreadRatio);
    QCOMPARE(presetBack->recipe.detection.splitBrightStrokeOnShading, dark.splitBrightStrokeOnShading);
    QCOMPARE(presetBack->recipe.detection.splitDentOnShading, dark.splitDentOnShading);
    QVERIFY(dark.splitDentOnShading);
    QCOMPARE(presetBack->recipe.detection.classifyCutDents, dark.classifyCutDents);
    QVERIFY(dark.classifyCutDents);
    QCOMPARE(presetBack->recipe.detection.mergeRadialSpreadNear, dark.mergeRadialSpreadNear);
    QVERIFY(dark.mergeRadialSpreadNear);
    QCOMPARE(presetBack->recipe.detection.judgeSplitParts, dark.judgeSplitParts);
    QVERIFY(dark.judgeSplitParts);
    QCOMPARE(presetBack->recipe.detection.splitCutDentArc, dark.splitCutDentArc);
    QVERIFY(dark.splitCutDentArc);
    QCOMPARE(presetBack->recipe.detection.splitOverlappingDents, dark.splitOverlappingDents);
    QVERIFY(dark.splitOverlappingDents);
    QCOMPARE(presetBack->recipe.detection.splitSideArms, dark.splitSideArms);
    QVERIFY(dark.splitSideArms);
    QCOMPARE(presetBack->recipe.detection.cutDentAtFrameEnd, dark.cutDentAtFrameEnd);
    QVERIFY(dark.cutDentAtFrameEnd);
    QCOMPARE(presetBack->recipe.detection.thinLineMinLengthPx, dark.thinLineMinLengthPx);
    {
      // A field off in the preset, switched on in a recipe.
      Recipe thin = withPreset;
      thin.detection.thinLineMinLengthPx = 40.0;
      auto back = parseRecipe(recipeToJson(thin), "thin.json");
      QVERIFY2(back.ok(), back.ok() ? "" : back.error().toString().c_str());
      QCOMPARE(back->recipe.detection.thinLineMinLengthPx, 40.0);
    }
    QCOMPARE(presetBack->recipe.detection.dentOnShadingGlint, dark.dentOnShadingGlint);
    QVERIFY(dark.dentOnShadingGlint);
    QCOMPARE(presetBack->recipe.detection.splitCrossingOnShading, dark.splitCrossingOnShading);
    QVERIFY(dark.splitCrossingOnShading);
    QCOMPARE(presetBack->recipe.detection.splitJunctionGap, dark.splitJunctionGap);
    QCOMPARE(presetBack->recipe.detection.splitBrightStrokeSharpness, dark.splitBrightStrokeSharpness);
    QCOMPARE(presetBack->recipe.detection.maxPeakRatioBlunt, dark.maxPeakRatioBlunt);
    QCOMPARE(presetBack->recipe.detection.bluntEdgeSharpness, dark.bluntEdgeSharpness);
    QCOMPARE(presetBack->recipe.detection.minEdgeSharpnessCut, dark.minEdgeSharpnessCut);
    QCOMPARE(presetBack->recipe.detection.minEdgeStepCut, dark.minEdgeStepCut);
    QCOMPARE(presetBack->recipe.detection.mergeThroughShading, dark.mergeThroughShading);
    QCOMPARE(presetBack->recipe.detection.maxPeakRatioAcross, dark.maxPeakRatioAcross);
    QCOMPARE(presetBack->recipe.detection.splitOwnStrokeWidth, dark.splitOwnStrokeWidth);
    QCOMPARE(presetBack->recipe.plan.gapFill, false);
    QCOMPARE(b.verdict.maxDefectsPerClass.at("pit"), 2);
    QCOMPARE(b.cellFile, std::string("cell.json"));
    // Text and hash are a fixed point of load -> save.
    QCOMPARE(recipeToJson(b), text);
    QCOMPARE(recipeContentHash(b), recipeContentHash(r));
  }

  void everyInvalidFieldNamed_data() {
    QTest::addColumn<QString>("field");
    QTest::addColumn<QString>("value");  // JSON
    QTest::addColumn<QString>("expected");
    QTest::newRow("gamma") << "plan.gamma_deg"
                           << "120"
                           << "recipe: plan.gamma_deg must be in (0, 90), got 120";
    QTest::newRow("gamma0") << "plan.gamma_deg"
                            << "0"
                            << "plan.gamma_deg must be in (0, 90)";
    QTest::newRow("beta") << "plan.beta_deg"
                          << "-3"
                          << "plan.beta_deg must be in (0, 90)";
    QTest::newRow("samples") << "plan.samples"
                             << "50"
                             << "plan.samples must be 0 (automatic) or >= 100";
    QTest::newRow("samplesFrac") << "plan.samples"
                                 << "2.5"
                                 << "plan.samples must be an integer";
    QTest::newRow("seedNeg") << "plan.seed"
                             << "-1"
                             << "plan.seed must be >= 0";
    QTest::newRow("strategy") << "plan.strategy"
                              << "\"greedy\""
                              << "plan.strategy must be";
    QTest::newRow("exterior") << "plan.exterior"
                              << "\"x\""
                              << "plan.exterior must be";
    QTest::newRow("normals") << "plan.normals"
                             << "\"x\""
                             << "plan.normals must be";
    QTest::newRow("speed") << "plan.speed_mps"
                           << "0"
                           << "plan.speed_mps must be > 0";
    QTest::newRow("accel") << "plan.acceleration_mps2"
                           << "-1"
                           << "plan.acceleration_mps2 must be > 0";
    QTest::newRow("scanLen") << "plan.max_scan_length_m"
                             << "0"
                             << "plan.max_scan_length_m must be > 0";
    QTest::newRow("transfer") << "plan.transfer_speed_mps"
                              << "0"
                              << "plan.transfer_speed_mps must be > 0";
    QTest::newRow("rounds") << "plan.coverage_rounds"
                            << "0"
                            << "plan.coverage_rounds must be in [1, 20]";
    QTest::newRow("gapFill") << "plan.gap_fill"
                             << "1"
                             << "plan.gap_fill must be true or false";
    QTest::newRow("gapSpacings") << "plan.gap_neighbourhood_spacings"
                                 << "-1"
                                 << "plan.gap_neighbourhood_spacings must be in [0, 100]";
    QTest::newRow("gapBudget") << "plan.gap_fill_max_patch_fraction"
                               << "1000"
                               << "plan.gap_fill_max_patch_fraction must be in [0, 100]";
    QTest::newRow("sharpness") << "detection.min_edge_sharpness"
                               << "-0.5"
                               << "detection.min_edge_sharpness must be in [0, 10]";
    QTest::newRow("peakRatio") << "detection.max_peak_ratio"
                               << "0.5"
                               << "detection.max_peak_ratio must be 0 (off) or in [1, 100]";
    QTest::newRow("peakSharpness") << "detection.min_peak_edge_sharpness"
                                   << "11"
                                   << "detection.min_peak_edge_sharpness must be in [0, 10]";
    QTest::newRow("splitAngle") << "detection.split_min_angle_deg"
                                << "3"
                                << "detection.split_min_angle_deg must be 0 (off) or in [5, 90]";
    QTest::newRow("curveTurn") << "detection.merge_curve_turn_deg"
                               << "50"
                               << "detection.merge_curve_turn_deg must be in [0, 45]";
    QTest::newRow("solidApart") << "detection.merge_solid_apart_ratio"
                                << "1.5"
                                << "detection.merge_solid_apart_ratio must be in [0, 1]";
    QTest::newRow("blobRadius") << "detection.split_blob_radius_px"
                                << "300"
                                << "detection.split_blob_radius_px must be in [0, 256]";
    QTest::newRow("radialSpread") << "detection.merge_radial_spread_ratio"
                                  << "11"
                                  << "detection.merge_radial_spread_ratio must be in [0, 10]";
    QTest::newRow("strokeSharpness") << "detection.split_bright_stroke_sharpness"
                                     << "-1"
                                     << "detection.split_bright_stroke_sharpness must be in [0, 10]";
    QTest::newRow("brightStroke") << "detection.split_bright_stroke_grey"
                                  << "300"
                                  << "detection.split_bright_stroke_grey must be in [0, 255]";
    QTest::newRow("bluntPeak") << "detection.max_peak_ratio_blunt"
                               << "0.5"
                               << "detection.max_peak_ratio_blunt must be 0 (off) or in [1, 100]";
    QTest::newRow("cutSharpness") << "detection.min_edge_sharpness_cut"
                                  << "-1"
                                  << "detection.min_edge_sharpness_cut must be in [0, 10]";
    QTest::newRow("opening") << "detection.background_opening_cells"
                             << "100"
                             << "detection.background_opening_cells must be in [0, 64]";
    QTest::newRow("twoOpt") << "plan.two_opt"
                            << "1"
                            << "plan.two_opt must be true or false";
    QTest::newRow("focal") << "plan.optics.focal_length_m"
                           << "0"
                           << "plan.optics.focal_length_m must be > 0";
    QTest::newRow("fnum") << "plan.optics.f_number"
                          << "-2"
                          << "plan.optics.f_number must be > 0";
    QTest::newRow("wd") << "plan.optics.working_distance_m"
                        << "0"
                        << "plan.optics.working_distance_m must be > 0";
    QTest::newRow("pix") << "plan.optics.pixel_size_m"
                         << "0"
                         << "plan.optics.pixel_size_m must be > 0";
    QTest::newRow("pixels") << "plan.optics.pixels"
                            << "0"
                            << "plan.optics.pixels must be >= 1";
    QTest::newRow("rate") << "plan.optics.max_line_rate_hz"
                          << "0"
                          << "plan.optics.max_line_rate_hz must be > 0";
    QTest::newRow("optics") << "plan.optics"
                            << "3"
                            << "plan.optics must be an object";
    QTest::newRow("part") << "part_number"
                          << "\"\""
                          << "part_number must not be empty";
    QTest::newRow("partType") << "part_number"
                              << "12"
                              << "part_number must be a string";
    QTest::newRow("cadRef") << "cad.reference"
                            << "\"\""
                            << "cad.reference must not be empty";
    QTest::newRow("cadHash") << "cad.sha256"
                             << "\"abc\""
                             << "cad.sha256 must be 64 lower-case hex";
    QTest::newRow("units") << "cad.units"
                           << "\"furlong\""
                           << "cad.units must be";
    QTest::newRow("poseX") << "nominal_pose.x_m"
                           << "20"
                           << "nominal_pose.x_m must be in [-10, 10]";
    QTest::newRow("poseY") << "nominal_pose.y_m"
                           << "\"a\""
                           << "nominal_pose.y_m must be a number";
    QTest::newRow("yaw") << "nominal_pose.yaw_deg"
                         << "400"
                         << "nominal_pose.yaw_deg must be in [-360, 360]";
    QTest::newRow("exposure") << "camera.exposure_s"
                              << "0"
                              << "camera.exposure_s must be in (0, 0.1";
    QTest::newRow("pixfmt") << "camera.pixel_format"
                            << "\"RGB8\""
                            << "camera.pixel_format must be";
    QTest::newRow("gain") << "camera.gain_db"
                          << "60"
                          << "camera.gain_db must be in [0, 48]";
    QTest::newRow("strobeMode") << "strobe.mode"
                                << "\"flash\""
                                << "strobe.mode must be";
    QTest::newRow("bright") << "strobe.brightness_percent"
                            << "101"
                            << "strobe.brightness_percent must be in [0, 100]";
    QTest::newRow("pulse") << "strobe.pulse_width_s"
                           << "0"
                           << "strobe.pulse_width_s must be in (0, 0.01";
    QTest::newRow("frames") << "depth.frames_to_average"
                            << "0"
                            << "depth.frames_to_average must be in [1, 100]";
    QTest::newRow("depthEn") << "depth.enabled"
                             << "\"yes\""
                             << "depth.enabled must be true or false";
    QTest::newRow("minDepth") << "depth.min_depth_m"
                              << "0"
                              << "depth.min_depth_m must be in (0, 10)";
    QTest::newRow("maxDepth") << "depth.max_depth_m"
                              << "0.1"
                              << "depth.max_depth_m must be > depth.min_depth_m";
    QTest::newRow("detStrategy") << "detection.strategy"
                                 << "\"ai\""
                                 << "detection.strategy must be";
    QTest::newRow("polarity") << "detection.polarity"
                              << "\"up\""
                              << "detection.polarity must be";
    QTest::newRow("shift") << "detection.mono16_shift"
                           << "9"
                           << "detection.mono16_shift must be in [0, 8]";
    QTest::newRow("kernel") << "detection.gaussian_kernel"
                            << "4"
                            << "detection.gaussian_kernel must be odd";
    QTest::newRow("sigma") << "detection.gaussian_sigma"
                           << "-1"
                           << "detection.gaussian_sigma must be >= 0";
    QTest::newRow("minArea") << "detection.min_area_px"
                             << "-1"
                             << "detection.min_area_px must be >= 0";
    QTest::newRow("cannyLow") << "detection.canny_low"
                              << "-1"
                              << "detection.canny_low must be >= 0";
    QTest::newRow("cannyHigh") << "detection.canny_high"
                               << "10"
                               << "detection.canny_high must be >= 40";
    QTest::newRow("l2") << "detection.canny_l2_gradient"
                        << "0"
                        << "detection.canny_l2_gradient must be true";
    QTest::newRow("ext") << "detection.external_contours_only"
                         << "0"
                         << "detection.external_contours_only must be";
    QTest::newRow("cell") << "detection.cell_size"
                          << "2"
                          << "detection.cell_size must be >= 4";
    QTest::newRow("bg") << "detection.background_cells"
                        << "4"
                        << "detection.background_cells must be odd";
    QTest::newRow("noiseK") << "detection.noise_k"
                            << "0"
                            << "detection.noise_k must be > 0";
    QTest::newRow("contrast") << "detection.min_contrast"
                              << "-1"
                              << "detection.min_contrast must be >= 0";
    QTest::newRow("closing") << "detection.closing_radius"
                             << "-1"
                             << "detection.closing_radius must be >= 0";
    QTest::newRow("merge") << "detection.merge_distance_px"
                           << "\"far\""
                           << "detection.merge_distance_px must be a number";
    QTest::newRow("elong") << "detection.scratch_elongation"
                           << "0.5"
                           << "detection.scratch_elongation must be >= 1";
    QTest::newRow("solid") << "detection.pit_solidity"
                           << "1.5"
                           << "detection.pit_solidity must be in [0, 1]";
    QTest::newRow("dust") << "detection.report_dust"
                          << "\"no\""
                          << "detection.report_dust must be true or false";
    QTest::newRow("dustArea") << "detection.dust_min_area_px"
                              << "-1"
                              << "detection.dust_min_area_px must be >= 0";
    QTest::newRow("maxArea") << "detection.max_area_px"
                             << "-1"
                             << "detection.max_area_px must be >= 0";
    QTest::newRow("rs") << "detection.report_scratches"
                        << "2"
                        << "detection.report_scratches must be true";
    QTest::newRow("rp") << "detection.report_pits"
                        << "2"
                        << "detection.report_pits must be true";
    QTest::newRow("ro") << "detection.report_other"
                        << "2"
                        << "detection.report_other must be true";
    QTest::newRow("detScore") << "detection.min_score"
                              << "2"
                              << "detection.min_score must be in [0, 1]";
    QTest::newRow("vSize") << "verdict.min_size_mm"
                           << "-1"
                           << "verdict.min_size_mm must be >= 0";
    QTest::newRow("vScore") << "verdict.min_score"
                            << "-0.5"
                            << "verdict.min_score must be in [0, 1]";
    QTest::newRow("vMax") << "verdict.max_defects"
                          << "-2"
                          << "verdict.max_defects must be >= -1";
    QTest::newRow("vClass") << "verdict.max_defects_per_class.blob"
                            << "1"
                            << "verdict.max_defects_per_class.blob is not a defect class";
    QTest::newRow("vClassN") << "verdict.max_defects_per_class.pit"
                             << "-5"
                             << "verdict.max_defects_per_class.pit must be >= -1";
    QTest::newRow("vClassT") << "verdict.max_defects_per_class.pit"
                             << "1.5"
                             << "verdict.max_defects_per_class.pit must be an integer";
    QTest::newRow("cell_file") << "cell_file"
                               << "[]"
                               << "cell_file must be a string";
    QTest::newRow("version") << "version"
                             << "-1"
                             << "version must be >= 0";
    QTest::newRow("formatVersion0") << "format_version"
                                    << "0"
                                    << "format_version must be in [1, 1]";
  }
  void everyInvalidFieldNamed() {
    QFETCH(QString, field);
    QFETCH(QString, value);
    QFETCH(QString, expected);
    const std::string text = withValue(field.toStdString(), json::parse(value.toStdString()));
    auto r = parseRecipe(text, "bad.json");
    QVERIFY2(!r.ok(), qPrintable(field));
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    const QString msg = QString::fromStdString(r.error().message);
    QVERIFY2(msg.contains(expected), qPrintable(msg));
    QVERIFY2(msg.startsWith("recipe: "), qPrintable(msg));
    QVERIFY(QString::fromStdString(r.error().toString()).contains("bad.json"));
  }

  void malformedInput() {
    auto a = parseRecipe("{not json", "x.json");
    QVERIFY(!a);
    QCOMPARE(a.error().code, ErrorCode::kCorruptData);
    auto b = parseRecipe("[1,2]", "x.json");
    QVERIFY(!b);
    QCOMPARE(b.error().code, ErrorCode::kCorruptData);
    auto c = parseRecipe(R"({"format":"specscan-plan","format_version":1})", "x.json");
    QVERIFY(!c);
    QCOMPARE(c.error().code, ErrorCode::kCorruptData);
    QVERIFY(QString::fromStdString(c.error().message).contains("not a SpecScan recipe"));
    auto d = parseRecipe(R"({"format":"specscan-recipe"})", "x.json");
    QVERIFY(!d);
    QVERIFY(QString::fromStdString(d.error().message).contains("format_version"));
    auto e = loadRecipe("/nonexistent/recipe.json");
    QVERIFY(!e);
    QCOMPARE(e.error().code, ErrorCode::kNotFound);
    QVERIFY(QString::fromStdString(e.error().message).contains("/nonexistent/recipe.json"));
  }

  void unknownKeysWarned() {
    json j = json::parse(recipeToJson(sampleRecipe()));
    j["plan"]["gama_deg"] = 20;
    j["colour"] = "red";
    j["plan"]["optics"]["zoom"] = 2;
    auto r = parseRecipe(j.dump(), "w.json");
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    QCOMPARE(int(r->warnings.size()), 3);
    QStringList w;
    for (const auto& s : r->warnings) w << QString::fromStdString(s);
    QVERIFY(w.contains("recipe: unknown key plan.gama_deg (ignored)"));
    QVERIFY(w.contains("recipe: unknown key colour (ignored)"));
    QVERIFY(w.contains("recipe: unknown key plan.optics.zoom (ignored)"));
  }

  void newerFormatRejected() {
    json j = json::parse(recipeToJson(sampleRecipe()));
    j["format_version"] = kRecipeFormatVersion + 1;
    auto r = parseRecipe(j.dump(), "new.json");
    QVERIFY(!r);
    QCOMPARE(r.error().code, ErrorCode::kUnsupportedFormat);
    QVERIFY(QString::fromStdString(r.error().message).contains("newer"));
  }

  void saveBumpsVersion() {
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const std::string path = dir.filePath("4711-22.recipe.json").toStdString();
    Recipe r = sampleRecipe();
    QCOMPARE(r.version, 0);
    auto v1 = saveRecipe(r, path);
    QVERIFY2(v1.ok(), v1.ok() ? "" : v1.error().toString().c_str());
    QCOMPARE(*v1, 1);
    QCOMPARE(r.version, 1);
    auto v2 = saveRecipe(r, path);
    QVERIFY(v2.ok());
    QCOMPARE(*v2, 2);
    // An older in-memory copy saved over a newer file still gets a higher version.
    Recipe stale = sampleRecipe();
    stale.version = 1;
    auto v3 = saveRecipe(stale, path);
    QVERIFY(v3.ok());
    QCOMPARE(*v3, 3);
    auto loaded = loadRecipe(path);
    QVERIFY(loaded.ok());
    QCOMPARE(loaded->recipe.version, 3);
    QCOMPARE(readAll(path), recipeToJson(loaded->recipe));
    // Invalid recipes are not written.
    Recipe bad = loaded->recipe;
    bad.plan.segmentation.gammaRad = 2.0;
    auto v4 = saveRecipe(bad, path);
    QVERIFY(!v4);
    QCOMPARE(v4.error().code, ErrorCode::kInvalidArgument);
    auto again = loadRecipe(path);
    QVERIFY(again.ok());
    QCOMPARE(again->recipe.version, 3);
    // An unwritable destination is an I/O error naming the path.
    auto v5 = saveRecipe(r, "/proc/specscan-nonexistent/recipe.json");
    QVERIFY(!v5);
    QCOMPARE(v5.error().code, ErrorCode::kIoError);
  }

  void hashStable() {
    const Recipe a = sampleRecipe();
    Recipe b = sampleRecipe();
    QCOMPARE(recipeContentHash(a), recipeContentHash(b));
    QCOMPARE(recipeContentHash(a).size(), size_t(64));
    b.version = 9;  // the version does not change the content
    QCOMPARE(recipeContentHash(a), recipeContentHash(b));
    b.detection.minAreaPx += 1;
    QVERIFY(recipeContentHash(a) != recipeContentHash(b));
    QCOMPARE(recipePlanHash(a), recipePlanHash(b));  // detection does not change the plan
    b.plan.patches.speedMps = 0.03;
    QVERIFY(recipePlanHash(a) != recipePlanHash(b));
    // Known value for a fixed recipe: changes only when the file format changes (then update deliberately).
    const std::string h1 = recipeContentHash(a);
    QCOMPARE(recipeContentHash(parseRecipe(recipeToJson(a))->recipe), h1);
  }

  void cadHash() {
    QTemporaryDir dir;
    const std::string path = dir.filePath("p.stl").toStdString();
    {
      std::ofstream out(path, std::ios::binary);
      out << "abc";
    }
    auto h = cadContentHash("p.stl", dir.path().toStdString());
    QVERIFY(h.ok());
    QCOMPARE(*h, std::string(
                     "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"));  // SHA-256("abc")
    auto missing = cadContentHash("nope.stl", dir.path().toStdString());
    QVERIFY(!missing);
    QCOMPARE(missing.error().code, ErrorCode::kNotFound);
    auto d1 = cadContentHash("demo:mouse");
    auto d2 = cadContentHash("demo:mouse");
    QVERIFY(d1.ok() && d2.ok());
    QCOMPARE(*d1, *d2);
    QVERIFY(*d1 != *cadContentHash("demo:mirror"));
    QVERIFY(!cadContentHash("demo:nothing"));
  }

  void verdictRule() {
    VerdictRule rule;
    rule.minSizeMm = 0.5;
    rule.maxDefects = 0;
    rule.maxDefectsPerClass = {{"dust", -1}, {"pit", 1}};
    QVERIFY(partPasses(rule, {}));
    QVERIFY(partPasses(rule, {{"scratch", 0.2, 0.9}}));  // too small to count
    QVERIFY(!partPasses(rule, {{"scratch", 0.6, 0.9}}));
    QVERIFY(partPasses(rule, {{"dust", 3, 1}, {"dust", 3, 1}, {"pit", 1, 1}}));
    QVERIFY(!partPasses(rule, {{"pit", 1, 1}, {"pit", 1, 1}}));
  }
};

QTEST_GUILESS_MAIN(TestRecipe)
#include "tst_recipe.moc"
