// Mesh formats read through assimp: STL, OBJ, PLY, OFF, glTF/GLB, COLLADA, 3MF.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"

namespace specscan::core {

struct AssimpMesh {
  Mesh mesh;                            ///< in the file's units, node transforms applied, SpecScan's +Z up
  std::optional<double> metresPerUnit;  ///< set when the format fixes or declares the unit (glTF, COLLADA)
  std::vector<std::string> notes;       ///< e.g. "glTF is +Y up: rotated to +Z up"
};

/// Reads every triangle of every mesh in the file (points and lines are ignored), applying the node
/// hierarchy. Y-up formats (glTF by specification, COLLADA as assimp normalises it) are rotated to SpecScan's
/// Z-up. kCorruptData with assimp's reason when it cannot parse the file, kEmpty when it holds no triangles,
/// kLimitExceeded above maxTriangles, kCancelled when `job` is cancelled. Never throws.
Result<AssimpMesh> readWithAssimp(const std::string& path, const std::string& lowerExt, size_t maxTriangles,
                                  JobContext* job);

/// Extensions readWithAssimp is used for.
const std::vector<std::string>& assimpExtensions();

}  // namespace specscan::core
