// Geometric and topological invariants of the generated demo parts (mirror, mouse, bottle).
#include <QtTest>

#include <cmath>
#include <cstdint>
#include <map>
#include <utility>

#include "core/mesh/demo_parts.h"

using specscan::core::ErrorCode;
using specscan::core::Mesh;

Q_DECLARE_METATYPE(Eigen::Vector3d)

namespace {

/// Directed-edge bookkeeping done here rather than through computeMeshStats, so this test checks
/// the generator on its own.
struct EdgeReport {
  size_t boundary = 0;      ///< undirected edges used once
  size_t nonManifold = 0;   ///< undirected edges used three or more times
  size_t inconsistent = 0;  ///< edges used twice in the same direction
};

EdgeReport checkEdges(const Mesh& mesh) {
  // Key (min, max); value counts the uses in each direction.
  std::map<std::pair<int, int>, std::pair<int, int>> edges;
  for (const auto& tri : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = tri[k], b = tri[(k + 1) % 3];
      auto& uses = edges[{std::min(a, b), std::max(a, b)}];
      (a < b ? uses.first : uses.second) += 1;
    }
  }
  EdgeReport report;
  for (const auto& [key, uses] : edges) {
    const int total = uses.first + uses.second;
    if (total == 1)
      ++report.boundary;
    else if (total > 2)
      ++report.nonManifold;
    else if (uses.first != 1)
      ++report.inconsistent;
  }
  return report;
}

double signedVolume(const Mesh& mesh) {
  double sum = 0.0;
  for (const auto& tri : mesh.triangles) {
    sum += mesh.vertices[tri[0]].dot(mesh.vertices[tri[1]].cross(mesh.vertices[tri[2]]));
  }
  return sum / 6.0;
}

Mesh build(const QString& part, int resolution) {
  if (part == "mirror") return specscan::core::makeMirrorHousing(resolution);
  if (part == "mouse") return specscan::core::makeMouseShell(resolution);
  return specscan::core::makeBottle(resolution);
}

}  // namespace

class TstDemoParts : public QObject {
  Q_OBJECT

 private slots:
  void invariants_data();
  void invariants();
  void mirrorHasFlatMountingFace();
  void flatBottoms();
  void domesAreConvex();
  void mouseHighestTowardsBack();
  void resolutionChangesTriangleCount();
  void deterministic();
  void namesAndSources();
  void generatedByName();
  void badNamesAndResolutions();
};

void TstDemoParts::invariants_data() {
  QTest::addColumn<QString>("part");
  QTest::addColumn<int>("resolution");
  QTest::addColumn<Eigen::Vector3d>("nominalSize");  // m
  QTest::addColumn<Eigen::Vector3d>("tolerance");    // relative, per axis
  QTest::addColumn<double>("minVolume");             // m^3
  QTest::addColumn<double>("maxVolume");             // m^3
  QTest::addColumn<QString>("expectedName");

  const Eigen::Vector3d fivePercent(0.05, 0.05, 0.05);
  for (int res : {16, 32, 96}) {
    // A convex dome lies between the cone and the box over its footprint; these bounds are loose
    // enough to hold for any sane profile and tight enough to catch a unit or scale slip.
    QTest::addRow("mirror-%d", res) << "mirror" << res << Eigen::Vector3d(0.200, 0.120, 0.080) << fivePercent
                                    << 0.4e-3 << 1.6e-3 << "demo:mirror";
    QTest::addRow("mouse-%d", res) << "mouse" << res << Eigen::Vector3d(0.110, 0.060, 0.035) << fivePercent
                                   << 0.05e-3 << 0.2e-3 << "demo:mouse";
    QTest::addRow("bottle-%d", res) << "bottle" << res << Eigen::Vector3d(0.070, 0.070, 0.250)
                                    << Eigen::Vector3d(0.05, 0.05, 0.02) << 0.6e-3 << 1.0e-3 << "demo:bottle";
  }
}

void TstDemoParts::invariants() {
  QFETCH(QString, part);
  QFETCH(int, resolution);
  QFETCH(Eigen::Vector3d, nominalSize);
  QFETCH(Eigen::Vector3d, tolerance);
  QFETCH(double, minVolume);
  QFETCH(double, maxVolume);
  QFETCH(QString, expectedName);

  const Mesh mesh = build(part, resolution);
  QCOMPARE(QString::fromStdString(mesh.name), expectedName);
  QVERIFY(!mesh.empty());

  // Size and placement: real size in metres, centred in x-y, standing on z = 0.
  const Eigen::AlignedBox3d box = mesh.bounds();
  const Eigen::Vector3d size = box.sizes();
  for (int axis = 0; axis < 3; ++axis) {
    const double rel = std::abs(size[axis] - nominalSize[axis]) / nominalSize[axis];
    QVERIFY2(
        rel <= tolerance[axis],
        qPrintable(
            QString("axis %1: size %2 m, nominal %3 m").arg(axis).arg(size[axis]).arg(nominalSize[axis])));
  }
  QVERIFY(std::abs(box.center().x()) < 1e-3);
  QVERIFY(std::abs(box.center().y()) < 1e-3);
  QVERIFY(std::abs(box.min().z()) < 1e-12);

  // Watertight and consistently oriented.
  const EdgeReport edges = checkEdges(mesh);
  QCOMPARE(edges.boundary, size_t{0});
  QCOMPARE(edges.nonManifold, size_t{0});
  QCOMPARE(edges.inconsistent, size_t{0});
  // A closed genus-0 surface: V - E + F = 2, with E = 3F/2.
  QCOMPARE(static_cast<long>(mesh.vertexCount()) - static_cast<long>(3 * mesh.triangleCount() / 2) +
               static_cast<long>(mesh.triangleCount()),
           2L);

  // Valid indices, no degenerate triangles.
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) QVERIFY(tri[k] >= 0 && static_cast<size_t>(tri[k]) < mesh.vertexCount());
    QVERIFY2(mesh.triangleArea(t) > 1e-12,
             qPrintable(QString("triangle %1 area %2").arg(t).arg(mesh.triangleArea(t))));
  }

  // Outward orientation and a plausible volume.
  const double volume = signedVolume(mesh);
  QVERIFY2(volume >= minVolume && volume <= maxVolume, qPrintable(QString("volume %1 m^3").arg(volume)));

  // Normals present and unit length.
  QCOMPARE(mesh.faceNormals.size(), mesh.triangleCount());
  QCOMPARE(mesh.vertexNormals.size(), mesh.vertexCount());
  for (const auto& n : mesh.vertexNormals) QVERIFY(std::abs(n.norm() - 1.0) < 1e-9);
  for (const auto& n : mesh.faceNormals) QVERIFY(std::abs(n.norm() - 1.0) < 1e-9);

  // Outward at the top: the highest vertex's normal points up (catches a mesh turned inside out
  // whose volume sign was fixed some other way). Ties (a flat cap) go to the vertex nearest the
  // z axis, away from the cap's rounded edge.
  size_t top = 0;
  for (size_t v = 1; v < mesh.vertexCount(); ++v) {
    const Eigen::Vector3d& p = mesh.vertices[v];
    const Eigen::Vector3d& best = mesh.vertices[top];
    if (p.z() > best.z() + 1e-9 || (p.z() > best.z() - 1e-9 && p.head<2>().norm() < best.head<2>().norm()))
      top = v;
  }
  QVERIFY(mesh.vertexNormals[top].z() > 0.99);
}

void TstDemoParts::mirrorHasFlatMountingFace() {
  const Mesh mesh = specscan::core::makeMirrorHousing(64);
  size_t flatVertices = 0;
  for (const auto& v : mesh.vertices)
    if (std::abs(v.z()) < 1e-9) ++flatVertices;
  QVERIFY2(flatVertices >= 64 * 4, qPrintable(QString("only %1 vertices on z = 0").arg(flatVertices)));

  size_t faceTriangles = 0;
  double faceArea = 0.0;
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const auto& tri = mesh.triangles[t];
    bool onFace = true;
    for (int k = 0; k < 3; ++k) onFace = onFace && std::abs(mesh.vertices[tri[k]].z()) < 1e-9;
    if (!onFace) continue;
    ++faceTriangles;
    faceArea += mesh.triangleArea(t);
    QVERIFY((mesh.faceNormals[t] - Eigen::Vector3d(0, 0, -1)).norm() < 1e-9);
  }
  QVERIFY(faceTriangles > 64 * 4);
  // The face covers most of the 200 x 120 mm footprint (a superellipse fills ~80-90 % of its box).
  QVERIFY2(faceArea > 0.7 * 0.200 * 0.120 && faceArea < 0.200 * 0.120, qPrintable(QString::number(faceArea)));

  // Steep side at the rim: the triangles just above the face are nearly vertical.
  double minRimWallAngle = 90.0;
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    const auto& tri = mesh.triangles[t];
    int onFace = 0;
    for (int k = 0; k < 3; ++k) onFace += std::abs(mesh.vertices[tri[k]].z()) < 1e-9 ? 1 : 0;
    if (onFace == 0 || onFace == 3) continue;
    const double wallAngleDeg = std::acos(std::abs(mesh.faceNormals[t].z())) * 180.0 / M_PI;
    minRimWallAngle = std::min(minRimWallAngle, wallAngleDeg);
  }
  QVERIFY2(minRimWallAngle > 60.0, qPrintable(QString("rim faces tilt to %1 deg").arg(minRimWallAngle)));
}

void TstDemoParts::flatBottoms() {
  for (const Mesh& mesh : {specscan::core::makeMouseShell(48), specscan::core::makeBottle(48)}) {
    size_t down = 0;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
      const auto& tri = mesh.triangles[t];
      bool onFloor = true;
      for (int k = 0; k < 3; ++k) onFloor = onFloor && std::abs(mesh.vertices[tri[k]].z()) < 1e-9;
      if (!onFloor) continue;
      ++down;
      QVERIFY((mesh.faceNormals[t] - Eigen::Vector3d(0, 0, -1)).norm() < 1e-9);
    }
    QVERIFY2(down >= 48, qPrintable(QString::fromStdString(mesh.name)));
  }
}

void TstDemoParts::domesAreConvex() {
  // A closed mesh is a convex polyhedron when no vertex lies outside any face's plane.
  for (const Mesh& mesh : {specscan::core::makeMirrorHousing(32), specscan::core::makeMouseShell(32)}) {
    double worst = 0.0;
    for (size_t t = 0; t < mesh.triangleCount(); ++t) {
      const Eigen::Vector3d& p0 = mesh.vertices[mesh.triangles[t][0]];
      for (const auto& v : mesh.vertices) worst = std::max(worst, (v - p0).dot(mesh.faceNormals[t]));
    }
    QVERIFY2(worst < 1e-12, qPrintable(QString("%1: a vertex %2 m outside a face plane")
                                           .arg(QString::fromStdString(mesh.name))
                                           .arg(worst)));
  }
}

void TstDemoParts::mouseHighestTowardsBack() {
  // Back = -x: the hump where the palm rests sits behind the middle of the footprint.
  const Mesh mesh = specscan::core::makeMouseShell(64);
  size_t top = 0;
  for (size_t v = 1; v < mesh.vertexCount(); ++v)
    if (mesh.vertices[v].z() > mesh.vertices[top].z()) top = v;
  QVERIFY2(mesh.vertices[top].x() < -0.005, qPrintable(QString::number(mesh.vertices[top].x())));
}

void TstDemoParts::resolutionChangesTriangleCount() {
  for (const QString part : {"mirror", "mouse", "bottle"}) {
    const size_t coarse = build(part, 32).triangleCount();
    const size_t fine = build(part, 96).triangleCount();
    QVERIFY2(fine > coarse, qPrintable(part));
    // Rings scale with the segment count, so the triangle count grows faster than linearly.
    QVERIFY2(fine > 3 * coarse, qPrintable(part));
  }
}

void TstDemoParts::deterministic() {
  for (const QString part : {"mirror", "mouse", "bottle"}) {
    const Mesh a = build(part, 40);
    const Mesh b = build(part, 40);
    QCOMPARE(a.vertexCount(), b.vertexCount());
    QCOMPARE(a.triangleCount(), b.triangleCount());
    for (size_t v = 0; v < a.vertexCount(); ++v) QVERIFY(a.vertices[v] == b.vertices[v]);
    for (size_t t = 0; t < a.triangleCount(); ++t) QVERIFY(a.triangles[t] == b.triangles[t]);
  }
}

void TstDemoParts::namesAndSources() {
  const std::vector<std::string> expected{"mirror", "mouse", "bottle", "ycb-bottle"};
  QVERIFY(specscan::core::demoPartNames() == expected);
  QVERIFY(specscan::core::isDemoSource("demo:mirror"));
  QVERIFY(specscan::core::isDemoSource("demo:"));
  QVERIFY(!specscan::core::isDemoSource("mirror"));
  QVERIFY(!specscan::core::isDemoSource("/parts/demo:mirror.stl"));
  QVERIFY(!specscan::core::isDemoSource("Demo:mirror"));
  QVERIFY(!specscan::core::isDemoSource(""));
}

void TstDemoParts::generatedByName() {
  auto byName = specscan::core::makeGeneratedDemoPart("mouse", 0);
  QVERIFY(byName.ok());
  const Mesh direct = specscan::core::makeMouseShell();
  QCOMPARE(byName->triangleCount(), direct.triangleCount());
  QCOMPARE(byName->name, std::string("demo:mouse"));

  auto explicitRes = specscan::core::makeGeneratedDemoPart("bottle", 24);
  QVERIFY(explicitRes.ok());
  QCOMPARE(explicitRes->triangleCount(), specscan::core::makeBottle(24).triangleCount());

  auto prefixed = specscan::core::makeGeneratedDemoPart("demo:mirror", 16);
  QVERIFY(prefixed.ok());
  QCOMPARE(prefixed->name, std::string("demo:mirror"));
}

void TstDemoParts::badNamesAndResolutions() {
  const auto code = [](const specscan::core::Result<Mesh>& r) { return static_cast<int>(r.error().code); };

  auto unknown = specscan::core::makeGeneratedDemoPart("teapot", 0);
  QVERIFY(!unknown.ok());
  QCOMPARE(code(unknown), static_cast<int>(ErrorCode::kNotFound));
  for (const char* valid : {"mirror", "mouse", "bottle", "ycb-bottle"})
    QVERIFY2(unknown.error().message.find(valid) != std::string::npos, valid);

  auto ycb = specscan::core::makeGeneratedDemoPart("ycb-bottle", 0);
  QVERIFY(!ycb.ok());
  QCOMPARE(code(ycb), static_cast<int>(ErrorCode::kNotFound));
  QVERIFY(ycb.error().message.find("mesh loader") != std::string::npos);

  auto empty = specscan::core::makeGeneratedDemoPart("", 0);
  QVERIFY(!empty.ok());
  QCOMPARE(code(empty), static_cast<int>(ErrorCode::kNotFound));

  for (int res : {-1, 1, 15, 1025, 100000}) {
    auto r = specscan::core::makeGeneratedDemoPart("mirror", res);
    QVERIFY2(!r.ok(), qPrintable(QString::number(res)));
    QCOMPARE(code(r), static_cast<int>(ErrorCode::kInvalidArgument));
  }
  auto smallest = specscan::core::makeGeneratedDemoPart("mouse", 16);
  QVERIFY(smallest.ok());

  // An unknown name is reported as such even when the resolution is also bad.
  auto both = specscan::core::makeGeneratedDemoPart("teapot", 3);
  QVERIFY(!both.ok());
  QCOMPARE(code(both), static_cast<int>(ErrorCode::kNotFound));
}

QTEST_GUILESS_MAIN(TstDemoParts)
#include "tst_demo_parts.moc"
