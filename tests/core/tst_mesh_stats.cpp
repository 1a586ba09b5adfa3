// Mesh statistics: area, volume, watertightness and edge defects on hand-made meshes.
#include <QtTest>

#include "core/mesh/mesh_cleaner.h"
#include "core/mesh/mesh_stats.h"

using namespace specscan::core;

namespace {
Mesh box(double a, double b, double c) {
  Mesh m;
  m.vertices = {{0, 0, 0}, {a, 0, 0}, {a, b, 0}, {0, b, 0}, {0, 0, c}, {a, 0, c}, {a, b, c}, {0, b, c}};
  m.triangles = {{0, 2, 1}, {0, 3, 2}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                 {2, 3, 7}, {2, 7, 6}, {0, 4, 7}, {0, 7, 3}, {1, 2, 6}, {1, 6, 5}};
  return m;
}
}  // namespace

class TestMeshStats : public QObject {
  Q_OBJECT
 private slots:
  void closedBox() {
    const auto s = computeMeshStats(box(1, 2, 3));
    QVERIFY(s.watertight);
    QCOMPARE(s.boundaryEdges, size_t(0));
    QCOMPARE(s.nonManifoldEdges, size_t(0));
    QCOMPARE(s.inconsistentEdges, size_t(0));
    QVERIFY(std::abs(s.areaM2 - 22.0) < 1e-12);
    QVERIFY(std::abs(s.volumeM3 - 6.0) < 1e-12);
  }
  void flippedTriangleIsInconsistent() {
    auto m = box(1, 1, 1);
    std::swap(m.triangles[0][1], m.triangles[0][2]);
    const auto s = computeMeshStats(m);
    QVERIFY(!s.watertight);
    QCOMPARE(s.inconsistentEdges, size_t(3));
  }
  void inwardBoxHasNegativeVolume() {
    auto m = box(1, 1, 1);
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
    const auto s = computeMeshStats(m);
    QVERIFY(s.watertight);  // consistently oriented, just inward
    QVERIFY(s.volumeM3 < 0);
  }
  void emptyMesh() {
    const auto s = computeMeshStats(Mesh{});
    QVERIFY(!s.watertight);
    QCOMPARE(s.triangles, size_t(0));
  }
  void cleanerJoinsAndDrops() {
    Mesh soup;  // a box as an STL-like soup: every corner repeated
    const auto b = box(1, 1, 1);
    for (const auto& t : b.triangles) {
      const int base = static_cast<int>(soup.vertices.size());
      for (int k = 0; k < 3; ++k) soup.vertices.push_back(b.vertices[t[k]]);
      soup.triangles.emplace_back(base, base + 1, base + 2);
    }
    soup.vertices.push_back({7, 7, 7});  // unused
    auto r = validateAndClean(soup);
    QVERIFY(r.ok());
    QCOMPARE(r->mergedVertices, size_t(36 - 8));
    QCOMPARE(r->removedUnused, size_t(1));
    QCOMPARE(soup.vertexCount(), size_t(8));
    QVERIFY(computeMeshStats(soup).watertight);
    Mesh bad = box(1, 1, 1);
    bad.triangles[2][1] = 99;
    QCOMPARE(validateAndClean(bad).error().code, ErrorCode::kCorruptData);
  }
};

QTEST_GUILESS_MAIN(TestMeshStats)
#include "tst_mesh_stats.moc"
