#include "core/planning/plan_export.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <system_error>
#include <vector>

#include "core/planning/tour_planner.h"
#include "core/version.h"

namespace specscan::core {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

// std::to_chars, not printf: a Qt application sets the C locale from the environment, and printf would then
// write "0,5" under a German locale.
std::string shortest(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string fixed(double v, int decimals) {
  char buf[512];  // 1e308 in fixed notation still fits
  const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (r.ec != std::errc()) return shortest(v);
  return std::string(buf, r.ptr);
}

// Appends s as a JSON string literal. Invalid UTF-8 becomes U+FFFD so the document always parses.
void appendJsonString(std::string& out, std::string_view s) {
  static const char* const kHex = "0123456789abcdef";
  out += '"';
  size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
      ++i;
    } else if (c == '\n') {
      out += "\\n", ++i;
    } else if (c == '\r') {
      out += "\\r", ++i;
    } else if (c == '\t') {
      out += "\\t", ++i;
    } else if (c < 0x20 || c == 0x7f) {
      out += "\\u00";
      out += kHex[c >> 4];
      out += kHex[c & 15];
      ++i;
    } else if (c < 0x80) {
      out += static_cast<char>(c);
      ++i;
    } else {
      // One UTF-8 sequence: lead byte, continuation count, and the smallest code point it may encode.
      int extra = 0;
      uint32_t cp = 0, minCp = 0;
      if ((c & 0xe0) == 0xc0)
        extra = 1, cp = c & 0x1f, minCp = 0x80;
      else if ((c & 0xf0) == 0xe0)
        extra = 2, cp = c & 0x0f, minCp = 0x800;
      else if ((c & 0xf8) == 0xf0)
        extra = 3, cp = c & 0x07, minCp = 0x10000;
      bool valid = extra > 0 && i + extra < s.size();
      for (int k = 1; valid && k <= extra; ++k) {
        const auto cc = static_cast<unsigned char>(s[i + k]);
        if ((cc & 0xc0) != 0x80) valid = false;
        cp = (cp << 6) | (cc & 0x3f);
      }
      valid = valid && cp >= minCp && cp <= 0x10ffff && !(cp >= 0xd800 && cp <= 0xdfff);
      if (valid) {
        out.append(s.substr(i, extra + 1));
        i += extra + 1;
      } else {
        out += "\\ufffd";
        ++i;
      }
    }
  }
  out += '"';
}

// A small streaming JSON writer: objects and arrays on their own lines, number arrays inline.
class JsonWriter {
 public:
  void beginObject(bool inlined = false) { open('{', inlined); }
  void endObject() { close('}'); }
  void beginArray(bool inlined = false) { open('[', inlined); }
  void endArray() { close(']'); }

  JsonWriter& key(std::string_view k) {
    separate();
    appendJsonString(out_, k);
    out_ += ": ";
    afterKey_ = true;
    return *this;
  }
  void number(double v) {
    separate();
    out_ += std::isfinite(v) ? shortest(v) : "null";  // JSON has no NaN / Inf
  }
  void integer(long long v) {
    separate();
    out_ += std::to_string(v);
  }
  void boolean(bool v) {
    separate();
    out_ += v ? "true" : "false";
  }
  void string(std::string_view v) {
    separate();
    appendJsonString(out_, v);
  }
  template <typename Vec>
  void numbers(const Vec& v) {
    beginArray(true);
    for (Eigen::Index i = 0; i < v.size(); ++i) number(v[i]);
    endArray();
  }
  void matrix(const Eigen::Matrix4d& m) {  // row-major
    beginArray(true);
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) number(m(r, c));
    endArray();
  }

  std::string take() {
    out_ += '\n';
    return std::move(out_);
  }

 private:
  struct Level {
    bool first = true;
    bool inlined = false;
  };

  void separate() {
    if (afterKey_) {
      afterKey_ = false;
      return;
    }
    if (levels_.empty()) return;
    Level& l = levels_.back();
    if (!l.first) out_ += ',';
    if (l.inlined) {
      if (!l.first) out_ += ' ';
    } else {
      newline(levels_.size());
    }
    l.first = false;
  }
  void open(char c, bool inlined) {
    separate();
    const bool parentInline = !levels_.empty() && levels_.back().inlined;
    out_ += c;
    levels_.push_back({true, inlined || parentInline});
  }
  void close(char c) {
    const Level l = levels_.back();
    levels_.pop_back();
    if (!l.inlined && !l.first) newline(levels_.size());
    out_ += c;
  }
  void newline(size_t depth) {
    out_ += '\n';
    out_.append(2 * depth, ' ');
  }

  std::string out_;
  std::vector<Level> levels_;
  bool afterKey_ = false;
};

const char* strategyName(SegmentationStrategy s) {
  switch (s) {
    case SegmentationStrategy::kPaper:
      return "paper";
    case SegmentationStrategy::kFast:
      return "fast";
  }
  return "unknown";
}
const char* exteriorName(ExteriorMode m) {
  switch (m) {
    case ExteriorMode::kLineEjection:
      return "line_ejection";
    case ExteriorMode::kRayCast:
      return "ray_cast";
  }
  return "unknown";
}
const char* normalsName(NormalSource n) {
  switch (n) {
    case NormalSource::kMeshInterpolated:
      return "mesh_interpolated";
    case NormalSource::kMeshFace:
      return "mesh_face";
    case NormalSource::kPcl:
      return "pcl";
  }
  return "unknown";
}
const char* directionName(ScanDirection d) {
  switch (d) {
    case ScanDirection::kPaperShortestEdge:
      return "paper_shortest_edge";
    case ScanDirection::kLongAxis:
      return "long_axis";
  }
  return "unknown";
}

void writePose(JsonWriter& j, const Eigen::Isometry3d& T) {
  const Eigen::Matrix<double, 6, 1> p = toUrPose(T);
  j.beginObject();
  j.key("position").numbers(p.head<3>());
  j.key("rotation_vector").numbers(p.tail<3>());
  j.key("matrix").matrix(T.matrix());
  j.endObject();
}

// Every position names an existing patch and has its `reversed` flag.
bool tourIsValid(const ScanPlan& plan) {
  for (int id : plan.tour.order)
    if (id < 0 || static_cast<size_t>(id) >= plan.patches.size()) return false;
  return plan.tour.reversed.size() == plan.tour.order.size();
}

bool validPatchIndex(const ScanPlan& plan, int id) {
  return id >= 0 && static_cast<size_t>(id) < plan.patches.size();
}

Error ioError(int err, const std::string& what) {
  return Error(ErrorCode::kIoError, what + ": " + std::generic_category().message(err));
}

std::string asciiComment(std::string_view s) {
  std::string out;
  for (char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    out += (c >= 0x20 && c < 0x7f) ? ch : '?';
  }
  return out;
}

bool isRigid(const Eigen::Isometry3d& T) {
  if (!T.matrix().allFinite()) return false;
  const Eigen::Matrix3d R = T.linear();
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0;
}

}  // namespace

// ---------------------------------------------------------------------------------------------- poses

Eigen::Matrix<double, 6, 1> toUrPose(const Eigen::Isometry3d& T) {
  // Eigen's matrix -> quaternion conversion picks the largest of trace and diagonal terms (Shepperd), which
  // keeps the axis accurate near pi, where the antisymmetric part vanishes; AngleAxis then takes the angle as
  // 2 atan2(|v|, |w|), in [0, pi], accurate near 0 too. Normalising the quaternion absorbs a slightly
  // non-orthonormal input.
  Eigen::Quaterniond q(Eigen::Matrix3d(T.linear()));
  q.normalize();
  const Eigen::AngleAxisd aa(q);
  Eigen::Matrix<double, 6, 1> out;
  out.head<3>() = T.translation();
  out.tail<3>() = aa.angle() * aa.axis();
  return out;
}

Eigen::Isometry3d fromUrPose(const Eigen::Matrix<double, 6, 1>& pose) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translation() = pose.head<3>();
  const Eigen::Vector3d rv = pose.tail<3>();
  const double angle = rv.norm();
  if (angle > 0.0) T.linear() = Eigen::AngleAxisd(angle, rv / angle).toRotationMatrix();
  return T;
}

// ---------------------------------------------------------------------------------------------- JSON

std::string planToJson(const ScanPlan& plan) {
  const PlanParams& pp = plan.params;
  const CameraOptics& o = pp.patches.optics;
  const PlanStats& st = plan.stats;
  JsonWriter j;
  j.beginObject();
  j.key("format").string(kPlanJsonFormat);
  j.key("version").integer(kPlanJsonVersion);
  j.key("generator").string(std::string("SpecScan ") + versionString());
  j.key("part").string(plan.partName);
  j.key("units").string("m");

  j.key("params").beginObject();
  j.key("gamma_deg").number(pp.segmentation.gammaRad * kRadToDeg);
  j.key("beta_deg").number(pp.patches.betaRad * kRadToDeg);
  j.key("samples").integer(static_cast<long long>(pp.sampling.count));
  j.key("density_per_mm2").number(pp.sampling.densityPerMm2);
  j.key("seed").integer(static_cast<long long>(pp.sampling.seed));
  j.key("segmentation_seed").integer(static_cast<long long>(pp.segmentation.seed));
  j.key("strategy").string(strategyName(pp.segmentation.strategy));
  j.key("max_regions").integer(pp.segmentation.maxRegions);
  j.key("exterior_mode").string(exteriorName(pp.exterior.mode));
  j.key("exterior").beginObject();
  j.key("polar_steps").integer(pp.exterior.polarSteps);
  j.key("azimuth_steps").integer(pp.exterior.azimuthSteps);
  j.key("line_tolerance_deg").number(pp.exterior.lineToleranceRad * kRadToDeg);
  j.key("rays_per_point").integer(pp.exterior.raysPerPoint);
  j.key("seed").integer(static_cast<long long>(pp.exterior.seed));
  j.endObject();
  j.key("normals_source").string(normalsName(pp.normals));
  j.key("normal_neighbours").integer(pp.normalNeighbours);
  j.key("split_disconnected").boolean(pp.splitDisconnected);
  j.key("scan_direction").string(directionName(pp.patches.direction));
  j.key("paper_uniform_split").boolean(pp.patches.paperUniformSplit);
  j.key("optics").beginObject();
  j.key("pixels").integer(o.pixels);
  j.key("pixel_size_m").number(o.pixelSizeM);
  j.key("focal_length_m").number(o.focalLengthM);
  j.key("f_number").number(o.fNumber);
  j.key("working_distance_m").number(o.workingDistanceM);
  j.key("max_line_rate_hz").number(o.maxLineRateHz);
  j.key("field_of_view_m").number(o.fieldOfViewM());
  j.key("depth_of_view_m").number(o.depthOfViewM());
  j.endObject();
  j.key("speed_mps").number(pp.patches.speedMps);
  j.key("acceleration_mps2").number(pp.patches.accelerationMps2);
  j.key("max_scan_length_m").number(pp.patches.maxScanLengthM);
  j.key("transfer_speed_mps").number(pp.transferSpeedMps);
  j.key("transfer_acceleration_mps2").number(pp.transferAccelerationMps2);
  j.key("two_opt").boolean(pp.tour.twoOpt);
  j.key("max_two_opt_passes").integer(pp.tour.maxTwoOptPasses);
  j.key("coverage_samples_per_point").integer(pp.coverageSamplesPerPoint);
  j.key("coverage_rounds").integer(pp.coverageRounds);
  j.key("gap_fill").boolean(pp.gapFill);
  j.key("gap_neighbourhood_spacings").number(pp.gapNeighbourhoodSpacings);
  j.key("gap_fill_max_patch_fraction").number(pp.gapFillMaxPatchFraction);
  j.endObject();

  j.key("stats").beginObject();
  j.key("N_M").integer(static_cast<long long>(st.sampled));
  j.key("N_E").integer(static_cast<long long>(st.exterior));
  j.key("N_R").integer(static_cast<long long>(st.regions));
  j.key("N_R_before_split").integer(static_cast<long long>(st.regionsBeforeSplit));
  j.key("patches").integer(static_cast<long long>(st.patches));
  j.key("coverage").number(st.coverage);
  j.key("sample_coverage").number(st.sampleCoverage);
  j.key("coverage_of_coverable").number(st.coverageOfCoverable);
  j.key("coverage_rounds").integer(st.coverageRounds);
  j.key("patches_before_gap_fill").integer(static_cast<long long>(st.patchesBeforeGapFill));
  j.key("gap_fill_patches").integer(static_cast<long long>(st.gapFillPatches));
  j.key("gap_fill_clusters").integer(static_cast<long long>(st.gapFillClusters));
  j.key("gap_fill_points").integer(static_cast<long long>(st.gapFillPoints));
  j.key("gap_fill_rounds").integer(st.gapFillRounds);
  j.key("gap_fill_skipped").integer(static_cast<long long>(st.gapFillSkipped));
  j.key("path_length_m").number(st.pathLengthM);
  j.key("nn_path_length_m").number(st.nearestNeighbourPathLengthM);
  j.key("scan_time_s").number(st.scanTimeS);
  j.key("sampling_s").number(st.samplingS);
  j.key("exterior_s").number(st.exteriorS);
  j.key("normals_s").number(st.normalsS);
  j.key("segmentation_s").number(st.segmentationS);
  j.key("patches_s").number(st.patchesS);
  j.key("tour_s").number(st.tourS);
  j.key("coverage_s").number(st.coverageS);
  j.key("total_s").number(st.totalS);
  j.endObject();

  j.key("coverage").beginObject();
  j.key("fraction").number(plan.coverage.fraction);
  j.key("samples").integer(static_cast<long long>(plan.coverage.samples));
  j.key("uncovered_points").integer(static_cast<long long>(plan.coverage.uncovered.size()));
  j.key("outside_every_pass").integer(static_cast<long long>(plan.coverage.outsideEveryPass));
  j.key("out_of_focus").integer(static_cast<long long>(plan.coverage.outOfFocus));
  j.key("too_oblique").integer(static_cast<long long>(plan.coverage.tooOblique));
  j.key("not_visible").integer(static_cast<long long>(plan.coverage.notVisible));
  j.key("coverable_fraction").number(plan.coverage.coverableFraction);
  const AreaCoverage& area = plan.coverage.area;
  j.key("area").beginObject();
  j.key("fraction").number(area.fraction);
  j.key("coverable_fraction").number(area.coverableFraction);
  j.key("exterior_mm2").number(area.exteriorAreaM2 * 1e6);
  j.key("covered_mm2").number(area.coveredAreaM2 * 1e6);
  j.key("uncovered_mm2").number(area.uncoveredAreaM2 * 1e6);
  j.key("outside_every_pass_mm2").number(area.outsideAreaM2 * 1e6);
  j.key("out_of_focus_mm2").number(area.outOfFocusAreaM2 * 1e6);
  j.key("too_oblique_mm2").number(area.tooObliqueAreaM2 * 1e6);
  j.key("straddling_mm2").number(area.straddlingAreaM2 * 1e6);
  j.key("not_visible_mm2").number(area.notVisibleAreaM2 * 1e6);
  j.key("resolution_mm").number(area.resolutionM * 1e3);
  j.key("pieces").integer(static_cast<long long>(area.pieces));
  j.key("uncovered_pieces").integer(static_cast<long long>(area.uncovered.size()));
  j.endObject();
  j.endObject();

  const Segmentation& seg = plan.regions;
  j.key("regions").beginArray();
  for (size_t r = 0; r < seg.regionCount(); ++r) {
    j.beginObject();
    j.key("id").integer(static_cast<long long>(r));
    j.key("size").integer(r < seg.sizes.size() ? seg.sizes[r] : 0);
    j.key("normal").numbers(seg.meanNormals[r]);
    j.key("max_angle_deg").number(r < seg.maxAngleRad.size() ? seg.maxAngleRad[r] * kRadToDeg : std::nan(""));
    j.endObject();
  }
  j.endArray();

  j.key("patches").beginArray();
  for (size_t i = 0; i < plan.patches.size(); ++i) {
    const Patch& p = plan.patches[i];
    j.beginObject();
    j.key("id").integer(static_cast<long long>(i));
    j.key("region").integer(p.region);
    j.key("point_count").integer(static_cast<long long>(p.points.size()));
    j.key("normal").numbers(p.normal);
    j.key("max_angle_deg").number(p.maxAngleRad * kRadToDeg);
    j.key("length_m").number(p.lengthM);
    j.key("width_m").number(p.widthM);
    j.key("depth_m").number(p.depthM);
    j.key("line_rate_hz").number(p.lineRateHz);
    j.key("roi_offset_px").integer(p.roiOffsetPx);
    j.key("roi_width_px").integer(p.roiWidthPx);
    j.key("lines").integer(p.lines);
    j.key("T_part_patch").matrix(p.T_part_patch.matrix());
    j.key("camera_start");
    writePose(j, p.T_part_cameraStart);
    j.key("camera_end");
    writePose(j, p.T_part_cameraEnd);
    j.endObject();
  }
  j.endArray();

  const Tour& t = plan.tour;
  j.key("tour").beginObject();
  j.key("order").beginArray(true);
  for (int id : t.order) j.integer(id);
  j.endArray();
  j.key("reversed").beginArray(true);
  for (char r : t.reversed) j.integer(r ? 1 : 0);
  j.endArray();
  j.key("transfer_m").number(t.transferM);
  j.key("nn_transfer_m").number(t.nearestNeighbourTransferM);
  j.key("scan_m").number(t.scanM);
  j.key("two_opt_moves").integer(t.twoOptMoves);
  j.endObject();

  j.endObject();
  return j.take();
}

// ---------------------------------------------------------------------------------------------- CSV

std::string planToCsv(const ScanPlan& plan) {
  std::string out =
      "step,patch,region,reversed,start_x,start_y,start_z,start_rx,start_ry,start_rz,"
      "end_x,end_y,end_z,end_rx,end_ry,end_rz,length_m,line_rate_hz,roi_offset_px,roi_width_px,lines\n";
  auto num = [&](double v) {
    out += ',';
    if (std::isfinite(v)) out += shortest(v);
  };
  const Tour& t = plan.tour;
  for (size_t k = 0; k < t.order.size(); ++k) {
    const int id = t.order[k];
    if (!validPatchIndex(plan, id)) continue;
    const Patch& p = plan.patches[id];
    const bool rev = k < t.reversed.size() && t.reversed[k];
    out += std::to_string(k) + ',' + std::to_string(id) + ',' + std::to_string(p.region) + ',' +
           (rev ? '1' : '0');
    for (const auto& pose : {tourStartPose(plan.patches, t, k), tourEndPose(plan.patches, t, k)}) {
      const Eigen::Matrix<double, 6, 1> v = toUrPose(pose);
      for (int c = 0; c < 6; ++c) num(v[c]);
    }
    num(p.lengthM);
    num(p.lineRateHz);
    out += ',' + std::to_string(p.roiOffsetPx) + ',' + std::to_string(p.roiWidthPx) + ',' +
           std::to_string(p.lines);
    out += '\n';
  }
  return out;
}

// ---------------------------------------------------------------------------------------------- URScript

Result<void> validateForUrScript(const ScanPlan& plan, const Eigen::Isometry3d& T_base_part,
                                 const Eigen::Isometry3d& T_flange_camera, const UrScriptOptions& options) {
  auto bad = [](const std::string& m) { return Error(ErrorCode::kInvalidArgument, m); };
  const Tour& t = plan.tour;
  if (t.order.empty()) return bad("the plan has no passes to scan");
  if (!tourIsValid(plan)) return bad("the tour names patches the plan does not have");
  if (!isRigid(T_base_part)) return bad("T_base_part is not a rigid transform");
  if (!isRigid(T_flange_camera)) return bad("T_flange_camera is not a rigid transform");
  auto positive = [](double v) { return std::isfinite(v) && v >= 1e-6; };
  if (!positive(plan.params.patches.speedMps)) return bad("the scan speed must be positive");
  if (!positive(plan.params.patches.accelerationMps2)) return bad("the scan acceleration must be positive");
  if (!positive(plan.params.transferSpeedMps)) return bad("the transfer speed must be positive");
  if (!positive(plan.params.transferAccelerationMps2))
    return bad("the transfer acceleration must be positive");
  if (!(options.approachClearanceM >= 0.0) || !std::isfinite(options.approachClearanceM))
    return bad("the approach clearance must not be negative");
  for (size_t k = 0; k < t.order.size(); ++k) {
    for (const auto& T : {tourStartPose(plan.patches, t, k), tourEndPose(plan.patches, t, k)}) {
      const Eigen::Isometry3d T_base_camera = T_base_part * T;
      if (!isRigid(T) || !T_base_camera.matrix().allFinite())
        return bad("the camera pose of patch " + std::to_string(t.order[k]) + " is not a rigid transform");
      if (T_base_camera.translation().norm() > 100.0)
        return bad("the camera pose of patch " + std::to_string(t.order[k]) + " is over 100 m from the base");
    }
  }
  return {};
}

std::string planToUrScript(const ScanPlan& plan, const Eigen::Isometry3d& T_base_part,
                           const Eigen::Isometry3d& T_flange_camera, const UrScriptOptions& options) {
  if (!validateForUrScript(plan, T_base_part, T_flange_camera, options).ok()) return {};
  const double v = plan.params.patches.speedMps, a = plan.params.patches.accelerationMps2;
  const double vt = plan.params.transferSpeedMps, at = plan.params.transferAccelerationMps2;
  const double runUp = v * v / (2.0 * a);  // distance to reach v from rest at a
  const double clearance = options.approachClearanceM;
  const Tour& t = plan.tour;

  auto pose = [](const Eigen::Isometry3d& T) {
    const Eigen::Matrix<double, 6, 1> p = toUrPose(T);
    std::string s = "p[";
    for (int i = 0; i < 6; ++i) {
      if (i) s += ", ";
      s += fixed(p[i], 8);
    }
    return s + "]";
  };
  auto movel = [&](const Eigen::Isometry3d& T, double acc, double vel) {
    return "  movel(" + pose(T) + ", a=" + fixed(acc, 6) + ", v=" + fixed(vel, 6) + ")\n";
  };
  auto backedOff = [&](Eigen::Isometry3d T) {
    T.translation() -= clearance * T.linear().col(2);  // away from the surface, against the view
    return T;
  };

  std::string s;
  s += "# SpecScan scan program, generated by SpecScan " + asciiComment(versionString()) + "\n";
  s += "# part: " + asciiComment(plan.partName) + "\n";
  s += "# passes: " + std::to_string(t.order.size()) + " at v = " + fixed(v, 6) + " m/s, a = " + fixed(a, 6) +
       " m/s^2, run-up and run-out " + fixed(runUp, 6) + " m; transfers at v = " + fixed(vt, 6) +
       " m/s, a = " + fixed(at, 6) + " m/s^2; clearance " + fixed(clearance, 6) + " m\n";
  s += "# poses: p[x, y, z, rx, ry, rz] of the camera (the TCP) in the robot base frame; m, rotation vector "
       "rad\n";
  s += "def specscan_scan():\n";
  s += "  # TCP = camera optical frame: +z view axis, +x travel\n";
  s += "  set_tcp(" + pose(T_flange_camera) + ")\n";
  for (size_t k = 0; k < t.order.size(); ++k) {
    const Patch& p = plan.patches[t.order[k]];
    const Eigen::Isometry3d start = T_base_part * tourStartPose(plan.patches, t, k);
    const Eigen::Isometry3d end = T_base_part * tourEndPose(plan.patches, t, k);
    Eigen::Isometry3d runUpStart = start, runOutEnd = end;
    runUpStart.translation() -= runUp * start.linear().col(0);  // +x is the travel
    runOutEnd.translation() += runUp * end.linear().col(0);
    s += "  # pass " + std::to_string(k + 1) + " of " + std::to_string(t.order.size()) + ": patch " +
         std::to_string(t.order[k]) + ", region " + std::to_string(p.region) +
         (k < t.reversed.size() && t.reversed[k] ? ", reversed" : "") + "; " + std::to_string(p.lines) +
         " lines at " + fixed(p.lineRateHz, 3) + " Hz, ROI " + std::to_string(p.roiWidthPx) + " px from " +
         std::to_string(p.roiOffsetPx) + " px, length " + fixed(p.lengthM, 6) + " m\n";
    if (clearance > 0.0) {
      s += "  # approach, then down to the run-up start\n";
      s += movel(backedOff(runUpStart), at, vt);
      s += movel(runUpStart, at, vt);
    } else {
      s += "  # transfer to the run-up start\n";
      s += movel(runUpStart, at, vt);
    }
    s += "  # scan: run-up, the pass at constant speed, run-out\n";
    s += movel(runOutEnd, a, v);
    if (clearance > 0.0) {
      s += "  # back off\n";
      s += movel(backedOff(runOutEnd), at, vt);
    }
  }
  s += "end\n";
  s += "specscan_scan()\n";
  return s;
}

// ---------------------------------------------------------------------------------------------- files

Result<void> writeFileAtomically(const std::string& path, const std::string& content) {
  if (path.empty()) return Error(ErrorCode::kInvalidArgument, "no file name given");
  if (path.back() == '/')
    return Error(ErrorCode::kInvalidArgument, "'" + path + "' names a folder, not a file");
  const size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : (slash == 0 ? "/" : path.substr(0, slash));
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string context = "writing " + path;

  // Our own unique name with O_EXCL rather than mkstemp: mkstemp creates the file 0600, which the rename
  // would carry over; open(..., 0666) applies the user's umask like any other new file.
  static std::atomic<unsigned> counter{0};
  std::string tmp;
  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; ++attempt) {
    tmp = (slash == std::string::npos ? std::string() : path.substr(0, slash + 1)) + "." + base + ".tmp-" +
          std::to_string(::getpid()) + "-" + std::to_string(counter.fetch_add(1));
    fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd < 0 && errno != EEXIST)
      return ioError(errno, "cannot create a file in " + dir).withContext(context);
  }
  if (fd < 0) return ioError(EEXIST, "cannot create a temporary file in " + dir).withContext(context);

  auto fail = [&](int err, const std::string& what) -> Result<void> {
    if (fd >= 0) ::close(fd);
    ::unlink(tmp.c_str());
    return ioError(err, what).withContext(context);
  };
  size_t done = 0;
  while (done < content.size()) {
    const ssize_t n = ::write(fd, content.data() + done, content.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      return fail(errno, "cannot write " + tmp);
    }
    done += static_cast<size_t>(n);
  }
  if (::fsync(fd) != 0) return fail(errno, "cannot flush " + tmp + " to disk");
  const int closed = ::close(fd);
  fd = -1;
  if (closed != 0) return fail(errno, "cannot close " + tmp);
  if (::rename(tmp.c_str(), path.c_str()) != 0) return fail(errno, "cannot replace " + path);
  // Make the rename itself durable; some file systems refuse fsync on a folder, which is harmless here.
  const int dfd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dfd >= 0) {
    ::fsync(dfd);
    ::close(dfd);
  }
  return {};
}

Result<void> writePlanJson(const ScanPlan& plan, const std::string& path) {
  return writeFileAtomically(path, planToJson(plan)).withContext("exporting the plan as JSON");
}

Result<void> writePlanCsv(const ScanPlan& plan, const std::string& path) {
  if (!tourIsValid(plan))
    return Result<void>(Error(ErrorCode::kInvalidArgument, "the tour names patches the plan does not have"))
        .withContext("exporting the plan as CSV");
  return writeFileAtomically(path, planToCsv(plan)).withContext("exporting the plan as CSV");
}

Result<void> writePlanUrScript(const ScanPlan& plan, const Eigen::Isometry3d& T_base_part,
                               const Eigen::Isometry3d& T_flange_camera, const std::string& path,
                               const UrScriptOptions& options) {
  if (auto ok = validateForUrScript(plan, T_base_part, T_flange_camera, options); !ok)
    return std::move(ok).withContext("exporting the plan as URScript");
  return writeFileAtomically(path, planToUrScript(plan, T_base_part, T_flange_camera, options))
      .withContext("exporting the plan as URScript");
}

}  // namespace specscan::core
