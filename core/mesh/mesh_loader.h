// Loading a part's mesh from a CAD or mesh file, or from a built-in demo part, with validation.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"

namespace specscan::core {

/// Length unit of the numbers in a mesh file. Internally everything is metres.
enum class LengthUnit { kMillimetre, kMetre, kInch };

/// "mm" / "m" / "in" (also "millimetre", "metre", "meter", "inch"); nullopt for anything else.
std::optional<LengthUnit> parseLengthUnit(std::string_view text);
const char* lengthUnitName(LengthUnit unit);  ///< "mm", "m", "in"
double metresPerUnit(LengthUnit unit);

struct MeshLoadOptions {
  /// Unit of the file's numbers. Unset: the format's convention (glTF: m; STEP/IGES: declared in the file;
  /// 3MF: its unit attribute, default mm; STL, OBJ, PLY, OFF: mm; COLLADA: its <unit> element).
  std::optional<LengthUnit> units;
  /// Files with more triangles than this are refused before they exhaust memory.
  size_t maxTriangles = 5'000'000;
  /// STEP/IGES tessellation: maximum distance between the surface and its triangles, in mm.
  double chordalToleranceMm = 0.05;
  /// STEP/IGES tessellation: maximum angle between adjacent triangle normals on a face, in degrees.
  double angularToleranceDeg = 15.0;
  /// Demo parts: mesh resolution (segments around); 0 = the part's default.
  int demoResolution = 0;
};

/// What the import did, for the user to check (a wrong unit shows as an absurd bounding box).
struct MeshImportReport {
  std::string source;  ///< path or demo name as given
  std::string format;  ///< "STL (binary)", "OBJ", "STEP", "demo", ...
  LengthUnit units = LengthUnit::kMillimetre;
  bool unitsFromFile = false;         ///< the file declared its unit (glTF, STEP, IGES, COLLADA, 3MF)
  size_t inputTriangles = 0;          ///< triangles after triangulation, before cleaning
  size_t droppedDegenerate = 0;       ///< zero-area or repeated-index triangles removed
  size_t mergedVertices = 0;          ///< duplicate vertices joined
  std::vector<std::string> warnings;  ///< things the user should know (units guessed, open boundaries, ...)
};

struct LoadedMesh {
  Mesh mesh;
  MeshImportReport report;
};

/// Loads `source`: a file path (STL ASCII/binary, OBJ, PLY, OFF, glTF/GLB, COLLADA .dae, 3MF, STEP/.stp,
/// IGES/.igs) or a demo name (`demo:mirror`, `demo:mouse`, `demo:bottle`, `demo:ycb-bottle`, optionally
/// `demo:mirror?res=N`). Triangulates, joins identical vertices, drops degenerate triangles (counted), scales
/// to metres and computes normals. Fails with a clear Error (never crashes) for a
/// missing/unreadable/empty/truncated/garbage file, an unknown format, no triangles, NaN/Inf coordinates,
/// only degenerate triangles, or more than options.maxTriangles. Checks `job` for cancellation between
/// stages. Thread-safe (no shared state).
Result<LoadedMesh> loadMesh(const std::string& source, const MeshLoadOptions& options = {},
                            JobContext* job = nullptr);

/// File name extensions loadMesh accepts, lower case without dot.
std::vector<std::string> supportedMeshExtensions();

}  // namespace specscan::core
