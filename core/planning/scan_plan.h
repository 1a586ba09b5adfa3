// The whole planning pipeline: mesh -> samples -> exterior -> normals -> regions -> patches -> tour (§III).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/planning/exterior_filter.h"
#include "core/planning/patch_planner.h"
#include "core/planning/region_segmenter.h"
#include "core/planning/surface_coverage.h"
#include "core/planning/surface_sampler.h"
#include "core/planning/tour_planner.h"

namespace specscan::core {

enum class NormalSource {
  kMeshInterpolated,  ///< barycentric interpolation of the mesh's area-weighted vertex normals (default)
  kMeshFace,          ///< the normal of the triangle each point was sampled from
  kPcl,               ///< PCL NormalEstimationOMP over k neighbours, flipped to point out of the part
};

struct PlanParams {
  /// count 0 and density 0 (the default): about six points across the widest pass the depth of view allows at
  /// the part's typical (90th percentile) curvature, and at least 8 per V_F; between 20,000 and 2,000,000.
  SamplingParams sampling{0, 0.0, 1};
  ExteriorParams exterior;
  NormalSource normals = NormalSource::kMeshInterpolated;
  int normalNeighbours = 20;        ///< k for kPcl
  SegmentationParams segmentation;  ///< gamma, strategy, seed
  bool splitDisconnected = true;    ///< a region is one connected piece of surface
  PatchPlanParams patches;          ///< beta, optics, v, a, V_L
  TourParams tour;
  double transferSpeedMps = 0.25;  ///< moves between passes
  double transferAccelerationMps2 = 0.5;
  /// The independent check of the coverage (Coverage::fraction) is a random sample of the surface this much
  /// denser than the planning one.
  int coverageSamplesPerPoint = 4;
  /// At most this many rounds of: judge the area coverage on the mesh, then give the visible uncovered pieces
  /// passes of their own (1 = no gap passes). The rounds stop once nothing visible is left uncovered; the
  /// demo parts reach 100 % in 7-8.
  int coverageRounds = 12;
  /// The area coverage splits a piece of surface no further once its longest edge is at most this (metres);
  /// <= 0: a sixteenth of the planning sample spacing, at least 50 um.
  double coverageResolutionM = 0.0;
  /// After the adaptive-ROI passes, each round's uncovered pieces that a camera can see (see
  /// UncoveredPiece::visible) are clustered and get passes of their own (gap_fill.h), instead of joining the
  /// planning cloud for a full re-plan (false: the re-plan of earlier versions).
  bool gapFill = true;
  /// Gap passes also take the check points within this many planning sample spacings of a gap, so they reach
  /// over the surface around it (3: the demo mirror keeps 6 of 62,136 check points uncovered with 1,174 gap
  /// passes, against 13 with 998 at 2 and 6 with 1,322 at 4).
  double gapNeighbourhoodSpacings = 3.0;
  /// Gap passes may add at most this fraction of the adaptive-ROI passes (all rounds together), so a mesh
  /// with sharp edges or rough facets, where gaps need many tiny passes, keeps a plan of sensible size; the
  /// gaps left out are counted (PlanStats::gapFillSkipped) and stay uncovered.
  double gapFillMaxPatchFraction = 1.5;
  /// The part rests on the table at its lowest z (part frame +z up): surface within this distance of that
  /// plane, facing down (normal within 60 deg of -z), cannot be seen and is neither planned nor counted in
  /// the coverage. <= 0 keeps it.
  double tableContactToleranceM = 0.0005;

  /// kInvalidArgument naming the parameter (gamma/beta outside (0, 90) deg, samples < 100, bad optics, ...).
  Result<void> validate() const;
};

/// The sample count the default (automatic) sampling picks for a mesh and optics, with the reason.
size_t automaticSampleCount(const Mesh& mesh, const CameraOptics& optics);

/// The plan's coverage: the area figure judged on the mesh (`area`, the one reported), and beside it the same
/// question asked of an independent random sample of the exterior surface (the other fields).
struct Coverage {
  AreaCoverage area;
  /// Fraction of the sample points inside a patch's scan volume and within beta of its camera axis.
  double fraction = 0.0;
  size_t samples = 0;                      ///< points it was measured on
  std::vector<Eigen::Vector3d> uncovered;  ///< where it is not covered (part frame), at most 10,000 points
  std::vector<int> uncoveredIndices;  ///< all uncovered check points, as indices into the measured points
  // Why the uncovered points are not covered (each counted once, by the first reason that applies):
  size_t outsideEveryPass = 0;  ///< not under any pass's line and travel (within V_D / 2 + V_F / 2 of it)
  size_t outOfFocus = 0;        ///< under a pass, but farther than V_D / 2 from its focal plane
  size_t tooOblique = 0;        ///< in focus under a pass, but its normal is beta or more off the camera axis
  /// Of the uncovered points, those no pass of the method can cover: the line of sight along the point's
  /// normal hits the part within the working distance w (a narrow concavity, a face turned towards another
  /// part of the surface). Counted in the three reasons above too; excluded from coverableFraction.
  size_t notVisible = 0;
  /// Covered points over the points the method can cover (samples - notVisible); 1 when all are seen.
  double coverableFraction = 0.0;
};

struct PlanStats {
  size_t sampled = 0;             ///< N_M
  size_t exterior = 0;            ///< N_E
  size_t onTable = 0;             ///< exterior points on the face the part rests on (not planned)
  size_t regions = 0;             ///< N_R (after the optional connectivity split)
  size_t regionsBeforeSplit = 0;  ///< N_R of the segmentation alone
  size_t patches = 0;
  double pathLengthM = 0.0;                  ///< transfers + passes of the final tour
  double nearestNeighbourPathLengthM = 0.0;  ///< the same with the paper's nearest-neighbour order
  double scanTimeS = 0.0;                    ///< passes at v with run-up + transfers, trapezoidal profiles
  double coverage = 0.0;                     ///< Coverage::area.fraction
  double sampleCoverage = 0.0;               ///< Coverage::fraction, the independent sample's figure
  int coverageRounds = 0;                    ///< plan / measure rounds done
  size_t addedPoints = 0;                    ///< check points that joined the planning cloud between rounds
  double coverageOfCoverable = 0.0;          ///< Coverage::area.coverableFraction
  size_t patchesBeforeGapFill = 0;           ///< passes of the adaptive-ROI stage alone
  size_t gapFillPatches = 0;                 ///< passes added over coverage gaps (all rounds)
  size_t gapFillClusters = 0;                ///< gap regions they were planned from
  size_t gapFillPoints = 0;                  ///< check points those regions hold (part of addedPoints)
  int gapFillRounds = 0;                     ///< rounds that added gap passes
  size_t gapFillSkipped = 0;  ///< gap check points left uncovered by the pass budget (all rounds)
  double gapFillS = 0.0;      ///< time in the gap-fill stage (part of patchesS)
  double samplingS = 0.0, exteriorS = 0.0, normalsS = 0.0, segmentationS = 0.0, patchesS = 0.0, tourS = 0.0,
         coverageS = 0.0, totalS = 0.0;
};

struct ScanPlan {
  std::string partName;
  PlanParams params;
  std::vector<Eigen::Vector3d> points;   ///< the exterior points E (part frame, m)
  std::vector<Eigen::Vector3d> normals;  ///< their outward unit normals
  Segmentation regions;
  std::vector<Patch> patches;
  Tour tour;
  Coverage coverage;
  PlanStats stats;
};

/// Scan time of a tour over `patches` (s): every pass at v with a run-up of v^2 / 2a before and after it
/// (trapezoidal profiles, so every line is taken at v), plus the transfers between consecutive passes (from
/// the end pose of one to the start pose of the next, in tour order and direction) at the plan's transfer
/// speed and acceleration. `transferM`, when given, receives the summed transfer distance (m). The one
/// definition of PlanStats::scanTimeS, also used after a plan is changed (pass variants). Pure function.
double tourScanTime(const std::vector<Patch>& patches, const Tour& tour, const PlanParams& params,
                    double* transferM = nullptr);

/// Runs every stage with progress and cancellation (returns kCancelled within ~100 ms of a cancel).
/// Errors carry the stage in their context. Thread-safe (no shared state).
Result<ScanPlan> planScan(const Mesh& mesh, const PlanParams& params, JobContext& job);

}  // namespace specscan::core
