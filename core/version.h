// Build identity of this SpecScan binary.
#pragma once

namespace specscan::core {

const char* versionString();     ///< "0.1.0"
const char* buildDescription();  ///< version, git commit and compiler, one line
/// Versions of the third-party libraries linked into core, one "name version" per line.
const char* coreLibraryVersions();

}  // namespace specscan::core
