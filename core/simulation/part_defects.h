// Surface defects on a part (scratches, dents, dust) in part coordinates: the ground truth the simulated line
// camera renders and that detection is scored against. JSON file format "specscan-defects" version 1.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "core/common/result.h"
#include "core/mesh/mesh.h"

namespace specscan::core {

enum class DefectType { kScratch, kDent, kDust };

/// Stable lower-case name ("scratch", "dent", "dust") used in JSON and logs.
const char* defectTypeName(DefectType type);

/// One defect. All geometry in metres, part frame, on the part's surface.
/// - scratch: `points` is a polyline (>= 2 points) on the surface, `width` its full width, `depth` its depth;
/// - dent: `centre`, `radius`, `depth` (a smooth depression);
/// - dust: `centre`, `radius` (a particle lying on the surface); `depth` unused (0).
struct PartDefect {
  DefectType type = DefectType::kDust;
  std::vector<Eigen::Vector3d> points;               ///< scratch only
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< dent and dust
  double width = 0.0;                                ///< scratch full width (m)
  double radius = 0.0;                               ///< dent and dust (m)
  double depth = 0.0;                                ///< scratch and dent (m)

  /// Distance (m) from `p` to the defect's footprint on the surface: 0 inside it (within width/2 of the
  /// polyline, within the radius of the centre), growing outside. Uses 3D distances (defects are small).
  double distanceTo(const Eigen::Vector3d& p) const;
  /// Radius (m) of a sphere around boundingCentre() that holds the whole footprint.
  double boundingRadius() const;
  Eigen::Vector3d boundingCentre() const;
  /// Polyline length (m) for a scratch, 2 * radius otherwise.
  double length() const;
};

/// All defects of one part. A defect's id everywhere (ground-truth planes, reports) is its index here.
struct PartDefects {
  std::vector<PartDefect> defects;
  size_t size() const { return defects.size(); }
  bool empty() const { return defects.empty(); }
};

/// kInvalidArgument naming the first bad field ("defects[2].radius must be positive"): non-finite values,
/// non-positive sizes, a scratch with fewer than 2 points. Thread-safe.
Result<void> validatePartDefects(const PartDefects& defects);

/// JSON text: {"format": "specscan-defects", "version": 1, "units": "m", "defects": [ {"type": "scratch",
/// "points": [[x,y,z],...], "width": w, "depth": d}, {"type": "dent", "centre": [x,y,z], "radius": r,
/// "depth": d}, {"type": "dust", "centre": [x,y,z], "radius": r} ]}. Doubles written with round-trip
/// precision.
std::string partDefectsToJson(const PartDefects& defects);
/// Parses and validates. kCorruptData for malformed JSON, a wrong "format", missing or mistyped fields (the
/// message names the field, e.g. "defects[1].centre: expected an array of 3 numbers"); kUnsupportedFormat for
/// a version other than 1; kInvalidArgument for values out of range.
Result<PartDefects> partDefectsFromJson(const std::string& text);

/// File versions of the above; kNotFound / kUnreadable / kIoError for file problems (context names the path).
Result<PartDefects> loadPartDefects(const std::string& path);
Result<void> savePartDefects(const PartDefects& defects, const std::string& path);

/// How many of each defect generateRandomDefects() places.
struct DefectCounts {
  int scratches = 3;
  int dents = 2;
  int dust = 10;
};

/// Closed ranges [min, max] (m) the generator draws sizes from uniformly. Defaults: scratches 2-10 mm long,
/// 30-150 um wide, 2-20 um deep; dents of 0.5-2 mm radius and 5-50 um depth; dust of 4-12 um radius (a few
/// pixels at the paper's 6.9 um footprint, below a 30 px area threshold).
struct DefectSizeRanges {
  double scratchLengthMin = 2e-3, scratchLengthMax = 10e-3;
  double scratchWidthMin = 30e-6, scratchWidthMax = 150e-6;
  double scratchDepthMin = 2e-6, scratchDepthMax = 20e-6;
  double dentRadiusMin = 0.5e-3, dentRadiusMax = 2e-3;
  double dentDepthMin = 5e-6, dentDepthMax = 50e-6;
  double dustRadiusMin = 4e-6, dustRadiusMax = 12e-6;
  /// Polyline step of a scratch (m): each step goes along the tangent and is re-projected onto the mesh.
  double scratchStep = 0.5e-3;
  /// Largest turn (rad) of a scratch's direction per step (scratches are gently curved).
  double scratchMaxTurnRad = 0.1;
};

/// Places defects on the surface of `mesh` (part frame): centres and scratch starts from core::sampleSurface
/// (area-uniform), scratches grown step by step along a tangent direction and re-projected onto the mesh by
/// ray casting along the local normal (every stored point lies on a triangle, to double precision). A scratch
/// that runs off the surface (no re-projection found) ends there; one shorter than 2 points is redrawn.
/// Order: scratches, then dents, then dust. Same mesh, counts, ranges and seed -> identical result on every
/// machine. kInvalidArgument for negative counts or bad ranges (min > max, non-positive), kEmpty for an empty
/// mesh, kInternal when the ray caster cannot be built. Thread-safe.
Result<PartDefects> generateRandomDefects(const Mesh& mesh, const DefectCounts& counts,
                                          const DefectSizeRanges& ranges, uint64_t seed);

}  // namespace specscan::core
