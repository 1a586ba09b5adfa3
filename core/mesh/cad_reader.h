// STEP and IGES (B-rep CAD) import through Open CASCADE, tessellated to a triangle mesh.
#pragma once

#include <string>
#include <vector>

#include "core/common/job_context.h"
#include "core/common/result.h"
#include "core/mesh/mesh.h"

namespace specscan::core {

struct CadTessellation {
  double chordalToleranceMm = 0.05;   ///< max surface-to-triangle distance (> 0)
  double angularToleranceDeg = 15.0;  ///< max normal change between neighbouring triangles (> 0, < 90)
};

/// True for .step, .stp, .iges, .igs (case-insensitive).
bool isCadExtension(const std::string& lowerExtension);

/// Reads a STEP (.step/.stp) or IGES (.iges/.igs) file, heals it lightly, tessellates every face with the
/// given tolerances and returns one mesh in METRES (STEP/IGES declare their unit; Open CASCADE converts it).
/// Vertices on edges shared by two faces are joined, so a closed solid gives a watertight mesh; reversed
/// faces are flipped so normals point out of solids. Notes for the user (free faces, failed faces) go to
/// `warnings`. Errors: kCorruptData (unparsable file, no shapes), kEmpty (no faces / nothing tessellated),
/// kInvalidArgument (bad tolerances), kCancelled. Never throws (Open CASCADE exceptions are caught).
/// Thread-safe for different files.
Result<Mesh> readCadFile(const std::string& path, const CadTessellation& tessellation, JobContext* job,
                         std::vector<std::string>* warnings);

}  // namespace specscan::core
