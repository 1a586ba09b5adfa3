#include "core/calibration/synthetic_calibration.h"

#include <cmath>
#include <filesystem>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <random>

#include "core/calibration/board_internal.h"

namespace specscan::core {
namespace {

// Portable samplers: std::uniform/normal_distribution differ between standard libraries, mt19937_64 does not.
double uniform01(std::mt19937_64& rng) {
  return (rng() >> 11) * (1.0 / 9007199254740992.0);
}
double uniform(std::mt19937_64& rng, double a, double b) {
  return a + (b - a) * uniform01(rng);
}
double gaussian(std::mt19937_64& rng) {
  const double u1 = std::max(uniform01(rng), 1e-300), u2 = uniform01(rng);
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

cv::Point2d project(const CameraIntrinsics& k, const Eigen::Vector3d& p_camera) {
  return {k.fx * p_camera.x() / p_camera.z() + k.cx, k.fy * p_camera.y() / p_camera.z() + k.cy};
}

// True when every marker corner projects inside the image (margin px) and the camera sees the front face.
bool boardVisible(const BoardSpec& board, const CameraIntrinsics& k, const Eigen::Isometry3d& T_camera_board,
                  double margin) {
  // The board's +z points into the board (away from the viewer): the printed face is seen when it points
  // away from the camera.
  const Eigen::Vector3d intoBoard = T_camera_board.linear().col(2);
  const Eigen::Vector3d fromCamera = (T_camera_board * board.centre_board()).normalized();
  if (intoBoard.dot(fromCamera) < std::cos(70.0 * M_PI / 180.0)) return false;
  for (double x : {0.0, board.widthM()})
    for (double y : {0.0, board.heightM()}) {
      const Eigen::Vector3d p = T_camera_board * Eigen::Vector3d(x, y, 0);
      if (p.z() < 0.05) return false;
      const cv::Point2d q = project(k, p);
      if (q.x < margin || q.y < margin || q.x > k.width - 1 - margin || q.y > k.height - 1 - margin)
        return false;
    }
  return true;
}

Eigen::Isometry3d perturb(const Eigen::Isometry3d& T, double sigmaP, double sigmaR, std::mt19937_64& rng) {
  const Eigen::Vector3d dp(gaussian(rng), gaussian(rng), gaussian(rng));
  const Eigen::Vector3d dr(gaussian(rng), gaussian(rng), gaussian(rng));
  Eigen::Isometry3d out = T;
  out.translation() += dp * sigmaP;
  const Eigen::Vector3d w = dr * sigmaR;
  if (w.norm() > 0)
    out.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix() * T.linear();
  return out;
}

// Supersampling factor of the renderer: the scene is drawn at kSuper x the resolution and box-filtered down
// (cv::INTER_AREA), so that edges are anti-aliased as a sensor integrates light over its pixels.
constexpr int kSuper = 4;
// White texture pixels around each marker's black border: bilinear sampling needs both neighbours, and
// cv::BORDER_TRANSPARENT leaves untouched every destination pixel whose source neighbourhood leaves the
// texture, which without this padding shrinks the drawn marker by half a texture pixel on every side.
constexpr int kPad = 2;
constexpr double kBackgroundGrey = 110, kWhiteGrey = 235, kBlackGrey = 20;

// Pixel-centre convention everywhere (OpenCV's): pixel (i, j) covers [i - 0.5, i + 0.5]. Camera pixel u maps
// to supersampled pixel (u + 0.5) * kSuper - 0.5, whose kSuper x kSuper block INTER_AREA averages back into
// camera pixel u.
cv::Point2d toSuper(const cv::Point2d& q) {
  return {(q.x + 0.5) * kSuper - 0.5, (q.y + 0.5) * kSuper - 0.5};
}

Result<Image> render(const BoardSpec& board, const CameraIntrinsics& k,
                     const Eigen::Isometry3d& T_camera_board, double pixelNoise, double greyNoise,
                     std::mt19937_64* rng) {
  cv::Mat canvas(k.height * kSuper, k.width * kSuper, CV_8UC1, cv::Scalar(kBackgroundGrey));
  constexpr int kShift = 4;  // fillConvexPoly's fractional bits
  auto fixed = [&](const cv::Point2d& q) {
    return cv::Point(static_cast<int>(std::lround(q.x * (1 << kShift))),
                     static_cast<int>(std::lround(q.y * (1 << kShift))));
  };
  // The white plate: the board plus a margin around it (grid: one separation; ChArUco: a quarter square).
  const double margin = board.charuco() ? 0.25 * board.squareLengthM : board.separationM;
  std::vector<cv::Point> plate;
  for (auto [x, y] : {std::pair<double, double>{-margin, -margin},
                      {board.widthM() + margin, -margin},
                      {board.widthM() + margin, board.heightM() + margin},
                      {-margin, board.heightM() + margin}}) {
    const Eigen::Vector3d p = T_camera_board * Eigen::Vector3d(x, y, 0);
    if (p.z() <= 0) return Error(ErrorCode::kInvalidArgument, "the board is behind the camera");
    plate.push_back(fixed(toSuper(project(k, p))));
  }
  cv::fillConvexPoly(canvas, plate, cv::Scalar(kWhiteGrey), cv::LINE_AA, kShift);
  const cv::Rect canvasRect(0, 0, canvas.cols, canvas.rows);
  // Warps one marker (drawn by cv::aruco::drawMarker) onto its outer corners `dst` (supersampled px).
  auto warpMarker = [&](const cv::Ptr<cv::aruco::Dictionary>& dictionary, int id,
                        const std::vector<cv::Point2f>& dst) {
    const int cells = dictionary->markerSize + 2;
    // The texture: at least one texture pixel per supersampled pixel along the longest edge, whole pixels
    // per bit, so that bilinear sampling does not alias.
    double edge = 0;
    for (int e = 0; e < 4; ++e)
      edge = std::max(edge, static_cast<double>(cv::norm(dst[e] - dst[(e + 1) % 4])));
    const int side = cells * std::max(1, static_cast<int>(std::ceil(edge / cells)));
    cv::Mat marker;
    cv::aruco::drawMarker(dictionary, id, side, marker, 1);
    // Printed white is not 255 and black is not 0 on a real sensor.
    marker.convertTo(marker, CV_8UC1, (kWhiteGrey - kBlackGrey) / 255.0, kBlackGrey);
    cv::Mat texture;
    cv::copyMakeBorder(marker, texture, kPad, kPad, kPad, kPad, cv::BORDER_CONSTANT, cv::Scalar(kWhiteGrey));
    // The black square's outer corners are the texture's pixel corners at kPad - 0.5 and kPad + side - 0.5.
    const float lo = kPad - 0.5f, hi = kPad + side - 0.5f;
    const std::vector<cv::Point2f> src = {{lo, lo}, {hi, lo}, {hi, hi}, {lo, hi}};
    const cv::Mat H = cv::getPerspectiveTransform(src, dst);
    // Warp only into the bounding box of the padded texture's footprint.
    std::vector<cv::Point2f> footprint;
    const float w = static_cast<float>(texture.cols) - 0.5f;
    cv::perspectiveTransform(std::vector<cv::Point2f>{{-0.5f, -0.5f}, {w, -0.5f}, {w, w}, {-0.5f, w}},
                             footprint, H);
    const cv::Rect roi = cv::boundingRect(footprint) + cv::Size(2, 2) - cv::Point(1, 1);
    const cv::Rect clipped = roi & canvasRect;
    if (clipped.empty()) return;
    const cv::Mat shift = (cv::Mat_<double>(3, 3) << 1, 0, -clipped.x, 0, 1, -clipped.y, 0, 0, 1);
    cv::Mat target = canvas(clipped);
    cv::warpPerspective(texture, target, shift * H, clipped.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  };
  if (board.charuco()) {
    // ChArUco: every chessboard grid point (corners of the squares) projected, with the corner noise; each
    // square drawn through its own homography from its four (noisy) corners, so the chessboard corners the
    // detector finds carry the noise. Squares holding a marker are white, the others black.
    const auto cvBoard = calibration_internal::makeCharucoBoard(board);
    const int nx = board.markersX, ny = board.markersY;
    const double sq = board.squareLengthM;
    std::vector<cv::Point2d> grid(static_cast<size_t>((nx + 1) * (ny + 1)));
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        cv::Point2d q = project(k, T_camera_board * Eigen::Vector3d(i * sq, j * sq, 0));
        if (rng && pixelNoise > 0) {
          q.x += gaussian(*rng) * pixelNoise;
          q.y += gaussian(*rng) * pixelNoise;
        }
        grid[static_cast<size_t>(j * (nx + 1) + i)] = toSuper(q);
      }
    std::vector<int> markerOf(static_cast<size_t>(nx * ny), -1);
    for (size_t m = 0; m < cvBoard->ids.size(); ++m) {
      cv::Point3f c(0, 0, 0);
      for (const auto& p : cvBoard->objPoints[m]) c += p * 0.25f;
      const int i = static_cast<int>(std::floor(c.x / sq)), j = static_cast<int>(std::floor(c.y / sq));
      if (i >= 0 && i < nx && j >= 0 && j < ny)
        markerOf[static_cast<size_t>(j * nx + i)] = static_cast<int>(m);
    }
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        const cv::Point2d c00 = grid[static_cast<size_t>(j * (nx + 1) + i)];
        const cv::Point2d c10 = grid[static_cast<size_t>(j * (nx + 1) + i + 1)];
        const cv::Point2d c11 = grid[static_cast<size_t>((j + 1) * (nx + 1) + i + 1)];
        const cv::Point2d c01 = grid[static_cast<size_t>((j + 1) * (nx + 1) + i)];
        const int m = markerOf[static_cast<size_t>(j * nx + i)];
        if (m < 0) {
          const std::vector<cv::Point> quad = {fixed(c00), fixed(c10), fixed(c11), fixed(c01)};
          cv::fillConvexPoly(canvas, quad, cv::Scalar(kBlackGrey), cv::LINE_AA, kShift);
          continue;
        }
        const std::vector<cv::Point2f> boardQuad = {
            {static_cast<float>(i * sq), static_cast<float>(j * sq)},
            {static_cast<float>((i + 1) * sq), static_cast<float>(j * sq)},
            {static_cast<float>((i + 1) * sq), static_cast<float>((j + 1) * sq)},
            {static_cast<float>(i * sq), static_cast<float>((j + 1) * sq)}};
        const std::vector<cv::Point2f> imageQuad = {c00, c10, c11, c01};
        const cv::Mat H = cv::getPerspectiveTransform(boardQuad, imageQuad);
        std::vector<cv::Point2f> src, dst;
        for (const auto& p : cvBoard->objPoints[static_cast<size_t>(m)]) src.emplace_back(p.x, p.y);
        cv::perspectiveTransform(src, dst, H);
        warpMarker(cvBoard->dictionary, cvBoard->ids[static_cast<size_t>(m)], dst);
      }
  } else {
    const auto cvBoard = calibration_internal::makeBoard(board);
    for (size_t i = 0; i < cvBoard->ids.size(); ++i) {
      // Marker corners (objPoints: the outer corners of the black border, clockwise from top-left in the
      // board's x-right / y-down frame) in supersampled pixels, with the corner noise of the camera pixels.
      std::vector<cv::Point2f> dst;
      for (const auto& c : cvBoard->objPoints[i]) {
        cv::Point2d q = project(k, T_camera_board * Eigen::Vector3d(c.x, c.y, c.z));
        if (rng && pixelNoise > 0) {
          q.x += gaussian(*rng) * pixelNoise;
          q.y += gaussian(*rng) * pixelNoise;
        }
        const cv::Point2d s = toSuper(q);
        dst.emplace_back(static_cast<float>(s.x), static_cast<float>(s.y));
      }
      warpMarker(cvBoard->dictionary, cvBoard->ids[i], dst);
    }
  }
  cv::resize(canvas, canvas, cv::Size(k.width, k.height), 0, 0, cv::INTER_AREA);
  if (rng && greyNoise > 0)
    for (int y = 0; y < canvas.rows; ++y)
      for (int x = 0; x < canvas.cols; ++x) {
        const double v = canvas.at<std::uint8_t>(y, x) + gaussian(*rng) * greyNoise;
        canvas.at<std::uint8_t>(y, x) = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
  Image out(canvas.cols, canvas.rows);
  for (int y = 0; y < canvas.rows; ++y) std::copy_n(canvas.ptr<std::uint8_t>(y), canvas.cols, out.row(y));
  return out;
}

Result<void> checkInputs(const BoardSpec& board, const CameraIntrinsics& k) {
  if (auto v = validateBoardSpec(board); !v) return v.error();
  if (auto v = validateCameraIntrinsics(k); !v) return v.error();
  for (double d : k.distortion)
    if (d != 0)
      return Error(ErrorCode::kInvalidArgument,
                   "synthetic images are rendered with an undistorted pinhole: give no distortion");
  return {};
}

}  // namespace

Eigen::Isometry3d SyntheticCalibrationParams::defaultFlangeBoard(const BoardSpec& board) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // Printed face along the flange +z (so the board's own +z, into the plate, is the flange's -z).
  T.linear() =
      (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()))
          .toRotationMatrix();
  T.translation() = Eigen::Vector3d(0, 0, 0.06) - T.linear() * board.centre_board();
  return T;
}

Result<Image> renderBoardImage(const BoardSpec& board, const CameraIntrinsics& intrinsics,
                               const Eigen::Isometry3d& T_camera_board) {
  if (auto v = checkInputs(board, intrinsics); !v) return v.error();
  try {
    return render(board, intrinsics, T_camera_board, 0, 0, nullptr);
  } catch (const cv::Exception& e) {
    return Error(ErrorCode::kInternal, std::string("rendering the board failed: ") + e.what());
  }
}

Result<SyntheticCalibrationSet> generateSyntheticCalibration(const SyntheticCalibrationParams& p) {
  const std::string ctx = "generating a synthetic calibration data set";
  auto bad = [&](const std::string& what) {
    return std::move(Error(ErrorCode::kInvalidArgument, what).withContext(ctx));
  };
  if (auto v = checkInputs(p.board, p.intrinsics); !v) return std::move(v.error().withContext(ctx));
  const bool fixedPoses = !p.T_base_flange_fixed.empty();
  const int poseCount = fixedPoses ? static_cast<int>(p.T_base_flange_fixed.size()) : p.poses;
  if (poseCount < 1 || poseCount > 1000) return bad("poses must be 1..1000");
  for (const auto& T : p.T_base_flange_fixed)
    if (!T.matrix().allFinite()) return bad("the fixed flange poses must be finite");
  for (double v : {p.pixelNoise, p.robotNoisePositionM, p.robotNoiseRotationRad, p.imageNoiseGrey,
                   p.maxTiltRad, p.maxSpinRad})
    if (!std::isfinite(v) || v < 0) return bad("noise levels and angles must be finite and >= 0");
  if (p.pixelNoise > 10) return bad("pixel noise must be <= 10 px");
  if (!(p.boxMin_base.array() <= p.boxMax_base.array()).all() || !p.boxMin_base.allFinite() ||
      !p.boxMax_base.allFinite())
    return bad("the pose box's minimum must not exceed its maximum");
  std::mt19937_64 rng(p.seed);
  SyntheticCalibrationSet set;
  set.dataset.intrinsics = p.intrinsics;
  set.dataset.board = p.board;
  const Eigen::Isometry3d T_camera_base = p.T_base_camera.inverse();
  try {
    for (int i = 0; i < poseCount; ++i) {
      Eigen::Isometry3d T_base_flange = Eigen::Isometry3d::Identity();
      bool found = fixedPoses;
      if (fixedPoses) T_base_flange = p.T_base_flange_fixed[static_cast<size_t>(i)];
      for (int attempt = 0; attempt < 2000 && !found; ++attempt) {
        T_base_flange.translation() = Eigen::Vector3d(uniform(rng, p.boxMin_base.x(), p.boxMax_base.x()),
                                                      uniform(rng, p.boxMin_base.y(), p.boxMax_base.y()),
                                                      uniform(rng, p.boxMin_base.z(), p.boxMax_base.z()));
        const double phi = uniform(rng, 0, 2 * M_PI);
        const double tilt = std::sqrt(uniform01(rng)) * p.maxTiltRad;
        const double spin = uniform(rng, -p.maxSpinRad, p.maxSpinRad);
        T_base_flange.linear() = (Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(phi), std::sin(phi), 0)) *
                                  Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ()))
                                     .toRotationMatrix();
        found = boardVisible(p.board, p.intrinsics, T_camera_base * T_base_flange * p.T_flange_board, 5);
      }
      if (!found)
        return std::move(Error(ErrorCode::kInvalidArgument,
                               "no flange pose in the box shows the whole board to the camera: move the box "
                               "into the camera's view")
                             .withContext(ctx));
      const bool hidden =
          std::find(p.posesWithoutBoard.begin(), p.posesWithoutBoard.end(), i) != p.posesWithoutBoard.end();
      Image img;
      if (hidden) {
        img = Image(p.intrinsics.width, p.intrinsics.height);
        for (int y = 0; y < img.height(); ++y) std::fill_n(img.row(y), img.width(), std::uint8_t{110});
      } else {
        auto r = render(p.board, p.intrinsics, T_camera_base * T_base_flange * p.T_flange_board, p.pixelNoise,
                        p.imageNoiseGrey, &rng);
        if (!r) return std::move(r.error().withContext(ctx));
        img = std::move(*r);
      }
      char name[32];
      std::snprintf(name, sizeof name, "%03d.png", i);
      set.dataset.poses.push_back(
          {name, perturb(T_base_flange, p.robotNoisePositionM, p.robotNoiseRotationRad, rng)});
      set.T_base_flange_true.push_back(T_base_flange);
      set.images.push_back(std::move(img));
    }
  } catch (const cv::Exception& e) {
    return std::move(
        Error(ErrorCode::kInternal, std::string("rendering failed in OpenCV: ") + e.what()).withContext(ctx));
  }
  return set;
}

Result<void> writeSyntheticCalibration(const SyntheticCalibrationSet& set, const std::string& folder) {
  if (auto r = writeCalibrationDataset(set.dataset, folder); !r) return r;
  for (size_t i = 0; i < set.images.size(); ++i)
    if (auto r = saveImage(set.images[i].view(),
                           (std::filesystem::path(folder) / set.dataset.poses[i].image).string());
        !r)
      return std::move(r).withContext("writing synthetic calibration images to " + folder);
  return {};
}

}  // namespace specscan::core
