// Stage 8 of planning, judged on the mesh itself: which part of the exterior surface's area the planned
// passes provably see, and where the rest lies.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"
#include "core/planning/exterior_filter.h"
#include "core/planning/patch_planner.h"

namespace specscan::core {

class RayCaster;

/// A flat piece of one mesh triangle: the unit the area coverage is judged on.
struct SurfacePiece {
  std::array<Eigen::Vector3d, 3> corners;  ///< metres, part frame
  /// The barycentric interpolation of the triangle's vertex normals at each corner, not normalised: inside
  /// the piece the surface normal is the normalised linear blend of these (as for the coverage samples,
  /// NormalSource::kMeshInterpolated), or the face normal where that blend leans 60 degrees or more from it.
  std::array<Eigen::Vector3d, 3> normals;
  int triangle = -1;

  double area() const;
  Eigen::Vector3d centroid() const;
  /// The surface normal at the centroid (unit), by the rule above.
  Eigen::Vector3d centroidNormal(const Mesh& mesh) const;
};

/// Why a piece is not proven covered, judged at its centroid (the first that applies).
enum class PieceGap : std::uint8_t {
  kOutside,     ///< not under any pass (within V_D / 2 + V_F / 2 of its focal plane, inside its footprint)
  kOutOfFocus,  ///< under a pass, but farther than V_D / 2 from every such pass's focal plane
  kTooOblique,  ///< in focus under a pass, but its normal is beta or more off that pass's camera axis
  kStraddling,  ///< its centroid is covered, but no single pass holds the whole piece (a pass border)
};

struct UncoveredPiece {
  SurfacePiece piece;
  double areaM2 = 0.0;
  PieceGap gap = PieceGap::kOutside;
  /// False when no pass of the method can see it: the line of sight along its normal meets the part within
  /// the working distance (set by the planner, which owns the ray caster; true until then).
  bool visible = true;
};

/// The area figure. Pieces are split (into four, at the edge midpoints) until one pass holds the whole
/// piece or the piece's longest edge is at most `resolutionM`; a piece is covered when all three corners lie
/// inside one pass's scan volume (x in [0, length], |y| <= half the ROI width, |z| <= V_D / 2 in the patch
/// frame) and the normals at its corners are within beta of that pass's camera axis. The volume is convex and
/// so is the cone of normals within beta of an axis, so every point of such a piece is covered: coveredAreaM2
/// is a lower bound of the covered area, exact up to the pieces at the resolution, and uncoveredAreaM2 (those
/// leaves) an upper bound of the uncovered one. Leaves whose corners' normal blends all lean 60 degrees or
/// more from the face (sharp edges) are judged by the face normal.
struct AreaCoverage {
  double fraction = 0.0;        ///< coveredAreaM2 / exteriorAreaM2 (1 for an empty surface)
  double exteriorAreaM2 = 0.0;  ///< the surface judged: the exterior pieces off the table
  double coveredAreaM2 = 0.0;
  double uncoveredAreaM2 = 0.0;
  /// The uncovered area by reason (PieceGap), and the part of it no pass can see (also in the reasons).
  double outsideAreaM2 = 0.0, outOfFocusAreaM2 = 0.0, tooObliqueAreaM2 = 0.0, straddlingAreaM2 = 0.0;
  double notVisibleAreaM2 = 0.0;
  /// Covered area over the area the method can cover (exterior - not visible); 1 when all of it is seen.
  double coverableFraction = 0.0;
  /// Per piece of the surface measured: 0 wholly covered, 1 wholly covered with leaves judged by their face
  /// normal (kFace: valid at this resolution only), 2 not wholly covered.
  std::vector<std::uint8_t> rootState;
  size_t pieces = 0;  ///< pieces judged (splits included; roots taken over from `previous` not counted)
  double resolutionM = 0.0;               ///< the longest edge below which a piece is not split
  std::vector<UncoveredPiece> uncovered;  ///< every uncovered leaf, in mesh order (deterministic)
};

/// The exterior surface as pieces: every triangle of non-zero area, less those on the face the part rests on
/// (outward normal more than 60 degrees downwards and centroid within `tableToleranceM` of the lowest
/// vertex), tested for exteriority (filterExterior with `exterior`) at its centroid and at three inner points
/// (barycentric 2/3, 1/6, 1/6); a triangle whose four answers disagree is split into 16 pieces, each judged
/// at its centroid. The mesh needs its normals. kInvalidArgument without them, kCancelled. Thread-safe.
Result<std::vector<SurfacePiece>> exteriorSurface(const Mesh& mesh, const ExteriorParams& exterior,
                                                  double tableToleranceM, JobContext* job = nullptr);

/// Measures the area coverage of `pieces` by `patches` (AreaCoverage). `resolutionM` > 0. `previous`, when
/// given, is the figure of the same pieces for passes that `patches` begins with (passes were only added
/// since): the pieces it found wholly covered are taken as covered without being judged again (a pass added
/// cannot uncover anything), except those judged by a face normal at another resolution. It is ignored when
/// the number of pieces differs. The answer does not depend on the threads. Thread-safe; uses all cores;
/// kInvalidArgument, kCancelled.
Result<AreaCoverage> measureAreaCoverage(const Mesh& mesh, const std::vector<SurfacePiece>& pieces,
                                         const std::vector<Patch>& patches, const PatchPlanParams& params,
                                         double resolutionM, JobContext* job = nullptr,
                                         const AreaCoverage* previous = nullptr);

/// Marks the uncovered pieces no pass can see (UncoveredPiece::visible: the ray along the centroid's normal
/// meets the part within `workingDistanceM`, starting `tNearM` off the surface) and sets notVisibleAreaM2 and
/// coverableFraction. Thread-safe for distinct `coverage` objects.
void classifyAreaVisibility(const RayCaster& caster, const Mesh& mesh, double workingDistanceM, double tNearM,
                            AreaCoverage& coverage);

}  // namespace specscan::core
