// Eye-to-hand calibration of the depth camera: exact recovery from exact poses, accuracy from rendered images
// with and without noise, every solver, pose-diversity checks, skipped images, data set errors, the cell
// file.
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "core/calibration/calibration_dataset.h"
#include "core/calibration/hand_eye.h"
#include "core/calibration/synthetic_calibration.h"
#include "core/cell/cell_description.h"

using namespace specscan::core;

namespace {

constexpr double kDeg = M_PI / 180.0;

double positionError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return (a.translation() - b.translation()).norm();
}
double rotationError(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b) {
  return Eigen::AngleAxisd(a.linear().transpose() * b.linear()).angle();
}

// Samples whose T_camera_board is computed from the ground truth (no images): the solver alone.
std::vector<HandEyeSample> exactSamples(const SyntheticCalibrationParams& p,
                                        const SyntheticCalibrationSet& set) {
  std::vector<HandEyeSample> s;
  for (size_t i = 0; i < set.dataset.poses.size(); ++i)
    s.push_back({set.dataset.poses[i].image, set.dataset.poses[i].T_base_flange,
                 p.T_base_camera.inverse() * set.T_base_flange_true[i] * p.T_flange_board});
  return s;
}

// Samples from the rendered images (detection included).
std::vector<HandEyeSample> detectedSamples(const SyntheticCalibrationParams& p,
                                           const SyntheticCalibrationSet& set) {
  std::vector<HandEyeSample> s;
  for (size_t i = 0; i < set.images.size(); ++i) {
    auto obs = detectBoard(set.images[i].view(), p.intrinsics, p.board);
    if (obs)
      s.push_back({set.dataset.poses[i].image, set.dataset.poses[i].T_base_flange, obs->T_camera_board});
  }
  return s;
}

HandEyeOptions options(HandEyeMethod m, const BoardSpec& board) {
  HandEyeOptions o;
  o.method = m;
  o.residualPoint_board = board.centre_board();
  return o;
}

// OpenCV 4.6's Tsai and Daniilidis solvers break down on eye-to-hand data with the inverted robot poses
// (measured here: errors of decimetres, caught as a "degenerate result"); they are reported, not bounded.
bool unreliable(HandEyeMethod m) {
  return m == HandEyeMethod::kTsai || m == HandEyeMethod::kDaniilidis;
}

}  // namespace

class TestHandEye : public QObject {
  Q_OBJECT

 private slots:
  void methodNames() {
    for (auto m :
         {HandEyeMethod::kTsai, HandEyeMethod::kPark, HandEyeMethod::kHoraud, HandEyeMethod::kAndreff,
          HandEyeMethod::kDaniilidis, HandEyeMethod::kShah, HandEyeMethod::kLi}) {
      auto back = handEyeMethodFromName(handEyeMethodName(m));
      QVERIFY(back.ok());
      QVERIFY(*back == m);
    }
    auto bad = handEyeMethodFromName("magic");
    QVERIFY(!bad.ok());
    QVERIFY(bad.error().message.find("park") != std::string::npos);
  }

  // The solver on exact pose pairs recovers the transform to rounding, for every method.
  void exactPosesEveryMethod() {
    SyntheticCalibrationParams p;
    p.poses = 10;
    auto set = generateSyntheticCalibration(p);
    QVERIFY2(set.ok(), set.ok() ? "" : set.error().toString().c_str());
    const auto samples = exactSamples(p, *set);
    {
      auto img = renderBoardImage(p.board, p.intrinsics, samples[0].T_camera_board);
      QVERIFY(img.ok());
      QVERIFY(saveImage(img->view(), std::string(SPECSCAN_TEST_OUTPUT_DIR) + "/hand_eye_pose0.png").ok());
    }
    for (auto m :
         {HandEyeMethod::kTsai, HandEyeMethod::kPark, HandEyeMethod::kHoraud, HandEyeMethod::kAndreff,
          HandEyeMethod::kDaniilidis, HandEyeMethod::kShah, HandEyeMethod::kLi}) {
      auto r = solveEyeToHand(samples, options(m, p.board));
      if (unreliable(m) && !r.ok()) {
        qInfo("exact poses, %-10s: %s", handEyeMethodName(m), r.error().message.c_str());
        QVERIFY(r.error().message.find("degenerate result") != std::string::npos);
        continue;
      }
      QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
      const double dp = positionError(r->T_base_camera, p.T_base_camera);
      const double dr = rotationError(r->T_base_camera, p.T_base_camera);
      qInfo("exact poses, %-10s: T_base_camera error %.3g m, %.3g rad; T_flange_board %.3g m; rms %.3g m",
            handEyeMethodName(m), dp, dr, positionError(r->T_flange_board, p.T_flange_board),
            r->rmsPositionM);
      if (unreliable(m)) continue;
      QVERIFY(dp < 1e-6);
      QVERIFY(dr < 1e-6);
      QVERIFY(positionError(r->T_flange_board, p.T_flange_board) < 1e-6);
      QVERIFY(rotationError(r->T_flange_board, p.T_flange_board) < 1e-6);
      QVERIFY(r->rmsPositionM < 1e-6);
      QCOMPARE(r->posesUsed, 10);
    }
  }

  // From rendered images: without noise, then with 0.5 px corner noise and robot noise. Every solver is run
  // and reported before the bounded ones are checked.
  void renderedImages_data() {
    QTest::addColumn<double>("noisePx");
    QTest::addColumn<double>("robotNoiseM");
    QTest::addColumn<double>("maxErrorM");
    QTest::addColumn<double>("maxErrorRad");
    // Bounds: about twice the largest error measured over Park, Horaud, Shah and Li (docs/calibration.md).
    // Noise-free, the detected corners match the projections to 0.02 px RMS, so only the rounding of the
    // renderer and the detector is left. With 0.5 px corner noise, every board pose is off by about
    // 0.5 mm / 0.26 deg (median); seed 7 is the worst of seeds 1-20 in rotation (median 0.17 deg).
    QTest::newRow("no noise") << 0.0 << 0.0 << 0.012e-3 << 0.001 * kDeg;
    QTest::newRow("0.5 px") << 0.5 << 0.0 << 4e-3 << 0.8 * kDeg;
    QTest::newRow("0.5 px + robot 0.1 mm") << 0.5 << 1e-4 << 4e-3 << 0.8 * kDeg;
  }
  void renderedImages() {
    QFETCH(double, noisePx);
    QFETCH(double, robotNoiseM);
    QFETCH(double, maxErrorM);
    QFETCH(double, maxErrorRad);
    SyntheticCalibrationParams p;
    p.poses = 15;
    p.seed = 7;
    p.pixelNoise = noisePx;
    p.robotNoisePositionM = robotNoiseM;
    p.robotNoiseRotationRad = robotNoiseM > 0 ? 0.01 * kDeg : 0;
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    const auto samples = detectedSamples(p, *set);
    QCOMPARE(static_cast<int>(samples.size()), 15);
    struct Outcome {
      HandEyeMethod method;
      double dp, dr;
    };
    std::vector<Outcome> bounded;
    for (auto m :
         {HandEyeMethod::kTsai, HandEyeMethod::kPark, HandEyeMethod::kHoraud, HandEyeMethod::kAndreff,
          HandEyeMethod::kDaniilidis, HandEyeMethod::kShah, HandEyeMethod::kLi}) {
      auto r = solveEyeToHand(samples, options(m, p.board));
      if (unreliable(m) && !r.ok()) {
        qInfo("%s, %-10s: %s", QTest::currentDataTag(), handEyeMethodName(m), r.error().message.c_str());
        continue;
      }
      QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
      const double dp = positionError(r->T_base_camera, p.T_base_camera);
      const double dr = rotationError(r->T_base_camera, p.T_base_camera);
      qInfo("%s, %-10s: error %.3f mm, %.4f deg; residual rms %.3f mm, %.4f deg", QTest::currentDataTag(),
            handEyeMethodName(m), dp * 1e3, dr / kDeg, r->rmsPositionM * 1e3, r->rmsRotationRad / kDeg);
      // Andreff (linear, no re-orthonormalised rotation first) reaches 10 mm at 0.5 px: reported, not
      // bounded.
      if (!unreliable(m) && m != HandEyeMethod::kAndreff) bounded.push_back({m, dp, dr});
    }
    QCOMPARE(bounded.size(), size_t(4));
    for (const auto& o : bounded) {
      QVERIFY2(o.dp < maxErrorM, handEyeMethodName(o.method));
      QVERIFY2(o.dr < maxErrorRad, handEyeMethodName(o.method));
    }
  }

  // ChArUco board (8 x 6 squares of 25 mm, 18 mm DICT_4X4_50 markers, 200 x 150 mm) on the same 15 poses as
  // the grid board of renderedImages (seed 7): noise-free to a tenth of a millimetre, 0.5 px corner noise
  // within measured bounds.
  void charucoRenderedImages_data() {
    QTest::addColumn<double>("noisePx");
    QTest::addColumn<double>("maxErrorM");
    QTest::addColumn<double>("maxErrorRad");
    // Bounds: about twice the largest error measured over Park, Horaud, Shah and Li (docs/calibration.md):
    // noise-free 0.11 mm / 0.011 deg (the renderer's anti-aliased squares leave 0.07 px corner error), with
    // 0.5 px 3.7 mm / 0.34 deg.
    QTest::newRow("no noise") << 0.0 << 0.25e-3 << 0.03 * kDeg;
    QTest::newRow("0.5 px") << 0.5 << 7.5e-3 << 0.7 * kDeg;
  }
  void charucoRenderedImages() {
    QFETCH(double, noisePx);
    QFETCH(double, maxErrorM);
    QFETCH(double, maxErrorRad);
    SyntheticCalibrationParams grid;
    grid.poses = 15;
    grid.seed = 7;
    auto gridSet = generateSyntheticCalibration(grid);
    QVERIFY(gridSet.ok());
    SyntheticCalibrationParams p;
    p.seed = 7;
    p.pixelNoise = noisePx;
    p.board = BoardSpec::defaultCharuco();
    p.T_flange_board = SyntheticCalibrationParams::defaultFlangeBoard(p.board);
    p.T_base_flange_fixed = gridSet->T_base_flange_true;
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    const auto samples = detectedSamples(p, *set);
    QCOMPARE(static_cast<int>(samples.size()), 15);
    double worstReprojection = 0;
    for (const auto& img : set->images) {
      auto obs = detectBoard(img.view(), p.intrinsics, p.board);
      QVERIFY(obs.ok());
      QVERIFY(obs->cornersFound >= 6);
      worstReprojection = std::max(worstReprojection, obs->reprojectionRmsPx);
    }
    for (auto m : {HandEyeMethod::kPark, HandEyeMethod::kHoraud, HandEyeMethod::kShah, HandEyeMethod::kLi}) {
      auto r = solveEyeToHand(samples, options(m, p.board));
      QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
      const double dp = positionError(r->T_base_camera, p.T_base_camera);
      const double dr = rotationError(r->T_base_camera, p.T_base_camera);
      qInfo(
          "charuco %s, %-8s: error %.4f mm, %.5f deg; residual rms %.3f mm, %.4f deg; worst corner rms "
          "%.3f px",
          QTest::currentDataTag(), handEyeMethodName(m), dp * 1e3, dr / kDeg, r->rmsPositionM * 1e3,
          r->rmsRotationRad / kDeg, worstReprojection);
      QVERIFY2(dp < maxErrorM, handEyeMethodName(m));
      QVERIFY2(dr < maxErrorRad, handEyeMethodName(m));
    }
  }

  // Grid and ChArUco boards on the same poses, 0.5 px corner noise, seeds 1-20 (Park).
  void charucoVersusGridManySeeds() {
    std::vector<double> gp, gr, cp, cr;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      SyntheticCalibrationParams g;
      g.poses = 15;
      g.seed = seed;
      g.pixelNoise = 0.5;
      auto gset = generateSyntheticCalibration(g);
      QVERIFY(gset.ok());
      auto rg = solveEyeToHand(detectedSamples(g, *gset), options(HandEyeMethod::kPark, g.board));
      QVERIFY2(rg.ok(), rg.ok() ? "" : rg.error().toString().c_str());
      gp.push_back(positionError(rg->T_base_camera, g.T_base_camera));
      gr.push_back(rotationError(rg->T_base_camera, g.T_base_camera));
      SyntheticCalibrationParams c = g;
      c.board = BoardSpec::defaultCharuco();
      c.T_flange_board = SyntheticCalibrationParams::defaultFlangeBoard(c.board);
      c.T_base_flange_fixed = gset->T_base_flange_true;
      auto cset = generateSyntheticCalibration(c);
      QVERIFY(cset.ok());
      const auto samples = detectedSamples(c, *cset);
      QVERIFY(samples.size() >= 12);
      auto rc = solveEyeToHand(samples, options(HandEyeMethod::kPark, c.board));
      QVERIFY2(rc.ok(), rc.ok() ? "" : rc.error().toString().c_str());
      cp.push_back(positionError(rc->T_base_camera, c.T_base_camera));
      cr.push_back(rotationError(rc->T_base_camera, c.T_base_camera));
    }
    for (auto* v : {&gp, &gr, &cp, &cr}) std::sort(v->begin(), v->end());
    qInfo(
        "0.5 px, park, seeds 1-20, same poses: grid median %.3f mm / %.4f deg, max %.3f mm / %.4f deg; "
        "charuco median %.3f mm / %.4f deg, max %.3f mm / %.4f deg",
        gp[10] * 1e3, gr[10] / kDeg, gp.back() * 1e3, gr.back() / kDeg, cp[10] * 1e3, cr[10] / kDeg,
        cp.back() * 1e3, cr.back() / kDeg);
    // Measured: grid median 1.84 mm / 0.17 deg, max 4.2 mm / 0.39 deg; ChArUco median 3.3 mm / 0.35 deg,
    // max 5.3 mm / 0.48 deg (35 corners against the grid's 48 marker corners, on a smaller board).
    QVERIFY(cp[10] < 6e-3);
    QVERIFY(cr[10] < 0.6 * kDeg);
    QVERIFY(cp.back() < 10e-3);
    QVERIFY(cr.back() < 0.9 * kDeg);
  }

  // Spec text / JSON round trips and bad ChArUco specs.
  void charucoSpec() {
    auto s = parseBoardSpec("charuco:6x4:0.03:0.022:DICT_4X4_50:3");  // not the default layout
    QVERIFY2(s.ok(), s.ok() ? "" : s.error().toString().c_str());
    QVERIFY(s->charuco());
    QCOMPARE(s->markersX, 6);
    QCOMPARE(s->squareLengthM, 0.03);
    QCOMPARE(s->markerLengthM, 0.022);
    QCOMPARE(s->firstId, 3);
    QCOMPARE(s->markerCount(), 12);
    QCOMPARE(s->widthM(), 0.18);
    auto again = parseBoardSpec(boardSpecToString(*s));
    QVERIFY(again.ok() && again->charuco() && again->squareLengthM == 0.03 && again->firstId == 3);
    auto json = boardSpecFromJson(boardSpecToJson(*s));
    QVERIFY2(json.ok(), json.ok() ? "" : json.error().toString().c_str());
    QVERIFY(json->charuco() && json->squareLengthM == 0.03 && json->markerLengthM == 0.022);
    // A grid spec's JSON has no type and still reads as a grid.
    auto grid = boardSpecFromJson(boardSpecToJson(BoardSpec{}));
    QVERIFY(grid.ok() && !grid->charuco());
    for (const char* badSpec : {"charuco:6x4:0.03:0.04", "charuco:2x2:0.03:0.02", "charuco:6x4:x:0.02",
                                "charuco:6x4:0.03", "charuco:40x40:0.01:0.005:DICT_4X4_50"}) {
      auto r = parseBoardSpec(badSpec);
      QVERIFY2(!r.ok(), badSpec);
      QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    }
    auto badType = boardSpecFromJson(R"({"type": "chess", "markers_x": 6, "markers_y": 4, "first_id": 0,
        "marker_length_m": 0.02, "square_length_m": 0.03, "dictionary": "DICT_4X4_50"})");
    QVERIFY(!badType.ok());
    QCOMPARE(badType.error().code, ErrorCode::kCorruptData);
    // Printing: the image has the board's size at the given resolution plus the margins.
    auto img = drawBoardForPrinting(*s, 5000, 0.01);
    QVERIFY(img.ok());
    QCOMPARE(img->width(), 900 + 100);
    QCOMPARE(img->height(), 600 + 100);
    // Corner detection on a grid spec is refused; an empty image is an error.
    CameraIntrinsics k;
    QVERIFY(!detectCharucoCorners(img->view(), k, BoardSpec{}).ok());
    QVERIFY(!detectBoard(ImageView{}, k, *s).ok());
  }

  // 0.5 px corner noise over 20 seeds (Park): the typical error, less dependent on one draw than seed 7.
  void renderedImagesManySeeds() {
    std::vector<double> dp, dr;
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
      SyntheticCalibrationParams p;
      p.poses = 15;
      p.seed = seed;
      p.pixelNoise = 0.5;
      auto set = generateSyntheticCalibration(p);
      QVERIFY(set.ok());
      auto r = solveEyeToHand(detectedSamples(p, *set), options(HandEyeMethod::kPark, p.board));
      QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
      dp.push_back(positionError(r->T_base_camera, p.T_base_camera));
      dr.push_back(rotationError(r->T_base_camera, p.T_base_camera));
    }
    std::sort(dp.begin(), dp.end());
    std::sort(dr.begin(), dr.end());
    qInfo("0.5 px, park, seeds 1-20: median %.3f mm, %.4f deg; max %.3f mm, %.4f deg", dp[10] * 1e3,
          dr[10] / kDeg, dp.back() * 1e3, dr.back() / kDeg);
    // Measured: median 1.84 mm / 0.17 deg, max 4.2 mm / 0.39 deg.
    QVERIFY(dp[10] < 3.7e-3);
    QVERIFY(dr[10] < 0.35 * kDeg);
    QVERIFY(dp.back() < 8.5e-3);
    QVERIFY(dr.back() < 0.8 * kDeg);
  }

  void tooFewPoses() {
    SyntheticCalibrationParams p;
    p.poses = 2;
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    auto r = solveEyeToHand(exactSamples(p, *set), options(HandEyeMethod::kPark, p.board));
    QVERIFY(!r.ok());
    QCOMPARE(r.error().code, ErrorCode::kInvalidArgument);
    QVERIFY2(r.error().message.find("too few usable poses: 2") != std::string::npos,
             r.error().message.c_str());
    QVERIFY(r.error().message.find("8 or more") != std::string::npos);
  }

  void fewPosesWarn() {
    SyntheticCalibrationParams p;
    p.poses = 5;
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    auto r = solveEyeToHand(exactSamples(p, *set), options(HandEyeMethod::kPark, p.board));
    QVERIFY(r.ok());
    QVERIFY(!r->warnings.empty());
    QVERIFY(r->warnings.front().find("8 or more") != std::string::npos);
  }

  void parallelRotationsRejected() {
    SyntheticCalibrationParams p;
    p.poses = 10;
    p.maxTiltRad = 0;  // only turns about the flange z axis: one rotation axis
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    auto r = solveEyeToHand(exactSamples(p, *set), options(HandEyeMethod::kPark, p.board));
    QVERIFY(!r.ok());
    QVERIFY2(r.error().message.find("rotations too parallel") != std::string::npos,
             r.error().message.c_str());
    QVERIFY(r.error().message.find("second axis") != std::string::npos);
  }

  void smallRotationsRejected() {
    SyntheticCalibrationParams p;
    p.poses = 10;
    p.maxTiltRad = 1 * kDeg;
    p.maxSpinRad = 1 * kDeg;
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    auto r = solveEyeToHand(exactSamples(p, *set), options(HandEyeMethod::kPark, p.board));
    QVERIFY(!r.ok());
    QVERIFY2(r.error().message.find("rotations too small") != std::string::npos, r.error().message.c_str());
  }

  void nonFinitePoseRejected() {
    SyntheticCalibrationParams p;
    p.poses = 4;
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    auto samples = exactSamples(p, *set);
    samples[1].T_camera_board.translation().x() = std::nan("");
    auto r = solveEyeToHand(samples, options(HandEyeMethod::kPark, p.board));
    QVERIFY(!r.ok());
    QVERIFY(r.error().message.find("not finite") != std::string::npos);
  }

  // Through a data set folder: a pose whose image has no board is skipped, named and counted.
  void datasetWithMissingBoard() {
    QTemporaryDir dir;
    SyntheticCalibrationParams p;
    p.poses = 10;
    p.posesWithoutBoard = {3};
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    QVERIFY(writeSyntheticCalibration(*set, dir.path().toStdString()).ok());
    auto data = readCalibrationDataset(dir.path().toStdString());
    QVERIFY2(data.ok(), data.ok() ? "" : data.error().toString().c_str());
    QCOMPARE(data->poses.size(), size_t(10));
    QVERIFY(data->board.has_value());
    auto r = calibrateEyeToHand(*data, nullptr, HandEyeOptions{});
    QVERIFY2(r.ok(), r.ok() ? "" : r.error().toString().c_str());
    QCOMPARE(r->posesUsed, 9);
    QCOMPARE(r->skipped.size(), size_t(1));
    QVERIFY2(r->skipped[0].find("003.png") != std::string::npos, r->skipped[0].c_str());
    QVERIFY(r->skipped[0].find("board not found") != std::string::npos);
    qInfo("data set folder, 9 noise-free images: error %.4f mm, %.5f deg",
          positionError(r->T_base_camera, p.T_base_camera) * 1e3,
          rotationError(r->T_base_camera, p.T_base_camera) / kDeg);
    QVERIFY(positionError(r->T_base_camera, p.T_base_camera) < 0.02e-3);

    // Cancelled before the first image.
    JobContext job;
    job.cancel();
    auto c = calibrateEyeToHand(*data, nullptr, HandEyeOptions{}, &job);
    QVERIFY(!c.ok());
    QCOMPARE(c.error().code, ErrorCode::kCancelled);
  }

  // Too many images without the board: the error says how many were skipped and why.
  void tooFewBoardsFound() {
    QTemporaryDir dir;
    SyntheticCalibrationParams p;
    p.poses = 4;
    p.posesWithoutBoard = {0, 2};
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    QVERIFY(writeSyntheticCalibration(*set, dir.path().toStdString()).ok());
    auto data = readCalibrationDataset(dir.path().toStdString());
    QVERIFY(data.ok());
    auto r = calibrateEyeToHand(*data, nullptr, HandEyeOptions{});
    QVERIFY(!r.ok());
    QVERIFY2(r.error().message.find("too few usable poses: 2") != std::string::npos,
             r.error().message.c_str());
    QVERIFY(r.error().message.find("2 of 4 images skipped") != std::string::npos);
    QVERIFY(r.error().message.find("000.png") != std::string::npos);
  }

  void cellFileRoundTrip() {
    SyntheticCalibrationParams p;
    p.poses = 10;
    auto set = generateSyntheticCalibration(p);
    QVERIFY(set.ok());
    auto r = solveEyeToHand(detectedSamples(p, *set), options(HandEyeMethod::kPark, p.board));
    QVERIFY(r.ok());
    CellDescription cell;
    cell.calibration.residuals["table_plane_rms_m"] = 0.0002;
    const std::string date = utcTimestampNow();
    QCOMPARE(date.size(), size_t(20));
    QCOMPARE(date.back(), 'Z');
    applyHandEyeToCell(*r, date, cell);
    QTemporaryDir dir;
    const std::string path = dir.filePath("cell.json").toStdString();
    QVERIFY(saveCellDescription(cell, path).ok());
    auto back = loadCellDescription(path);
    QVERIFY2(back.ok(), back.ok() ? "" : back.error().toString().c_str());
    QVERIFY(positionError(back->T_base_depth, r->T_base_camera) < 1e-12);
    QVERIFY(rotationError(back->T_base_depth, r->T_base_camera) < 1e-12);
    QCOMPARE(back->calibration.date, date);
    QCOMPARE(back->calibration.residuals.at("hand_eye_rms_m"), r->rmsPositionM);
    QCOMPARE(back->calibration.residuals.at("hand_eye_rms_rad"), r->rmsRotationRad);
    QCOMPARE(back->calibration.residuals.at("poses_used"), 10.0);
    QCOMPARE(back->calibration.residuals.at("poses_skipped"), 0.0);
    QCOMPARE(back->calibration.residuals.at("table_plane_rms_m"), 0.0002);
  }

  void malformedDatasets() {
    QTemporaryDir dir;
    const std::filesystem::path d = dir.path().toStdString();
    auto write = [&](const std::string& name, const std::string& text) {
      std::ofstream(d / name, std::ios::binary | std::ios::trunc) << text;
    };
    auto expect = [&](ErrorCode code, const char* fragment) {
      auto r = readCalibrationDataset(d.string());
      QVERIFY(!r.ok());
      QVERIFY2(r.error().code == code, r.error().toString().c_str());
      QVERIFY2(r.error().toString().find(fragment) != std::string::npos, r.error().toString().c_str());
    };
    {
      auto r = readCalibrationDataset((d / "nope").string());
      QVERIFY(!r.ok());
      QCOMPARE(r.error().code, ErrorCode::kNotFound);
    }
    expect(ErrorCode::kNotFound, "intrinsics.json not found");
    write("intrinsics.json", "{\"fx\": 570, \"fy\": 570, \"cx\": 319.5");
    expect(ErrorCode::kCorruptData, "intrinsics: not a JSON object");
    write("intrinsics.json",
          "{\"fx\": -1, \"fy\": 570, \"cx\": 319.5, \"cy\": 239.5, \"width\": 640, \"height\": 480}");
    expect(ErrorCode::kInvalidArgument, "fx must be positive");
    write("intrinsics.json", cameraIntrinsicsToJson(CameraIntrinsics{}));
    expect(ErrorCode::kNotFound, "poses.json not found");
    write("poses.json", "[{\"image\": ");
    expect(ErrorCode::kCorruptData, "poses.json is not valid JSON");
    write("poses.json", "[]");
    expect(ErrorCode::kEmpty, "no poses");
    write("poses.json", "{\"poses\": 3}");
    expect(ErrorCode::kCorruptData, "list of");
    write("poses.json", "[{\"image\": \"000.png\"}]");
    expect(ErrorCode::kCorruptData, "pose 0: T_base_flange is missing");
    write("poses.json",
          "[{\"image\": \"000.png\", \"T_base_flange\": {\"position\": [0, 0], \"rotation_vector\": [0, 0, "
          "0]}}]");
    expect(ErrorCode::kCorruptData, "pose 0: T_base_flange.position must have 3 numbers");
    write("poses.json",
          "[{\"image\": \"000.png\", \"T_base_flange\": {\"position\": [0, 0, 0], \"rotation_vector\": [0, "
          "\"a\", 0]}}]");
    expect(ErrorCode::kCorruptData, "rotation_vector must have 3 numbers");
    write("poses.json", "[{\"image\": 5, \"T_base_flange\": {}}]");
    expect(ErrorCode::kCorruptData, "pose 0: image must be a file name");
    write("poses.json",
          "[{\"image\": \"000.png\", \"T_base_flange\": {\"position\": [0, 0, 0], \"rotation_vector\": [0, "
          "0, 0]}}]");
    expect(ErrorCode::kNotFound, "pose 0: image 000.png not found");
    write("000.png", "not a png");
    write("board.json", "{\"markers_x\": 4}");
    expect(ErrorCode::kCorruptData, "board: markers_y must be a whole number");
    std::filesystem::remove(d / "board.json");
    auto ok = readCalibrationDataset(d.string());
    QVERIFY(ok.ok());
    // An undecodable image is skipped with the decoder's reason, so too few poses remain.
    auto r = calibrateEyeToHand(*ok, nullptr, HandEyeOptions{});
    QVERIFY(!r.ok());
    QVERIFY2(r.error().message.find("000.png") != std::string::npos, r.error().message.c_str());
  }

  void poseJsonRoundTrip() {
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.linear() = Eigen::AngleAxisd(2.5, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    T.translation() = Eigen::Vector3d(0.1, -0.2, 0.3);
    auto back = poseFromJson(poseToJson(T), "pose");
    QVERIFY(back.ok());
    QVERIFY((back->matrix() - T.matrix()).cwiseAbs().maxCoeff() < 1e-12);
    QVERIFY(!poseFromJson("{\"position\": [0,0,0]}", "pose").ok());
  }

  void generatorDeterministicAndChecked() {
    SyntheticCalibrationParams p;
    p.poses = 3;
    p.seed = 42;
    p.pixelNoise = 0.3;
    auto a = generateSyntheticCalibration(p), b = generateSyntheticCalibration(p);
    QVERIFY(a.ok() && b.ok());
    for (size_t i = 0; i < 3; ++i) {
      QVERIFY(a->dataset.poses[i].T_base_flange.isApprox(b->dataset.poses[i].T_base_flange, 0));
      QVERIFY(std::equal(a->images[i].row(0), a->images[i].row(0) + 640 * 480, b->images[i].row(0)));
    }
    p.poses = 0;
    QVERIFY(!generateSyntheticCalibration(p).ok());
    p.poses = 3;
    p.intrinsics.distortion = {0.1, 0, 0, 0};
    auto d = generateSyntheticCalibration(p);
    QVERIFY(!d.ok());
    QVERIFY(d.error().message.find("undistorted") != std::string::npos);
    p.intrinsics.distortion.clear();
    p.boxMin_base = Eigen::Vector3d(5, 5, 0.2);
    p.boxMax_base = Eigen::Vector3d(6, 6, 0.3);
    auto far = generateSyntheticCalibration(p);
    QVERIFY(!far.ok());
    QVERIFY(far.error().message.find("camera's view") != std::string::npos);
  }
};

QTEST_GUILESS_MAIN(TestHandEye)
#include "tst_hand_eye.moc"
