// Part defects: JSON round trip and validation, and the seeded random generator (on the surface,
// deterministic).
#include <QtTest>

#include <cmath>
#include <fstream>

#include "core/mesh/demo_parts.h"
#include "core/simulation/part_defects.h"

using namespace specscan::core;

namespace {

// Closest point on triangle abc to p (Ericson, Real-Time Collision Detection 5.1.5).
Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a,
                                  const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Eigen::Vector3d bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + d1 / (d1 - d3) * ab;
  const Eigen::Vector3d cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + d2 / (d2 - d6) * ac;
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0) return b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
  const double denom = 1.0 / (va + vb + vc);
  return a + ab * (vb * denom) + ac * (vc * denom);
}

double distanceToMesh(const Mesh& m, const Eigen::Vector3d& p) {
  double best = 1e30;
  for (const auto& t : m.triangles)
    best = std::min(best,
                    (p - closestOnTriangle(p, m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]])).norm());
  return best;
}

PartDefects sample() {
  PartDefects d;
  PartDefect s;
  s.type = DefectType::kScratch;
  s.points = {{0.01, 0.02, 0.03}, {0.0111111111111111, 0.0213, 0.0301}, {0.012, 0.023, 0.0305}};
  s.width = 6.123456789e-5;
  s.depth = 1e-5;
  PartDefect dent;
  dent.type = DefectType::kDent;
  dent.centre = {-0.02, 0.1 / 3.0, 0.05};
  dent.radius = 0.8e-3;
  dent.depth = 2e-5;
  PartDefect dust;
  dust.type = DefectType::kDust;
  dust.centre = {0.0, -0.01, 0.07};
  dust.radius = 7e-6;
  d.defects = {s, dent, dust};
  return d;
}

bool equal(const PartDefects& a, const PartDefects& b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i) {
    const PartDefect &x = a.defects[i], &y = b.defects[i];
    if (x.type != y.type || x.points != y.points || x.centre != y.centre || x.width != y.width ||
        x.radius != y.radius || x.depth != y.depth)
      return false;
  }
  return true;
}

}  // namespace

class TestPartDefects : public QObject {
  Q_OBJECT
 private slots:
  void jsonRoundTripIsExact() {
    const PartDefects d = sample();
    auto back = partDefectsFromJson(partDefectsToJson(d));
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().toString().c_str());
    QVERIFY(equal(d, *back));
  }

  void fileRoundTrip() {
    const std::string path = std::string(SPECSCAN_TEST_OUTPUT_DIR) + "/part_defects_roundtrip.json";
    QVERIFY(savePartDefects(sample(), path).ok());
    auto back = loadPartDefects(path);
    QVERIFY(back.ok());
    QVERIFY(equal(sample(), *back));
    auto missing = loadPartDefects(std::string(SPECSCAN_TEST_OUTPUT_DIR) + "/no_such_defects.json");
    QVERIFY(!missing.ok());
    QCOMPARE(missing.error().code, ErrorCode::kNotFound);
  }

  void badJsonNamesTheField_data() {
    QTest::addColumn<QString>("text");
    QTest::addColumn<int>("code");
    QTest::addColumn<QString>("mentions");
    const int corrupt = static_cast<int>(ErrorCode::kCorruptData);
    const int invalid = static_cast<int>(ErrorCode::kInvalidArgument);
    QTest::newRow("not json") << "{\"format\": " << corrupt << "JSON";
    QTest::newRow("wrong format") << R"({"format":"other","version":1,"defects":[]})" << corrupt << "format";
    QTest::newRow("version 2") << R"({"format":"specscan-defects","version":2,"defects":[]})"
                               << static_cast<int>(ErrorCode::kUnsupportedFormat) << "version";
    QTest::newRow("no defects") << R"({"format":"specscan-defects","version":1})" << corrupt << "defects";
    QTest::newRow("bad type") << R"({"format":"specscan-defects","version":1,"defects":[{"type":"crack"}]})"
                              << corrupt << "defects[0].type";
    QTest::newRow("missing radius")
        << R"({"format":"specscan-defects","version":1,"defects":[{"type":"dust","centre":[0,0,0]}]})"
        << corrupt << "defects[0].radius";
    QTest::newRow("bad centre")
        << R"({"format":"specscan-defects","version":1,"defects":[{"type":"dent","centre":[0,0],"radius":1e-3,"depth":0}]})"
        << corrupt << "defects[0].centre";
    QTest::newRow("negative width")
        << R"({"format":"specscan-defects","version":1,"defects":[{"type":"dust","centre":[0,0,0],"radius":1e-5},
              {"type":"scratch","points":[[0,0,0],[0.001,0,0]],"width":-1e-5,"depth":1e-6}]})"
        << invalid << "defects[1].width";
    QTest::newRow("one point scratch")
        << R"({"format":"specscan-defects","version":1,"defects":[{"type":"scratch","points":[[0,0,0]],"width":1e-5,"depth":1e-6}]})"
        << invalid << "defects[0].points";
    QTest::newRow("string radius")
        << R"({"format":"specscan-defects","version":1,"defects":[{"type":"dust","centre":[0,0,0],"radius":"big"}]})"
        << corrupt << "defects[0].radius";
  }
  void badJsonNamesTheField() {
    QFETCH(QString, text);
    QFETCH(int, code);
    QFETCH(QString, mentions);
    auto r = partDefectsFromJson(text.toStdString());
    QVERIFY(!r.ok());
    QCOMPARE(static_cast<int>(r.error().code), code);
    QVERIFY2(QString::fromStdString(r.error().message).contains(mentions), r.error().message.c_str());
  }

  void generatorPlacesEverythingOnTheSurface() {
    Mesh mesh = makeMirrorHousing(48);
    DefectCounts counts{5, 4, 20};
    DefectSizeRanges ranges;
    auto r = generateRandomDefects(mesh, counts, ranges, 7);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    QCOMPARE(static_cast<int>(r->size()), 29);
    double worst = 0.0;
    int scratches = 0, dents = 0, dust = 0;
    for (const PartDefect& d : r->defects) {
      if (d.type == DefectType::kScratch) {
        ++scratches;
        QVERIFY(d.points.size() >= 2);
        QVERIFY(d.width >= ranges.scratchWidthMin && d.width <= ranges.scratchWidthMax);
        QVERIFY(d.length() <= ranges.scratchLengthMax + 1e-9);
        for (const auto& p : d.points) worst = std::max(worst, distanceToMesh(mesh, p));
      } else {
        d.type == DefectType::kDent ? ++dents : ++dust;
        const bool dent = d.type == DefectType::kDent;
        QVERIFY(d.radius >= (dent ? ranges.dentRadiusMin : ranges.dustRadiusMin));
        QVERIFY(d.radius <= (dent ? ranges.dentRadiusMax : ranges.dustRadiusMax));
        worst = std::max(worst, distanceToMesh(mesh, d.centre));
      }
    }
    QCOMPARE(scratches, 5);
    QCOMPARE(dents, 4);
    QCOMPARE(dust, 20);
    qInfo("largest distance of a generated defect point to the mesh: %.3g m", worst);
    QVERIFY(worst < 1e-6);
    QVERIFY(validatePartDefects(*r).ok());
  }

  void generatorIsDeterministic() {
    Mesh mesh = makeMirrorHousing(32);
    auto a = generateRandomDefects(mesh, {3, 2, 5}, {}, 42);
    auto b = generateRandomDefects(mesh, {3, 2, 5}, {}, 42);
    auto c = generateRandomDefects(mesh, {3, 2, 5}, {}, 43);
    QVERIFY(a.ok() && b.ok() && c.ok());
    QVERIFY(equal(*a, *b));
    QVERIFY(!equal(*a, *c));
  }

  void generatorRejectsBadInput() {
    Mesh mesh = makeMirrorHousing(32);
    DefectSizeRanges bad;
    bad.dustRadiusMin = 2e-5;
    bad.dustRadiusMax = 1e-5;
    auto r = generateRandomDefects(mesh, {1, 1, 1}, bad, 1);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    QVERIFY(QString::fromStdString(r.error().message).contains("dustRadius"));
    auto neg = generateRandomDefects(mesh, {-1, 0, 0}, {}, 1);
    QVERIFY(!neg.ok());
    auto empty = generateRandomDefects(Mesh{}, {1, 0, 0}, {}, 1);
    QVERIFY(!empty.ok());
    QCOMPARE(empty.error().code, ErrorCode::kEmpty);
  }
};

QTEST_GUILESS_MAIN(TestPartDefects)
#include "tst_part_defects.moc"
