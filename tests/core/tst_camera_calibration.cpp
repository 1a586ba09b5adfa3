// Area-camera intrinsics from rendered board images; the renderer and the corner detector against the exact
// projections; intrinsics JSON; board spec parsing and printing.
#include <QtTest>

#include <array>
#include <cmath>

#include "core/calibration/calibration_board.h"
#include "core/calibration/camera_calibration.h"
#include "core/calibration/synthetic_calibration.h"

using namespace specscan::core;

namespace {

// The outer corners of marker `index` (row by row), board frame, in the order of detectBoardMarkers().
std::array<Eigen::Vector3d, 4> markerCorners(const BoardSpec& b, int index) {
  const double pitch = b.markerLengthM + b.separationM, l = b.markerLengthM;
  const double x = (index % b.markersX) * pitch, y = (index / b.markersX) * pitch;
  return {Eigen::Vector3d(x, y, 0), Eigen::Vector3d(x + l, y, 0), Eigen::Vector3d(x + l, y + l, 0),
          Eigen::Vector3d(x, y + l, 0)};
}

}  // namespace

class TestCameraCalibration : public QObject {
  Q_OBJECT

 private slots:
  // Noise-free renders: every detected marker corner lies on the projection of the board's object point
  // (no half-pixel offset, no shrinking of the markers, no jumps to bit corners under steep tilt).
  void renderedCornersMatchProjections_data() {
    QTest::addColumn<int>("seed");
    QTest::addColumn<double>("maxTiltDeg");
    QTest::newRow("hand-eye poses, 35 deg") << 7 << 35.0;
    QTest::newRow("intrinsics poses, 45 deg") << 3 << 45.0;
  }
  void renderedCornersMatchProjections() {
    QFETCH(int, seed);
    QFETCH(double, maxTiltDeg);
    SyntheticCalibrationParams p;
    p.poses = 15;
    p.seed = static_cast<std::uint64_t>(seed);
    p.maxTiltRad = maxTiltDeg * M_PI / 180.0;
    p.intrinsics.fx = 580;
    p.intrinsics.fy = 575;
    p.intrinsics.cx = 322;
    p.intrinsics.cy = 236;
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    double sumSq = 0, worst = 0;
    int n = 0;
    for (size_t i = 0; i < set->images.size(); ++i) {
      const Eigen::Isometry3d T_camera_board =
          p.T_base_camera.inverse() * set->T_base_flange_true[i] * p.T_flange_board;
      auto markers = detectBoardMarkers(set->images[i].view(), p.board, &p.intrinsics);
      QVERIFY2(markers.ok(), markers.ok() ? "" : markers.error().toString().c_str());
      QCOMPARE(static_cast<int>(markers->size()), p.board.markersX * p.board.markersY);
      for (const auto& m : *markers) {
        const auto object = markerCorners(p.board, m.id - p.board.firstId);
        for (int k = 0; k < 4; ++k) {
          const Eigen::Vector3d q = T_camera_board * object[k];
          const Eigen::Vector2d projected(p.intrinsics.fx * q.x() / q.z() + p.intrinsics.cx,
                                          p.intrinsics.fy * q.y() / q.z() + p.intrinsics.cy);
          const Eigen::Vector2d d = m.corners_px[k] - projected;
          sum += d;
          sumSq += d.squaredNorm();
          worst = std::max(worst, d.norm());
          ++n;
        }
      }
    }
    const Eigen::Vector2d mean = sum / n;
    const double rms = std::sqrt(sumSq / n);
    qInfo("%d corners: mean offset (%.4f, %.4f) px, rms %.4f px, max %.4f px", n, mean.x(), mean.y(), rms,
          worst);
    // Measured: mean 0.0001 px, rms 0.004 px, max 0.035 px.
    QVERIFY(mean.norm() < 0.002);
    QVERIFY(rms < 0.01);
    QVERIFY(worst < 0.07);

    // With a (small) distortion in the intrinsics the edges are straightened before the fit; on this
    // undistorted render that moves the corners by a small fraction of a pixel only.
    CameraIntrinsics distorted = p.intrinsics;
    distorted.distortion = {-0.02, 0, 0, 0, 0};
    auto plain = detectBoardMarkers(set->images[0].view(), p.board);
    auto curved = detectBoardMarkers(set->images[0].view(), p.board, &distorted);
    QVERIFY(plain.ok() && curved.ok());
    QCOMPARE(plain->size(), curved->size());
    double moved = 0;
    for (size_t m = 0; m < plain->size(); ++m)
      for (int k = 0; k < 4; ++k)
        moved = std::max(moved, ((*plain)[m].corners_px[k] - (*curved)[m].corners_px[k]).norm());
    qInfo("k1 = -0.02 moves the corners by up to %.4f px", moved);
    QVERIFY(moved < 0.2);
  }

  void recoversIntrinsics() {
    SyntheticCalibrationParams p;
    p.poses = 20;
    p.seed = 3;
    p.maxTiltRad = 45.0 * M_PI / 180.0;
    p.intrinsics.fx = 580;
    p.intrinsics.fy = 575;
    p.intrinsics.cx = 322;
    p.intrinsics.cy = 236;
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    std::vector<ImageView> views;
    for (const auto& img : set->images) views.push_back(img.view());
    CameraIntrinsics guess;  // the nominal 570 / 319.5 / 239.5
    CameraCalibrationOptions o;
    o.distortionTerms = 2;
    auto r = calibrateCamera(views, {}, p.board, guess, o);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    const auto& k = r->intrinsics;
    qInfo("fx %.2f fy %.2f cx %.2f cy %.2f k1 %.4f k2 %.4f rms %.3f px, %d images", k.fx, k.fy, k.cx, k.cy,
          k.distortion[0], k.distortion[1], r->rmsPx, r->imagesUsed);
    QCOMPARE(r->imagesUsed, 20);
    // Measured with the board's detectBoardMarkers() corners: fx 579.98, fy 574.98, cx 322.00, cy 236.00,
    // rms 0.004 px (true 580 / 575 / 322 / 236; OpenCV's own sub-pixel corners gave 578.7 / 573.5 / 321.3 /
    // 236.3 at 0.74 px). Bounds with margin for other platforms' OpenCV builds.
    QVERIFY(std::abs(k.fx - 580) < 0.3);
    QVERIFY(std::abs(k.fy - 575) < 0.3);
    QVERIFY(std::abs(k.cx - 322) < 0.3);
    QVERIFY(std::abs(k.cy - 236) < 0.3);
    QVERIFY(r->rmsPx < 0.05);
  }

  // ChArUco: the detected chessboard corners against the exact projections, and intrinsics from 20 renders.
  void charucoCornersAndIntrinsics() {
    SyntheticCalibrationParams p;
    p.poses = 20;
    p.seed = 3;
    p.maxTiltRad = 45.0 * M_PI / 180.0;
    p.intrinsics.fx = 580;
    p.intrinsics.fy = 575;
    p.intrinsics.cx = 322;
    p.intrinsics.cy = 236;
    p.board = BoardSpec::defaultCharuco();
    p.T_flange_board = SyntheticCalibrationParams::defaultFlangeBoard(p.board);
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    double sumSq = 0, worst = 0;
    Eigen::Vector2d meanOffset = Eigen::Vector2d::Zero();
    int n = 0;
    for (size_t i = 0; i < set->images.size(); ++i) {
      const Eigen::Isometry3d T_camera_board =
          p.T_base_camera.inverse() * set->T_base_flange_true[i] * p.T_flange_board;
      auto corners = detectCharucoCorners(set->images[i].view(), p.intrinsics, p.board);
      QVERIFY2(corners.ok(), corners.ok() ? "" : corners.error().toString().c_str());
      for (const auto& c : *corners) {
        const Eigen::Vector3d q = T_camera_board * c.point_board;
        const Eigen::Vector2d proj(p.intrinsics.fx * q.x() / q.z() + p.intrinsics.cx,
                                   p.intrinsics.fy * q.y() / q.z() + p.intrinsics.cy);
        const double e = (c.px - proj).norm();
        meanOffset += c.px - proj;
        sumSq += e * e;
        worst = std::max(worst, e);
        ++n;
      }
    }
    const double rms = std::sqrt(sumSq / std::max(1, n));
    meanOffset /= std::max(1, n);
    qInfo(
        "charuco: %d chessboard corners in %zu renders, mean offset (%.4f, %.4f) px, rms %.4f px, max %.4f "
        "px",
        n, set->images.size(), meanOffset.x(), meanOffset.y(), rms, worst);
    QVERIFY(n >= 15 * 15);
    // Measured (default 8 x 6 board, 45 deg tilts): 700 corners, mean offset (0.002, 0.002) px, rms 0.078 px,
    // max 0.31 px (the renderer's anti-aliased polygon fill grows each black square by about 0.2 px; the
    // saddle stays put, its shape does not).
    QVERIFY(meanOffset.norm() < 0.02);
    QVERIFY(rms < 0.15);
    QVERIFY(worst < 0.5);
    std::vector<ImageView> views;
    for (const auto& img : set->images) views.push_back(img.view());
    CameraIntrinsics guess;
    CameraCalibrationOptions o;
    o.distortionTerms = 2;
    auto r = calibrateCamera(views, {}, p.board, guess, o);
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    const auto& k = r->intrinsics;
    qInfo("charuco intrinsics: fx %.2f fy %.2f cx %.2f cy %.2f rms %.3f px, %d images", k.fx, k.fy, k.cx,
          k.cy, r->rmsPx, r->imagesUsed);
    QVERIFY(r->imagesUsed >= 18);
    // Measured: fx 579.19, fy 574.12, cx 321.74, cy 236.24, rms 0.074 px (true 580 / 575 / 322 / 236).
    QVERIFY(std::abs(k.fx - 580) < 1.5);
    QVERIFY(std::abs(k.fy - 575) < 1.5);
    QVERIFY(std::abs(k.cx - 322) < 1.5);
    QVERIFY(std::abs(k.cy - 236) < 1.5);
  }

  void tooFewImages() {
    SyntheticCalibrationParams p;
    p.poses = 4;
    p.posesWithoutBoard = {1};
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    std::vector<ImageView> views;
    for (const auto& img : set->images) views.push_back(img.view());
    auto r = calibrateCamera(views, {"a.png", "b.png", "c.png", "d.png"}, p.board, p.intrinsics);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kEmpty);
    QVERIFY2(r.error().message.find("only 3 images, need 5") != std::string::npos, r.error().message.c_str());
    // Wrong sizes and label counts.
    Image small(320, 240);
    auto s = calibrateCamera({small.view()}, {"small.png"}, p.board, p.intrinsics);
    QVERIFY(!s.ok());
    QVERIFY(s.error().message.find("small.png is 320 x 240") != std::string::npos);
    QVERIFY(!calibrateCamera(views, {"x"}, p.board, p.intrinsics).ok());
    CameraCalibrationOptions o;
    o.distortionTerms = 7;
    QVERIFY(!calibrateCamera(views, {}, p.board, p.intrinsics, o).ok());
  }

  void intrinsicsJson() {
    CameraIntrinsics k;
    k.fx = 571.25;
    k.distortion = {0.1, -0.02, 0, 0, 0.001};
    auto back = cameraIntrinsicsFromJson(cameraIntrinsicsToJson(k));
    QVERIFY(back.ok());
    QCOMPARE(back->fx, 571.25);
    QCOMPARE(back->distortion.size(), size_t(5));
    QVERIFY(!cameraIntrinsicsFromJson("[]").ok());
    QVERIFY(!cameraIntrinsicsFromJson("{\"fx\": 1}").ok());
    k.distortion = {0.1, 0.2};
    auto bad = validateCameraIntrinsics(k);
    QVERIFY(!bad.ok());
    QVERIFY(bad.error().message.find("0, 4, 5 or 8") != std::string::npos);
    k.distortion.clear();
    k.cx = 1000;
    QVERIFY(!validateCameraIntrinsics(k).ok());
  }

  void boardSpecs() {
    auto s = parseBoardSpec("5x4:0.03:0.006:DICT_4X4_50:2");
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().toString().c_str());
    QCOMPARE(s->markersX, 5);
    QCOMPARE(s->markersY, 4);
    QCOMPARE(s->markerLengthM, 0.03);
    QCOMPARE(s->firstId, 2);
    auto again = parseBoardSpec(boardSpecToString(*s));
    QVERIFY(again.ok());
    QCOMPARE(again->separationM, 0.006);
    auto json = boardSpecFromJson(boardSpecToJson(*s));
    QVERIFY(json.ok());
    QCOMPARE(json->dictionary, std::string("DICT_4X4_50"));
    for (const char* bad :
         {"", "4x3", "4x3:a:0.01", "4,3:0.04:0.01", "4x3:0.04:-1", "4x3:0.04:0.01:DICT_9X9",
          "10x10:0.04:0.01:DICT_4X4_50", "4x3:0.04:0.01:DICT_5X5_100:1.5", "1x1:0.04:0.01"}) {
      auto r = parseBoardSpec(bad);
      QVERIFY2(!r.ok(), bad);
      QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    }
    auto unknown = parseBoardSpec("4x3:0.04:0.01:DICT_9X9");
    QVERIFY(unknown.error().message.find("DICT_5X5_100") != std::string::npos);
  }

  void printableBoard() {
    BoardSpec s;
    auto img = drawBoardForPrinting(s, 5000, 0.01);  // 5 px/mm
    QVERIFY2(img.ok(), img.ok() ? "" : img.error().toString().c_str());
    QCOMPARE(img->width(), 950 + 100);
    QCOMPARE(img->height(), 700 + 100);
    // The printed board is found by the detector in a fronto-parallel view of itself.
    CameraIntrinsics k;
    k.width = img->width();
    k.height = img->height();
    k.cx = k.width / 2.0;
    k.cy = k.height / 2.0;
    auto obs = detectBoard(img->view(), k, s);
    QVERIFY2(obs.ok(), obs.ok() ? "" : obs.error().toString().c_str());
    QCOMPARE(obs->markersFound, 12);
    QVERIFY(!drawBoardForPrinting(s, 1).ok());
  }

  void detectionErrors() {
    BoardSpec s;
    CameraIntrinsics k;
    Image blank(640, 480);
    auto r = detectBoard(blank.view(), k, s);
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kNotFound);
    QVERIFY(r.error().message.find("board not found: 0") != std::string::npos);
    QVERIFY(!detectBoard(ImageView{}, k, s).ok());
    auto none = detectBoardMarkers(blank.view(), s, &k);
    QVERIFY(none.ok());
    QVERIFY(none->empty());
    auto empty = detectBoardMarkers(ImageView{}, s);
    QVERIFY(!empty.ok());
    QCOMPARE(empty.error().code, ErrorCode::kInvalidArgument);
    BoardSpec badSpec;
    badSpec.dictionary = "DICT_9X9";
    QVERIFY(!detectBoardMarkers(blank.view(), badSpec).ok());
    k.fx = 0;
    QVERIFY(!detectBoard(blank.view(), k, s).ok());
  }
};

QTEST_GUILESS_MAIN(TestCameraCalibration)
#include "tst_camera_calibration.moc"
