#include "core/records/recipe.h"

#include <cmath>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/mesh/mesh_loader.h"
#include "core/planning/plan_export.h"
#include "core/records/record_store.h"

namespace specscan::core {

namespace {

using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kFormatName = "specscan-recipe";

// Angles are stored in degrees, rounded to 1e-9 deg, so that deg -> rad -> deg is a fixed point and the
// content hash of a reloaded recipe equals the saved one.
double toDeg(double rad) {
  return std::round(rad * 180.0 / kPi * 1e9) / 1e9;
}
double toRad(double deg) {
  return deg * kPi / 180.0;
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

Error fieldError(const std::string& field, const std::string& what) {
  return makeError(ErrorCode::kInvalidArgument, "recipe: " + field + " " + what);
}

// ---- reading ----

/// Reads one JSON object, remembering which keys were used; the rest become warnings.
class ObjectReader {
 public:
  ObjectReader(const json& obj, std::string prefix, std::vector<std::string>* warnings)
      : obj_(obj), prefix_(std::move(prefix)), warnings_(warnings) {}
  ~ObjectReader() {
    if (!obj_.is_object()) return;
    for (auto it = obj_.begin(); it != obj_.end(); ++it)
      if (!used_.count(it.key()))
        warnings_->push_back("recipe: unknown key " + name(it.key()) + " (ignored)");
  }
  ObjectReader(const ObjectReader&) = delete;
  ObjectReader& operator=(const ObjectReader&) = delete;

  std::string name(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }
  const json* find(const std::string& key) {
    used_.insert(key);
    auto it = obj_.find(key);
    return it == obj_.end() ? nullptr : &*it;
  }
  Result<void> number(const std::string& key, double& out) {
    const json* v = find(key);
    if (!v) return {};
    if (!v->is_number()) return fieldError(name(key), "must be a number, got " + v->dump());
    out = v->get<double>();
    if (!std::isfinite(out)) return fieldError(name(key), "must be finite");
    return {};
  }
  Result<void> degrees(const std::string& key, double& outRad) {
    double deg = toDeg(outRad);
    auto r = number(key, deg);
    if (r) outRad = toRad(deg);
    return r;
  }
  template <typename Int>
  Result<void> integer(const std::string& key, Int& out) {
    const json* v = find(key);
    if (!v) return {};
    if (!v->is_number_integer()) return fieldError(name(key), "must be an integer, got " + v->dump());
    if (std::is_unsigned<Int>::value) {
      if (v->is_number_unsigned()) {
        out = static_cast<Int>(v->get<uint64_t>());
        return {};
      }
      if (v->get<long long>() < 0) return fieldError(name(key), "must be >= 0, got " + v->dump());
    }
    out = static_cast<Int>(v->get<long long>());
    if (!std::is_unsigned<Int>::value && static_cast<long long>(out) != v->get<long long>())
      return fieldError(name(key), "is out of range, got " + v->dump());
    return {};
  }
  Result<void> boolean(const std::string& key, bool& out) {
    const json* v = find(key);
    if (!v) return {};
    if (!v->is_boolean()) return fieldError(name(key), "must be true or false, got " + v->dump());
    out = v->get<bool>();
    return {};
  }
  Result<void> text(const std::string& key, std::string& out) {
    const json* v = find(key);
    if (!v) return {};
    if (!v->is_string()) return fieldError(name(key), "must be a string, got " + v->dump());
    out = v->get<std::string>();
    return {};
  }
  /// A nested object; kInvalidArgument if present but not an object. Returns nullptr when absent.
  Result<const json*> object(const std::string& key) {
    const json* v = find(key);
    if (!v) return static_cast<const json*>(nullptr);
    if (!v->is_object()) return fieldError(name(key), "must be an object, got " + v->dump());
    return v;
  }

 private:
  const json& obj_;
  std::string prefix_;
  std::vector<std::string>* warnings_;
  std::set<std::string> used_;
};

#define SPECSCAN_TRY(expr)      \
  do {                          \
    auto r_ = (expr);           \
    if (!r_) return r_.error(); \
  } while (false)

const char* segmentationName(SegmentationStrategy s) {
  return s == SegmentationStrategy::kPaper ? "paper" : "fast";
}
const char* exteriorName(ExteriorMode m) {
  return m == ExteriorMode::kLineEjection ? "line_ejection" : "ray_cast";
}
const char* normalsName(NormalSource n) {
  switch (n) {
    case NormalSource::kMeshFace:
      return "mesh_face";
    case NormalSource::kPcl:
      return "pcl";
    default:
      return "mesh_interpolated";
  }
}

Result<void> readPlan(const json& obj, PlanParams& p, std::vector<std::string>* w) {
  ObjectReader r(obj, "plan", w);
  SPECSCAN_TRY(r.degrees("gamma_deg", p.segmentation.gammaRad));
  SPECSCAN_TRY(r.degrees("beta_deg", p.patches.betaRad));
  SPECSCAN_TRY(r.integer("samples", p.sampling.count));
  SPECSCAN_TRY(r.number("sample_density_per_mm2", p.sampling.densityPerMm2));
  SPECSCAN_TRY(r.integer("seed", p.sampling.seed));
  p.segmentation.seed = p.sampling.seed;
  p.exterior.seed = p.sampling.seed;
  std::string s = segmentationName(p.segmentation.strategy);
  SPECSCAN_TRY(r.text("strategy", s));
  if (s == "paper")
    p.segmentation.strategy = SegmentationStrategy::kPaper;
  else if (s == "fast")
    p.segmentation.strategy = SegmentationStrategy::kFast;
  else
    return fieldError("plan.strategy", "must be \"paper\" or \"fast\", got \"" + s + "\"");
  s = exteriorName(p.exterior.mode);
  SPECSCAN_TRY(r.text("exterior", s));
  if (s == "ray_cast")
    p.exterior.mode = ExteriorMode::kRayCast;
  else if (s == "line_ejection")
    p.exterior.mode = ExteriorMode::kLineEjection;
  else
    return fieldError("plan.exterior", "must be \"ray_cast\" or \"line_ejection\", got \"" + s + "\"");
  s = normalsName(p.normals);
  SPECSCAN_TRY(r.text("normals", s));
  if (s == "mesh_interpolated")
    p.normals = NormalSource::kMeshInterpolated;
  else if (s == "mesh_face")
    p.normals = NormalSource::kMeshFace;
  else if (s == "pcl")
    p.normals = NormalSource::kPcl;
  else
    return fieldError("plan.normals",
                      "must be \"mesh_interpolated\", \"mesh_face\" or \"pcl\", got \"" + s + "\"");
  SPECSCAN_TRY(r.number("max_scan_length_m", p.patches.maxScanLengthM));
  SPECSCAN_TRY(r.number("border_overlap_m", p.patches.borderOverlapM));
  SPECSCAN_TRY(r.number("speed_mps", p.patches.speedMps));
  SPECSCAN_TRY(r.number("acceleration_mps2", p.patches.accelerationMps2));
  SPECSCAN_TRY(r.number("transfer_speed_mps", p.transferSpeedMps));
  SPECSCAN_TRY(r.number("transfer_acceleration_mps2", p.transferAccelerationMps2));
  SPECSCAN_TRY(r.integer("coverage_rounds", p.coverageRounds));
  SPECSCAN_TRY(r.boolean("gap_fill", p.gapFill));
  SPECSCAN_TRY(r.number("gap_neighbourhood_spacings", p.gapNeighbourhoodSpacings));
  SPECSCAN_TRY(r.number("gap_fill_max_patch_fraction", p.gapFillMaxPatchFraction));
  SPECSCAN_TRY(r.boolean("two_opt", p.tour.twoOpt));
  auto optics = r.object("optics");
  if (!optics) return optics.error();
  if (*optics) {
    ObjectReader o(**optics, "plan.optics", w);
    auto& c = p.patches.optics;
    SPECSCAN_TRY(o.number("focal_length_m", c.focalLengthM));
    SPECSCAN_TRY(o.number("f_number", c.fNumber));
    SPECSCAN_TRY(o.number("working_distance_m", c.workingDistanceM));
    SPECSCAN_TRY(o.number("pixel_size_m", c.pixelSizeM));
    SPECSCAN_TRY(o.integer("pixels", c.pixels));
    SPECSCAN_TRY(o.number("max_line_rate_hz", c.maxLineRateHz));
  }
  return {};
}

Result<void> readDetection(const json& obj, DetectorParams& d, std::vector<std::string>* w) {
  ObjectReader r(obj, "detection", w);
  std::string s = strategyName(d.strategy);
  SPECSCAN_TRY(r.text("strategy", s));
  auto st = parseStrategy(s);
  if (!st) return fieldError("detection.strategy", "must be \"paper\" or \"default\", got \"" + s + "\"");
  d.strategy = *st;
  s = polarityName(d.polarity);
  SPECSCAN_TRY(r.text("polarity", s));
  auto pol = parsePolarity(s);
  if (!pol)
    return fieldError("detection.polarity", "must be \"bright\", \"dark\" or \"both\", got \"" + s + "\"");
  d.polarity = *pol;
  SPECSCAN_TRY(r.integer("mono16_shift", d.mono16Shift));
  SPECSCAN_TRY(r.integer("gaussian_kernel", d.gaussianKernel));
  SPECSCAN_TRY(r.number("gaussian_sigma", d.gaussianSigma));
  SPECSCAN_TRY(r.number("min_area_px", d.minAreaPx));
  SPECSCAN_TRY(r.number("canny_low", d.cannyLow));
  SPECSCAN_TRY(r.number("canny_high", d.cannyHigh));
  SPECSCAN_TRY(r.boolean("canny_l2_gradient", d.cannyL2Gradient));
  SPECSCAN_TRY(r.boolean("external_contours_only", d.externalContoursOnly));
  SPECSCAN_TRY(r.integer("cell_size", d.cellSize));
  SPECSCAN_TRY(r.integer("background_cells", d.backgroundCells));
  SPECSCAN_TRY(r.number("noise_k", d.noiseK));
  SPECSCAN_TRY(r.number("min_contrast", d.minContrast));
  SPECSCAN_TRY(r.integer("closing_radius", d.closingRadius));
  SPECSCAN_TRY(r.number("merge_distance_px", d.mergeDistancePx));
  SPECSCAN_TRY(r.integer("background_opening_cells", d.backgroundOpeningCells));
  SPECSCAN_TRY(r.number("merge_relative", d.mergeRelative));
  SPECSCAN_TRY(r.integer("dust_max_extent_px", d.dustMaxExtentPx));
  SPECSCAN_TRY(r.number("min_edge_step", d.minEdgeStep));
  SPECSCAN_TRY(r.number("min_edge_sharpness", d.minEdgeSharpness));
  SPECSCAN_TRY(r.number("min_edge_sharpness_elongated", d.minEdgeSharpnessElongated));
  SPECSCAN_TRY(r.number("max_peak_ratio", d.maxPeakRatio));
  SPECSCAN_TRY(r.number("min_peak_edge_sharpness", d.minPeakEdgeSharpness));
  SPECSCAN_TRY(r.number("split_min_angle_deg", d.splitMinAngleDeg));
  SPECSCAN_TRY(r.boolean("split_by_skeleton", d.splitBySkeleton));
  SPECSCAN_TRY(r.number("merge_curve_turn_deg", d.mergeCurveTurnDeg));
  SPECSCAN_TRY(r.boolean("merge_curve_arc", d.mergeCurveArc));
  SPECSCAN_TRY(r.number("merge_dash_min_elongation", d.mergeDashMinElongation));
  SPECSCAN_TRY(r.number("merge_solid_apart_ratio", d.mergeSolidApartRatio));
  SPECSCAN_TRY(r.number("merge_radial_spread_ratio", d.mergeRadialSpreadRatio));
  SPECSCAN_TRY(r.boolean("merge_radial_spread_near", d.mergeRadialSpreadNear));
  SPECSCAN_TRY(r.boolean("merge_outline_gap", d.mergeOutlineGap));
  SPECSCAN_TRY(r.number("merge_max_scratch_angle_deg", d.mergeMaxScratchAngleDeg));
  SPECSCAN_TRY(r.boolean("merge_end_tangent", d.mergeEndTangent));
  SPECSCAN_TRY(r.boolean("split_own_stroke_width", d.splitOwnStrokeWidth));
  SPECSCAN_TRY(r.boolean("split_junction_gap", d.splitJunctionGap));
  SPECSCAN_TRY(r.boolean("split_side_arms", d.splitSideArms));
  SPECSCAN_TRY(r.boolean("cut_dent_at_frame_end", d.cutDentAtFrameEnd));
  SPECSCAN_TRY(r.number("thin_line_min_length_px", d.thinLineMinLengthPx));
  SPECSCAN_TRY(r.integer("split_blob_radius_px", d.splitBlobRadiusPx));
  SPECSCAN_TRY(r.number("split_bright_stroke_grey", d.splitBrightStrokeGrey));
  SPECSCAN_TRY(r.number("split_bright_stroke_sharpness", d.splitBrightStrokeSharpness));
  SPECSCAN_TRY(r.boolean("split_bright_stroke_on_shading", d.splitBrightStrokeOnShading));
  SPECSCAN_TRY(r.boolean("split_dent_on_shading", d.splitDentOnShading));
  SPECSCAN_TRY(r.boolean("dent_on_shading_glint", d.dentOnShadingGlint));
  SPECSCAN_TRY(r.boolean("classify_cut_dents", d.classifyCutDents));
  SPECSCAN_TRY(r.boolean("judge_split_parts", d.judgeSplitParts));
  SPECSCAN_TRY(r.boolean("split_cut_dent_arc", d.splitCutDentArc));
  SPECSCAN_TRY(r.boolean("split_overlapping_dents", d.splitOverlappingDents));
  SPECSCAN_TRY(r.boolean("split_crossing_on_shading", d.splitCrossingOnShading));
  SPECSCAN_TRY(r.number("max_peak_ratio_across", d.maxPeakRatioAcross));
  SPECSCAN_TRY(r.number("max_peak_ratio_blunt", d.maxPeakRatioBlunt));
  SPECSCAN_TRY(r.number("blunt_edge_sharpness", d.bluntEdgeSharpness));
  SPECSCAN_TRY(r.number("min_edge_sharpness_cut", d.minEdgeSharpnessCut));
  SPECSCAN_TRY(r.number("min_edge_step_cut", d.minEdgeStepCut));
  SPECSCAN_TRY(r.boolean("merge_through_shading", d.mergeThroughShading));
  SPECSCAN_TRY(r.number("scratch_elongation", d.scratchElongation));
  SPECSCAN_TRY(r.number("pit_solidity", d.pitSolidity));
  SPECSCAN_TRY(r.boolean("report_dust", d.reportDust));
  SPECSCAN_TRY(r.number("dust_min_area_px", d.dustMinAreaPx));
  SPECSCAN_TRY(r.number("max_area_px", d.maxAreaPx));
  SPECSCAN_TRY(r.boolean("report_scratches", d.reportScratches));
  SPECSCAN_TRY(r.boolean("report_pits", d.reportPits));
  SPECSCAN_TRY(r.boolean("report_other", d.reportOther));
  SPECSCAN_TRY(r.number("min_score", d.minScore));
  return {};
}

// ---- writing ----

json planJson(const PlanParams& p) {
  const auto& c = p.patches.optics;
  return json{{"gamma_deg", toDeg(p.segmentation.gammaRad)},
              {"beta_deg", toDeg(p.patches.betaRad)},
              {"samples", p.sampling.count},
              {"sample_density_per_mm2", p.sampling.densityPerMm2},
              {"seed", p.sampling.seed},
              {"strategy", segmentationName(p.segmentation.strategy)},
              {"exterior", exteriorName(p.exterior.mode)},
              {"normals", normalsName(p.normals)},
              {"max_scan_length_m", p.patches.maxScanLengthM},
              {"border_overlap_m", p.patches.borderOverlapM},
              {"speed_mps", p.patches.speedMps},
              {"acceleration_mps2", p.patches.accelerationMps2},
              {"transfer_speed_mps", p.transferSpeedMps},
              {"transfer_acceleration_mps2", p.transferAccelerationMps2},
              {"coverage_rounds", p.coverageRounds},
              {"gap_fill", p.gapFill},
              {"gap_neighbourhood_spacings", p.gapNeighbourhoodSpacings},
              {"gap_fill_max_patch_fraction", p.gapFillMaxPatchFraction},
              {"two_opt", p.tour.twoOpt},
              {"optics",
               {{"focal_length_m", c.focalLengthM},
                {"f_number", c.fNumber},
                {"working_distance_m", c.workingDistanceM},
                {"pixel_size_m", c.pixelSizeM},
                {"pixels", c.pixels},
                {"max_line_rate_hz", c.maxLineRateHz}}}};
}

json detectionJson(const DetectorParams& d) {
  return json{{"strategy", strategyName(d.strategy)},
              {"polarity", polarityName(d.polarity)},
              {"mono16_shift", d.mono16Shift},
              {"gaussian_kernel", d.gaussianKernel},
              {"gaussian_sigma", d.gaussianSigma},
              {"min_area_px", d.minAreaPx},
              {"canny_low", d.cannyLow},
              {"canny_high", d.cannyHigh},
              {"canny_l2_gradient", d.cannyL2Gradient},
              {"external_contours_only", d.externalContoursOnly},
              {"cell_size", d.cellSize},
              {"background_cells", d.backgroundCells},
              {"noise_k", d.noiseK},
              {"min_contrast", d.minContrast},
              {"closing_radius", d.closingRadius},
              {"merge_distance_px", d.mergeDistancePx},
              {"background_opening_cells", d.backgroundOpeningCells},
              {"merge_relative", d.mergeRelative},
              {"dust_max_extent_px", d.dustMaxExtentPx},
              {"min_edge_step", d.minEdgeStep},
              {"min_edge_sharpness", d.minEdgeSharpness},
              {"min_edge_sharpness_elongated", d.minEdgeSharpnessElongated},
              {"max_peak_ratio", d.maxPeakRatio},
              {"min_peak_edge_sharpness", d.minPeakEdgeSharpness},
              {"split_min_angle_deg", d.splitMinAngleDeg},
              {"split_by_skeleton", d.splitBySkeleton},
              {"merge_curve_turn_deg", d.mergeCurveTurnDeg},
              {"merge_curve_arc", d.mergeCurveArc},
              {"merge_dash_min_elongation", d.mergeDashMinElongation},
              {"merge_solid_apart_ratio", d.mergeSolidApartRatio},
              {"merge_radial_spread_ratio", d.mergeRadialSpreadRatio},
              {"merge_radial_spread_near", d.mergeRadialSpreadNear},
              {"merge_outline_gap", d.mergeOutlineGap},
              {"merge_max_scratch_angle_deg", d.mergeMaxScratchAngleDeg},
              {"merge_end_tangent", d.mergeEndTangent},
              {"split_own_stroke_width", d.splitOwnStrokeWidth},
              {"split_junction_gap", d.splitJunctionGap},
              {"split_side_arms", d.splitSideArms},
              {"cut_dent_at_frame_end", d.cutDentAtFrameEnd},
              {"thin_line_min_length_px", d.thinLineMinLengthPx},
              {"split_blob_radius_px", d.splitBlobRadiusPx},
              {"split_bright_stroke_grey", d.splitBrightStrokeGrey},
              {"split_bright_stroke_sharpness", d.splitBrightStrokeSharpness},
              {"split_bright_stroke_on_shading", d.splitBrightStrokeOnShading},
              {"split_dent_on_shading", d.splitDentOnShading},
              {"dent_on_shading_glint", d.dentOnShadingGlint},
              {"classify_cut_dents", d.classifyCutDents},
              {"judge_split_parts", d.judgeSplitParts},
              {"split_cut_dent_arc", d.splitCutDentArc},
              {"split_overlapping_dents", d.splitOverlappingDents},
              {"split_crossing_on_shading", d.splitCrossingOnShading},
              {"max_peak_ratio_across", d.maxPeakRatioAcross},
              {"max_peak_ratio_blunt", d.maxPeakRatioBlunt},
              {"blunt_edge_sharpness", d.bluntEdgeSharpness},
              {"min_edge_sharpness_cut", d.minEdgeSharpnessCut},
              {"min_edge_step_cut", d.minEdgeStepCut},
              {"merge_through_shading", d.mergeThroughShading},
              {"scratch_elongation", d.scratchElongation},
              {"pit_solidity", d.pitSolidity},
              {"report_dust", d.reportDust},
              {"dust_min_area_px", d.dustMinAreaPx},
              {"max_area_px", d.maxAreaPx},
              {"report_scratches", d.reportScratches},
              {"report_pits", d.reportPits},
              {"report_other", d.reportOther},
              {"min_score", d.minScore}};
}

json recipeJsonObject(const Recipe& r) {
  json perClass = json::object();
  for (const auto& [k, v] : r.verdict.maxDefectsPerClass) perClass[k] = v;
  return json{
      {"format", kFormatName},
      {"format_version", r.formatVersion},
      {"version", r.version},
      {"part_number", r.partNumber},
      {"description", r.description},
      {"cad", {{"reference", r.cad.reference}, {"sha256", r.cad.sha256}, {"units", r.cad.units}}},
      {"nominal_pose",
       {{"x_m", r.nominalPose.xM}, {"y_m", r.nominalPose.yM}, {"yaw_deg", toDeg(r.nominalPose.yawRad)}}},
      {"plan", planJson(r.plan)},
      {"camera",
       {{"exposure_s", r.camera.exposureS},
        {"pixel_format", r.camera.pixelFormat},
        {"gain_db", r.camera.gainDb}}},
      {"strobe",
       {{"mode", r.strobe.mode},
        {"brightness_percent", r.strobe.brightnessPercent},
        {"pulse_width_s", r.strobe.pulseWidthS}}},
      {"depth",
       {{"enabled", r.depth.enabled},
        {"frames_to_average", r.depth.framesToAverage},
        {"min_depth_m", r.depth.minDepthM},
        {"max_depth_m", r.depth.maxDepthM}}},
      {"detection", detectionJson(r.detection)},
      {"verdict",
       {{"min_size_mm", r.verdict.minSizeMm},
        {"min_score", r.verdict.minScore},
        {"max_defects", r.verdict.maxDefects},
        {"max_defects_per_class", perClass}}},
      {"cell_file", r.cellFile}};
}

// ---- validation helpers ----

Result<void> inOpen(const std::string& field, double v, double lo, double hi) {
  if (!(v > lo && v < hi))
    return fieldError(field, "must be in (" + num(lo) + ", " + num(hi) + "), got " + num(v));
  return {};
}
Result<void> inClosed(const std::string& field, double v, double lo, double hi) {
  if (!(v >= lo && v <= hi))
    return fieldError(field, "must be in [" + num(lo) + ", " + num(hi) + "], got " + num(v));
  return {};
}
Result<void> positive(const std::string& field, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) return fieldError(field, "must be > 0, got " + num(v));
  return {};
}
Result<void> atLeast(const std::string& field, double v, double lo) {
  if (!(v >= lo) || !std::isfinite(v)) return fieldError(field, "must be >= " + num(lo) + ", got " + num(v));
  return {};
}
Result<void> oddAtLeast(const std::string& field, int v, int lo) {
  if (v < lo || v % 2 == 0)
    return fieldError(field, "must be odd and >= " + std::to_string(lo) + ", got " + std::to_string(v));
  return {};
}

}  // namespace

Result<void> validateRecipe(const Recipe& r) {
  if (r.formatVersion < 1 || r.formatVersion > kRecipeFormatVersion)
    return fieldError("format_version", "must be in [1, " + std::to_string(kRecipeFormatVersion) + "], got " +
                                            std::to_string(r.formatVersion));
  if (r.version < 0) return fieldError("version", "must be >= 0, got " + std::to_string(r.version));
  if (r.partNumber.empty()) return fieldError("part_number", "must not be empty");
  if (r.cad.reference.empty()) return fieldError("cad.reference", "must not be empty (a path or demo:NAME)");
  if (!r.cad.sha256.empty()) {
    bool hex = r.cad.sha256.size() == 64;
    for (char c : r.cad.sha256) hex = hex && ((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'));
    if (!hex)
      return fieldError("cad.sha256",
                        "must be 64 lower-case hex digits or empty, got \"" + r.cad.sha256 + "\"");
  }
  if (!parseLengthUnit(r.cad.units))
    return fieldError("cad.units", "must be \"mm\", \"m\" or \"in\", got \"" + r.cad.units + "\"");
  SPECSCAN_TRY(inClosed("nominal_pose.x_m", r.nominalPose.xM, -10.0, 10.0));
  SPECSCAN_TRY(inClosed("nominal_pose.y_m", r.nominalPose.yM, -10.0, 10.0));
  SPECSCAN_TRY(inClosed("nominal_pose.yaw_deg", toDeg(r.nominalPose.yawRad), -360.0, 360.0));

  const PlanParams& p = r.plan;
  SPECSCAN_TRY(inOpen("plan.gamma_deg", toDeg(p.segmentation.gammaRad), 0.0, 90.0));
  SPECSCAN_TRY(inOpen("plan.beta_deg", toDeg(p.patches.betaRad), 0.0, 90.0));
  if (p.sampling.count != 0 && p.sampling.count < 100)
    return fieldError("plan.samples",
                      "must be 0 (automatic) or >= 100, got " + std::to_string(p.sampling.count));
  if (p.sampling.count > 50'000'000)
    return fieldError("plan.samples", "must be <= 50000000, got " + std::to_string(p.sampling.count));
  SPECSCAN_TRY(atLeast("plan.sample_density_per_mm2", p.sampling.densityPerMm2, 0.0));
  SPECSCAN_TRY(positive("plan.max_scan_length_m", p.patches.maxScanLengthM));
  SPECSCAN_TRY(positive("plan.speed_mps", p.patches.speedMps));
  SPECSCAN_TRY(positive("plan.acceleration_mps2", p.patches.accelerationMps2));
  SPECSCAN_TRY(positive("plan.transfer_speed_mps", p.transferSpeedMps));
  SPECSCAN_TRY(positive("plan.transfer_acceleration_mps2", p.transferAccelerationMps2));
  if (p.coverageRounds < 1 || p.coverageRounds > 20)
    return fieldError("plan.coverage_rounds", "must be in [1, 20], got " + std::to_string(p.coverageRounds));
  if (!(p.patches.borderOverlapM >= -1.0 && p.patches.borderOverlapM <= 0.01))
    return fieldError(
        "plan.border_overlap_m",
        "must be in [0, 0.01] m, or -1 for half the sample spacing, got " + num(p.patches.borderOverlapM));
  if (!(p.gapNeighbourhoodSpacings >= 0.0 && p.gapNeighbourhoodSpacings <= 100.0))
    return fieldError("plan.gap_neighbourhood_spacings",
                      "must be in [0, 100], got " + num(p.gapNeighbourhoodSpacings));
  if (!(p.gapFillMaxPatchFraction >= 0.0 && p.gapFillMaxPatchFraction <= 100.0))
    return fieldError("plan.gap_fill_max_patch_fraction",
                      "must be in [0, 100], got " + num(p.gapFillMaxPatchFraction));
  const auto& c = p.patches.optics;
  SPECSCAN_TRY(positive("plan.optics.focal_length_m", c.focalLengthM));
  SPECSCAN_TRY(positive("plan.optics.f_number", c.fNumber));
  SPECSCAN_TRY(positive("plan.optics.working_distance_m", c.workingDistanceM));
  SPECSCAN_TRY(positive("plan.optics.pixel_size_m", c.pixelSizeM));
  if (c.pixels < 1) return fieldError("plan.optics.pixels", "must be >= 1, got " + std::to_string(c.pixels));
  SPECSCAN_TRY(positive("plan.optics.max_line_rate_hz", c.maxLineRateHz));

  SPECSCAN_TRY(inOpen("camera.exposure_s", r.camera.exposureS, 0.0, 0.1000001));
  if (r.camera.pixelFormat != "Mono8" && r.camera.pixelFormat != "Mono12" && r.camera.pixelFormat != "Mono16")
    return fieldError("camera.pixel_format",
                      "must be \"Mono8\", \"Mono12\" or \"Mono16\", got \"" + r.camera.pixelFormat + "\"");
  SPECSCAN_TRY(inClosed("camera.gain_db", r.camera.gainDb, 0.0, 48.0));
  if (r.strobe.mode != "continuous" && r.strobe.mode != "pulse")
    return fieldError("strobe.mode", "must be \"continuous\" or \"pulse\", got \"" + r.strobe.mode + "\"");
  SPECSCAN_TRY(inClosed("strobe.brightness_percent", r.strobe.brightnessPercent, 0.0, 100.0));
  SPECSCAN_TRY(inOpen("strobe.pulse_width_s", r.strobe.pulseWidthS, 0.0, 0.0100001));
  if (r.depth.framesToAverage < 1 || r.depth.framesToAverage > 100)
    return fieldError("depth.frames_to_average",
                      "must be in [1, 100], got " + std::to_string(r.depth.framesToAverage));
  SPECSCAN_TRY(inOpen("depth.min_depth_m", r.depth.minDepthM, 0.0, 10.0));
  SPECSCAN_TRY(inClosed("depth.max_depth_m", r.depth.maxDepthM, 0.0, 10.0));
  if (!(r.depth.maxDepthM > r.depth.minDepthM))
    return fieldError("depth.max_depth_m", "must be > depth.min_depth_m (" + num(r.depth.minDepthM) +
                                               "), got " + num(r.depth.maxDepthM));

  const DetectorParams& d = r.detection;
  if (d.mono16Shift < 0 || d.mono16Shift > 8)
    return fieldError("detection.mono16_shift", "must be in [0, 8], got " + std::to_string(d.mono16Shift));
  SPECSCAN_TRY(oddAtLeast("detection.gaussian_kernel", d.gaussianKernel, 1));
  SPECSCAN_TRY(atLeast("detection.gaussian_sigma", d.gaussianSigma, 0.0));
  SPECSCAN_TRY(atLeast("detection.min_area_px", d.minAreaPx, 0.0));
  SPECSCAN_TRY(atLeast("detection.canny_low", d.cannyLow, 0.0));
  SPECSCAN_TRY(atLeast("detection.canny_high", d.cannyHigh, d.cannyLow));
  if (d.cellSize < 4)
    return fieldError("detection.cell_size", "must be >= 4, got " + std::to_string(d.cellSize));
  SPECSCAN_TRY(oddAtLeast("detection.background_cells", d.backgroundCells, 3));
  SPECSCAN_TRY(positive("detection.noise_k", d.noiseK));
  SPECSCAN_TRY(atLeast("detection.min_contrast", d.minContrast, 0.0));
  if (d.closingRadius < 0)
    return fieldError("detection.closing_radius", "must be >= 0, got " + std::to_string(d.closingRadius));
  if (!std::isfinite(d.mergeDistancePx)) return fieldError("detection.merge_distance_px", "must be finite");
  if (d.backgroundOpeningCells < 0 || d.backgroundOpeningCells > 64)
    return fieldError("detection.background_opening_cells",
                      "must be in [0, 64], got " + std::to_string(d.backgroundOpeningCells));
  SPECSCAN_TRY(inClosed("detection.merge_relative", d.mergeRelative, 0.0, 10.0));
  if (d.dustMaxExtentPx < 0)
    return fieldError("detection.dust_max_extent_px",
                      "must be >= 0, got " + std::to_string(d.dustMaxExtentPx));
  SPECSCAN_TRY(atLeast("detection.min_edge_step", d.minEdgeStep, 0.0));
  SPECSCAN_TRY(inClosed("detection.min_edge_sharpness", d.minEdgeSharpness, 0.0, 10.0));
  SPECSCAN_TRY(inClosed("detection.min_edge_sharpness_elongated", d.minEdgeSharpnessElongated, 0.0, 10.0));
  SPECSCAN_TRY(inClosed("detection.min_peak_edge_sharpness", d.minPeakEdgeSharpness, 0.0, 10.0));
  SPECSCAN_TRY(inClosed("detection.merge_curve_turn_deg", d.mergeCurveTurnDeg, 0.0, 45.0));
  SPECSCAN_TRY(inClosed("detection.merge_max_scratch_angle_deg", d.mergeMaxScratchAngleDeg, 0.0, 90.0));
  SPECSCAN_TRY(inClosed("detection.merge_solid_apart_ratio", d.mergeSolidApartRatio, 0.0, 1.0));
  SPECSCAN_TRY(inClosed("detection.merge_radial_spread_ratio", d.mergeRadialSpreadRatio, 0.0, 10.0));
  if (d.splitBlobRadiusPx < 0 || d.splitBlobRadiusPx > 256)
    return fieldError("detection.split_blob_radius_px",
                      "must be in [0, 256] (0 = off), got " + std::to_string(d.splitBlobRadiusPx));
  SPECSCAN_TRY(inClosed("detection.split_bright_stroke_grey", d.splitBrightStrokeGrey, 0.0, 255.0));
  SPECSCAN_TRY(inClosed("detection.split_bright_stroke_sharpness", d.splitBrightStrokeSharpness, 0.0, 10.0));
  if (d.splitBrightStrokeGrey > 0.0 && d.splitBlobRadiusPx == 0)
    return fieldError("detection.split_bright_stroke_grey",
                      "needs detection.split_blob_radius_px (the stroke's width limit), which is 0");
  if (!(d.mergeDashMinElongation == 0.0 ||
        (d.mergeDashMinElongation >= 1.0 && d.mergeDashMinElongation <= 100.0)))
    return fieldError("detection.merge_dash_min_elongation",
                      "must be 0 (off) or in [1, 100], got " + std::to_string(d.mergeDashMinElongation));
  if (!(d.maxPeakRatioAcross == 0.0 || (d.maxPeakRatioAcross >= 1.0 && d.maxPeakRatioAcross <= 100.0)))
    return fieldError("detection.max_peak_ratio_across",
                      "must be 0 (off) or in [1, 100], got " + std::to_string(d.maxPeakRatioAcross));
  SPECSCAN_TRY(inClosed("detection.min_edge_sharpness_cut", d.minEdgeSharpnessCut, 0.0, 10.0));
  SPECSCAN_TRY(inClosed("detection.min_edge_step_cut", d.minEdgeStepCut, 0.0, 255.0));
  if (!(d.maxPeakRatioBlunt == 0.0 || (d.maxPeakRatioBlunt >= 1.0 && d.maxPeakRatioBlunt <= 100.0)))
    return fieldError("detection.max_peak_ratio_blunt",
                      "must be 0 (off) or in [1, 100], got " + std::to_string(d.maxPeakRatioBlunt));
  SPECSCAN_TRY(inClosed("detection.blunt_edge_sharpness", d.bluntEdgeSharpness, 0.0, 10.0));
  if (!(d.maxPeakRatio == 0.0 || (d.maxPeakRatio >= 1.0 && d.maxPeakRatio <= 100.0)))
    return fieldError("detection.max_peak_ratio",
                      "must be 0 (off) or in [1, 100], got " + std::to_string(d.maxPeakRatio));
  if (!(d.splitMinAngleDeg == 0.0 || (d.splitMinAngleDeg >= 5.0 && d.splitMinAngleDeg <= 90.0)))
    return fieldError("detection.split_min_angle_deg",
                      "must be 0 (off) or in [5, 90] degrees, got " + std::to_string(d.splitMinAngleDeg));
  SPECSCAN_TRY(atLeast("detection.scratch_elongation", d.scratchElongation, 1.0));
  SPECSCAN_TRY(inClosed("detection.pit_solidity", d.pitSolidity, 0.0, 1.0));
  SPECSCAN_TRY(atLeast("detection.dust_min_area_px", d.dustMinAreaPx, 0.0));
  SPECSCAN_TRY(atLeast("detection.max_area_px", d.maxAreaPx, 0.0));
  SPECSCAN_TRY(inClosed("detection.min_score", d.minScore, 0.0, 1.0));

  SPECSCAN_TRY(atLeast("verdict.min_size_mm", r.verdict.minSizeMm, 0.0));
  SPECSCAN_TRY(inClosed("verdict.min_score", r.verdict.minScore, 0.0, 1.0));
  if (r.verdict.maxDefects < -1)
    return fieldError("verdict.max_defects",
                      "must be >= -1 (-1 = unlimited), got " + std::to_string(r.verdict.maxDefects));
  for (const auto& [cls, n] : r.verdict.maxDefectsPerClass) {
    if (cls != "scratch" && cls != "pit" && cls != "dust" && cls != "other")
      return fieldError("verdict.max_defects_per_class." + cls,
                        "is not a defect class (scratch, pit, dust, other)");
    if (n < -1)
      return fieldError("verdict.max_defects_per_class." + cls,
                        "must be >= -1 (-1 = unlimited), got " + std::to_string(n));
  }

  // The modules' own checks last: they know constraints between fields the recipe does not repeat.
  if (auto v = p.validate(); !v)
    return makeError(ErrorCode::kInvalidArgument, "recipe: plan: " + v.error().message);
  if (auto v = validateParams(d); !v)
    return makeError(ErrorCode::kInvalidArgument, "recipe: detection: " + v.error().message);
  return {};
}

Result<LoadedRecipe> parseRecipe(const std::string& text, const std::string& source) {
  const json root = json::parse(text, nullptr, false);
  if (root.is_discarded()) return makeError(ErrorCode::kCorruptData, source + " is not valid JSON");
  if (!root.is_object()) return makeError(ErrorCode::kCorruptData, source + ": a recipe is a JSON object");
  auto fmt = root.find("format");
  if (fmt == root.end() || !fmt->is_string() || fmt->get<std::string>() != kFormatName)
    return makeError(ErrorCode::kCorruptData,
                     source + " is not a SpecScan recipe (\"format\" must be \"" + kFormatName + "\")");
  auto fv = root.find("format_version");
  if (fv == root.end() || !fv->is_number_integer())
    return makeError(ErrorCode::kCorruptData, source + ": recipe: format_version must be an integer");
  if (fv->get<long long>() > kRecipeFormatVersion)
    return makeError(ErrorCode::kUnsupportedFormat,
                     source + ": recipe format_version " + std::to_string(fv->get<long long>()) +
                         " is newer than this build reads (" + std::to_string(kRecipeFormatVersion) +
                         "); use a newer SpecScan");

  LoadedRecipe out;
  Recipe& r = out.recipe;
  auto fail = [&](Error e) -> Error {
    e.withContext("reading " + source);
    return e;
  };
  auto wrap = [&](Result<void> res) -> Result<void> {
    if (!res) res.error().withContext("reading " + source);
    return res;
  };
  {
    ObjectReader top(root, "", &out.warnings);
    top.find("format");
    SPECSCAN_TRY(wrap(top.integer("format_version", r.formatVersion)));
    SPECSCAN_TRY(wrap(top.integer("version", r.version)));
    SPECSCAN_TRY(wrap(top.text("part_number", r.partNumber)));
    SPECSCAN_TRY(wrap(top.text("description", r.description)));
    SPECSCAN_TRY(wrap(top.text("cell_file", r.cellFile)));
    auto cad = top.object("cad");
    if (!cad) return fail(cad.error());
    if (*cad) {
      ObjectReader o(**cad, "cad", &out.warnings);
      SPECSCAN_TRY(wrap(o.text("reference", r.cad.reference)));
      SPECSCAN_TRY(wrap(o.text("sha256", r.cad.sha256)));
      SPECSCAN_TRY(wrap(o.text("units", r.cad.units)));
    }
    auto pose = top.object("nominal_pose");
    if (!pose) return fail(pose.error());
    if (*pose) {
      ObjectReader o(**pose, "nominal_pose", &out.warnings);
      SPECSCAN_TRY(wrap(o.number("x_m", r.nominalPose.xM)));
      SPECSCAN_TRY(wrap(o.number("y_m", r.nominalPose.yM)));
      SPECSCAN_TRY(wrap(o.degrees("yaw_deg", r.nominalPose.yawRad)));
    }
    auto plan = top.object("plan");
    if (!plan) return fail(plan.error());
    if (*plan) SPECSCAN_TRY(wrap(readPlan(**plan, r.plan, &out.warnings)));
    auto cam = top.object("camera");
    if (!cam) return fail(cam.error());
    if (*cam) {
      ObjectReader o(**cam, "camera", &out.warnings);
      SPECSCAN_TRY(wrap(o.number("exposure_s", r.camera.exposureS)));
      SPECSCAN_TRY(wrap(o.text("pixel_format", r.camera.pixelFormat)));
      SPECSCAN_TRY(wrap(o.number("gain_db", r.camera.gainDb)));
    }
    auto strobe = top.object("strobe");
    if (!strobe) return fail(strobe.error());
    if (*strobe) {
      ObjectReader o(**strobe, "strobe", &out.warnings);
      SPECSCAN_TRY(wrap(o.text("mode", r.strobe.mode)));
      SPECSCAN_TRY(wrap(o.number("brightness_percent", r.strobe.brightnessPercent)));
      SPECSCAN_TRY(wrap(o.number("pulse_width_s", r.strobe.pulseWidthS)));
    }
    auto depth = top.object("depth");
    if (!depth) return fail(depth.error());
    if (*depth) {
      ObjectReader o(**depth, "depth", &out.warnings);
      SPECSCAN_TRY(wrap(o.boolean("enabled", r.depth.enabled)));
      SPECSCAN_TRY(wrap(o.integer("frames_to_average", r.depth.framesToAverage)));
      SPECSCAN_TRY(wrap(o.number("min_depth_m", r.depth.minDepthM)));
      SPECSCAN_TRY(wrap(o.number("max_depth_m", r.depth.maxDepthM)));
    }
    auto det = top.object("detection");
    if (!det) return fail(det.error());
    if (*det) SPECSCAN_TRY(wrap(readDetection(**det, r.detection, &out.warnings)));
    auto verdict = top.object("verdict");
    if (!verdict) return fail(verdict.error());
    if (*verdict) {
      ObjectReader o(**verdict, "verdict", &out.warnings);
      SPECSCAN_TRY(wrap(o.number("min_size_mm", r.verdict.minSizeMm)));
      SPECSCAN_TRY(wrap(o.number("min_score", r.verdict.minScore)));
      SPECSCAN_TRY(wrap(o.integer("max_defects", r.verdict.maxDefects)));
      auto per = o.object("max_defects_per_class");
      if (!per) return fail(per.error());
      if (*per) {
        for (auto it = (*per)->begin(); it != (*per)->end(); ++it) {
          if (!it->is_number_integer())
            return fail(fieldError("verdict.max_defects_per_class." + it.key(),
                                   "must be an integer, got " + it->dump()));
          r.verdict.maxDefectsPerClass[it.key()] = static_cast<int>(it->get<long long>());
        }
      }
    }
  }
  SPECSCAN_TRY(wrap(validateRecipe(r)));
  return out;
}

Result<LoadedRecipe> loadRecipe(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::ifstream probe(path);
    const int e = errno;
    return makeError(e == ENOENT ? ErrorCode::kNotFound : ErrorCode::kUnreadable,
                     "cannot open the recipe " + path + ": " + std::strerror(e));
  }
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) return makeError(ErrorCode::kIoError, "cannot read the recipe " + path);
  return parseRecipe(ss.str(), path);
}

std::string recipeToJson(const Recipe& recipe) {
  return recipeJsonObject(recipe).dump(2) + "\n";
}

std::string recipeContentHash(const Recipe& recipe) {
  json j = recipeJsonObject(recipe);
  j.erase("version");
  return sha256Hex(j.dump());
}

std::string recipePlanHash(const Recipe& recipe) {
  const json j{
      {"cad",
       {{"reference", recipe.cad.reference}, {"sha256", recipe.cad.sha256}, {"units", recipe.cad.units}}},
      {"plan", planJson(recipe.plan)}};
  return sha256Hex(j.dump());
}

Result<int> saveRecipe(Recipe& recipe, const std::string& path) {
  SPECSCAN_TRY(validateRecipe(recipe));
  int onDisk = 0;
  {
    std::ifstream in(path, std::ios::binary);
    if (in) {
      std::ostringstream ss;
      ss << in.rdbuf();
      const json j = json::parse(ss.str(), nullptr, false);
      if (!j.is_discarded() && j.is_object()) {
        auto v = j.find("version");
        if (v != j.end() && v->is_number_integer()) onDisk = static_cast<int>(v->get<long long>());
      }
    }
  }
  Recipe copy = recipe;
  copy.version = std::max(recipe.version, onDisk) + 1;
  auto w = writeFileAtomically(path, recipeToJson(copy));
  if (!w) return std::move(w.error()).withContext("saving the recipe " + path);
  recipe.version = copy.version;
  return recipe.version;
}

Result<std::string> cadContentHash(const std::string& reference, const std::string& baseDir) {
  if (reference.rfind("demo:", 0) == 0) {
    auto mesh = loadMesh(reference);
    if (!mesh) return std::move(mesh.error()).withContext("hashing the CAD reference " + reference);
    // Little-endian doubles and int32 (the only byte order SpecScan builds for).
    std::string bytes;
    bytes.reserve(mesh->mesh.vertices.size() * 24 + mesh->mesh.triangles.size() * 12);
    for (const auto& v : mesh->mesh.vertices)
      for (int k = 0; k < 3; ++k) bytes.append(reinterpret_cast<const char*>(&v[k]), sizeof(double));
    for (const auto& t : mesh->mesh.triangles)
      for (int k = 0; k < 3; ++k) {
        const int32_t i = t[k];
        bytes.append(reinterpret_cast<const char*>(&i), sizeof i);
      }
    return sha256Hex(bytes);
  }
  std::string path = reference;
  if (!path.empty() && path[0] != '/' && !baseDir.empty()) path = baseDir + "/" + path;
  return sha256File(path);
}

bool defectCounts(const VerdictRule& rule, const VerdictDefect& d) {
  return d.sizeMm >= rule.minSizeMm && d.score >= rule.minScore;
}

bool partPasses(const VerdictRule& rule, const std::vector<VerdictDefect>& defects) {
  std::map<std::string, int> counts;
  for (const auto& d : defects)
    if (defectCounts(rule, d)) ++counts[d.defectClass];
  for (const auto& [cls, n] : counts) {
    auto it = rule.maxDefectsPerClass.find(cls);
    const int limit = it == rule.maxDefectsPerClass.end() ? rule.maxDefects : it->second;
    if (limit >= 0 && n > limit) return false;
  }
  return true;
}

}  // namespace specscan::core
