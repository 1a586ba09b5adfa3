// Validation and repair of imported triangles: non-finite coordinates, duplicate vertices, degenerate faces.
#pragma once

#include <cstddef>

#include "core/common/result.h"
#include "core/mesh/mesh.h"

namespace specscan::core {

struct CleanReport {
  size_t droppedDegenerate = 0;  ///< triangles with a repeated vertex or (numerically) zero area
  size_t mergedVertices = 0;     ///< vertices at exactly the same position as an earlier one
  size_t removedUnused = 0;      ///< vertices no triangle uses
};

/// Checks every coordinate is finite and every index in range, joins vertices at identical positions, drops
/// degenerate triangles, removes unused vertices and recomputes normals. In place.
/// kCorruptData for NaN/Inf coordinates or bad indices (naming the first one), kEmpty when no triangle is
/// left (saying how many degenerate ones were dropped). O(n) expected. Thread-safe for different meshes.
Result<CleanReport> validateAndClean(Mesh& mesh);

}  // namespace specscan::core
