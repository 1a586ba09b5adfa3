// The 3D view's level of detail while the user drags: a 1 M point plan with over 1,000 patches is drawn at
// half the resolution while the view moves and at full resolution and detail when it stops; a click picks
// on the full-resolution view, a small drag turns the camera a little (no jump when the resolution
// changes), screenshots are full size, the benchmark orbit reports what it drew, and a scratch's marker
// carries its axis line, drawn in the marker's colour, highlighted with it and picked anywhere along it.
// Needs an X display with OpenGL (run under xvfb-run).
#include <QSignalSpy>
#include <QSurfaceFormat>
#include <QtTest>
#include <cmath>
#include <limits>
#include <memory>
#include <numeric>
#include <random>

#include "core/cell/cell_description.h"
#include "core/mesh/demo_parts.h"
#include "core/planning/scan_plan.h"
#include "ui/views/part_view.h"
#include "ui_test_support.h"

using specscan::ui::PartView;

static void setVtkSurfaceFormat() {
  QSurfaceFormat::setDefaultFormat(PartView::defaultSurfaceFormat());
}
Q_CONSTRUCTOR_FUNCTION(setVtkSurfaceFormat)

namespace {

using specscan::uitest::outputDir;
using specscan::uitest::waitFor;

constexpr int kCloudPoints = 1000000;
constexpr int kPatches = 1200;
constexpr int kRegions = 40;

/// A plan over the mirror housing without running the planner: `kCloudPoints` points spread over its
/// triangles (seeded), regions by position, `kPatches` small patches lying on the surface.
specscan::core::ScanPlan syntheticPlan(const specscan::core::Mesh& mesh) {
  specscan::core::ScanPlan plan;
  std::mt19937_64 rng(20261213);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<size_t> triangle(0, mesh.triangles.size() - 1);
  plan.points.reserve(kCloudPoints);
  plan.normals.reserve(kCloudPoints);
  plan.regions.labels.reserve(kCloudPoints);
  for (int i = 0; i < kCloudPoints; ++i) {
    const Eigen::Vector3i& t = mesh.triangles[triangle(rng)];
    const Eigen::Vector3d a = mesh.vertices[static_cast<size_t>(t.x())];
    const Eigen::Vector3d b = mesh.vertices[static_cast<size_t>(t.y())];
    const Eigen::Vector3d c = mesh.vertices[static_cast<size_t>(t.z())];
    double u = unit(rng), v = unit(rng);
    if (u + v > 1.0) {
      u = 1.0 - u;
      v = 1.0 - v;
    }
    plan.points.push_back(a + u * (b - a) + v * (c - a));
    const Eigen::Vector3d n = (b - a).cross(c - a);
    plan.normals.push_back(n.norm() > 0.0 ? Eigen::Vector3d(n.normalized()) : Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d& p = plan.points.back();
    plan.regions.labels.push_back(static_cast<int>(std::floor((p.x() + 0.2) / 0.01)) % kRegions);
  }
  plan.stats.regions = kRegions;
  for (int k = 0; k < kPatches; ++k) {
    const size_t i = static_cast<size_t>(k) * (kCloudPoints / kPatches);
    specscan::core::Patch patch;
    patch.region = plan.regions.labels[i];
    patch.normal = plan.normals[i];
    patch.T_part_patch.linear() =
        Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), patch.normal).toRotationMatrix();
    patch.T_part_patch.translation() = plan.points[i];
    patch.lengthM = 0.02;
    patch.widthM = 0.006;
    patch.points = {static_cast<int>(i)};
    patch.T_part_cameraStart = patch.T_part_patch * Eigen::Translation3d(0, 0, 0.1);
    patch.T_part_cameraEnd = patch.T_part_patch * Eigen::Translation3d(0.02, 0, 0.1);
    plan.patches.push_back(patch);
  }
  plan.stats.patches = plan.patches.size();
  return plan;
}

/// Fraction of pixels whose colour differs by more than 40 (sum over R, G, B) between two frames.
double changedFraction(const QImage& a, const QImage& b) {
  const QImage x = a.convertToFormat(QImage::Format_RGB32);
  const QImage y = b.convertToFormat(QImage::Format_RGB32);
  if (x.size() != y.size() || x.isNull()) return 1.0;
  qint64 changed = 0;
  for (int r = 0; r < x.height(); ++r) {
    const auto* p = reinterpret_cast<const QRgb*>(x.constScanLine(r));
    const auto* q = reinterpret_cast<const QRgb*>(y.constScanLine(r));
    for (int c = 0; c < x.width(); ++c) {
      const int d = std::abs(qRed(p[c]) - qRed(q[c])) + std::abs(qGreen(p[c]) - qGreen(q[c])) +
                    std::abs(qBlue(p[c]) - qBlue(q[c]));
      if (d > 40) ++changed;
    }
  }
  return static_cast<double>(changed) / (static_cast<double>(x.width()) * x.height());
}

double mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

}  // namespace

class TestPartViewLod : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase();
  void dragDrawsAtHalfResolutionThenFullAgain();
  void smallDragTurnsTheCameraALittle();
  void clickPicksOnTheFullResolutionView();
  void screenshotWhileDraggingIsFullSize();
  void benchmarkOrbitReportsSizeAndCpuTime();
  void scratchAxisIsDrawnHighlightedAndPickedAlongItsLength();
  void badInputsChangeNothing();
  void viewThatWasNeverShownDoesNotCrash();
  void cleanupTestCase();

 private:
  std::unique_ptr<PartView> view_;
  std::shared_ptr<const PartView::PreparedPlan> plan_;
  QSize fullSize_;
  Eigen::Vector3d front_ = Eigen::Vector3d::Zero();  ///< the plan's point nearest the default camera

  double changedByDrag(int dx);

  void waitStill() {
    QVERIFY(waitFor([&] { return !view_->isInteracting(); }, 3000));
  }
};

void TestPartViewLod::initTestCase() {
  const specscan::core::Mesh mesh = specscan::core::makeMirrorHousing();
  const specscan::core::ScanPlan plan = syntheticPlan(mesh);
  QElapsedTimer clock;
  clock.start();
  // resetCamera() looks along -(0.55, -1, 0.75): nothing of the part lies in front of this point.
  const Eigen::Vector3d towardsCamera = Eigen::Vector3d(0.55, -1.0, 0.75).normalized();
  for (const Eigen::Vector3d& q : plan.points)
    if (q.dot(towardsCamera) > front_.dot(towardsCamera)) front_ = q;
  plan_ = PartView::preparePlan(plan, specscan::core::CellDescription());
  qInfo("preparePlan (1 M points, %d patches): %lld ms", kPatches, static_cast<long long>(clock.elapsed()));
  view_ = std::make_unique<PartView>();
  view_->resize(960, 840);
  view_->show();
  QVERIFY(QTest::qWaitForWindowExposed(view_.get()));
  view_->showPart(PartView::prepare(mesh), QStringLiteral("demo:mirror"));
  view_->showPlan(plan_);
  QVERIFY(view_->hasPlan());
  view_->grabFramebuffer();  // the first frame uploads the layers
  fullSize_ = view_->renderWidget()->size() * view_->renderWidget()->devicePixelRatioF();
  QCOMPARE(view_->renderSize(), fullSize_);
}

void TestPartViewLod::dragDrawsAtHalfResolutionThenFullAgain() {
  QWidget* gl = view_->renderWidget();
  const QPoint p = gl->rect().center() + QPoint(30, 20);
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, p);
  QVERIFY(view_->isInteracting());
  const QSize half = view_->renderSize();
  QVERIFY2(std::abs(half.width() - fullSize_.width() / 2) <= 1 &&
               std::abs(half.height() - fullSize_.height() / 2) <= 1,
           qPrintable(QStringLiteral("drag size %1x%2 of %3x%4")
                          .arg(half.width())
                          .arg(half.height())
                          .arg(fullSize_.width())
                          .arg(fullSize_.height())));
  QTest::mouseMove(gl, p + QPoint(25, 0));
  QTest::mouseMove(gl, p + QPoint(50, 5));
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, p + QPoint(50, 5));
  waitStill();
  QCOMPARE(view_->renderSize(), fullSize_);
  const QImage frame = view_->grabFramebuffer();
  QCOMPARE(frame.size(), fullSize_);
  view_->resetCamera();
}

/// The frame before and after a drag of `dx` px (left button, from the middle), once the view is still.
double TestPartViewLod::changedByDrag(int dx) {
  view_->resetCamera();
  const QImage before = view_->grabFramebuffer();
  QWidget* gl = view_->renderWidget();
  const QPoint p = gl->rect().center() + QPoint(-40, 10);
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, p);
  QTest::mouseMove(gl, p + QPoint(dx / 2, 0));
  QTest::mouseMove(gl, p + QPoint(dx, 0));
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, p + QPoint(dx, 0));
  if (!waitFor([&] { return !view_->isInteracting(); }, 3000)) return 1.0;
  return changedFraction(before, view_->grabFramebuffer());
}

void TestPartViewLod::smallDragTurnsTheCameraALittle() {
  // The part alone (the speckle of a million region points changes with any turn at all).
  view_->showPlan(nullptr);
  const double small = changedByDrag(4);
  const double large = changedByDrag(120);
  view_->showPlan(plan_);
  view_->resetCamera();
  // A 4 px drag turns the camera by about 2 degrees; the press recorded in full-resolution pixels but read
  // in half-resolution ones would turn it by about 90, more than the 120 px drag.
  qInfo("a 4 px drag changed %.1f %% of the pixels, a 120 px drag %.1f %%", 100.0 * small, 100.0 * large);
  QVERIFY2(small < 0.1 && small < 0.5 * large, qPrintable(QString::number(small)));
}

void TestPartViewLod::clickPicksOnTheFullResolutionView() {
  view_->resetCamera();
  view_->grabFramebuffer();
  QSignalSpy regions(view_.get(), &PartView::regionPicked);
  QSignalSpy patches(view_.get(), &PartView::patchPicked);
  QSignalSpy cleared(view_.get(), &PartView::pickCleared);
  QWidget* gl = view_->renderWidget();
  // The part fills the middle of the view: a click there hits the region cloud or a patch outline.
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, gl->rect().center());
  QVERIFY(view_->isInteracting());
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, gl->rect().center());
  QCOMPARE(view_->renderSize(), fullSize_);
  QCOMPARE(regions.size() + patches.size(), 1);
  QVERIFY(cleared.isEmpty());
  if (!regions.isEmpty()) {
    const int region = regions.first().first().toInt();
    QVERIFY(region >= 0 && region < kRegions);
  }
  // A corner is background: the pick is cleared.
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, QPoint(4, 4));
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, QPoint(4, 4));
  QCOMPARE(cleared.size(), 1);
  waitStill();
}

void TestPartViewLod::screenshotWhileDraggingIsFullSize() {
  QWidget* gl = view_->renderWidget();
  const QPoint p = gl->rect().center();
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, p);
  QTest::mouseMove(gl, p + QPoint(10, 0));
  QVERIFY(view_->isInteracting());
  const QImage frame = view_->grabFramebuffer();
  QCOMPARE(frame.size(), fullSize_);
  QVERIFY(!view_->isInteracting());
  QCOMPARE(view_->renderSize(), fullSize_);
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, p + QPoint(10, 0));
  waitStill();
  view_->resetCamera();
}

void TestPartViewLod::benchmarkOrbitReportsSizeAndCpuTime() {
  PartView::OrbitStats drag;
  const std::vector<double> ms = view_->benchmarkOrbit(12, true, &drag);
  QCOMPARE(ms.size(), size_t{12});
  QCOMPARE(drag.cpuMs.size(), size_t{12});
  QVERIFY(std::abs(drag.renderedSize.width() - fullSize_.width() / 2) <= 1);
  QVERIFY(!view_->isInteracting());
  QCOMPARE(view_->renderSize(), fullSize_);
  PartView::OrbitStats still;
  const std::vector<double> stillMs = view_->benchmarkOrbit(3, false, &still);
  QCOMPARE(stillMs.size(), size_t{3});
  QCOMPARE(still.renderedSize, fullSize_);
  for (double v : ms) QVERIFY(v > 0.0 && std::isfinite(v));
  qInfo("drag frame %.1f ms (cpu %.1f ms) at %dx%d, still frame %.1f ms (cpu %.1f ms) at %dx%d", mean(ms),
        mean(drag.cpuMs), drag.renderedSize.width(), drag.renderedSize.height(), mean(stillMs),
        mean(still.cpuMs), still.renderedSize.width(), still.renderedSize.height());
  view_->resetCamera();
}

void TestPartViewLod::scratchAxisIsDrawnHighlightedAndPickedAlongItsLength() {
  // A scratch's marker with its axis, 5 mm in front of the part's nearest point and 20 mm long across the
  // view (so nothing hides it), and a second marker without one: one line, drawn in the marker's colour,
  // yellow when highlighted, picked 7 mm from its marker, where only the line is.
  using specscan::ui::OverlayLayer;
  const Eigen::Vector3d towardsCamera = Eigen::Vector3d(0.55, -1.0, 0.75).normalized();
  const Eigen::Vector3d across = Eigen::Vector3d::UnitZ().cross(towardsCamera).normalized();  // screen x
  const Eigen::Vector3d middle = front_ + 0.005 * towardsCamera;
  const std::vector<Eigen::Vector3d> points{middle, middle - 0.03 * across};
  const std::vector<QRgb> colours{PartView::defectClassColour(0).rgb(), PartView::defectClassColour(1).rgb()};
  std::vector<PartView::OverlayAxis> axes(2);
  axes[0] = {true, middle - 0.01 * across, middle + 0.01 * across};
  view_->setOverlay(OverlayLayer::kDefects, PartView::prepareOverlay(points, colours));
  QCOMPARE(view_->overlayAxisCount(OverlayLayer::kDefects), 0);
  view_->setOverlay(OverlayLayer::kDefects, PartView::prepareOverlay(points, colours, false, axes));
  QCOMPARE(view_->overlayPointCount(OverlayLayer::kDefects), 2);
  QCOMPARE(view_->overlayAxisCount(OverlayLayer::kDefects), 1);
  const QRgb green = qRgb(40, 200, 60);
  QVERIFY(view_->setOverlayColours(OverlayLayer::kDefects, {green, green}));
  QCOMPARE(view_->overlayAxisCount(OverlayLayer::kDefects), 1);

  // The view centred on the line 7 mm from the marker; pixels within 12 px of the middle of the frame.
  view_->resetCamera();
  const Eigen::Vector3d onLine = middle + 0.007 * across;
  view_->focusPoint(onLine);
  auto countNearMiddle = [&](const QImage& frame, auto&& isColour) {
    const QImage rgb = frame.convertToFormat(QImage::Format_RGB32);
    const int reach = static_cast<int>(12 * view_->devicePixelRatioF());
    int n = 0;
    for (int y = rgb.height() / 2 - reach; y <= rgb.height() / 2 + reach; ++y)
      for (int x = rgb.width() / 2 - reach; x <= rgb.width() / 2 + reach; ++x)
        if (rgb.rect().contains(x, y) && isColour(rgb.pixel(x, y))) ++n;
    return n;
  };
  auto isGreen = [](QRgb c) {
    return qGreen(c) > 120 && qGreen(c) > qRed(c) + 60 && qGreen(c) > qBlue(c) + 60;
  };
  auto isYellow = [](QRgb c) { return qRed(c) > 200 && qGreen(c) > 180 && qBlue(c) < 120; };
  QTest::qWait(100);  // the view renders at the next event-loop turn
  const QImage plain = view_->grabFramebuffer();
  const int greenLine = countNearMiddle(plain, isGreen);
  QVERIFY2(greenLine > 30, qPrintable(QString::number(greenLine)));
  view_->setHighlightedDefect(0);
  QCOMPARE(view_->highlightedDefect(), 0);
  QTest::qWait(100);
  const QImage highlighted = view_->grabFramebuffer();
  QVERIFY(highlighted.save(outputDir() + QStringLiteral("/scratch_axis.png")));
  const int yellowLine = countNearMiddle(highlighted, isYellow);
  qInfo("scratch axis near the middle of the view: %d green px, %d yellow px highlighted", greenLine,
        yellowLine);
  QVERIFY2(yellowLine > 30, qPrintable(QString::number(yellowLine)));
  QCOMPARE(countNearMiddle(plain, isYellow), 0);

  // A click on the line, far from any marker, picks its defect; off the line nothing is picked.
  QSignalSpy picked(view_.get(), &PartView::defectPicked);
  QWidget* gl = view_->renderWidget();
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, gl->rect().center());
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, gl->rect().center());
  QCOMPARE(picked.size(), 1);
  QCOMPARE(picked.first().first().toInt(), 0);
  const QPoint offLine = gl->rect().center() + QPoint(0, 40);
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, offLine);
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, offLine);
  QCOMPARE(picked.size(), 1);
  view_->clearHighlightedDefect();
  view_->resetCamera();
  waitStill();

  // Bad axes are left out, the indices stay those of the points.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<PartView::OverlayAxis> bad(3);
  bad[0] = {true, middle, middle};                                    // no length
  bad[1] = {true, middle, Eigen::Vector3d(nan, 0.0, 0.0)};            // non-finite end
  bad[2] = {true, middle, middle + Eigen::Vector3d::UnitX() * 0.01};  // its marker is non-finite
  const std::vector<Eigen::Vector3d> badPoints{middle, middle, Eigen::Vector3d(nan, nan, nan)};
  view_->setOverlay(OverlayLayer::kDefects, PartView::prepareOverlay(badPoints, {}, false, bad));
  QCOMPARE(view_->overlayPointCount(OverlayLayer::kDefects), 2);
  QCOMPARE(view_->overlayAxisCount(OverlayLayer::kDefects), 0);
  view_->setOverlay(OverlayLayer::kDefects,
                    PartView::prepareOverlay(points, colours, false, bad));  // sizes differ
  QCOMPARE(view_->overlayAxisCount(OverlayLayer::kDefects), 0);
  QVERIFY(!view_->setOverlayColours(OverlayLayer::kDefects, {qRgb(1, 2, 3)}));
  view_->setOverlay(OverlayLayer::kDefects, nullptr);
  QCOMPARE(view_->overlayAxisCount(OverlayLayer::kDefects), 0);
  view_->grabFramebuffer();
}

void TestPartViewLod::badInputsChangeNothing() {
  PartView::OrbitStats stats;
  QVERIFY(view_->benchmarkOrbit(0, true, &stats).empty());
  QVERIFY(view_->benchmarkOrbit(-5, false).empty());
  QVERIFY(!view_->isInteracting());
  QCOMPARE(view_->renderSize(), fullSize_);
  // Removing the plan while the view moves: the part alone, still full size afterwards.
  QWidget* gl = view_->renderWidget();
  QTest::mousePress(gl, Qt::LeftButton, Qt::NoModifier, gl->rect().center());
  view_->showPlan(nullptr);
  QTest::mouseMove(gl, gl->rect().center() + QPoint(8, 0));
  QTest::mouseRelease(gl, Qt::LeftButton, Qt::NoModifier, gl->rect().center() + QPoint(8, 0));
  waitStill();
  QVERIFY(!view_->hasPlan());
  QCOMPARE(view_->renderSize(), fullSize_);
  QCOMPARE(view_->grabFramebuffer().size(), fullSize_);
}

void TestPartViewLod::viewThatWasNeverShownDoesNotCrash() {
  PartView hidden;
  hidden.resize(320, 240);
  const std::vector<double> ms = hidden.benchmarkOrbit(2, true);
  QCOMPARE(ms.size(), size_t{2});
  QVERIFY(!hidden.isInteracting());
}

void TestPartViewLod::cleanupTestCase() {
  view_.reset();
}

QTEST_MAIN(TestPartViewLod)
#include "tst_part_view_lod.moc"
