// Pixel -> 3D: where on the part a detection in a line-scan image lies (§IV.C, eq. 18), and merging the
// detections of one physical defect seen in overlapping passes.
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/result.h"
#include "core/geometry/ray_caster.h"
#include "core/inspection/defect_detector.h"
#include "core/mesh/mesh.h"
#include "core/planning/optics.h"

namespace specscan::core {

/// The geometry of one acquired pass. Image convention (the same as SimLineCamera and the real camera set up
/// by SpecScan): column c of the image is sensor pixel roiOffsetPx + c; its ray leaves the optical centre
/// along f * z_cam + s * y_cam with s = (pixel + 0.5 - n / 2) * pixel pitch (pinhole, no inversion); row k is
/// the line taken at the k-th line trigger.
struct PassGeometry {
  CameraOptics optics;
  int roiOffsetPx = 0;
  /// Camera pose (part frame) at image row `line` (fractional rows interpolate). For a planned pass at
  /// constant speed this is `constantSpeedPass()`; in a real run it comes from the robot's timestamped TCP
  /// poses.
  std::function<Eigen::Isometry3d(double line)> T_part_camera;
};

/// The pose of a straight pass at constant speed: start pose moved along its own +x by line * speed /
/// lineRate.
std::function<Eigen::Isometry3d(double)> constantSpeedPass(const Eigen::Isometry3d& T_part_cameraStart,
                                                           double speedMps, double lineRateHz);

/// Exact mapping: the pixel's ray from the camera pose of its line, intersected with the CAD mesh.
/// kNotFound when the ray misses the part. `normal` is the hit triangle's face normal. Thread-safe.
struct SurfacePoint {
  Eigen::Vector3d position;  ///< part frame, m
  Eigen::Vector3d normal;    ///< unit, outward
  int triangle = -1;
};
Result<SurfacePoint> mapPixelExact(const PassGeometry& pass, const RayCaster& caster, const Mesh& mesh,
                                   double column, double line);

/// The paper's eq. 18: mu = [i_x kappa, (i_y - n / 2) kappa, w] in the pass's first camera frame (i_x the
/// line, i_y the sensor pixel, kappa = V_F / n), mapped into the part frame. It assumes the pass is flat at
/// the working distance, which is where its error comes from. Pure function.
Eigen::Vector3d mapPixelPaper(const PassGeometry& pass, double column, double line);

/// A defect on the part, from one detection or merged from several.
struct MappedDefect {
  Eigen::Vector3d position;  ///< part frame, m (the detection's centre, see mapDetection)
  Eigen::Vector3d normal;
  double sizeM = 0.0;  ///< m: a fitted dent's diameter, else the largest distance between its box's corners
  DefectClass defectClass = DefectClass::kOther;
  double score = 0.0;
  std::vector<int> passes;      ///< passes (indices) it was seen in
  std::vector<int> detections;  ///< indices of the detections it came from (in the caller's list)
  /// A scratch's long axis on the part (part frame, m): the ends of its detection's oriented box, or of all
  /// the pieces merged into it. Both equal `position` for any other defect, and where an end's ray misses.
  Eigen::Vector3d endA = Eigen::Vector3d::Zero(), endB = Eigen::Vector3d::Zero();
};

/// Maps a detection by exact mapping: its position is its box's centre, or for a dent with a fitted circle
/// (Detection::circleRadiusPx > 0) the circle's centre; its size the circle's larger diameter on the part,
/// else the largest distance between its box's mapped corners (corners that miss are skipped). kNotFound
/// when even the box's centre misses the part.
Result<MappedDefect> mapDetection(const PassGeometry& pass, const RayCaster& caster, const Mesh& mesh,
                                  const Detection& detection, int passIndex, int detectionIndex);

/// Merges the detections of one physical defect (single linkage) into one: score-weighted position, the
/// largest size and score, the class of the highest-scoring member, the union of passes and detections, and
/// for scratches the two farthest ends of the pieces (the size at least their distance). Two scratches are
/// one where their long axes come within `scratchOffsetM` of each other and run within 30 degrees of one
/// direction (the pieces of a long scratch that overlapping passes each see in part; crossing scratches
/// stay apart); a scratch shorter than `distanceM` joins a scratch whose axis passes within `scratchOffsetM`
/// of its centre. Any other pair is one where their positions are closer than `distanceM`. Deterministic.
std::vector<MappedDefect> mergeDefects(const std::vector<MappedDefect>& defects, double distanceM,
                                       double scratchOffsetM = 0.0005);

}  // namespace specscan::core
