// Where SpecScan finds the data it ships (the YCB demo part, ...).
#pragma once

#include <string>
#include <vector>

#include "core/common/result.h"

namespace specscan::core {

/// Candidate data directories in search order: $SPECSCAN_DATA_DIR, <executable dir>/../share/specscan,
/// the install prefix's share/specscan, the source tree's resources/data. Thread-safe.
std::vector<std::string> dataDirectoryCandidates();

/// Absolute path of `relative` in the first data directory that has it; kNotFound listing where it looked.
Result<std::string> findDataFile(const std::string& relative);

/// Lower-case extension without the dot ("stl"), or "" when there is none.
std::string lowerExtension(const std::string& path);

}  // namespace specscan::core
