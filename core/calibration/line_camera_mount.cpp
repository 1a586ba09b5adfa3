#include "core/calibration/line_camera_mount.h"

#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <cmath>

namespace specscan::core {

Result<LineCameraMountResult> refineLineCameraMount(const std::vector<LineCameraObservation>& obs,
                                                    const Eigen::Isometry3d& nominal) {
  const std::string ctx = "refining the line camera mount";
  if (obs.size() < 3)
    return std::move(
        Error(ErrorCode::kInvalidArgument, "too few observations: " + std::to_string(obs.size()) +
                                               " (at least 3 non-collinear points, 10 or more recommended)")
            .withContext(ctx));
  Eigen::Matrix3Xd q(3, obs.size()), r(3, obs.size());
  for (size_t j = 0; j < obs.size(); ++j) {
    const auto& o = obs[j];
    if (!o.T_base_flange.matrix().allFinite() || !o.point_base.allFinite() || !o.point_camera.allFinite())
      return std::move(
          Error(ErrorCode::kInvalidArgument, "observation " + std::to_string(j) + " is not finite")
              .withContext(ctx));
    q.col(static_cast<Eigen::Index>(j)) = o.point_camera;
    r.col(static_cast<Eigen::Index>(j)) = o.T_base_flange.inverse() * o.point_base;
  }
  // Collinear (or coincident) points leave the rotation about their line free.
  for (const Eigen::Matrix3Xd* m : {&q, &r}) {
    const Eigen::Matrix3Xd c = m->colwise() - m->rowwise().mean();
    const Eigen::JacobiSVD<Eigen::Matrix3Xd> svd(c);
    const Eigen::Vector3d s = svd.singularValues();
    if (s[0] < 1e-9 || s[1] < 1e-4 * s[0])
      return std::move(Error(ErrorCode::kInvalidArgument,
                             "observations are collinear (spread " +
                                 std::to_string(s[1] / std::max(s[0], 1e-300)) +
                                 "): measure features off one line, or at flange poses turned about the line")
                           .withContext(ctx));
  }
  LineCameraMountResult res;
  const Eigen::Matrix4d T = Eigen::umeyama(q, r, false);
  res.T_flange_camera.matrix() = T;
  double sum = 0;
  for (size_t j = 0; j < obs.size(); ++j) {
    const double e =
        (obs[j].T_base_flange * res.T_flange_camera * obs[j].point_camera - obs[j].point_base).norm();
    res.residualsM.push_back(e);
    sum += e * e;
    res.maxM = std::max(res.maxM, e);
  }
  res.rmsM = std::sqrt(sum / obs.size());
  res.changeFromNominalM = (res.T_flange_camera.translation() - nominal.translation()).norm();
  res.changeFromNominalRad =
      Eigen::AngleAxisd(nominal.linear().transpose() * res.T_flange_camera.linear()).angle();
  if (res.changeFromNominalM > 0.005 || res.changeFromNominalRad > 3.0 * M_PI / 180.0) {
    char buf[200];
    std::snprintf(
        buf, sizeof buf,
        "the mount differs from the CAD value by %.1f mm / %.1f deg: check that the holder is seated",
        res.changeFromNominalM * 1e3, res.changeFromNominalRad * 180.0 / M_PI);
    res.warnings.push_back(buf);
  }
  return res;
}

void applyLineCameraMountToCell(const LineCameraMountResult& r, size_t observations,
                                const std::string& dateUtc, CellDescription& cell) {
  cell.T_flange_camera = r.T_flange_camera;
  cell.calibration.date = dateUtc;
  cell.calibration.residuals["line_camera_mount_rms_m"] = r.rmsM;
  cell.calibration.residuals["line_camera_mount_max_m"] = r.maxM;
  cell.calibration.residuals["line_camera_mount_observations"] = static_cast<double>(observations);
}

}  // namespace specscan::core
