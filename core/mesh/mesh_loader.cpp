#include "core/mesh/mesh_loader.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "core/common/log.h"
#include "core/common/paths.h"
#include "core/mesh/assimp_reader.h"
#include "core/mesh/cad_reader.h"
#include "core/mesh/demo_parts.h"
#include "core/mesh/mesh_cleaner.h"
#include "core/mesh/mesh_stats.h"
#include "core/mesh/stl_probe.h"

namespace specscan::core {
namespace fs = std::filesystem;
namespace {

// The YCB mustard bottle ships with the product (CC BY 4.0, licence beside it).
constexpr const char* kYcbBottlePath = "parts/ycb_mustard_bottle/006_mustard_bottle_textured.obj";

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
  return s;
}

std::string formatName(const std::string& ext, bool stlBinary) {
  if (ext == "stl") return stlBinary ? "STL (binary)" : "STL (ASCII)";
  if (ext == "obj") return "OBJ";
  if (ext == "ply") return "PLY";
  if (ext == "off") return "OFF";
  if (ext == "gltf") return "glTF";
  if (ext == "glb") return "glTF (binary)";
  if (ext == "dae") return "COLLADA";
  if (ext == "3mf") return "3MF";
  if (ext == "step" || ext == "stp") return "STEP";
  if (ext == "iges" || ext == "igs") return "IGES";
  return ext;
}

std::string formatMm(double metres) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.1f", metres * 1000.0);
  return buf;
}

// Applies units, validates and cleans: the common tail of every source.
Result<LoadedMesh> finish(Mesh mesh, MeshImportReport report, const MeshLoadOptions& options,
                          JobContext* job) {
  report.inputTriangles = mesh.triangles.size();
  if (mesh.triangles.size() > options.maxTriangles)
    return Error(ErrorCode::kLimitExceeded, "the mesh has " + std::to_string(mesh.triangles.size()) +
                                                " triangles, above the configured limit of " +
                                                std::to_string(options.maxTriangles));
  const double scale = metresPerUnit(report.units);
  if (scale != 1.0) {
    for (auto& v : mesh.vertices) v *= scale;
  }
  if (job && job->cancelled()) return JobContext::cancelledError("cleaning mesh");
  if (job) job->progress(0.92, "cleaning mesh");
  auto cleaned = validateAndClean(mesh);
  if (!cleaned) return Error(cleaned.error()).withContext("validating the mesh");
  report.droppedDegenerate = cleaned->droppedDegenerate;
  report.mergedVertices = cleaned->mergedVertices;
  if (report.droppedDegenerate > 0)
    report.warnings.push_back(std::to_string(report.droppedDegenerate) + " degenerate triangles dropped");

  const MeshStats stats = computeMeshStats(mesh);
  if (stats.boundaryEdges > 0)
    report.warnings.push_back("the mesh is open: " + std::to_string(stats.boundaryEdges) + " boundary edges");
  if (stats.nonManifoldEdges > 0)
    report.warnings.push_back(std::to_string(stats.nonManifoldEdges) + " non-manifold edges");
  if (stats.inconsistentEdges > 0)
    report.warnings.push_back(std::to_string(stats.inconsistentEdges) +
                              " edges with inconsistently oriented neighbours");
  const Eigen::Vector3d size = stats.bounds.sizes();
  const double largest = size.maxCoeff();
  const std::string sizeText =
      formatMm(size.x()) + " x " + formatMm(size.y()) + " x " + formatMm(size.z()) + " mm";
  if (!report.unitsFromFile && largest < 0.01)
    report.warnings.push_back("the part is only " + sizeText + " assuming " + lengthUnitName(report.units) +
                              ": if the file is in metres, load it with units m");
  if (!report.unitsFromFile && largest > 5.0)
    report.warnings.push_back("the part is " + sizeText + " assuming " + lengthUnitName(report.units) +
                              ": check the file's unit");
  if (job) job->progress(1.0, "mesh loaded");
  return LoadedMesh{std::move(mesh), std::move(report)};
}

Result<LoadedMesh> loadDemo(const std::string& source, const MeshLoadOptions& options, JobContext* job) {
  std::string spec = source.substr(5);
  int resolution = options.demoResolution;
  if (const auto q = spec.find('?'); q != std::string::npos) {
    const std::string query = spec.substr(q + 1);
    spec = spec.substr(0, q);
    if (query.rfind("res=", 0) != 0)
      return Error(ErrorCode::kInvalidArgument, "unknown demo option '" + query + "' (use ?res=N)");
    try {
      size_t used = 0;
      resolution = std::stoi(query.substr(4), &used);
      if (used != query.size() - 4) throw std::invalid_argument(query);
    } catch (const std::exception&) {
      return Error(ErrorCode::kInvalidArgument, "demo resolution '" + query.substr(4) + "' is not a number");
    }
  }
  spec = lower(spec);
  if (spec == "ycb-bottle") {
    auto path = findDataFile(kYcbBottlePath);
    if (!path) return Error(path.error()).withContext("loading demo:ycb-bottle");
    MeshLoadOptions fileOptions = options;
    fileOptions.units = LengthUnit::kMetre;  // YCB models are in metres
    auto loaded = loadMesh(*path, fileOptions, job);
    if (!loaded) return std::move(loaded).withContext("loading demo:ycb-bottle");
    loaded->mesh.name = "demo:ycb-bottle";
    loaded->report.source = source;
    loaded->report.format = "demo (YCB mustard bottle, OBJ)";
    loaded->report.unitsFromFile = true;
    return loaded;
  }
  auto mesh = makeGeneratedDemoPart(spec, resolution);
  if (!mesh) return Error(mesh.error()).withContext("building " + source);
  MeshImportReport report;
  report.source = source;
  report.format = "demo";
  report.units = LengthUnit::kMetre;
  report.unitsFromFile = true;
  return finish(std::move(*mesh), std::move(report), options, job);
}

Result<LoadedMesh> loadFile(const std::string& path, const MeshLoadOptions& options, JobContext* job) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (ec || !fs::exists(status)) return Error(ErrorCode::kNotFound, "file not found");
  if (fs::is_directory(status)) return Error(ErrorCode::kUnreadable, "is a folder, not a mesh file");
  if (!fs::is_regular_file(status)) return Error(ErrorCode::kUnreadable, "is not a regular file");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) return Error(ErrorCode::kUnreadable, "cannot be opened for reading (check its permissions)");
  }
  const uint64_t size = fs::file_size(path, ec);
  if (ec) return Error(ErrorCode::kUnreadable, "cannot read the file size: " + ec.message());

  const std::string ext = lowerExtension(path);
  const auto exts = supportedMeshExtensions();
  if (std::find(exts.begin(), exts.end(), ext) == exts.end()) {
    std::string list;
    for (const auto& e : exts) list += (list.empty() ? "" : ", ") + e;
    return Error(ErrorCode::kUnsupportedFormat,
                 "unknown mesh format '" + (ext.empty() ? std::string("(no extension)") : "." + ext) +
                     "'; SpecScan reads " + list);
  }
  if (size == 0) return Error(ErrorCode::kEmpty, "the file is empty (0 bytes)");

  MeshImportReport report;
  report.source = path;
  if (isCadExtension(ext)) {
    report.format = formatName(ext, false);
    std::vector<std::string> warnings;
    auto mesh = readCadFile(path, CadTessellation{options.chordalToleranceMm, options.angularToleranceDeg},
                            job, &warnings);
    if (!mesh) return Error(mesh.error()).withContext("reading " + report.format);
    report.warnings = std::move(warnings);
    report.units = LengthUnit::kMetre;  // the reader converts the file's declared unit
    report.unitsFromFile = true;
    if (options.units)
      report.warnings.push_back(report.format + " declares its own unit: the given unit is ignored");
    return finish(std::move(*mesh), std::move(report), options, job);
  }

  bool stlBinary = false;
  if (ext == "stl") {
    auto probe = probeStl(path, size, options.maxTriangles);
    if (!probe) return Error(probe.error()).withContext("checking STL");
    stlBinary = probe->binary;
  }
  report.format = formatName(ext, stlBinary);
  auto read = readWithAssimp(path, ext, options.maxTriangles, job);
  if (!read) return Error(read.error()).withContext("reading " + report.format);
  report.warnings = read->notes;
  if (options.units) {
    report.units = *options.units;
    if (read->metresPerUnit) {
      // The file fixes its unit; an explicit unit still wins, and the user is told so.
      report.warnings.push_back(report.format + " declares metres; using the given unit " +
                                lengthUnitName(*options.units) + " instead");
    }
  } else if (read->metresPerUnit) {
    report.units = LengthUnit::kMetre;
    report.unitsFromFile = true;
  } else {
    report.units = LengthUnit::kMillimetre;
    report.warnings.push_back(report.format + " carries no unit: millimetres assumed");
  }
  return finish(std::move(read->mesh), std::move(report), options, job);
}

}  // namespace

std::optional<LengthUnit> parseLengthUnit(std::string_view text) {
  std::string t = lower(std::string(text));
  if (t == "mm" || t == "millimetre" || t == "millimeter" || t == "millimetres" || t == "millimeters")
    return LengthUnit::kMillimetre;
  if (t == "m" || t == "metre" || t == "meter" || t == "metres" || t == "meters") return LengthUnit::kMetre;
  if (t == "in" || t == "inch" || t == "inches") return LengthUnit::kInch;
  return std::nullopt;
}

const char* lengthUnitName(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMillimetre:
      return "mm";
    case LengthUnit::kMetre:
      return "m";
    case LengthUnit::kInch:
      return "in";
  }
  return "mm";
}

double metresPerUnit(LengthUnit unit) {
  switch (unit) {
    case LengthUnit::kMillimetre:
      return 1e-3;
    case LengthUnit::kMetre:
      return 1.0;
    case LengthUnit::kInch:
      return 0.0254;
  }
  return 1e-3;
}

std::vector<std::string> supportedMeshExtensions() {
  std::vector<std::string> exts = assimpExtensions();
  for (const char* e : {"step", "stp", "iges", "igs"}) exts.emplace_back(e);
  return exts;
}

Result<LoadedMesh> loadMesh(const std::string& source, const MeshLoadOptions& options, JobContext* job) {
  if (options.maxTriangles == 0)
    return Error(ErrorCode::kInvalidArgument, "the triangle limit must be positive");
  if (job && job->cancelled()) return JobContext::cancelledError("loading " + source);
  auto result = isDemoSource(source) ? loadDemo(source, options, job) : loadFile(source, options, job);
  if (!result) return std::move(result).withContext("loading " + source);
  if (result->mesh.name.empty())
    result->mesh.name = isDemoSource(source) ? source : fs::path(source).filename().string();
  logInfo("loaded " + source + ": " + std::to_string(result->mesh.triangleCount()) + " triangles (" +
          result->report.format + ")");
  return result;
}

}  // namespace specscan::core
