// Mesh import: every format from small generated files, every bad input with a clear error, demo parts.
#include <QTemporaryDir>
#include <QtTest>
#include <cmath>
#include <limits>

#include "core/mesh/mesh_loader.h"
#include "core/mesh/mesh_stats.h"
#include "mesh_fixtures.h"

using namespace specscan;
using core::ErrorCode;

class TestMeshLoader : public QObject {
  Q_OBJECT

 private:
  QTemporaryDir dir_;
  QString path(const QString& name) const { return dir_.filePath(name); }

  // Loads and expects failure with `code`; the message must not be empty.
  core::Error expectError(const QString& file, ErrorCode code, const core::MeshLoadOptions& opt = {}) {
    auto r = core::loadMesh(file.toStdString(), opt);
    if (r.ok()) {
      QTest::qFail(qPrintable("expected an error for " + file), __FILE__, __LINE__);
      return {};
    }
    const auto& e = r.error();
    if (e.code != code)
      QTest::qFail(qPrintable(QString("expected %1, got %2: %3")
                                  .arg(core::errorCodeName(code), core::errorCodeName(e.code),
                                       QString::fromStdString(e.toString()))),
                   __FILE__, __LINE__);
    if (e.message.empty()) QTest::qFail("empty error message", __FILE__, __LINE__);
    return e;
  }

  static void checkBox(const core::LoadedMesh& loaded, const Eigen::Vector3d& sizeM) {
    const auto s = core::computeMeshStats(loaded.mesh);
    QCOMPARE(s.triangles, size_t(12));
    QCOMPARE(s.vertices, size_t(8));
    QVERIFY2(s.watertight, "box must be watertight after joining vertices");
    QVERIFY2((s.bounds.sizes() - sizeM).norm() < 1e-6 * sizeM.norm(),
             qPrintable(QString("size %1 %2 %3")
                            .arg(s.bounds.sizes().x())
                            .arg(s.bounds.sizes().y())
                            .arg(s.bounds.sizes().z())));
    QVERIFY(s.volumeM3 > 0.0);  // outward orientation kept
    QVERIFY(std::abs(s.volumeM3 - sizeM.prod()) < 1e-6 * sizeM.prod());
  }

 private slots:
  void initTestCase() { QVERIFY(dir_.isValid()); }

  void everyFormat_data() {
    QTest::addColumn<QString>("file");
    QTest::addColumn<QString>("format");
    QTest::addColumn<double>("scale");  // metres per file unit the loader must apply by default
    const auto box = specscan::tests::makeBox(10, 20, 30);
    const auto boxM = specscan::tests::makeBox(0.01, 0.02, 0.03);
    specscan::tests::writeAsciiStl(path("a.stl"), box);
    specscan::tests::writeBinaryStl(path("b.stl"), box);
    specscan::tests::writeObj(path("c.obj"), box);
    specscan::tests::writePlyAscii(path("d.ply"), box);
    specscan::tests::writePlyBinary(path("e.ply"), box);
    specscan::tests::writeOff(path("f.off"), box);
    specscan::tests::writeGltf(path("g.gltf"), boxM);
    specscan::tests::writeGlb(path("h.glb"), boxM);
    specscan::tests::writeCollada(path("i.dae"), box, 0.001);
    specscan::tests::write3mf(path("j.3mf"), box);
    QTest::newRow("stl-ascii") << path("a.stl") << "STL (ASCII)" << 1e-3;
    QTest::newRow("stl-binary") << path("b.stl") << "STL (binary)" << 1e-3;
    QTest::newRow("obj") << path("c.obj") << "OBJ" << 1e-3;
    QTest::newRow("ply-ascii") << path("d.ply") << "PLY" << 1e-3;
    QTest::newRow("ply-binary") << path("e.ply") << "PLY" << 1e-3;
    QTest::newRow("off") << path("f.off") << "OFF" << 1e-3;
    QTest::newRow("gltf") << path("g.gltf") << "glTF" << 1e-3;
    QTest::newRow("glb") << path("h.glb") << "glTF (binary)" << 1e-3;
    QTest::newRow("collada") << path("i.dae") << "COLLADA" << 1e-3;
    QTest::newRow("3mf") << path("j.3mf") << "3MF" << 1e-3;
  }

  // The box is 10 x 20 x 30 mm along x, y, z: wrong units or a lost axis convention change the size.
  void everyFormat() {
    QFETCH(QString, file);
    QFETCH(QString, format);
    QFETCH(double, scale);
    auto r = core::loadMesh(file.toStdString());
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    QCOMPARE(QString::fromStdString(r->report.format), format);
    checkBox(*r, Eigen::Vector3d(10, 20, 30) * scale);
    QCOMPARE(r->mesh.faceNormals.size(), size_t(12));
    QCOMPARE(r->mesh.vertexNormals.size(), size_t(8));
    for (const auto& n : r->mesh.vertexNormals) QVERIFY(std::abs(n.norm() - 1.0) < 1e-9);
  }

  void unitsOption() {
    specscan::tests::writeBinaryStl(path("u.stl"), specscan::tests::makeBox(1, 2, 3));
    core::MeshLoadOptions inch;
    inch.units = core::LengthUnit::kInch;
    auto r = core::loadMesh(path("u.stl").toStdString(), inch);
    QVERIFY(r.ok());
    QVERIFY((r->mesh.bounds().sizes() - Eigen::Vector3d(0.0254, 0.0508, 0.0762)).norm() < 1e-6);
    QCOMPARE(r->report.units, core::LengthUnit::kInch);

    // Default mm: a 3 mm part is implausibly small; the report says so, so a wrong unit is obvious.
    auto mm = core::loadMesh(path("u.stl").toStdString());
    QVERIFY(mm.ok());
    QCOMPARE(mm->report.units, core::LengthUnit::kMillimetre);
    QVERIFY(!mm->report.unitsFromFile);
    bool hinted = false;
    for (const auto& w : mm->report.warnings) hinted |= w.find("units m") != std::string::npos;
    QVERIFY2(hinted, "expected a hint about metres for a 1 x 2 x 3 mm part");

    QCOMPARE(core::parseLengthUnit("MM"), std::optional<core::LengthUnit>(core::LengthUnit::kMillimetre));
    QCOMPARE(core::parseLengthUnit("metre"), std::optional<core::LengthUnit>(core::LengthUnit::kMetre));
    QVERIFY(!core::parseLengthUnit("furlong"));
  }

  void missingFile() { expectError(path("does-not-exist.stl"), ErrorCode::kNotFound); }
  void folderNotFile() { expectError(dir_.path(), ErrorCode::kUnreadable); }

  void unknownFormat() {
    specscan::tests::writeBytes(path("part.xyz"), "1 2 3\n");
    const auto e = expectError(path("part.xyz"), ErrorCode::kUnsupportedFormat);
    QVERIFY(e.message.find("stl") != std::string::npos);  // lists what is supported
    specscan::tests::writeBytes(path("noext"), "solid\n");
    expectError(path("noext"), ErrorCode::kUnsupportedFormat);
  }

  void emptyFile() {
    for (const char* name : {"empty.stl", "empty.obj", "empty.ply", "empty.step", "empty.glb"}) {
      specscan::tests::writeBytes(path(name), QByteArray());
      expectError(path(name), ErrorCode::kEmpty);
    }
  }

  void truncatedBinaryStl() {
    specscan::tests::writeBinaryStl(path("full.stl"), specscan::tests::makeBox(10, 10, 10));
    QFile f(path("full.stl"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    specscan::tests::writeBytes(path("truncated.stl"), bytes.left(84 + 50 * 5 + 17));
    const auto e = expectError(path("truncated.stl"), ErrorCode::kCorruptData);
    QVERIFY2(e.message.find("truncated") != std::string::npos, e.message.c_str());
    QVERIFY(e.message.find("12 triangles") != std::string::npos);
    specscan::tests::writeBytes(path("header-only.stl"), bytes.left(40));
    expectError(path("header-only.stl"), ErrorCode::kCorruptData);
  }

  void garbageWithStlName() {
    QByteArray junk;
    quint32 x = 12345;
    for (int i = 0; i < 5000; ++i) {
      x = x * 1664525u + 1013904223u;
      junk.append(static_cast<char>(x >> 24));
    }
    specscan::tests::writeBytes(path("garbage.stl"), junk);
    expectError(path("garbage.stl"), ErrorCode::kCorruptData);
    specscan::tests::writeBytes(path("garbage.ply"), junk);
    QVERIFY(!core::loadMesh(path("garbage.ply").toStdString()).ok());
    specscan::tests::writeBytes(path("garbage.glb"), junk);
    QVERIFY(!core::loadMesh(path("garbage.glb").toStdString()).ok());
    specscan::tests::writeBytes(path("garbage.3mf"), junk);
    QVERIFY(!core::loadMesh(path("garbage.3mf").toStdString()).ok());
    specscan::tests::writeBytes(path("garbage.dae"), junk);
    QVERIFY(!core::loadMesh(path("garbage.dae").toStdString()).ok());
    specscan::tests::writeBytes(path("text.obj"), "this is not a mesh\njust some words\n");
    QVERIFY(!core::loadMesh(path("text.obj").toStdString()).ok());
  }

  void zeroTriangles() {
    core::Mesh none;
    specscan::tests::writeBinaryStl(path("zero.stl"), none);
    expectError(path("zero.stl"), ErrorCode::kEmpty);
    specscan::tests::writeBytes(path("zero-ascii.stl"), "solid nothing\nendsolid nothing\n");
    expectError(path("zero-ascii.stl"), ErrorCode::kEmpty);
    specscan::tests::writeBytes(path("zero.obj"), "v 0 0 0\nv 1 0 0\nv 0 1 0\n");
    expectError(path("zero.obj"), ErrorCode::kEmpty);
  }

  void truncatedAsciiStl() {
    specscan::tests::writeAsciiStl(path("t.stl"), specscan::tests::makeBox(1, 1, 1));
    QFile f(path("t.stl"));
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    specscan::tests::writeBytes(path("t-cut.stl"), bytes.left(bytes.size() / 2));
    expectError(path("t-cut.stl"), ErrorCode::kCorruptData);
  }

  void nanAndInfCoordinates() {
    auto box = specscan::tests::makeBox(10, 10, 10);
    box.vertices[3].x() = std::numeric_limits<double>::quiet_NaN();
    specscan::tests::writeBinaryStl(path("nan.stl"), box);
    const auto e = expectError(path("nan.stl"), ErrorCode::kCorruptData);
    QVERIFY(e.message.find("NaN") != std::string::npos);
    box.vertices[3].x() = std::numeric_limits<double>::infinity();
    specscan::tests::writeBinaryStl(path("inf.stl"), box);
    expectError(path("inf.stl"), ErrorCode::kCorruptData);
    box.vertices[3].x() = std::numeric_limits<double>::quiet_NaN();
    specscan::tests::writePlyBinary(path("nan.ply"), box);
    expectError(path("nan.ply"), ErrorCode::kCorruptData);
  }

  void onlyDegenerateTriangles() {
    core::Mesh m;
    m.vertices = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 0}};
    m.triangles = {{0, 1, 2}, {0, 3, 1}, {1, 1, 2}};  // collinear, repeated corner, repeated index
    specscan::tests::writeBinaryStl(path("degenerate.stl"), m);
    const auto e = expectError(path("degenerate.stl"), ErrorCode::kEmpty);
    QVERIFY(e.message.find("degenerate") != std::string::npos);
  }

  void degenerateDroppedAndCounted() {
    auto box = specscan::tests::makeBox(10, 10, 10);
    box.triangles.push_back({0, 1, 1});
    box.vertices.push_back({5, 0, 0});
    box.triangles.push_back({0, 8, 1});  // collinear with edge 0-1
    specscan::tests::writeBinaryStl(path("some-degenerate.stl"), box);
    auto r = core::loadMesh(path("some-degenerate.stl").toStdString());
    QVERIFY(r.ok());
    QCOMPARE(r->report.droppedDegenerate, size_t(2));
    QCOMPARE(r->mesh.triangleCount(), size_t(12));
  }

  void openAndNonManifoldReported() {
    auto open = specscan::tests::makeBox(10, 10, 10);
    open.triangles.resize(10);  // remove the +x face
    specscan::tests::writeObj(path("open.obj"), open);
    auto r = core::loadMesh(path("open.obj").toStdString());
    QVERIFY(r.ok());
    auto s = core::computeMeshStats(r->mesh);
    QCOMPARE(s.boundaryEdges, size_t(4));
    QVERIFY(!s.watertight);
    bool warned = false;
    for (const auto& w : r->report.warnings) warned |= w.find("open") != std::string::npos;
    QVERIFY(warned);

    auto fin = specscan::tests::makeBox(10, 10, 10);
    fin.vertices.push_back({5, -10, 5});
    fin.triangles.push_back({0, 1, 8});  // a third triangle on edge 0-1
    specscan::tests::writeObj(path("fin.obj"), fin);
    r = core::loadMesh(path("fin.obj").toStdString());
    QVERIFY(r.ok());
    s = core::computeMeshStats(r->mesh);
    QCOMPARE(s.nonManifoldEdges, size_t(1));
  }

  void sizeLimit() {
    specscan::tests::writeBinaryStl(path("limit.stl"), specscan::tests::makeBox(10, 10, 10));
    specscan::tests::writeObj(path("limit.obj"), specscan::tests::makeBox(10, 10, 10));
    specscan::tests::writeAsciiStl(path("limit-ascii.stl"), specscan::tests::makeBox(10, 10, 10));
    core::MeshLoadOptions opt;
    opt.maxTriangles = 11;
    for (const char* name : {"limit.stl", "limit.obj", "limit-ascii.stl"}) {
      const auto e = expectError(path(name), ErrorCode::kLimitExceeded, opt);
      QVERIFY(e.message.find("11") != std::string::npos);
    }
    opt.maxTriangles = 12;
    QVERIFY(core::loadMesh(path("limit.stl").toStdString(), opt).ok());
    QCOMPARE(core::MeshLoadOptions{}.maxTriangles, size_t(5'000'000));
  }

  void cancelled() {
    specscan::tests::writeBinaryStl(path("c.stl"), specscan::tests::makeBox(10, 10, 10));
    core::JobContext job;
    job.cancel();
    auto r = core::loadMesh(path("c.stl").toStdString(), {}, &job);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kCancelled);
  }

  void progressReported() {
    int calls = 0;
    double last = 0;
    core::JobContext job([&](double f, const std::string&) {
      ++calls;
      last = f;
    });
    auto r = core::loadMesh("demo:bottle", {}, &job);
    QVERIFY(r.ok());
    QVERIFY(calls > 0);
    QCOMPARE(last, 1.0);
  }

  void demoParts() {
    for (const char* name : {"demo:mirror", "demo:mouse", "demo:bottle"}) {
      auto r = core::loadMesh(name);
      QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
      QCOMPARE(QString::fromStdString(r->mesh.name), QString(name));
      QVERIFY(core::computeMeshStats(r->mesh).watertight);
    }
    auto coarse = core::loadMesh("demo:bottle?res=24");
    auto fine = core::loadMesh("demo:bottle?res=128");
    QVERIFY(coarse.ok() && fine.ok());
    QVERIFY(fine->mesh.triangleCount() > coarse->mesh.triangleCount());
    QVERIFY(!core::loadMesh("demo:bottle?res=abc").ok());
    QCOMPARE(core::loadMesh("demo:bottle?colour=red").error().code, ErrorCode::kInvalidArgument);
    QCOMPARE(core::loadMesh("demo:teapot").error().code, ErrorCode::kNotFound);
  }

  // The shipped YCB mustard bottle (CC BY 4.0): metres, about 0.19 m tall.
  void ycbBottle() {
    auto r = core::loadMesh("demo:ycb-bottle");
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    const auto s = core::computeMeshStats(r->mesh);
    QVERIFY(s.triangles > 10000);
    const double height = s.bounds.sizes().maxCoeff();
    QVERIFY2(height > 0.17 && height < 0.21, qPrintable(QString::number(height)));
    QCOMPARE(QString::fromStdString(r->mesh.name), QString("demo:ycb-bottle"));
  }

  // Real meshes made by others load, with sizes as their sources state.
  void sharedMeshes() {
    const QString root = SPECSCAN_SHARED_DATA_DIR "/meshes/";
    if (!QFileInfo::exists(root)) QSKIP("shared data not present");
    for (const char* rel :
         {"trimesh/featuretype.STL", "trimesh/round.stl", "trimesh/soup.stl", "trimesh/unit_sphere.STL",
          "trimesh/fuze.ply", "trimesh/fuze.obj", "trimesh/capsule.obj", "trimesh/cylinder.stl",
          "tri_bell_pepper/yellow_bell_pepper_no_stem_low.gltf"}) {
      auto r = core::loadMesh((root + rel).toStdString());
      QVERIFY2(r.ok(), qPrintable(QString(rel) + ": " +
                                  (r.ok() ? "" : QString::fromStdString(r.error().toString()))));
      QVERIFY(r->mesh.triangleCount() > 0);
    }
    core::MeshLoadOptions metres;
    metres.units = core::LengthUnit::kMetre;
    auto sphere = core::loadMesh((root + "trimesh/unit_sphere.STL").toStdString(), metres);
    QVERIFY(sphere.ok());
    QVERIFY(std::abs(sphere->mesh.bounds().sizes().x() - 2.0) < 0.01);
  }
};

QTEST_GUILESS_MAIN(TestMeshLoader)
#include "tst_mesh_loader.moc"
