// Part localisation from the depth camera (paper section IV.A, eqs. 13-15): the specular part returns no
// depth, so it shows as a hole in the table. SpecScan fits the table plane, predicts the hole the CAD model
// leaves at a candidate pose and registers the predicted hole boundary to the measured one.
//
// Method (see docs/registration.md for the measured figures):
//   1. table plane: PCL RANSAC plane (SACSegmentation) on a subsample of the cloud, refined by least squares
//      on its inliers; with an expected plane (from the cell) the candidate closest to it is taken, otherwise
//      the largest.
//   2. predicted hole (H_proj / H_bd, eq. 14): the part's triangles at the candidate pose projected onto the
//      plane in perspective from the depth camera's centre (the part's silhouette seen by the camera) and,
//      optionally, from the IR projector's centre (the shadow the part casts on the table); their union is
//      rasterised on a fine plane grid and its outer contour traced (OpenCV).
//   3. measured hole boundary (G_bd): the connected no-return region of the image that overlaps the predicted
//      hole; a boundary point is placed between every hole pixel and each 4-neighbour that is a table inlier,
//      back-projected onto the plane (half-pixel unbiased edge positions).
//   4. registration: ICP in the table plane (x, y, yaw; the part rests on the table) with closed-form 2D
//      Procrustes and distance-based correspondence rejection. Because the perspective silhouette changes
//      with position, the prediction is recomputed at each new pose (outer iterations) until it stops moving.
//   5. quality: RMS and mean / std of the boundary-to-boundary distance, hole / footprint area ratio, a
//      multi-start yaw test for footprints whose yaw is not observable, a test of the boundary normals'
//      scatter for footprints that slide along themselves (translation not observable), and a verdict.
//
// Frames: `depth` = depth camera optical frame (+z viewing, +x right, +y down, metres); `part` = the CAD
// model frame; `base` = robot base. T_a_b maps b coordinates to a coordinates.
//
// Thread-safety: localisePart() is reentrant (no shared state); the inputs are only read.
#pragma once

#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "core/cell/cell_description.h"
#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/registration/depth_io.h"

namespace specscan::core {

/// Outcome of a localisation. Anything but kOk means the pose must not be used (Scan stays disabled).
enum class LocaliseVerdict {
  kOk,
  kNoPlane,            ///< no table plane (or none matching the expected one) in the cloud
  kNoHole,             ///< the table has no no-return region where the part should be
  kFootprintMismatch,  ///< a hole exists but its shape / size does not match the part's footprint
  kNotConverged,       ///< ICP did not settle within the iteration limit or left the allowed range
  kAmbiguous,          ///< the footprint is symmetric: some degree of freedom (usually yaw) is not observable
};

/// Stable lower-case name ("ok", "no_plane", "no_hole", "footprint_mismatch", "not_converged", "ambiguous").
const char* localiseVerdictName(LocaliseVerdict verdict);

/// A plane n . p + d = 0 in the depth frame, n unit and pointing towards the camera (d > 0 for a plane in
/// front of it).
struct TablePlane {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
  double d = 0.0;
  size_t inlierCount = 0;
  double rmsM = 0.0;  ///< RMS point-to-plane distance of the inliers, metres

  double signedDistance(const Eigen::Vector3d& p) const { return normal.dot(p) + d; }
};

/// Tuning of localisePart(). Metres, radians.
struct LocaliseParams {
  /// Expected table plane in the depth frame (from the cell); used when expectTable is true to choose
  /// between candidate planes and reject a wrong one (normal within maxNormalDeviationRad, |d - d_expected|
  /// within maxPlaneOffsetM).
  bool expectTable = false;
  Eigen::Vector3d expectedNormal = -Eigen::Vector3d::UnitZ();
  double expectedD = 0.9;
  double maxNormalDeviationRad = 0.26;
  double maxPlaneOffsetM = 0.05;

  double planeThresholdM = 0.006;  ///< RANSAC inlier distance; points within it count as table
  int planeSubsample = 4;          ///< every n-th row and column fed to RANSAC (the refit uses every 2nd)
  size_t minPlaneInliers = 2000;   ///< fewer inliers (estimated for the full cloud) = no_plane
  int maxPlaneCandidates = 3;      ///< RANSAC planes extracted in turn when looking for the expected one

  double gridResolutionM = 0.0005;   ///< plane raster for the predicted footprint
  bool modelProjectorShadow = true;  ///< include the projector's shadow in the predicted hole
  /// IR projector centre in the depth frame (Astra-like: 75 mm along +x).
  Eigen::Vector3d projectorCentre = Eigen::Vector3d(0.075, 0.0, 0.0);

  double maxOffsetM = 0.05;        ///< how far from the nominal pose the part may be (search window, verdict)
  double maxYawRad = 0.35;         ///< how far the yaw may differ from nominal
  int maxIcpIterations = 40;       ///< inner ICP iterations per prediction
  int maxOuterIterations = 4;      ///< re-predictions of the perspective silhouette
  double rejectDistanceM = 0.008;  ///< correspondences farther than this are dropped (after the first pass)
  double convergedStepM = 2e-5;    ///< inner ICP stops when the step is below this (and 1e-5 rad)

  /// Verdict thresholds.
  double maxRmsM = 0.0025;         ///< RMS of inlier correspondences above this = footprint_mismatch
  double minInlierFraction = 0.8;  ///< measured boundary points within 3 mm of the model
  double minAreaRatio = 0.8;       ///< measured hole area / predicted hole area
  double maxAreaRatio = 1.25;
  /// Yaw observability test: the fitted outline is turned by each of these offsets about the part origin and
  /// re-centred by translation-only ICP; an offset larger than ambiguityYawRad whose RMS stays within
  /// ambiguityRmsRatio of the best (+0.1 mm) and whose fitness stays within 90 % makes yaw ambiguous.
  std::vector<double> yawStartsRad{-0.26, -0.13, 0.13, 0.26};
  double ambiguityYawRad = 0.035;
  double ambiguityRmsRatio = 1.15;
  /// Translation observability test: the fitted boundary's normals at the measured inlier points give the
  /// scatter matrix S = mean(n n^T) of the point-to-line ICP's normal equations for (x, y) (trace 1). Its
  /// smaller eigenvalue is the share of the boundary that pins the position along the weakest direction;
  /// below this share, or pinned by fewer than minPinningPoints points' worth, the footprint slides along
  /// itself (a straight strip whose ends are not seen against the table) -> ambiguous, naming the direction.
  /// A rectangle with all four edges seen has share W / (L + W): 0.09 for a 10:1 bar.
  double minTranslationObservability = 0.02;
  double minPinningPoints = 10;

  Eigen::Isometry3d T_base_depth = Eigen::Isometry3d::Identity();  ///< for T_base_part (eq. 13)
  uint64_t seed = 1;           ///< RANSAC seed: the same inputs and seed give the same result
  bool keepBoundaries = true;  ///< fill Localisation::measuredBoundary / modelBoundary
};

/// The result of a localisation. Poses are meaningful only for verdict kOk (kAmbiguous: the observable part
/// is meaningful, the unobservable degrees of freedom stay at their nominal value).
struct Localisation {
  LocaliseVerdict verdict = LocaliseVerdict::kNoPlane;
  std::string message;  ///< why, for a non-ok verdict (what the operator can check)
  /// Degrees of freedom that cannot be determined: "yaw", "translation" (along freeDirection_depth) or
  /// "yaw,translation"; empty otherwise.
  std::string unobservable;
  /// Unit direction on the table plane (depth frame) along which the footprint slides without changing the
  /// measured boundary; zero unless translation is unobservable. The position along it stays nominal.
  Eigen::Vector3d freeDirection_depth = Eigen::Vector3d::Zero();
  /// Smaller eigenvalue of the boundary normals' scatter matrix (trace 1; 0.5 = a circle, 0 = a straight
  /// strip): how well the measured boundary fixes the position in its weakest direction.
  double translationObservability = 0.0;
  bool planeFound = false;
  bool holeFound = false;
  TablePlane plane;
  Eigen::Isometry3d T_depth_part = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_part = Eigen::Isometry3d::Identity();  ///< T_base_depth * T_depth_part
  /// In-plane correction found relative to the nominal pose (plane frame): metres, radians.
  Eigen::Vector2d offsetM = Eigen::Vector2d::Zero();
  double yawOffsetRad = 0.0;
  double rmsM = 0.0;           ///< RMS distance of the inlier correspondences
  double fitness = 0.0;        ///< fraction of measured boundary points within 3 mm of the model
  double boundaryMeanM = 0.0;  ///< mean distance measured -> model boundary (all points)
  double boundaryStdM = 0.0;   ///< its standard deviation
  double areaRatio = 0.0;      ///< measured / predicted hole area
  int iterations = 0;          ///< inner ICP iterations in total
  bool converged = false;
  size_t measuredBoundaryCount = 0;
  /// Boundaries in the depth frame (on the plane), when params.keepBoundaries: the measured hole boundary
  /// (G_bd) and the predicted one at the nominal pose (H_bd), for export / other ICP tools.
  std::vector<Eigen::Vector3d> measuredBoundary;
  std::vector<Eigen::Vector3d> modelBoundaryNominal;
  double seconds = 0.0;  ///< wall time of localisePart()
};

/// Localises the part resting on the table. `cloud` is organised (width x height = the intrinsics' image),
/// `mesh` the part in metres, `T_depth_partNominal` where the cell says the part is. Returns an Error only
/// for unusable input (kInvalidArgument: unorganised cloud, size mismatch, bad intrinsics, empty mesh) or
/// kCancelled; every localisation failure is a Localisation with a non-ok verdict and a message.
Result<Localisation> localisePart(const DepthCloud& cloud, const DepthIntrinsics& intrinsics,
                                  const Mesh& mesh, const Eigen::Isometry3d& T_depth_partNominal,
                                  const LocaliseParams& params, JobContext& job);

/// Only the table plane (step 1), for tools and tests. Errors: kEmpty (no valid points), kNotFound (no plane
/// with enough inliers / none matching the expected one).
Result<TablePlane> fitTablePlane(const DepthCloud& cloud, const LocaliseParams& params);

/// How findTableHoles() decides what is a hole in the table. Metres.
struct HoleMaskParams {
  double tableThresholdM = 0.01;  ///< a return within this of the plane is table
  /// Keep only holes inside the table's outline in the image (the convex hull of the table patches, each at
  /// least 1 % of the image, after a closing of closingPx): no-return areas beyond the table's edge or in
  /// the sensor's dead band are not holes in the table.
  bool insideTableOnly = true;
  int closingPx = 15;
  /// A return farther than this behind the plane (seen through a transparent part, refracted) is a hole.
  double behindPlaneM = 0.01;
  /// Fill what a hole ring encloses: returns inside the ring (off the plane, or at table height seen through
  /// the part) are the part, not table. Regions larger than maxEnclosedPixels are left alone.
  bool fillEnclosed = true;
  int maxEnclosedPixels = 200000;
};

/// The hole mask of an organised cloud, row-major width x height, 1 = hole: pixels without a return, with a
/// return behind the table plane by more than behindPlaneM, and (fillEnclosed) everything enclosed by such
/// pixels; (insideTableOnly) within the table's outline. This is what a real sensor leaves where a
/// transparent or specular part stands; localisePart() itself uses only the no-return pixels (the simulated
/// specular part). kInvalidArgument for an unorganised cloud. Reentrant.
Result<std::vector<uint8_t>> findTableHoles(const DepthCloud& cloud, const TablePlane& plane,
                                            const HoleMaskParams& params = {});

/// Success for verdict kOk; otherwise an Error (kNotFound for no_plane / no_hole, kCorruptData for a
/// mismatch, kTimeout for not_converged, kInvalidArgument for ambiguous) carrying the verdict's message.
Result<void> requireLocalised(const Localisation& localisation);

}  // namespace specscan::core
