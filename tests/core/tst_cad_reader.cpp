// Tests for readCadFile: STEP and IGES fixtures are generated with Open CASCADE itself, read back and
// checked against the analytic solids (extent, watertightness, orientation, volume, chordal accuracy).
#include <QTemporaryDir>
#include <QtTest>

#include <BRepBuilderAPI_MakeEdge.hxx>
#include <BRepBuilderAPI_MakeVertex.hxx>
#include <BRepPrimAPI_MakeBox.hxx>
#include <BRepPrimAPI_MakeCylinder.hxx>
#include <BRepPrimAPI_MakeSphere.hxx>
#include <IFSelect_ReturnStatus.hxx>
#include <IGESControl_Controller.hxx>
#include <IGESControl_Writer.hxx>
#include <Interface_Static.hxx>
#include <STEPControl_Writer.hxx>
#include <TopExp_Explorer.hxx>
#include <TopLoc_Location.hxx>
#include <TopoDS.hxx>
#include <TopoDS_Shape.hxx>
#include <gp_Pnt.hxx>
#include <gp_Trsf.hxx>
#include <gp_Vec.hxx>

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/mesh/cad_reader.h"

using specscan::core::CadTessellation;
using specscan::core::ErrorCode;
using specscan::core::JobContext;
using specscan::core::Mesh;
using specscan::core::readCadFile;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Analytic parts, in mm as written to the files.
constexpr double kBoxX = 100.0, kBoxY = 50.0, kBoxZ = 20.0;
constexpr double kCylR = 30.0, kCylH = 80.0;
constexpr double kSphereR = 25.0;

enum class Part { kBox, kCylinder, kSphere };

TopoDS_Shape makePart(Part part) {
  switch (part) {
    case Part::kBox:
      return BRepPrimAPI_MakeBox(kBoxX, kBoxY, kBoxZ).Shape();
    case Part::kCylinder:
      return BRepPrimAPI_MakeCylinder(kCylR, kCylH).Shape();
    case Part::kSphere:
      return BRepPrimAPI_MakeSphere(kSphereR).Shape();
  }
  return {};
}

bool writeStep(const TopoDS_Shape& shape, const QString& path) {
  STEPControl_Writer writer;
  if (writer.Transfer(shape, STEPControl_AsIs) != IFSelect_RetDone) return false;
  return writer.Write(path.toLocal8Bit().constData()) == IFSelect_RetDone;
}

// Default IGES brep mode ("Faces"): trimmed surfaces without shared topology, as most CAD systems export.
bool writeIges(const TopoDS_Shape& shape, const QString& path) {
  IGESControl_Controller::Init();
  IGESControl_Writer writer("MM", 0);
  if (!writer.AddShape(shape)) return false;
  writer.ComputeModel();
  return writer.Write(path.toLocal8Bit().constData());
}

double signedVolume(const Mesh& mesh) {
  double sum = 0.0;
  for (const auto& t : mesh.triangles)
    sum += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]]));
  return sum / 6.0;
}

/// Every undirected edge is used by exactly two triangles, once in each direction (closed and consistently
/// oriented). Returns the number of edges breaking that.
int badEdges(const Mesh& mesh) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++directed[{t[k], t[(k + 1) % 3]}];
  int bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto it = directed.find({edge.second, edge.first});
    if (count != 1 || it == directed.end() || it->second != 1) ++bad;
  }
  return bad;
}

double analyticVolumeM3(Part part) {
  switch (part) {
    case Part::kBox:
      return kBoxX * kBoxY * kBoxZ * 1e-9;
    case Part::kCylinder:
      return kPi * kCylR * kCylR * kCylH * 1e-9;
    case Part::kSphere:
      return 4.0 / 3.0 * kPi * std::pow(kSphereR, 3) * 1e-9;
  }
  return 0.0;
}

/// Area of the curved faces in m^2. An inscribed tessellation loses at most (curved area x chordal tolerance)
/// of volume, because no point of the true surface lies farther than the tolerance from its triangles.
double curvedAreaM2(Part part) {
  switch (part) {
    case Part::kBox:
      return 0.0;
    case Part::kCylinder:
      return 2.0 * kPi * kCylR * kCylH * 1e-6;
    case Part::kSphere:
      return 4.0 * kPi * kSphereR * kSphereR * 1e-6;
  }
  return 0.0;
}

Eigen::AlignedBox3d analyticBoundsM(Part part) {
  switch (part) {
    case Part::kBox:
      return {Eigen::Vector3d::Zero(), Eigen::Vector3d(kBoxX, kBoxY, kBoxZ) * 1e-3};
    case Part::kCylinder:
      return {Eigen::Vector3d(-kCylR, -kCylR, 0.0) * 1e-3, Eigen::Vector3d(kCylR, kCylR, kCylH) * 1e-3};
    case Part::kSphere:
      return {Eigen::Vector3d::Constant(-kSphereR) * 1e-3, Eigen::Vector3d::Constant(kSphereR) * 1e-3};
  }
  return {};
}

CadTessellation tolerance(double chordalMm, double angularDeg = 15.0) {
  CadTessellation t;
  t.chordalToleranceMm = chordalMm;
  t.angularToleranceDeg = angularDeg;
  return t;
}

}  // namespace

Q_DECLARE_METATYPE(Part)

class TestCadReader : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;

  QString fixture(const QString& name) const { return dir_.filePath(name); }

 private slots:
  void initTestCase() {
    QVERIFY(dir_.isValid());
    for (const auto& [name, part] : std::vector<std::pair<QString, Part>>{
             {"box", Part::kBox}, {"cylinder", Part::kCylinder}, {"sphere", Part::kSphere}}) {
      QVERIFY2(writeStep(makePart(part), fixture(name + ".step")), qPrintable(name));
      QVERIFY2(writeIges(makePart(part), fixture(name + ".igs")), qPrintable(name));
    }
  }

  void extensions() {
    for (const char* ext : {"step", "stp", "iges", "igs", "STEP", ".stp"})
      QVERIFY2(specscan::core::isCadExtension(ext), ext);
    for (const char* ext : {"stl", "obj", "", "st", "stepx"})
      QVERIFY2(!specscan::core::isCadExtension(ext), ext);
  }

  void readsSolids_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<Part>("part");
    for (const char* ext : {".step", ".igs"}) {
      QTest::newRow(qPrintable(QString("box") + ext)) << QString("box") + ext << Part::kBox;
      QTest::newRow(qPrintable(QString("cylinder") + ext)) << QString("cylinder") + ext << Part::kCylinder;
      QTest::newRow(qPrintable(QString("sphere") + ext)) << QString("sphere") + ext << Part::kSphere;
    }
  }

  void readsSolids() {
    QFETCH(QString, file);
    QFETCH(Part, part);
    const double chordalMm = 0.05;
    std::vector<std::string> warnings;
    auto result = readCadFile(fixture(file).toStdString(), tolerance(chordalMm), nullptr, &warnings);
    QVERIFY2(result.ok(), result.ok() ? "" : result.error().toString().c_str());
    const Mesh& mesh = *result;
    QVERIFY(mesh.triangleCount() > 0);
    QCOMPARE(mesh.faceNormals.size(), mesh.triangleCount());

    // Metres. Vertices lie on the surface, so the mesh's box sits inside the true one; on curved faces the
    // extremes fall between vertices, short of the true box by about the sag (allow twice the tolerance).
    const Eigen::AlignedBox3d expected = analyticBoundsM(part);
    const Eigen::AlignedBox3d box = mesh.bounds();
    const double slack = part == Part::kBox ? 1e-6 : 2.0 * chordalMm * 1e-3;
    QVERIFY2(expected.exteriorDistance(box.min()) < 1e-9 && expected.exteriorDistance(box.max()) < 1e-9,
             qPrintable(file));
    QVERIFY2((box.min() - expected.min()).cwiseAbs().maxCoeff() < slack, qPrintable(file));
    QVERIFY2((box.max() - expected.max()).cwiseAbs().maxCoeff() < slack, qPrintable(file));

    QCOMPARE(badEdges(mesh), 0);

    const double volume = signedVolume(mesh);
    const double exact = analyticVolumeM3(part);
    QVERIFY2(volume > 0.0, "triangles must face outward");
    const double bound = curvedAreaM2(part) * chordalMm * 1e-3;
    qInfo("%s: %zu triangles, %zu vertices, volume error %.3e m^3 (bound %.3e), %zu warnings",
          qPrintable(file), mesh.triangleCount(), mesh.vertexCount(), exact - volume, bound, warnings.size());
    for (const auto& w : warnings) qInfo("  warning: %s", w.c_str());
    if (part == Part::kBox) {
      QVERIFY(std::abs(volume - exact) < 1e-12);
    } else {
      // Inscribed polyhedron: slightly smaller than the solid, by no more than the bound.
      QVERIFY(volume < exact);
      QVERIFY2(exact - volume <= bound, qPrintable(QString::number(exact - volume)));
    }
  }

  void finerToleranceIsMoreAccurate_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<Part>("part");
    QTest::newRow("cylinder.step") << "cylinder.step" << Part::kCylinder;
    QTest::newRow("sphere.step") << "sphere.step" << Part::kSphere;
    QTest::newRow("sphere.igs") << "sphere.igs" << Part::kSphere;
  }

  void finerToleranceIsMoreAccurate() {
    QFETCH(QString, file);
    QFETCH(Part, part);
    size_t previousTriangles = 0;
    double previousError = std::numeric_limits<double>::infinity();
    for (double chordalMm : {0.5, 0.1, 0.02, 0.005}) {
      // A loose angular tolerance lets the chordal tolerance alone decide the density.
      auto result = readCadFile(fixture(file).toStdString(), tolerance(chordalMm, 60.0), nullptr, nullptr);
      QVERIFY2(result.ok(), result.ok() ? "" : result.error().toString().c_str());
      const double error = analyticVolumeM3(part) - signedVolume(*result);
      qInfo("%s chordal %.3f mm: %zu triangles, volume error %.3e m^3 (%.4f %%)", qPrintable(file), chordalMm,
            result->triangleCount(), error, 100.0 * error / analyticVolumeM3(part));
      QCOMPARE(badEdges(*result), 0);
      QVERIFY(result->triangleCount() > previousTriangles);
      QVERIFY(error > 0.0);
      QVERIFY(error < previousError);
      QVERIFY(error <= curvedAreaM2(part) * chordalMm * 1e-3);
      previousTriangles = result->triangleCount();
      previousError = error;
    }
  }

  void sphereWithinChordalTolerance_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<double>("chordalMm");
    for (const char* file : {"sphere.step", "sphere.igs"})
      for (double chordalMm : {0.1, 0.01})
        QTest::newRow(qPrintable(QString("%1 %2 mm").arg(file).arg(chordalMm))) << QString(file) << chordalMm;
  }

  void sphereWithinChordalTolerance() {
    QFETCH(QString, file);
    QFETCH(double, chordalMm);
    auto result = readCadFile(fixture(file).toStdString(), tolerance(chordalMm), nullptr, nullptr);
    QVERIFY2(result.ok(), result.ok() ? "" : result.error().toString().c_str());
    const double r = kSphereR * 1e-3;
    const double chordal = chordalMm * 1e-3;
    double maxVertex = 0.0;
    for (const auto& v : result->vertices) maxVertex = std::max(maxVertex, v.norm());
    QVERIFY2(std::abs(maxVertex - r) < 1e-9, qPrintable(QString::number(maxVertex - r)));
    double worstSag = 0.0;
    size_t over = 0;
    for (const auto& t : result->triangles) {
      const Eigen::Vector3d centroid =
          (result->vertices[t[0]] + result->vertices[t[1]] + result->vertices[t[2]]) / 3.0;
      const double sag = r - centroid.norm();
      QVERIFY(sag >= 0.0);  // inscribed
      worstSag = std::max(worstSag, sag);
      if (sag > chordal) ++over;
    }
    qInfo("%s chordal %.3f mm: worst centroid sag %.4f mm, %zu of %zu triangles over the tolerance",
          qPrintable(file), chordalMm, worstSag * 1e3, over, result->triangleCount());
    // BRepMesh checks its deflection on edges and sampled interior points only: next to the seam of the
    // STEP sphere a few triangles (~1 %) sag up to ~1.7x the tolerance. Hold it to that, not to an ideal.
    QVERIFY2(over * 100 <= result->triangleCount(), qPrintable(QString::number(over)));
    QVERIFY2(worstSag <= 2.0 * chordal, qPrintable(QString::number(worstSag * 1e3)));
  }

  void appliesLocations() {
    gp_Trsf shift;
    shift.SetTranslation(gp_Vec(10.0, 20.0, 30.0));
    const TopoDS_Shape moved = makePart(Part::kBox).Moved(TopLoc_Location(shift));
    const QString path = fixture("moved_box.step");
    QVERIFY(writeStep(moved, path));
    auto result = readCadFile(path.toStdString(), tolerance(0.05), nullptr, nullptr);
    QVERIFY2(result.ok(), result.ok() ? "" : result.error().toString().c_str());
    const Eigen::AlignedBox3d box = result->bounds();
    QVERIFY((box.min() - Eigen::Vector3d(0.01, 0.02, 0.03)).cwiseAbs().maxCoeff() < 1e-6);
    QVERIFY((box.max() - Eigen::Vector3d(0.11, 0.07, 0.05)).cwiseAbs().maxCoeff() < 1e-6);
    QCOMPARE(badEdges(*result), 0);
    QVERIFY(std::abs(signedVolume(*result) - 1e-4) < 1e-12);
  }

  void honoursFileUnit() {
    // A STEP file in metres must read exactly like one in millimetres.
    const QString path = fixture("box_in_metres.step");
    const std::string previous = Interface_Static::CVal("write.step.unit");
    QVERIFY(Interface_Static::SetCVal("write.step.unit", "M"));
    const bool written = writeStep(makePart(Part::kBox), path);
    Interface_Static::SetCVal("write.step.unit", previous.c_str());
    QVERIFY(written);
    auto result = readCadFile(path.toStdString(), tolerance(0.05), nullptr, nullptr);
    QVERIFY2(result.ok(), result.ok() ? "" : result.error().toString().c_str());
    QVERIFY((result->bounds().max() - Eigen::Vector3d(0.1, 0.05, 0.02)).cwiseAbs().maxCoeff() < 1e-6);
  }

  void warnsAboutOpenShells() {
    // One face of the box: a valid surface, but open all round.
    TopExp_Explorer ex(makePart(Part::kBox), TopAbs_FACE);
    QVERIFY(ex.More());
    const QString path = fixture("one_face.step");
    QVERIFY(writeStep(ex.Current(), path));
    std::vector<std::string> warnings;
    auto result = readCadFile(path.toStdString(), tolerance(0.05), nullptr, &warnings);
    QVERIFY2(result.ok(), result.ok() ? "" : result.error().toString().c_str());
    QCOMPARE(result->triangleCount(), size_t{2});
    bool mentionsFreeEdges = false;
    for (const auto& w : warnings) mentionsFreeEdges |= w.find("free edges") != std::string::npos;
    QVERIFY(mentionsFreeEdges);
  }

  void reportsProgress() {
    std::vector<std::pair<double, std::string>> reports;
    JobContext job([&reports](double f, const std::string& stage) { reports.emplace_back(f, stage); });
    auto result = readCadFile(fixture("sphere.step").toStdString(), tolerance(0.01), &job, nullptr);
    QVERIFY(result.ok());
    QVERIFY(reports.size() >= 3);
    for (size_t i = 1; i < reports.size(); ++i) QVERIFY(reports[i].first >= reports[i - 1].first);
    QCOMPARE(reports.back().first, 1.0);
  }

  void cancels() {
    JobContext cancelled;
    cancelled.cancel();
    auto result = readCadFile(fixture("box.step").toStdString(), tolerance(0.05), &cancelled, nullptr);
    QVERIFY(!result.ok());
    QCOMPARE(result.error().code, ErrorCode::kCancelled);
  }

  void cancelsWhileTessellating() {
    JobContext* self = nullptr;
    JobContext job([&self](double, const std::string& stage) {
      if (stage == "tessellating" && self) self->cancel();
    });
    self = &job;
    auto result = readCadFile(fixture("sphere.igs").toStdString(), tolerance(0.01), &job, nullptr);
    QVERIFY(!result.ok());
    QCOMPARE(result.error().code, ErrorCode::kCancelled);
  }

  void rejectsBadTolerances_data() {
    QTest::addColumn<double>("chordalMm");
    QTest::addColumn<double>("angularDeg");
    QTest::newRow("chordal 0") << 0.0 << 15.0;
    QTest::newRow("chordal < 0") << -0.1 << 15.0;
    QTest::newRow("chordal NaN") << std::nan("") << 15.0;
    QTest::newRow("angular 0") << 0.05 << 0.0;
    QTest::newRow("angular 90") << 0.05 << 90.0;
  }

  void rejectsBadTolerances() {
    QFETCH(double, chordalMm);
    QFETCH(double, angularDeg);
    auto result =
        readCadFile(fixture("box.step").toStdString(), tolerance(chordalMm, angularDeg), nullptr, nullptr);
    QVERIFY(!result.ok());
    QCOMPARE(result.error().code, ErrorCode::kInvalidArgument);
  }

  void rejectsBadFiles_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("content");
    QTest::newRow("garbage.step") << "garbage.step" << QByteArray("this is not\na STEP file ;;; )(\n");
    QTest::newRow("garbage.igs") << "garbage.igs" << QByteArray("neither is this an IGES file\n\x01\x02\x03");
    QTest::newRow("truncated.step") << "truncated.step"
                                    << QByteArray("ISO-10303-21;\nHEADER;\nFILE_DESCRIPTION(('x'),'2;1');\n");
  }

  void rejectsBadFiles() {
    QFETCH(QString, name);
    QFETCH(QByteArray, content);
    const QString path = fixture(name);
    {
      std::ofstream out(path.toStdString(), std::ios::binary);
      out.write(content.constData(), content.size());
    }
    auto result = readCadFile(path.toStdString(), tolerance(0.05), nullptr, nullptr);
    QVERIFY(!result.ok());
    QCOMPARE(result.error().code, ErrorCode::kCorruptData);
  }

  void rejectsEmptyFile() {
    const QString path = fixture("empty.step");
    { std::ofstream out(path.toStdString()); }
    auto result = readCadFile(path.toStdString(), tolerance(0.05), nullptr, nullptr);
    QVERIFY(!result.ok());
    QVERIFY(result.error().code == ErrorCode::kCorruptData || result.error().code == ErrorCode::kEmpty);
  }

  void rejectsShapesWithoutFaces_data() {
    QTest::addColumn<QString>("name");
    QTest::addColumn<bool>("edge");
    QTest::newRow("edge.step") << "edge.step" << true;
    QTest::newRow("vertex.step") << "vertex.step" << false;
  }

  void rejectsShapesWithoutFaces() {
    QFETCH(QString, name);
    QFETCH(bool, edge);
    const TopoDS_Shape shape =
        edge ? TopoDS_Shape(BRepBuilderAPI_MakeEdge(gp_Pnt(0, 0, 0), gp_Pnt(10, 0, 0)).Edge())
             : TopoDS_Shape(BRepBuilderAPI_MakeVertex(gp_Pnt(1, 2, 3)).Vertex());
    const QString path = fixture(name);
    QVERIFY(writeStep(shape, path));
    auto result = readCadFile(path.toStdString(), tolerance(0.05), nullptr, nullptr);
    QVERIFY(!result.ok());
    qInfo("%s: %s", qPrintable(name), result.error().toString().c_str());
    QCOMPARE(result.error().code, ErrorCode::kEmpty);
  }

  void rejectsMissingAndUnknownFiles() {
    auto missing = readCadFile(fixture("nope.step").toStdString(), tolerance(0.05), nullptr, nullptr);
    QVERIFY(!missing.ok());
    QCOMPARE(missing.error().code, ErrorCode::kNotFound);
    auto unknown = readCadFile(fixture("box.stl").toStdString(), tolerance(0.05), nullptr, nullptr);
    QVERIFY(!unknown.ok());
    QCOMPARE(unknown.error().code, ErrorCode::kUnsupportedFormat);
  }
};

QTEST_GUILESS_MAIN(TestCadReader)
#include "tst_cad_reader.moc"
