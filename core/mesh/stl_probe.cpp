#include "core/mesh/stl_probe.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <fstream>
#include <vector>

namespace specscan::core {
namespace {

constexpr uint64_t kBinaryHeaderBytes = 84;
constexpr uint64_t kBinaryTriangleBytes = 50;

// An ASCII STL starts with "solid" and consists of printable text; binary files may also start with
// "solid" in their 80-byte header (several CAD exporters do this), so text-ness is checked too.
bool looksLikeAsciiStl(const std::vector<char>& head) {
  size_t i = 0;
  while (i < head.size() && std::isspace(static_cast<unsigned char>(head[i]))) ++i;
  if (head.size() - i < 5 || std::strncmp(head.data() + i, "solid", 5) != 0) return false;
  return std::all_of(head.begin(), head.end(), [](char c) {
    const auto u = static_cast<unsigned char>(c);
    return u == '\n' || u == '\r' || u == '\t' || (u >= 32 && u < 127);
  });
}

}  // namespace

Result<StlProbe> probeStl(const std::string& path, uint64_t fileSize, uint64_t maxTriangles) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error(ErrorCode::kUnreadable, "cannot open '" + path + "' for reading");
  std::vector<char> head(static_cast<size_t>(std::min<uint64_t>(fileSize, 512)));
  in.read(head.data(), static_cast<std::streamsize>(head.size()));

  StlProbe probe;
  if (looksLikeAsciiStl(head)) {
    // Count facets by streaming the words: cheap, and lets us refuse oversized files before parsing.
    in.clear();
    in.seekg(0);
    std::string word;
    uint64_t facets = 0;
    bool endsolid = false;
    while (in >> word) {
      if (word == "facet")
        ++facets;
      else if (word.rfind("endsolid", 0) == 0)
        endsolid = true;
      if (facets > maxTriangles) break;
    }
    probe.binary = false;
    probe.declaredTriangles = facets;
    if (facets > maxTriangles)
      return Error(ErrorCode::kLimitExceeded, "ASCII STL has more than " + std::to_string(maxTriangles) +
                                                  " triangles (the configured limit)");
    if (facets == 0) return Error(ErrorCode::kEmpty, "ASCII STL contains no facets (zero triangles)");
    if (!endsolid)
      return Error(ErrorCode::kCorruptData, "ASCII STL ends without 'endsolid' after " +
                                                std::to_string(facets) + " facets: truncated");
    return probe;
  }

  if (fileSize < kBinaryHeaderBytes)
    return Error(ErrorCode::kCorruptData, "file is " + std::to_string(fileSize) +
                                              " bytes: too short for a binary STL (84-byte header) and not "
                                              "ASCII STL text");
  uint32_t count = 0;
  std::memcpy(&count, head.data() + 80, sizeof(count));  // little-endian on every platform we build for
  probe.binary = true;
  probe.declaredTriangles = count;
  const uint64_t expected = kBinaryHeaderBytes + kBinaryTriangleBytes * static_cast<uint64_t>(count);
  if (count == 0) return Error(ErrorCode::kEmpty, "binary STL declares zero triangles");
  if (fileSize < expected)
    return Error(ErrorCode::kCorruptData, "binary STL is truncated or not an STL: header declares " +
                                              std::to_string(count) + " triangles (" +
                                              std::to_string(expected) + " bytes) but the file has " +
                                              std::to_string(fileSize) + " bytes");
  if (fileSize > expected + 4096)
    return Error(ErrorCode::kCorruptData, "not a valid STL: binary header declares " + std::to_string(count) +
                                              " triangles (" + std::to_string(expected) +
                                              " bytes) but the file has " + std::to_string(fileSize) +
                                              " bytes, and it is not ASCII STL text");
  if (count > maxTriangles)
    return Error(ErrorCode::kLimitExceeded, "binary STL has " + std::to_string(count) +
                                                " triangles, above the configured limit of " +
                                                std::to_string(maxTriangles));
  return probe;
}

}  // namespace specscan::core
