#include "core/common/paths.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace specscan::core {
namespace fs = std::filesystem;

std::vector<std::string> dataDirectoryCandidates() {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("SPECSCAN_DATA_DIR"); env && *env) dirs.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / "share" / "specscan").string());
  dirs.emplace_back(SPECSCAN_INSTALL_DATA_DIR);
  dirs.emplace_back(SPECSCAN_SOURCE_DATA_DIR);
  return dirs;
}

Result<std::string> findDataFile(const std::string& relative) {
  std::string searched;
  for (const auto& dir : dataDirectoryCandidates()) {
    std::error_code ec;
    const fs::path candidate = fs::path(dir) / relative;
    if (fs::is_regular_file(candidate, ec)) return candidate.string();
    if (!searched.empty()) searched += ", ";
    searched += dir;
  }
  return Error(ErrorCode::kNotFound, "data file '" + relative + "' not found in " + searched +
                                         " (set SPECSCAN_DATA_DIR to the folder holding SpecScan's data)");
}

std::string lowerExtension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  if (!ext.empty() && ext.front() == '.') ext.erase(0, 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace specscan::core
