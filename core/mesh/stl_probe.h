// Cheap checks on an STL file before a full parse: ASCII or binary, declared size, truncation, garbage.
#pragma once

#include <cstdint>
#include <string>

#include "core/common/result.h"

namespace specscan::core {

struct StlProbe {
  bool binary = false;
  uint64_t declaredTriangles = 0;  ///< binary: the header's count; ASCII: "facet" keywords counted
};

/// Reads the header (binary) or scans the text (ASCII) of an STL file.
/// kCorruptData for a binary file whose size does not match its triangle count (truncated or garbage, with
/// the numbers in the message), kEmpty for zero triangles, kLimitExceeded above maxTriangles.
Result<StlProbe> probeStl(const std::string& path, uint64_t fileSize, uint64_t maxTriangles);

}  // namespace specscan::core
