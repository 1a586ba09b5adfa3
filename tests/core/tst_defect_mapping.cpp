// Pixel -> 3D mapping: exact ray casting against the CAD and the paper's eq. 18, and merging across passes.
#include <QtTest>
#include <cmath>

#include "core/inspection/defect_mapping.h"
#include "core/mesh/demo_parts.h"

using namespace specscan::core;

namespace {

Mesh plate(double half) {
  Mesh m;
  m.vertices = {{-half, -half, 0}, {half, -half, 0}, {half, half, 0}, {-half, half, 0}};
  m.triangles = {{0, 1, 2}, {0, 2, 3}};
  m.computeNormals();
  return m;
}

// Camera at the working distance above z = 0 looking down (-z), travelling along +x, line along -y... as a
// plan makes it: camera x = travel, z = view.
Eigen::Isometry3d lookingDown(const CameraOptics& o, const Eigen::Vector3d& over) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  Eigen::Matrix3d R;
  R.col(0) = Eigen::Vector3d::UnitX();
  R.col(2) = -Eigen::Vector3d::UnitZ();
  R.col(1) = R.col(2).cross(R.col(0));
  T.linear() = R;
  T.translation() = over + o.workingDistanceM * Eigen::Vector3d::UnitZ();
  return T;
}

// A pass over the part's origin at 50 mm/s, the line rate giving square pixels.
PassGeometry passOverOrigin() {
  PassGeometry pass;
  pass.T_part_camera =
      constantSpeedPass(lookingDown(pass.optics, {0, 0, 0}), 0.05, pass.optics.lineRateHz(0.05));
  return pass;
}

}  // namespace

class TestDefectMapping : public QObject {
  Q_OBJECT
 private slots:
  // On a flat surface at the working distance the two mappings agree: eq. 18 is exact there.
  void flatSurfaceExactEqualsPaper() {
    const Mesh m = plate(0.1);
    auto caster = RayCaster::build(m);
    QVERIFY(caster.ok());
    const PassGeometry pass = passOverOrigin();
    for (double column : {0.0, 100.0, 1023.5, 2047.0})
      for (double line : {0.0, 10.0, 5000.0}) {
        auto exact = mapPixelExact(pass, *caster, m, column, line);
        QVERIFY(exact.ok());
        QVERIFY(std::abs(exact->position.z()) < 1e-7);  // Embree works in single precision: 0.1 um
        const Eigen::Vector3d paper = mapPixelPaper(pass, column, line);
        QVERIFY2((exact->position - paper).norm() < 1e-7,
                 qPrintable(QString("%1 um").arg((exact->position - paper).norm() * 1e6)));
        QVERIFY((exact->normal - Eigen::Vector3d::UnitZ()).norm() < 1e-12);
      }
    // One line moves the camera by v / phi = V_F / n: square pixels.
    const auto a = mapPixelExact(pass, *caster, m, 1000, 0), b = mapPixelExact(pass, *caster, m, 1000, 1);
    QVERIFY(std::abs((b->position - a->position).norm() - pass.optics.pixelFootprintM()) < 1e-7);
  }
  // On a curved part the exact mapping lands on the surface; eq. 18 does not.
  void curvedSurface() {
    const Mesh bottle = makeBottle(96);
    auto caster = RayCaster::build(bottle);
    QVERIFY(caster.ok());
    PassGeometry pass;
    // Looking at the bottle's side (radius 35 mm) from +x at the working distance, travelling up +z.
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    Eigen::Matrix3d R;
    R.col(0) = Eigen::Vector3d::UnitZ();
    R.col(2) = -Eigen::Vector3d::UnitX();
    R.col(1) = R.col(2).cross(R.col(0));
    T.linear() = R;
    T.translation() = Eigen::Vector3d(0.035 + pass.optics.workingDistanceM, 0, 0.08);
    pass.T_part_camera = constantSpeedPass(T, 0.05, pass.optics.lineRateHz(0.05));
    double worstPaper = 0;
    for (double column : {0.0, 512.0, 1024.0, 1536.0, 2047.0}) {
      auto exact = mapPixelExact(pass, *caster, bottle, column, 100);
      QVERIFY(exact.ok());
      const double radius = std::hypot(exact->position.x(), exact->position.y());
      QVERIFY2(std::abs(radius - 0.035) < 2e-4, qPrintable(QString::number(radius)));  // on the faceted body
      worstPaper = std::max(worstPaper, (mapPixelPaper(pass, column, 100) - exact->position).norm());
    }
    qInfo("eq. 18 is off by up to %.3f mm at the edge of the line on a 35 mm radius", worstPaper * 1e3);
    QVERIFY(worstPaper > 1e-4);
  }
  void missReported() {
    const Mesh m = plate(0.001);
    auto caster = RayCaster::build(m);
    PassGeometry pass;
    pass.T_part_camera = constantSpeedPass(lookingDown(pass.optics, {0, 0, 0}), 0.05, 7000);
    auto r = mapPixelExact(pass, *caster, m, 0, 0);  // the line's end looks 7 mm sideways: off the 2 mm plate
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kNotFound);
  }
  void detectionSizeAndMerge() {
    const Mesh m = plate(0.1);
    auto caster = RayCaster::build(m);
    const PassGeometry pass = passOverOrigin();
    Detection d;
    d.box = PixelBox{1000, 200, 11, 11};
    d.score = 0.8;
    d.defectClass = DefectClass::kPit;
    auto mapped = mapDetection(pass, *caster, m, d, 3, 0);
    QVERIFY(mapped.ok());
    QVERIFY(std::abs(mapped->sizeM - std::sqrt(2.0) * 10 * pass.optics.pixelFootprintM()) < 1e-7);
    QCOMPARE(mapped->passes, std::vector<int>{3});

    MappedDefect a = *mapped, b = *mapped, c = *mapped;
    b.position += Eigen::Vector3d(0.0003, 0, 0);  // the same pit seen again from the next pass
    b.passes = {4};
    b.detections = {1};
    b.score = 0.9;
    b.defectClass = DefectClass::kScratch;
    c.position += Eigen::Vector3d(0.01, 0, 0);  // another defect 10 mm away
    c.detections = {2};
    const auto merged = mergeDefects({a, b, c}, 0.001);
    QCOMPARE(merged.size(), size_t(2));
    QCOMPARE(merged[0].passes, (std::vector<int>{3, 4}));
    QCOMPARE(merged[0].detections, (std::vector<int>{0, 1}));
    QCOMPARE(merged[0].score, 0.9);
    QCOMPARE(merged[0].defectClass, DefectClass::kScratch);
    QVERIFY((merged[0].position - (0.8 * a.position + 0.9 * b.position) / 1.7).norm() < 1e-12);
    QCOMPARE(merged[1].detections, std::vector<int>{2});
  }
  // A dent with a fitted rim circle maps at the circle's centre, beyond the image's side where it lies
  // there, and measures the circle's diameter; where that centre's ray misses the part, the box's centre.
  void fittedDentCentreAndSize() {
    const Mesh m = plate(0.1);
    auto caster = RayCaster::build(m);
    const PassGeometry pass = passOverOrigin();
    const double px = pass.optics.pixelFootprintM();
    Detection d;
    d.box = PixelBox{0, 300, 60, 200};  // cut by the line's start
    d.defectClass = DefectClass::kPit;
    d.centreX = -40.0;
    d.centreY = 400.0;
    d.circleRadiusPx = 100.0;
    auto mapped = mapDetection(pass, *caster, m, d, 0, 0);
    QVERIFY(mapped.ok());
    const Eigen::Vector3d expected = mapPixelPaper(pass, -40.0, 400.0);  // exact on a flat plate
    QVERIFY2((mapped->position - expected).norm() < 1e-7,
             qPrintable(QString("%1 um").arg((mapped->position - expected).norm() * 1e6)));
    QVERIFY(std::abs(mapped->sizeM - 200.0 * px) < 1e-7);

    const Mesh small = plate(0.004);  // 8 mm: the line's start (7 mm sideways) and the centre beyond it miss
    auto smallCaster = RayCaster::build(small);
    QVERIFY(smallCaster.ok());
    Detection e = d;
    e.box = PixelBox{900, 300, 60, 200};
    e.centreX = -40.0;
    auto fallback = mapDetection(pass, *smallCaster, small, e, 0, 0);
    QVERIFY(fallback.ok());
    QVERIFY((fallback->position - mapPixelPaper(pass, 929.5, 399.5)).norm() < 1e-7);
  }
  // A scratch's mapped axis runs between its oriented box's ends.
  void scratchAxisIsMapped() {
    const Mesh m = plate(0.1);
    auto caster = RayCaster::build(m);
    const PassGeometry pass = passOverOrigin();
    Detection d;
    d.box = PixelBox{900, 100, 201, 9};
    d.defectClass = DefectClass::kScratch;
    d.orientedBox = {1000.0, 104.0, 200.0, 8.0, 0.0};
    auto mapped = mapDetection(pass, *caster, m, d, 0, 0);
    QVERIFY(mapped.ok());
    QVERIFY((mapped->endA - mapPixelPaper(pass, 900.0, 104.0)).norm() < 1e-7);
    QVERIFY((mapped->endB - mapPixelPaper(pass, 1100.0, 104.0)).norm() < 1e-7);
    d.defectClass = DefectClass::kPit;  // any other class: no axis
    auto pit = mapDetection(pass, *caster, m, d, 0, 0);
    QVERIFY(pit.ok());
    QVERIFY(pit->endA == pit->position && pit->endB == pit->position);
  }

  // Pieces of one long scratch that overlapping passes each see in part are one defect; crossing and
  // parallel scratches, and a dent on a scratch, are not.
  void scratchPiecesMergeByTheirAxes() {
    auto scratch = [](Eigen::Vector3d a, Eigen::Vector3d b, int id) {
      MappedDefect d;
      d.position = 0.5 * (a + b);
      d.normal = Eigen::Vector3d::UnitZ();
      d.endA = a;
      d.endB = b;
      d.sizeM = (b - a).norm();
      d.defectClass = DefectClass::kScratch;
      d.score = 0.5;
      d.passes = {id};
      d.detections = {id};
      return d;
    };
    const double mm = 1e-3;
    // A 12 mm scratch along x seen as 0-7 mm and 5-12 mm (centres 5 mm apart), 0.1 mm apart laterally.
    const MappedDefect a = scratch({0, 0, 0}, {7 * mm, 0, 0}, 0);
    const MappedDefect b = scratch({5 * mm, 0.1 * mm, 0}, {12 * mm, 0.1 * mm, 0}, 1);
    auto merged = mergeDefects({a, b}, 2 * mm);
    QCOMPARE(merged.size(), size_t(1));
    QVERIFY(std::abs(merged[0].sizeM - (b.endB - a.endA).norm()) < 1e-12);
    QVERIFY(std::abs((merged[0].endB - merged[0].endA).norm() - merged[0].sizeM) < 1e-12);
    QCOMPARE(merged[0].detections, (std::vector<int>{0, 1}));
    // The same pieces merged by their positions alone (5 mm apart) stay two.
    MappedDefect pa = a, pb = b;
    pa.endA = pa.endB = pa.position;
    pb.endA = pb.endB = pb.position;
    QCOMPARE(mergeDefects({pa, pb}, 2 * mm).size(), size_t(2));
    // A short piece (1 mm) on the long axis, 3 mm from its centre, joins it.
    const MappedDefect shortPiece = scratch({6 * mm, 0.05 * mm, 0}, {7 * mm, 0.05 * mm, 0}, 2);
    QCOMPARE(mergeDefects({a, shortPiece}, 2 * mm).size(), size_t(1));
    // A scratch crossing at 90 degrees, one running parallel 1 mm away: three defects.
    const MappedDefect crossing = scratch({3 * mm, -4 * mm, 0}, {3 * mm, 4 * mm, 0}, 3);
    const MappedDefect parallel = scratch({0, 1 * mm, 0}, {7 * mm, 1 * mm, 0}, 4);
    QCOMPARE(mergeDefects({a, crossing, parallel}, 2 * mm).size(), size_t(3));
    // A dent whose centre lies on the scratch, 3 mm from the scratch's centre: two.
    MappedDefect dent;
    dent.position = Eigen::Vector3d(6.5 * mm, 0, 0);
    dent.normal = Eigen::Vector3d::UnitZ();
    dent.endA = dent.endB = dent.position;
    dent.defectClass = DefectClass::kPit;
    dent.detections = {5};
    QCOMPARE(mergeDefects({a, dent}, 2 * mm).size(), size_t(2));
  }
};

QTEST_GUILESS_MAIN(TestDefectMapping)
#include "tst_defect_mapping.moc"
