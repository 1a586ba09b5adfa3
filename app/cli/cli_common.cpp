#include "app/cli/cli_common.h"

#include <QJsonDocument>
#include <cstdio>

namespace specscan::app {

void printJsonLine(const QJsonObject& object) {
  std::printf("%s\n", QJsonDocument(object).toJson(QJsonDocument::Compact).constData());
  std::fflush(stdout);
}

double secondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

int reportError(const core::Error& error) {
  std::fprintf(stderr, "specscan-cli: error: %s\n", error.toString().c_str());
  return kExitError;
}

int reportUsageError(const QString& message) {
  std::fprintf(stderr, "specscan-cli: error: %s\n", message.toLocal8Bit().constData());
  return kExitError;
}

void addMeshLoadOptions(QCommandLineParser& parser) {
  parser.addOption({"units",
                    "Unit of the file's numbers: mm, m or in (default: the format's convention; mm for "
                    "STL/OBJ/PLY/OFF).",
                    "unit"});
  parser.addOption({"max-triangles", "Refuse meshes with more triangles (default 5000000).", "count"});
  parser.addOption(
      {"chordal-tolerance", "STEP/IGES tessellation: max surface deviation in mm (default 0.05).", "mm"});
  parser.addOption({"angular-tolerance",
                    "STEP/IGES tessellation: max angle between triangles in degrees (default 15).", "deg"});
}

core::Result<core::MeshLoadOptions> meshLoadOptions(const QCommandLineParser& parser) {
  core::MeshLoadOptions options;
  if (parser.isSet("units")) {
    const auto unit = core::parseLengthUnit(parser.value("units").toStdString());
    if (!unit)
      return core::Error(core::ErrorCode::kInvalidArgument,
                         "--units must be mm, m or in, not '" + parser.value("units").toStdString() + "'");
    options.units = *unit;
  }
  if (parser.isSet("max-triangles")) {
    bool ok = false;
    const qulonglong n = parser.value("max-triangles").toULongLong(&ok);
    if (!ok || n == 0)
      return core::Error(core::ErrorCode::kInvalidArgument,
                         "--max-triangles must be a positive whole number");
    options.maxTriangles = static_cast<size_t>(n);
  }
  if (parser.isSet("chordal-tolerance")) {
    bool ok = false;
    const double v = parser.value("chordal-tolerance").toDouble(&ok);
    if (!ok || !(v > 0.0))
      return core::Error(core::ErrorCode::kInvalidArgument,
                         "--chordal-tolerance must be a positive number of mm");
    options.chordalToleranceMm = v;
  }
  if (parser.isSet("angular-tolerance")) {
    bool ok = false;
    const double v = parser.value("angular-tolerance").toDouble(&ok);
    if (!ok || !(v > 0.0) || v >= 90.0)
      return core::Error(core::ErrorCode::kInvalidArgument,
                         "--angular-tolerance must be between 0 and 90 degrees");
    options.angularToleranceDeg = v;
  }
  return options;
}

}  // namespace specscan::app
