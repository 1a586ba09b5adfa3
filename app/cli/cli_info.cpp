#include "app/cli/cli_info.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <cstdio>

#include "app/cli/cli_common.h"
#include "core/mesh/mesh_loader.h"
#include "core/mesh/mesh_stats.h"

namespace specscan::app {
namespace {

QJsonArray toJson(const Eigen::Vector3d& v) {
  return QJsonArray{v.x(), v.y(), v.z()};
}

QJsonObject infoJson(const core::LoadedMesh& loaded, const core::MeshStats& s) {
  QJsonObject o;
  o["source"] = QString::fromStdString(loaded.report.source);
  o["format"] = QString::fromStdString(loaded.report.format);
  o["units"] = core::lengthUnitName(loaded.report.units);
  o["units_from_file"] = loaded.report.unitsFromFile;
  o["vertices"] = static_cast<double>(s.vertices);
  o["triangles"] = static_cast<double>(s.triangles);
  o["area_m2"] = s.areaM2;
  o["volume_m3"] = s.volumeM3;
  o["bbox_min_m"] = toJson(s.bounds.min());
  o["bbox_max_m"] = toJson(s.bounds.max());
  o["size_mm"] = toJson(s.bounds.sizes() * 1000.0);
  o["watertight"] = s.watertight;
  o["boundary_edges"] = static_cast<double>(s.boundaryEdges);
  o["non_manifold_edges"] = static_cast<double>(s.nonManifoldEdges);
  o["inconsistent_edges"] = static_cast<double>(s.inconsistentEdges);
  o["degenerate_dropped"] = static_cast<double>(loaded.report.droppedDegenerate);
  o["degenerate_remaining"] = static_cast<double>(s.degenerateTriangles);
  o["merged_vertices"] = static_cast<double>(loaded.report.mergedVertices);
  QJsonArray warnings;
  for (const auto& w : loaded.report.warnings) warnings.append(QString::fromStdString(w));
  o["warnings"] = warnings;
  return o;
}

void printText(const core::LoadedMesh& loaded, const core::MeshStats& s) {
  const QLocale c = QLocale::c();
  auto count = [&](size_t n) { return QLocale(QLocale::English).toString(static_cast<qulonglong>(n)); };
  const Eigen::Vector3d mm = s.bounds.sizes() * 1000.0;
  QString out;
  out += QString("%1\n").arg(QString::fromStdString(loaded.report.source));
  out += QString("  format         %1\n").arg(QString::fromStdString(loaded.report.format));
  out += QString("  units          %1 (%2)\n")
             .arg(core::lengthUnitName(loaded.report.units))
             .arg(loaded.report.unitsFromFile ? "declared by the source" : "assumed or given");
  out += QString("  vertices       %1\n").arg(count(s.vertices));
  out += QString("  triangles      %1\n").arg(count(s.triangles));
  out += QString("  bounding box   %1 x %2 x %3 mm\n")
             .arg(c.toString(mm.x(), 'f', 1), c.toString(mm.y(), 'f', 1), c.toString(mm.z(), 'f', 1));
  out += QString("    from         (%1, %2, %3) mm\n")
             .arg(c.toString(s.bounds.min().x() * 1e3, 'f', 2), c.toString(s.bounds.min().y() * 1e3, 'f', 2),
                  c.toString(s.bounds.min().z() * 1e3, 'f', 2));
  out += QString("    to           (%1, %2, %3) mm\n")
             .arg(c.toString(s.bounds.max().x() * 1e3, 'f', 2), c.toString(s.bounds.max().y() * 1e3, 'f', 2),
                  c.toString(s.bounds.max().z() * 1e3, 'f', 2));
  out += QString("  area           %1 mm^2\n").arg(c.toString(s.areaM2 * 1e6, 'f', 1));
  out += QString("  volume         %1 cm^3%2\n")
             .arg(c.toString(s.volumeM3 * 1e6, 'f', 2))
             .arg(s.watertight ? "" : " (not meaningful: the mesh is not closed)");
  out += QString("  watertight     %1\n").arg(s.watertight ? "yes" : "no");
  out += QString("  open boundary  %1 edges\n").arg(count(s.boundaryEdges));
  out += QString("  non-manifold   %1 edges\n").arg(count(s.nonManifoldEdges));
  out += QString("  misoriented    %1 edges\n").arg(count(s.inconsistentEdges));
  out += QString("  degenerate     %1 dropped, %2 remaining\n")
             .arg(count(loaded.report.droppedDegenerate), count(s.degenerateTriangles));
  for (const auto& w : loaded.report.warnings) out += QString("  note: %1\n").arg(QString::fromStdString(w));
  std::fputs(out.toLocal8Bit().constData(), stdout);
}

}  // namespace

int runInfo(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription("Print a mesh's size, topology and import report.");
  parser.addHelpOption();
  parser.addPositionalArgument("mesh", "Mesh or CAD file, or demo:mirror|mouse|bottle|ycb-bottle.");
  addMeshLoadOptions(parser);
  parser.addOption({"json", "Print one JSON object instead of text."});
  if (!parser.parse(QStringList{"specscan-cli info"} + arguments))
    return reportUsageError(parser.errorText());
  if (parser.isSet("help")) {
    std::fputs(parser.helpText().toLocal8Bit().constData(), stdout);
    return kExitOk;
  }
  const QStringList positional = parser.positionalArguments();
  if (positional.size() != 1) return reportUsageError("info takes exactly one MESH argument (see --help)");
  auto options = meshLoadOptions(parser);
  if (!options) return reportError(options.error());

  auto loaded = core::loadMesh(positional.front().toStdString(), *options);
  if (!loaded) return reportError(loaded.error());
  const core::MeshStats stats = core::computeMeshStats(loaded->mesh);
  if (parser.isSet("json")) {
    std::printf("%s\n", QJsonDocument(infoJson(*loaded, stats)).toJson(QJsonDocument::Compact).constData());
  } else {
    printText(*loaded, stats);
  }
  return kExitOk;
}

}  // namespace specscan::app
