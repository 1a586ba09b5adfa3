#include "core/calibration/hand_eye.h"

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <chrono>
#include <cmath>
#include <ctime>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

namespace specscan::core {
namespace {

constexpr double kDeg = M_PI / 180.0;

struct MethodName {
  HandEyeMethod method;
  const char* name;
};
constexpr MethodName kMethods[] = {{HandEyeMethod::kTsai, "tsai"},
                                   {HandEyeMethod::kPark, "park"},
                                   {HandEyeMethod::kHoraud, "horaud"},
                                   {HandEyeMethod::kAndreff, "andreff"},
                                   {HandEyeMethod::kDaniilidis, "daniilidis"},
                                   {HandEyeMethod::kShah, "shah"},
                                   {HandEyeMethod::kLi, "li"}};

double rotationAngle(const Eigen::Matrix3d& R) {
  return Eigen::AngleAxisd(R).angle();
}

cv::Mat rotationMat(const Eigen::Isometry3d& T) {
  cv::Mat R;
  const Eigen::Matrix3d Re = T.linear();
  cv::eigen2cv(Re, R);
  return R;
}

cv::Mat translationMat(const Eigen::Isometry3d& T) {
  cv::Mat t;
  const Eigen::Vector3d te = T.translation();
  cv::eigen2cv(te, t);
  return t;
}

Eigen::Isometry3d fromMats(const cv::Mat& R, const cv::Mat& t) {
  Eigen::Matrix3d Re;
  Eigen::Vector3d te;
  cv::Mat R64, t64;
  R.convertTo(R64, CV_64F);
  t.convertTo(t64, CV_64F);
  cv::cv2eigen(R64, Re);
  cv::cv2eigen(t64.reshape(1, 3), te);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  // Re-orthonormalise: the solvers return nearly, not exactly, orthonormal matrices.
  T.linear() = Eigen::Quaterniond(Re).normalized().toRotationMatrix();
  T.translation() = te;
  return T;
}

// Mean of rotations (projection of the summed matrices onto SO(3), the chordal L2 mean).
Eigen::Matrix3d meanRotation(const std::vector<Eigen::Matrix3d>& Rs) {
  Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
  for (const auto& R : Rs) sum += R;
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0 ? -1 : 1;
  return svd.matrixU() * D * svd.matrixV().transpose();
}

std::string fmt(double v, int decimals = 2) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

}  // namespace

const char* handEyeMethodName(HandEyeMethod m) {
  for (const auto& k : kMethods)
    if (k.method == m) return k.name;
  return "unknown";
}

Result<HandEyeMethod> handEyeMethodFromName(const std::string& name) {
  for (const auto& k : kMethods)
    if (name == k.name) return k.method;
  return Error(
      ErrorCode::kInvalidArgument,
      "unknown hand-eye method '" + name + "' (use tsai, park, horaud, andreff, daniilidis, shah or li)");
}

Result<void> checkHandEyePoses(const std::vector<HandEyeSample>& samples, const HandEyeOptions& options) {
  const size_t n = samples.size();
  if (n < 3)
    return Error(ErrorCode::kInvalidArgument, "too few usable poses: " + std::to_string(n) +
                                                  " (at least 3 are needed, 8 or more recommended)");
  for (const auto& s : samples)
    if (!s.T_base_flange.matrix().allFinite() || !s.T_camera_board.matrix().allFinite())
      return Error(ErrorCode::kInvalidArgument, "pose " + s.label + " is not finite");
  // Motions between all pairs of robot poses: their rotation angles and axes.
  double largest = 0;
  int motions = 0;
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j) {
      const Eigen::AngleAxisd aa(samples[i].T_base_flange.linear().transpose() *
                                 samples[j].T_base_flange.linear());
      largest = std::max(largest, aa.angle());
      if (aa.angle() < options.minRotationRad) continue;
      ++motions;
      // In the base frame, so that axes of different motions are comparable.
      const Eigen::Vector3d axis = samples[i].T_base_flange.linear() * aa.axis();
      scatter += axis * axis.transpose();
    }
  if (motions < 2)
    return Error(ErrorCode::kInvalidArgument,
                 "rotations too small: only " + std::to_string(motions) + " pose pairs differ by at least " +
                     fmt(options.minRotationRad / kDeg, 1) + " deg (largest " + fmt(largest / kDeg, 1) +
                     " deg): tilt the board by 15-30 deg between poses");
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(scatter);
  const Eigen::Vector3d ev = eig.eigenvalues();  // ascending; sqrt = singular values of the axis matrix
  const double spread = std::sqrt(std::max(0.0, ev[1]) / std::max(1e-300, ev[2]));
  if (spread < options.minAxisSpread) {
    const Eigen::Vector3d a = eig.eigenvectors().col(2);
    return Error(ErrorCode::kInvalidArgument,
                 "rotations too parallel: all motions turn about nearly one axis (base frame [" + fmt(a.x()) +
                     ", " + fmt(a.y()) + ", " + fmt(a.z()) + "], spread " + fmt(spread, 3) + ", need " +
                     fmt(options.minAxisSpread, 3) + "): also tilt the board about a second axis");
  }
  return {};
}

Result<HandEyeResult> solveEyeToHand(const std::vector<HandEyeSample>& samples,
                                     const HandEyeOptions& options) {
  if (auto c = checkHandEyePoses(samples, options); !c)
    return std::move(c.error().withContext("hand-eye calibration"));
  HandEyeResult r;
  r.method = options.method;
  try {
    std::vector<cv::Mat> R_a, t_a, R_b, t_b;
    cv::Mat R_x, t_x, R_z, t_z;
    if (options.method == HandEyeMethod::kShah || options.method == HandEyeMethod::kLi) {
      // T_board_camera_i * T_camera_base = T_board_flange * T_flange_base_i: OpenCV's A_i X = Z B_i with
      // "world2cam" = T_board_camera_i, "base2gripper" = T_flange_base_i.
      for (const auto& s : samples) {
        const Eigen::Isometry3d A = s.T_camera_board.inverse(), B = s.T_base_flange.inverse();
        R_a.push_back(rotationMat(A));
        t_a.push_back(translationMat(A));
        R_b.push_back(rotationMat(B));
        t_b.push_back(translationMat(B));
      }
      cv::calibrateRobotWorldHandEye(R_a, t_a, R_b, t_b, R_x, t_x, R_z, t_z,
                                     options.method == HandEyeMethod::kShah
                                         ? cv::CALIB_ROBOT_WORLD_HAND_EYE_SHAH
                                         : cv::CALIB_ROBOT_WORLD_HAND_EYE_LI);
      r.T_base_camera = fromMats(R_x, t_x).inverse();
      r.T_flange_board = fromMats(R_z, t_z).inverse();
    } else {
      // Fixed camera: pass the inverted robot poses as "gripper2base"; the result is then camera-to-base.
      for (const auto& s : samples) {
        const Eigen::Isometry3d A = s.T_base_flange.inverse();
        R_a.push_back(rotationMat(A));
        t_a.push_back(translationMat(A));
        R_b.push_back(rotationMat(s.T_camera_board));
        t_b.push_back(translationMat(s.T_camera_board));
      }
      const cv::HandEyeCalibrationMethod m[] = {cv::CALIB_HAND_EYE_TSAI, cv::CALIB_HAND_EYE_PARK,
                                                cv::CALIB_HAND_EYE_HORAUD, cv::CALIB_HAND_EYE_ANDREFF,
                                                cv::CALIB_HAND_EYE_DANIILIDIS};
      cv::calibrateHandEye(R_a, t_a, R_b, t_b, R_x, t_x, m[static_cast<int>(options.method)]);
      r.T_base_camera = fromMats(R_x, t_x);
      // The board on the flange: the mean over the poses of T_flange_base_i * T_base_camera *
      // T_camera_board_i.
      std::vector<Eigen::Matrix3d> Rs;
      Eigen::Vector3d t = Eigen::Vector3d::Zero();
      for (const auto& s : samples) {
        const Eigen::Isometry3d T = s.T_base_flange.inverse() * r.T_base_camera * s.T_camera_board;
        Rs.push_back(T.linear());
        t += T.translation();
      }
      r.T_flange_board.linear() = meanRotation(Rs);
      r.T_flange_board.translation() = t / static_cast<double>(samples.size());
    }
  } catch (const cv::Exception& e) {
    return std::move(Error(ErrorCode::kInternal, std::string("OpenCV's hand-eye solver failed: ") + e.what())
                         .withContext("hand-eye calibration"));
  }
  auto degenerate = [](const std::string& why) {
    return std::move(Error(ErrorCode::kCorruptData,
                           "degenerate result: " + why + "; record more poses with larger, varied rotations")
                         .withContext("hand-eye calibration"));
  };
  if (!r.T_base_camera.matrix().allFinite() || !r.T_flange_board.matrix().allFinite())
    return degenerate("the solution is not finite");
  double sumP = 0, sumR = 0;
  for (const auto& s : samples) {
    const Eigen::Isometry3d predicted = r.T_base_camera.inverse() * s.T_base_flange * r.T_flange_board;
    if ((predicted * options.residualPoint_board).z() <= 0)
      return degenerate("it puts the board behind the camera at pose " + s.label);
    HandEyeResidual res;
    res.label = s.label;
    res.positionM =
        (predicted * options.residualPoint_board - s.T_camera_board * options.residualPoint_board).norm();
    res.rotationRad = rotationAngle(predicted.linear().transpose() * s.T_camera_board.linear());
    sumP += res.positionM * res.positionM;
    sumR += res.rotationRad * res.rotationRad;
    r.maxPositionM = std::max(r.maxPositionM, res.positionM);
    r.maxRotationRad = std::max(r.maxRotationRad, res.rotationRad);
    r.residuals.push_back(res);
  }
  r.posesUsed = static_cast<int>(samples.size());
  r.rmsPositionM = std::sqrt(sumP / samples.size());
  r.rmsRotationRad = std::sqrt(sumR / samples.size());
  if (r.rmsPositionM > 0.05) return degenerate("the RMS residual is " + fmt(r.rmsPositionM * 1e3, 1) + " mm");
  if (samples.size() < 8)
    r.warnings.push_back("only " + std::to_string(samples.size()) + " poses used: 8 or more are recommended");
  for (const auto& res : r.residuals)
    if (res.positionM > 3 * r.rmsPositionM && res.positionM > 0.002)
      r.warnings.push_back("pose " + res.label + " has a residual of " + fmt(res.positionM * 1e3) +
                           " mm (RMS " + fmt(r.rmsPositionM * 1e3) +
                           " mm): check that image and robot pose belong together");
  return r;
}

Result<HandEyeResult> calibrateEyeToHand(const CalibrationDataset& dataset, const BoardSpec* board,
                                         HandEyeOptions options, JobContext* job) {
  const BoardSpec spec = board ? *board : dataset.board.value_or(BoardSpec{});
  if (auto v = validateBoardSpec(spec); !v) return std::move(v.error().withContext("hand-eye calibration"));
  options.residualPoint_board = spec.centre_board();
  std::vector<HandEyeSample> samples;
  std::vector<std::string> skipped;
  for (size_t i = 0; i < dataset.poses.size(); ++i) {
    if (job && job->cancelled()) return JobContext::cancelledError("hand-eye calibration");
    if (job) job->progress(static_cast<double>(i) / dataset.poses.size(), "detecting the board");
    const auto& pose = dataset.poses[i];
    auto image = loadImage(dataset.imagePath(i));
    if (!image) {
      skipped.push_back(pose.image + ": " + image.error().toString());
      continue;
    }
    auto obs = detectBoard(image->view(), dataset.intrinsics, spec);
    if (!obs) {
      skipped.push_back(pose.image + ": " + obs.error().message);
      continue;
    }
    samples.push_back({pose.image, pose.T_base_flange, obs->T_camera_board});
  }
  auto r = solveEyeToHand(samples, options);
  if (!r) {
    if (!skipped.empty())
      r.error().message += " (" + std::to_string(skipped.size()) + " of " +
                           std::to_string(dataset.poses.size()) +
                           " images skipped, first: " + skipped.front() + ")";
    return std::move(r).withContext("calibrating from " + dataset.folder);
  }
  r->skipped = std::move(skipped);
  if (job) job->progress(1.0, "hand-eye calibration done");
  return r;
}

std::string utcTimestampNow() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

void applyHandEyeToCell(const HandEyeResult& r, const std::string& dateUtc, CellDescription& cell) {
  cell.T_base_depth = r.T_base_camera;
  cell.calibration.date = dateUtc;
  auto& res = cell.calibration.residuals;
  res["hand_eye_rms_m"] = r.rmsPositionM;
  res["hand_eye_rms_rad"] = r.rmsRotationRad;
  res["hand_eye_max_m"] = r.maxPositionM;
  res["hand_eye_max_rad"] = r.maxRotationRad;
  res["poses_used"] = r.posesUsed;
  res["poses_skipped"] = static_cast<double>(r.skipped.size());
}

}  // namespace specscan::core
