#include "core/registration/part_localiser.h"

#include <pcl/ModelCoefficients.h>
#include <pcl/PointIndices.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/segmentation/sac_segmentation.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>

namespace specscan::core {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInlierDistanceM = 0.003;  // a measured boundary point this close to the model "fits"

double wrapAngle(double a) {
  while (a > kPi) a -= 2 * kPi;
  while (a < -kPi) a += 2 * kPi;
  return a;
}

std::string mm(double metres, int precision = 2) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(precision);
  s << metres * 1000.0 << " mm";
  return s.str();
}

std::string deg(double radians) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << radians * 180.0 / kPi << " deg";
  return s.str();
}

// Orthonormal frame on the table plane: origin on the plane, z = plane normal (towards the camera).
struct PlaneFrame {
  Eigen::Vector3d origin;
  Eigen::Matrix3d R_depth_plane;  // columns e1, e2, n

  Eigen::Vector2d to2d(const Eigen::Vector3d& p_depth) const {
    const Eigen::Vector3d q = R_depth_plane.transpose() * (p_depth - origin);
    return {q.x(), q.y()};
  }
  Eigen::Vector3d to3d(const Eigen::Vector2d& q) const {
    return origin + R_depth_plane.col(0) * q.x() + R_depth_plane.col(1) * q.y();
  }
};

// Intersection of the ray from `centre` through `through` with the plane; false when it does not reach it.
bool intersectPlane(const TablePlane& plane, const Eigen::Vector3d& centre, const Eigen::Vector3d& through,
                    Eigen::Vector3d& hit) {
  const Eigen::Vector3d dir = through - centre;
  const double denom = plane.normal.dot(dir);
  if (std::abs(denom) < 1e-12) return false;
  const double t = -(plane.normal.dot(centre) + plane.d) / denom;
  if (t <= 0) return false;
  hit = centre + t * dir;
  return true;
}

Eigen::Vector3d pixelRay(double u, double v, const DepthIntrinsics& k) {
  return {(u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0};
}

// Planar pose of the part in the plane frame: yaw about the plane normal, (x, y) of the part origin.
struct PlanarPose {
  double x = 0, y = 0, yaw = 0;
};

// What stays fixed while the part slides on the table.
struct PartOnPlane {
  PlaneFrame frame;
  Eigen::Matrix3d R_plane_part0;  // nominal orientation, tilt corrected to rest on the plane
  double height = 0;              // part origin above the plane (lowest vertex touches the plane)

  Eigen::Isometry3d T_depth_part(const PlanarPose& p) const {
    Eigen::Isometry3d T_plane_part = Eigen::Isometry3d::Identity();
    T_plane_part.linear() =
        Eigen::AngleAxisd(p.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() * R_plane_part0;
    T_plane_part.translation() = Eigen::Vector3d(p.x, p.y, height);
    Eigen::Isometry3d T_depth_plane = Eigen::Isometry3d::Identity();
    T_depth_plane.linear() = frame.R_depth_plane;
    T_depth_plane.translation() = frame.origin;
    return T_depth_plane * T_plane_part;
  }
};

// The predicted hole at one pose: boundary points and area, in plane coordinates.
struct Prediction {
  std::vector<Eigen::Vector2d> boundary;
  double areaM2 = 0;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  cv::Mat mask;  // CV_8U, 255 inside
  Eigen::Vector2d gridOrigin = Eigen::Vector2d::Zero();
  double res = 0;

  bool inside(const Eigen::Vector2d& q) const {
    const int c = static_cast<int>(std::lround((q.x() - gridOrigin.x()) / res));
    const int r = static_cast<int>(std::lround((q.y() - gridOrigin.y()) / res));
    if (r < 0 || c < 0 || r >= mask.rows || c >= mask.cols) return false;
    return mask.at<uint8_t>(r, c) != 0;
  }
};

// Projects every triangle of the mesh from `centre` onto the plane and appends the 2D triangles.
void projectMesh(const Mesh& mesh, const Eigen::Isometry3d& T_depth_part, const TablePlane& plane,
                 const PlaneFrame& frame, const Eigen::Vector3d& centre,
                 std::vector<Eigen::Vector2d>& verts2d, std::vector<uint8_t>& ok) {
  verts2d.resize(mesh.vertices.size());
  ok.assign(mesh.vertices.size(), 0);
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    Eigen::Vector3d hit;
    const Eigen::Vector3d p = T_depth_part * mesh.vertices[i];
    if (intersectPlane(plane, centre, p, hit)) {
      verts2d[i] = frame.to2d(hit);
      ok[i] = 1;
    }
  }
}

Prediction predictHole(const Mesh& mesh, const PartOnPlane& pop, const TablePlane& plane,
                       const PlanarPose& pose, const LocaliseParams& params) {
  Prediction pred;
  const Eigen::Isometry3d T = pop.T_depth_part(pose);
  std::vector<std::vector<Eigen::Vector2d>> views(1);
  std::vector<std::vector<uint8_t>> oks(1);
  projectMesh(mesh, T, plane, pop.frame, Eigen::Vector3d::Zero(), views[0], oks[0]);
  if (params.modelProjectorShadow) {
    views.emplace_back();
    oks.emplace_back();
    projectMesh(mesh, T, plane, pop.frame, params.projectorCentre, views[1], oks[1]);
  }
  Eigen::AlignedBox2d box;
  for (size_t v = 0; v < views.size(); ++v)
    for (size_t i = 0; i < views[v].size(); ++i)
      if (oks[v][i]) box.extend(views[v][i]);
  if (box.isEmpty()) return pred;
  const double res = params.gridResolutionM;
  pred.res = res;
  pred.gridOrigin = box.min() - Eigen::Vector2d(3 * res, 3 * res);
  const int cols = static_cast<int>(std::ceil(box.sizes().x() / res)) + 7;
  const int rows = static_cast<int>(std::ceil(box.sizes().y() / res)) + 7;
  if (cols <= 0 || rows <= 0 || static_cast<double>(cols) * rows > 6e7) return pred;
  pred.mask = cv::Mat::zeros(rows, cols, CV_8U);
  constexpr int kShift = 4;
  const double scale = (1 << kShift) / res;
  // A closed, outward-oriented mesh's silhouette is covered by its front faces alone: skip the faces turned
  // away from the centre (half the work). When the split is far from even the orientation is not to be
  // trusted and every face is drawn.
  const Eigen::Vector3d centres[2] = {Eigen::Vector3d::Zero(), params.projectorCentre};
  for (size_t v = 0; v < views.size(); ++v) {
    std::vector<uint8_t> front(mesh.triangles.size(), 1);
    size_t frontCount = 0;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      const Eigen::Vector3d a = T * mesh.vertices[static_cast<size_t>(tri[0])];
      const Eigen::Vector3d b = T * mesh.vertices[static_cast<size_t>(tri[1])];
      const Eigen::Vector3d c = T * mesh.vertices[static_cast<size_t>(tri[2])];
      front[t] = (b - a).cross(c - a).dot(centres[v] - a) >= 0 ? 1 : 0;
      frontCount += front[t];
    }
    const double share = static_cast<double>(frontCount) / static_cast<double>(mesh.triangles.size());
    const bool cull = share > 0.3 && share < 0.7;
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& tri = mesh.triangles[t];
      if (cull && !front[t]) continue;
      if (!oks[v][tri[0]] || !oks[v][tri[1]] || !oks[v][tri[2]]) continue;
      cv::Point pts[3];
      for (int k = 0; k < 3; ++k) {
        const Eigen::Vector2d q = (views[v][tri[k]] - pred.gridOrigin) * scale;
        pts[k] = cv::Point(static_cast<int>(q.x() + 0.5), static_cast<int>(q.y() + 0.5));  // q > 0
      }
      cv::fillConvexPoly(pred.mask, pts, 3, cv::Scalar(255), cv::LINE_8, kShift);
    }
  }
  // Outer outline only: fill interior gaps (the hole a handle leaves is not seen from above anyway).
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(pred.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
  pred.mask.setTo(0);
  cv::drawContours(pred.mask, contours, -1, cv::Scalar(255), cv::FILLED);
  // Boundary = midpoints between inside cells and their outside 4-neighbours (unbiased edge positions).
  double sx = 0, sy = 0;
  size_t count = 0;
  for (int r = 0; r < rows; ++r) {
    const uint8_t* row = pred.mask.ptr<uint8_t>(r);
    for (int c = 0; c < cols; ++c) {
      if (!row[c]) continue;
      ++count;
      sx += c;
      sy += r;
      const Eigen::Vector2d q = pred.gridOrigin + Eigen::Vector2d(c * res, r * res);
      if (c == 0 || !row[c - 1]) pred.boundary.push_back(q + Eigen::Vector2d(-0.5 * res, 0));
      if (c == cols - 1 || !row[c + 1]) pred.boundary.push_back(q + Eigen::Vector2d(0.5 * res, 0));
      if (r == 0 || !pred.mask.at<uint8_t>(r - 1, c))
        pred.boundary.push_back(q + Eigen::Vector2d(0, -0.5 * res));
      if (r == rows - 1 || !pred.mask.at<uint8_t>(r + 1, c))
        pred.boundary.push_back(q + Eigen::Vector2d(0, 0.5 * res));
    }
  }
  pred.areaM2 = static_cast<double>(count) * res * res;
  if (count > 0) pred.centroid = pred.gridOrigin + Eigen::Vector2d(sx / count * res, sy / count * res);
  return pred;
}

// Nearest-neighbour lookup on a 2D point set: a uniform bucket grid searched in rings (exact). Queries are
// many and tiny, so this beats a kd-tree call per query.
class NearestModel {
 public:
  explicit NearestModel(const std::vector<Eigen::Vector2d>& pts, double cell = 0.002)
      : pts_(pts), cell_(cell) {
    Eigen::AlignedBox2d box;
    for (const auto& p : pts) box.extend(p);
    if (box.isEmpty()) return;
    origin_ = box.min();
    cols_ = std::max(1, static_cast<int>(std::ceil(box.sizes().x() / cell_)) + 1);
    rows_ = std::max(1, static_cast<int>(std::ceil(box.sizes().y() / cell_)) + 1);
    start_.assign(static_cast<size_t>(cols_) * rows_ + 1, 0);
    std::vector<int> cellOf(pts.size());
    for (size_t i = 0; i < pts.size(); ++i) {
      cellOf[i] = cellIndex(pts[i]);
      ++start_[static_cast<size_t>(cellOf[i]) + 1];
    }
    for (size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
    items_.resize(pts.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (size_t i = 0; i < pts.size(); ++i)
      items_[static_cast<size_t>(fill[static_cast<size_t>(cellOf[i])]++)] = static_cast<int>(i);
  }

  // Index of the nearest model point to q (-1 when there are none) and its squared distance.
  int nearest(const Eigen::Vector2d& q, double& d2) const {
    d2 = std::numeric_limits<double>::infinity();
    if (pts_.empty()) return -1;
    const double fx = (q.x() - origin_.x()) / cell_, fy = (q.y() - origin_.y()) / cell_;
    const int cx = std::clamp(static_cast<int>(std::floor(fx)), 0, cols_ - 1);
    const int cy = std::clamp(static_cast<int>(std::floor(fy)), 0, rows_ - 1);
    // Distance from q to its (clamped) cell: lowers the ring bound when q lies outside the grid.
    const double ox = std::max({0.0, cx - fx, fx - (cx + 1)}) * cell_;
    const double oy = std::max({0.0, cy - fy, fy - (cy + 1)}) * cell_;
    const double offset = std::hypot(ox, oy);
    int best = -1;
    const int maxRing = std::max(cols_, rows_);
    for (int r = 0; r <= maxRing; ++r) {
      for (int y = cy - r; y <= cy + r; ++y) {
        if (y < 0 || y >= rows_) continue;
        const bool edgeRow = (y == cy - r || y == cy + r);
        for (int x = cx - r; x <= cx + r; x += (edgeRow ? 1 : 2 * r)) {
          if (x >= 0 && x < cols_) {
            const size_t c = static_cast<size_t>(y) * cols_ + x;
            for (int k = start_[c]; k < start_[c + 1]; ++k) {
              const int i = items_[static_cast<size_t>(k)];
              const double dd = (pts_[static_cast<size_t>(i)] - q).squaredNorm();
              if (dd < d2) {
                d2 = dd;
                best = i;
              }
            }
          }
          if (r == 0) break;
        }
      }
      const double bound = r * cell_ - offset;
      if (best >= 0 && bound > 0 && d2 <= bound * bound) break;
    }
    return best;
  }

 private:
  int cellIndex(const Eigen::Vector2d& p) const {
    const int x = std::clamp(static_cast<int>((p.x() - origin_.x()) / cell_), 0, cols_ - 1);
    const int y = std::clamp(static_cast<int>((p.y() - origin_.y()) / cell_), 0, rows_ - 1);
    return y * cols_ + x;
  }

  const std::vector<Eigen::Vector2d>& pts_;
  double cell_;
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  int cols_ = 0, rows_ = 0;
  std::vector<int> start_, items_;
};

// 2D rigid transform: q = R(angle) p + t.
struct Rigid2 {
  double angle = 0;
  Eigen::Vector2d t = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const { return Eigen::Rotation2Dd(angle) * p + t; }
  Rigid2 after(const Rigid2& first) const {  // this o first
    return {angle + first.angle, Eigen::Rotation2Dd(angle) * first.t + t};
  }
};

struct IcpOutcome {
  Rigid2 transform;  // model -> measured
  double rms = std::numeric_limits<double>::infinity();
  int iterations = 0;
  bool converged = false;
};

// ICP moving the model points onto the measured ones: closed-form 2D Procrustes per iteration; pairs farther
// than the rejection distance are dropped. `pivot` is the rotation centre used when yaw is not estimated.
IcpOutcome icp2d(const std::vector<Eigen::Vector2d>& measured, const std::vector<Eigen::Vector2d>& model,
                 const Rigid2& initial, bool estimateYaw, const LocaliseParams& params) {
  IcpOutcome out;
  out.transform = initial;
  // Correspondences: for each measured point the nearest transformed model point. Transforming the
  // measured points by the inverse keeps one kd-tree on the model.
  NearestModel tree(model);
  std::vector<Eigen::Vector2d> src;
  std::vector<Eigen::Vector2d> dst;
  src.reserve(measured.size());
  dst.reserve(measured.size());
  std::vector<double> dists;
  for (int it = 0; it < params.maxIcpIterations; ++it) {
    ++out.iterations;
    const Eigen::Rotation2Dd Rinv(-out.transform.angle);
    dists.clear();
    std::vector<std::pair<int, double>> nn(measured.size());
    for (size_t i = 0; i < measured.size(); ++i) {
      const Eigen::Vector2d q = Rinv * (measured[i] - out.transform.t);
      double d2 = 0;
      nn[i] = {tree.nearest(q, d2), std::sqrt(d2)};
      dists.push_back(nn[i].second);
    }
    std::vector<double> sorted = dists;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const double reject = std::max(params.rejectDistanceM * (it < 3 ? 3.0 : 1.0), 3.0 * median);
    src.clear();
    dst.clear();
    double sum2 = 0;
    for (size_t i = 0; i < measured.size(); ++i) {
      if (nn[i].first < 0 || nn[i].second > reject) continue;
      src.push_back(out.transform.apply(model[nn[i].first]));
      dst.push_back(measured[i]);
      sum2 += nn[i].second * nn[i].second;
    }
    if (src.size() < 3) return out;
    out.rms = std::sqrt(sum2 / src.size());
    Eigen::Vector2d cs = Eigen::Vector2d::Zero(), cd = Eigen::Vector2d::Zero();
    for (size_t i = 0; i < src.size(); ++i) {
      cs += src[i];
      cd += dst[i];
    }
    cs /= static_cast<double>(src.size());
    cd /= static_cast<double>(src.size());
    double angle = 0;
    if (estimateYaw) {
      double sdot = 0, scross = 0;
      for (size_t i = 0; i < src.size(); ++i) {
        const Eigen::Vector2d a = src[i] - cs, b = dst[i] - cd;
        sdot += a.dot(b);
        scross += a.x() * b.y() - a.y() * b.x();
      }
      angle = std::atan2(scross, sdot);
    }
    Rigid2 step;
    step.angle = angle;
    step.t = cd - Eigen::Rotation2Dd(angle) * cs;
    out.transform = step.after(out.transform);
    if (step.t.norm() < params.convergedStepM && std::abs(angle) < 1e-5) {
      out.converged = true;
      break;
    }
  }
  return out;
}

struct Stats {
  double rms = 0, mean = 0, std = 0, fitness = 0;
};

Stats boundaryStats(const std::vector<Eigen::Vector2d>& measured, const std::vector<Eigen::Vector2d>& model) {
  Stats s;
  if (measured.empty() || model.empty()) return s;
  NearestModel tree(model);
  double sum = 0, sum2 = 0, in2 = 0;
  size_t in = 0;
  for (const auto& q : measured) {
    double d2 = 0;
    tree.nearest(q, d2);
    const double d = std::sqrt(d2);
    sum += d;
    sum2 += d2;
    if (d <= kInlierDistanceM) {
      ++in;
      in2 += d2;
    }
  }
  const double n = static_cast<double>(measured.size());
  s.mean = sum / n;
  s.std = std::sqrt(std::max(0.0, sum2 / n - s.mean * s.mean));
  s.fitness = in / n;
  s.rms = in > 0 ? std::sqrt(in2 / in) : std::numeric_limits<double>::infinity();
  return s;
}

// Outward-agnostic unit normals along the predicted outline: the outer contour of the prediction's mask
// (OpenCV, every cell), each normal perpendicular to the chord between the contour cells 4 before and after
// (2 mm on the 0.5 mm grid), so a slanted edge gets its true normal and not the raster's axis-aligned steps.
void outlineNormals(const Prediction& pred, std::vector<Eigen::Vector2d>& points,
                    std::vector<Eigen::Vector2d>& normals) {
  points.clear();
  normals.clear();
  if (pred.mask.empty()) return;
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(pred.mask.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  constexpr int kHalf = 4;
  for (const auto& c : contours) {
    const int n = static_cast<int>(c.size());
    if (n < 2 * kHalf + 1) continue;
    for (int k = 0; k < n; ++k) {
      const cv::Point a = c[static_cast<size_t>((k - kHalf + n) % n)],
                      b = c[static_cast<size_t>((k + kHalf) % n)];
      const Eigen::Vector2d t(b.x - a.x, b.y - a.y);
      if (t.norm() < 1e-9) continue;
      points.push_back(pred.gridOrigin +
                       Eigen::Vector2d(c[static_cast<size_t>(k)].x, c[static_cast<size_t>(k)].y) * pred.res);
      normals.push_back(Eigen::Vector2d(-t.y(), t.x()).normalized());
    }
  }
}

// Scatter of the outline normals at the measured boundary points that fit (within kInlierDistanceM):
// S = mean(n n^T) over them. Returns the number of points used.
size_t normalScatter(const std::vector<Eigen::Vector2d>& measured, const Prediction& pred,
                     Eigen::Matrix2d& S) {
  S.setZero();
  std::vector<Eigen::Vector2d> points, normals;
  outlineNormals(pred, points, normals);
  if (points.empty()) return 0;
  NearestModel tree(points);
  size_t used = 0;
  for (const auto& q : measured) {
    double d2 = 0;
    const int i = tree.nearest(q, d2);
    if (i < 0 || d2 > kInlierDistanceM * kInlierDistanceM) continue;
    const Eigen::Vector2d& n = normals[static_cast<size_t>(i)];
    S += n * n.transpose();
    ++used;
  }
  if (used > 0) S /= static_cast<double>(used);
  return used;
}

TablePlane refitPlane(const DepthCloud& cloud, const Eigen::Vector4d& coeffs, double threshold) {
  Eigen::Vector3d n = coeffs.head<3>();
  double d = coeffs[3];
  const double norm = n.norm();
  n /= norm;
  d /= norm;
  TablePlane plane;
  for (int pass = 0; pass < 2; ++pass) {
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    size_t count = 0;
    // Every other row and column of an organised cloud: plenty of points, a quarter of the time.
    const int w = std::max(1, cloud.width);
    const int step = cloud.organised() ? 2 : 1;
    const int h = static_cast<int>(cloud.points.size() / static_cast<size_t>(w));
    for (int v = 0; v < h; v += step) {
      for (int u = 0; u < w; u += step) {
        const auto& pf = cloud.points[static_cast<size_t>(v) * w + u];
        if (!pf.allFinite()) continue;
        const Eigen::Vector3d p = pf.cast<double>();
        if (std::abs(n.dot(p) + d) > threshold) continue;
        mean += p;
        cov += p * p.transpose();
        ++count;
      }
    }
    if (count < 3) break;
    mean /= static_cast<double>(count);
    cov = cov / static_cast<double>(count) - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
    Eigen::Vector3d nn = es.eigenvectors().col(0);
    if (nn.dot(n) < 0) nn = -nn;
    n = nn;
    d = -n.dot(mean);
    plane.inlierCount = count * static_cast<size_t>(step * step);
    plane.rmsM = std::sqrt(std::max(0.0, es.eigenvalues()[0]));
  }
  // Orient towards the camera (origin on the positive side).
  if (d < 0) {
    n = -n;
    d = -d;
  }
  plane.normal = n;
  plane.d = d;
  return plane;
}

bool matchesExpected(const TablePlane& plane, const LocaliseParams& params) {
  Eigen::Vector3d en = params.expectedNormal.normalized();
  double ed = params.expectedD / params.expectedNormal.norm();
  if (ed < 0) {
    en = -en;
    ed = -ed;
  }
  const double angle = std::acos(std::clamp(plane.normal.dot(en), -1.0, 1.0));
  return angle <= params.maxNormalDeviationRad && std::abs(plane.d - ed) <= params.maxPlaneOffsetM;
}

}  // namespace

const char* localiseVerdictName(LocaliseVerdict verdict) {
  switch (verdict) {
    case LocaliseVerdict::kOk:
      return "ok";
    case LocaliseVerdict::kNoPlane:
      return "no_plane";
    case LocaliseVerdict::kNoHole:
      return "no_hole";
    case LocaliseVerdict::kFootprintMismatch:
      return "footprint_mismatch";
    case LocaliseVerdict::kNotConverged:
      return "not_converged";
    case LocaliseVerdict::kAmbiguous:
      return "ambiguous";
  }
  return "unknown";
}

Result<void> requireLocalised(const Localisation& loc) {
  switch (loc.verdict) {
    case LocaliseVerdict::kOk:
      return {};
    case LocaliseVerdict::kNoPlane:
    case LocaliseVerdict::kNoHole:
      return Error(ErrorCode::kNotFound, loc.message);
    case LocaliseVerdict::kFootprintMismatch:
      return Error(ErrorCode::kCorruptData, loc.message);
    case LocaliseVerdict::kNotConverged:
      return Error(ErrorCode::kTimeout, loc.message);
    case LocaliseVerdict::kAmbiguous:
      return Error(ErrorCode::kInvalidArgument, loc.message);
  }
  return Error(ErrorCode::kInternal, loc.message);
}

Result<TablePlane> fitTablePlane(const DepthCloud& cloud, const LocaliseParams& params) {
  const int step = std::max(1, params.planeSubsample);
  pcl::PointCloud<pcl::PointXYZ>::Ptr sub(new pcl::PointCloud<pcl::PointXYZ>);
  const int w = std::max(1, cloud.width);
  const int h = cloud.organised() ? cloud.height : 1;
  for (int v = 0; v < h; v += (cloud.organised() ? step : 1)) {
    for (int u = 0; u < w; u += step) {
      const size_t i = static_cast<size_t>(v) * w + u;
      if (i >= cloud.points.size()) break;
      const auto& p = cloud.points[i];
      if (p.allFinite()) sub->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    }
  }
  if (sub->size() < 10) return Error(ErrorCode::kEmpty, "the depth cloud has no (or too few) valid points");
  // Seeded shuffle: RANSAC draws depend on the order, so the seed picks the draws reproducibly.
  std::mt19937_64 rng(params.seed);
  for (size_t i = sub->size() - 1; i > 0; --i) std::swap((*sub)[i], (*sub)[rng() % (i + 1)]);
  sub->width = static_cast<uint32_t>(sub->size());
  sub->height = 1;

  pcl::SACSegmentation<pcl::PointXYZ> seg;
  seg.setOptimizeCoefficients(true);
  seg.setModelType(pcl::SACMODEL_PLANE);
  seg.setMethodType(pcl::SAC_RANSAC);
  seg.setDistanceThreshold(params.planeThresholdM);
  seg.setMaxIterations(300);
  std::string rejected;
  const int candidates = params.expectTable ? std::max(1, params.maxPlaneCandidates) : 1;
  for (int c = 0; c < candidates && sub->size() >= 10; ++c) {
    pcl::ModelCoefficients coeffs;
    pcl::PointIndices inliers;
    seg.setInputCloud(sub);
    seg.segment(inliers, coeffs);
    if (inliers.indices.size() < 3 || coeffs.values.size() != 4) break;
    const TablePlane plane = refitPlane(
        cloud, Eigen::Vector4d(coeffs.values[0], coeffs.values[1], coeffs.values[2], coeffs.values[3]),
        params.planeThresholdM);
    if (plane.inlierCount >= params.minPlaneInliers &&
        (!params.expectTable || matchesExpected(plane, params)))
      return plane;
    std::ostringstream why;
    why << " plane " << c + 1 << ": normal (" << plane.normal.transpose() << "), d " << plane.d << " m, "
        << plane.inlierCount << " inliers;";
    rejected += why.str();
    // Remove this plane's inliers and look for the next one.
    pcl::PointCloud<pcl::PointXYZ>::Ptr rest(new pcl::PointCloud<pcl::PointXYZ>);
    std::vector<uint8_t> drop(sub->size(), 0);
    for (int i : inliers.indices) drop[static_cast<size_t>(i)] = 1;
    for (size_t i = 0; i < sub->size(); ++i)
      if (!drop[i]) rest->push_back((*sub)[i]);
    sub = rest;
  }
  return Error(ErrorCode::kNotFound,
               "no table plane with at least " + std::to_string(params.minPlaneInliers) + " points within " +
                   mm(params.planeThresholdM, 1) + (params.expectTable ? " matching the cell's table" : "") +
                   (rejected.empty() ? std::string() : " (rejected:" + rejected + ")") +
                   "; check that the depth camera sees the table");
}

Result<std::vector<uint8_t>> findTableHoles(const DepthCloud& cloud, const TablePlane& plane,
                                            const HoleMaskParams& params) {
  if (!cloud.organised() || cloud.width <= 0 ||
      cloud.points.size() != static_cast<size_t>(cloud.width) * static_cast<size_t>(cloud.height))
    return Error(ErrorCode::kInvalidArgument,
                 "finding holes needs an organised depth cloud (width x height)");
  const int W = cloud.width, H = cloud.height;
  cv::Mat hole(H, W, CV_8U);
  for (int v = 0; v < H; ++v) {
    uint8_t* r = hole.ptr<uint8_t>(v);
    for (int u = 0; u < W; ++u) {
      const auto& p = cloud.points[static_cast<size_t>(v) * W + u];
      r[u] = (!p.allFinite() || plane.signedDistance(p.cast<double>()) < -params.behindPlaneM) ? 255 : 0;
    }
  }
  if (params.fillEnclosed) {
    // Regions of returns that touch no table pixel outside a ring of hole pixels: the connected components
    // of the complement that do not reach the image border and are small enough.
    cv::Mat rest = hole == 0, labels, stats, centroids;
    const int n = cv::connectedComponentsWithStats(rest, labels, stats, centroids, 4, CV_32S);
    std::vector<uint8_t> fill(static_cast<size_t>(n), 0);
    for (int l = 1; l < n; ++l) {
      const int x = stats.at<int>(l, cv::CC_STAT_LEFT), y = stats.at<int>(l, cv::CC_STAT_TOP);
      const int w = stats.at<int>(l, cv::CC_STAT_WIDTH), h = stats.at<int>(l, cv::CC_STAT_HEIGHT);
      const bool border = x == 0 || y == 0 || x + w >= W || y + h >= H;
      fill[static_cast<size_t>(l)] =
          !border && stats.at<int>(l, cv::CC_STAT_AREA) <= params.maxEnclosedPixels;
    }
    for (int v = 0; v < H; ++v) {
      const int* rl = labels.ptr<int>(v);
      uint8_t* r = hole.ptr<uint8_t>(v);
      for (int u = 0; u < W; ++u)
        if (rl[u] > 0 && fill[static_cast<size_t>(rl[u])]) r[u] = 255;
    }
  }
  if (params.insideTableOnly) {
    cv::Mat table(H, W, CV_8U);
    for (int v = 0; v < H; ++v) {
      uint8_t* r = table.ptr<uint8_t>(v);
      for (int u = 0; u < W; ++u) {
        const auto& p = cloud.points[static_cast<size_t>(v) * W + u];
        r[u] = (p.allFinite() && std::abs(plane.signedDistance(p.cast<double>())) <= params.tableThresholdM)
                   ? 255
                   : 0;
      }
    }
    const int k = std::max(1, params.closingPx) | 1;
    cv::morphologyEx(table, table, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}));
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(table, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE);
    // The convex hull of the table patches (not specks): a no-return region that connects a part's hole
    // with the area beyond the table's edge would otherwise cut the part out of a traced outline.
    std::vector<cv::Point> patches;
    const double minArea = 0.01 * W * H;
    for (const auto& c : contours)
      if (cv::contourArea(c) >= minArea) patches.insert(patches.end(), c.begin(), c.end());
    cv::Mat outline = cv::Mat::zeros(H, W, CV_8U);
    if (!patches.empty()) {
      std::vector<cv::Point> hull;
      cv::convexHull(patches, hull);
      cv::fillConvexPoly(outline, hull, cv::Scalar(255));
    }
    hole &= outline;
  }
  std::vector<uint8_t> out(static_cast<size_t>(W) * H);
  for (int v = 0; v < H; ++v)
    for (int u = 0; u < W; ++u) out[static_cast<size_t>(v) * W + u] = hole.at<uint8_t>(v, u) ? 1 : 0;
  return out;
}

Result<Localisation> localisePart(const DepthCloud& cloud, const DepthIntrinsics& intrinsics,
                                  const Mesh& mesh, const Eigen::Isometry3d& T_depth_partNominal,
                                  const LocaliseParams& params, JobContext& job) {
  const auto start = std::chrono::steady_clock::now();
  if (!cloud.organised() || cloud.width <= 0 ||
      cloud.points.size() != static_cast<size_t>(cloud.width) * static_cast<size_t>(cloud.height))
    return Error(ErrorCode::kInvalidArgument,
                 "part localisation needs an organised depth cloud (width x height points), got " +
                     std::to_string(cloud.width) + " x " + std::to_string(cloud.height) + " with " +
                     std::to_string(cloud.points.size()) + " points");
  if (!(intrinsics.fx > 0) || !(intrinsics.fy > 0) || !std::isfinite(intrinsics.cx) ||
      !std::isfinite(intrinsics.cy))
    return Error(ErrorCode::kInvalidArgument,
                 "depth intrinsics: fx and fy must be positive, cx and cy finite");
  if (mesh.empty()) return Error(ErrorCode::kInvalidArgument, "part mesh has no triangles");
  if (!(params.gridResolutionM > 0) || params.maxIcpIterations < 1 || params.maxOuterIterations < 1)
    return Error(
        ErrorCode::kInvalidArgument,
        "localise parameters: gridResolutionM, maxIcpIterations and maxOuterIterations must be positive");

  Localisation loc;
  auto finish = [&](LocaliseVerdict verdict, std::string message) -> Result<Localisation> {
    loc.verdict = verdict;
    loc.message = std::move(message);
    loc.T_base_part = params.T_base_depth * loc.T_depth_part;
    loc.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return loc;
  };
  loc.T_depth_part = T_depth_partNominal;

  // 1. Table plane.
  job.progress(0.0, "table plane");
  auto plane = fitTablePlane(cloud, params);
  if (!plane) return finish(LocaliseVerdict::kNoPlane, plane.error().message);
  loc.planeFound = true;
  loc.plane = *plane;
  const TablePlane& P = loc.plane;
  if (job.cancelled()) return JobContext::cancelledError("localising the part");

  // 2. The part resting on the plane at its nominal position.
  PartOnPlane pop;
  {
    Eigen::Vector3d en = params.expectedNormal.normalized();
    if (en.dot(P.normal) < 0) en = -en;
    const Eigen::Matrix3d R_corr = Eigen::Quaterniond::FromTwoVectors(en, P.normal).toRotationMatrix();
    const Eigen::Matrix3d R0 = R_corr * T_depth_partNominal.linear();
    const Eigen::Vector3d o = T_depth_partNominal.translation();
    pop.frame.origin = o - P.signedDistance(o) * P.normal;
    Eigen::Vector3d e1 = R0.col(0) - R0.col(0).dot(P.normal) * P.normal;
    if (e1.norm() < 1e-6) e1 = Eigen::Vector3d::UnitX() - P.normal.x() * P.normal;
    e1.normalize();
    pop.frame.R_depth_plane.col(0) = e1;
    pop.frame.R_depth_plane.col(1) = P.normal.cross(e1);
    pop.frame.R_depth_plane.col(2) = P.normal;
    pop.R_plane_part0 = pop.frame.R_depth_plane.transpose() * R0;
    double minZ = std::numeric_limits<double>::infinity();
    for (const auto& v : mesh.vertices) minZ = std::min(minZ, (pop.R_plane_part0 * v).z());
    pop.height = -minZ;
  }
  PlanarPose pose;  // nominal
  loc.T_depth_part = pop.T_depth_part(pose);
  Prediction nominal = predictHole(mesh, pop, P, pose, params);
  if (nominal.boundary.empty())
    return finish(LocaliseVerdict::kNoHole,
                  "the part's footprint at the nominal pose does not project onto the table plane");
  if (params.keepBoundaries) {
    loc.modelBoundaryNominal.reserve(nominal.boundary.size());
    for (const auto& q : nominal.boundary) loc.modelBoundaryNominal.push_back(pop.frame.to3d(q));
  }
  job.progress(0.2, "hole");

  // 3. Measured hole: no-return pixels, connected, overlapping the predicted hole's neighbourhood.
  const int W = cloud.width, H = cloud.height;
  cv::Mat invalid(H, W, CV_8U), table(H, W, CV_8U);
  for (int v = 0; v < H; ++v) {
    uint8_t* ri = invalid.ptr<uint8_t>(v);
    uint8_t* rt = table.ptr<uint8_t>(v);
    for (int u = 0; u < W; ++u) {
      const auto& p = cloud.points[static_cast<size_t>(v) * W + u];
      const bool valid = p.allFinite();
      ri[u] = valid ? 0 : 255;
      rt[u] = (valid && std::abs(P.signedDistance(p.cast<double>())) <= params.planeThresholdM) ? 255 : 0;
    }
  }
  cv::Mat labels, statsMat, centroids;
  const int nLabels = cv::connectedComponentsWithStats(invalid, labels, statsMat, centroids, 8, CV_32S);
  // Image window: the nominal boundary projected, grown by the allowed offset.
  Eigen::AlignedBox2d window;
  for (const auto& q : nominal.boundary) {
    const Eigen::Vector3d p = pop.frame.to3d(q);
    if (p.z() > 0)
      window.extend(Eigen::Vector2d(intrinsics.fx * p.x() / p.z() + intrinsics.cx,
                                    intrinsics.fy * p.y() / p.z() + intrinsics.cy));
  }
  const double zPart = std::max(0.05, std::abs(pop.frame.origin.z()));
  const double growPx = params.maxOffsetM * intrinsics.fx / zPart + 2;
  window.extend(window.min() - Eigen::Vector2d(growPx, growPx));
  window.extend(window.max() + Eigen::Vector2d(growPx, growPx));
  const int u0 = std::max(0, static_cast<int>(window.min().x())),
            u1 = std::min(W - 1, static_cast<int>(window.max().x()));
  const int v0 = std::max(0, static_cast<int>(window.min().y())),
            v1 = std::min(H - 1, static_cast<int>(window.max().y()));
  std::vector<size_t> overlap(static_cast<size_t>(nLabels), 0), inWindow(static_cast<size_t>(nLabels), 0);
  for (int v = v0; v <= v1; ++v) {
    const int* rl = labels.ptr<int>(v);
    for (int u = u0; u <= u1; ++u) {
      const int l = rl[u];
      if (l == 0) continue;
      ++inWindow[static_cast<size_t>(l)];
      Eigen::Vector3d hit;
      if (intersectPlane(P, Eigen::Vector3d::Zero(), pixelRay(u, v, intrinsics), hit) &&
          nominal.inside(pop.frame.to2d(hit)))
        ++overlap[static_cast<size_t>(l)];
    }
  }
  // Minimum size of a hole: 5 % of the predicted one (in pixels at the part's distance).
  const double pixelAreaM2 = (zPart / intrinsics.fx) * (zPart / intrinsics.fy);
  const size_t minHolePixels = std::max<size_t>(30, static_cast<size_t>(0.05 * nominal.areaM2 / pixelAreaM2));
  int hole = -1;
  size_t best = 0;
  for (int l = 1; l < nLabels; ++l) {
    const size_t area = static_cast<size_t>(statsMat.at<int>(l, cv::CC_STAT_AREA));
    if (area < minHolePixels) continue;
    const size_t score = overlap[static_cast<size_t>(l)] * 4 + inWindow[static_cast<size_t>(l)];
    if (inWindow[static_cast<size_t>(l)] > 0 && score > best) {
      best = score;
      hole = l;
    }
  }
  if (hole < 0)
    return finish(LocaliseVerdict::kNoHole,
                  "no no-return region (hole) in the table within " + mm(params.maxOffsetM, 0) +
                      " of the nominal part position; is the part on the table, inside the camera's view?");
  loc.holeFound = true;

  // Boundary points between hole pixels and table pixels, on the plane; hole area and centroid.
  std::vector<Eigen::Vector2d> measured;
  double holeArea = 0;
  Eigen::Vector2d holeCentroid = Eigen::Vector2d::Zero();
  const int bx = statsMat.at<int>(hole, cv::CC_STAT_LEFT), by = statsMat.at<int>(hole, cv::CC_STAT_TOP);
  const int bw = statsMat.at<int>(hole, cv::CC_STAT_WIDTH), bh = statsMat.at<int>(hole, cv::CC_STAT_HEIGHT);
  bool touchesBorder = bx == 0 || by == 0 || bx + bw >= W || by + bh >= H;
  const int du[4] = {-1, 1, 0, 0}, dv[4] = {0, 0, -1, 1};
  for (int v = by; v < by + bh; ++v) {
    const int* rl = labels.ptr<int>(v);
    for (int u = bx; u < bx + bw; ++u) {
      if (rl[u] != hole) continue;
      Eigen::Vector3d c, a, b;
      if (intersectPlane(P, Eigen::Vector3d::Zero(), pixelRay(u, v, intrinsics), c) &&
          intersectPlane(P, Eigen::Vector3d::Zero(), pixelRay(u + 1, v, intrinsics), a) &&
          intersectPlane(P, Eigen::Vector3d::Zero(), pixelRay(u, v + 1, intrinsics), b)) {
        const double area = (a - c).cross(b - c).norm();
        holeArea += area;
        holeCentroid += area * pop.frame.to2d(c);
      }
      for (int k = 0; k < 4; ++k) {
        const int nu = u + du[k], nv = v + dv[k];
        if (nu < 0 || nv < 0 || nu >= W || nv >= H || !table.at<uint8_t>(nv, nu)) continue;
        Eigen::Vector3d hit;
        if (intersectPlane(P, Eigen::Vector3d::Zero(), pixelRay(u + 0.5 * du[k], v + 0.5 * dv[k], intrinsics),
                           hit))
          measured.push_back(pop.frame.to2d(hit));
      }
    }
  }
  if (holeArea > 0) holeCentroid /= holeArea;
  loc.measuredBoundaryCount = measured.size();
  if (params.keepBoundaries) {
    loc.measuredBoundary.reserve(measured.size());
    for (const auto& q : measured) loc.measuredBoundary.push_back(pop.frame.to3d(q));
  }
  if (measured.size() < 20)
    return finish(LocaliseVerdict::kNoHole,
                  "the hole near the nominal part position has almost no edge against "
                  "the table (" +
                      std::to_string(measured.size()) + " boundary points)");
  if (job.cancelled()) return JobContext::cancelledError("localising the part");
  job.progress(0.3, "registration");

  // 4. Registration with re-predicted perspective silhouettes.
  auto registerFrom = [&](PlanarPose p, bool estimateYaw, bool centroidInit, Prediction& pred,
                          int& iterations, bool& converged) {
    pred = predictHole(mesh, pop, P, p, params);
    if (centroidInit && holeArea > 0) {  // shift so the hole areas' centroids agree
      const Eigen::Vector2d shift = holeCentroid - pred.centroid;
      p.x += shift.x();
      p.y += shift.y();
      pred = predictHole(mesh, pop, P, p, params);
    }
    converged = false;
    for (int outer = 0; outer < params.maxOuterIterations; ++outer) {
      if (pred.boundary.empty()) break;
      const IcpOutcome r = icp2d(measured, pred.boundary, Rigid2{}, estimateYaw, params);
      iterations += r.iterations;
      // New pose = r o current (rotation about the plane origin), applied to the part origin.
      const Eigen::Vector2d o =
          Eigen::Rotation2Dd(r.transform.angle) * Eigen::Vector2d(p.x, p.y) + r.transform.t;
      p.x = o.x();
      p.y = o.y();
      p.yaw = wrapAngle(p.yaw + r.transform.angle);
      pred = predictHole(mesh, pop, P, p, params);
      // Re-predicting after a move of under 0.2 mm changes the perspective outline by far less than that.
      const double moved = r.transform.t.norm() + std::abs(r.transform.angle) * 0.1;
      if (r.converged && moved < 2e-4) {
        converged = true;
        break;
      }
      converged = r.converged;
    }
    return p;
  };
  Prediction finalPred;
  int iterations = 0;
  bool converged = false;
  PlanarPose bestPose = registerFrom(pose, true, true, finalPred, iterations, converged);
  Stats st = boundaryStats(measured, finalPred.boundary);
  if (job.cancelled()) return JobContext::cancelledError("localising the part");
  job.progress(0.7, "observability");

  // 5. Yaw observability: restarts at other yaws, rigidly rotating the final model about the part origin.
  bool yawAmbiguous = false;
  double worstAltYaw = 0;
  {
    for (double s : params.yawStartsRad) {
      // The part turned by s (outline re-predicted in perspective) and re-centred by translation-only ICP: a
      // footprint that does not change when turned fits as well, i.e. its yaw is not observable.
      PlanarPose turned = bestPose;
      turned.yaw = wrapAngle(bestPose.yaw + s);
      const Prediction alt = predictHole(mesh, pop, P, turned, params);
      if (alt.boundary.empty()) continue;
      const IcpOutcome r = icp2d(measured, alt.boundary, Rigid2{}, false, params);
      iterations += r.iterations;
      if (!std::isfinite(r.rms)) continue;
      const double altYaw = s;
      const Stats altStats = boundaryStats(measured, [&] {
        std::vector<Eigen::Vector2d> moved;
        moved.reserve(alt.boundary.size());
        for (const auto& q : alt.boundary) moved.push_back(r.transform.apply(q));
        return moved;
      }());
      if (std::abs(altYaw) > params.ambiguityYawRad && altStats.fitness >= 0.9 * st.fitness &&
          altStats.rms <= params.ambiguityRmsRatio * st.rms + 1e-4) {
        yawAmbiguous = true;
        if (std::abs(altYaw) > std::abs(worstAltYaw)) worstAltYaw = altYaw;
      }
    }
  }
  if (yawAmbiguous) {  // yaw stays nominal; translation only
    PlanarPose p = bestPose;
    p.yaw = 0;
    bestPose = registerFrom(p, false, false, finalPred, iterations, converged);
    st = boundaryStats(measured, finalPred.boundary);
  }

  // 6. Translation observability: the boundary normals' scatter (the 2D point-to-line normal equations for
  // x, y). A footprint whose measured edges are all nearly parallel slides along them.
  bool slides = false;
  Eigen::Vector2d freeDir = Eigen::Vector2d::Zero();
  {
    Eigen::Matrix2d S;
    const size_t used = normalScatter(measured, finalPred, S);
    if (used > 0) {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(S);
      loc.translationObservability = std::max(0.0, es.eigenvalues()[0]);
      freeDir = es.eigenvectors().col(0);
      slides = loc.translationObservability < params.minTranslationObservability ||
               loc.translationObservability * static_cast<double>(used) < params.minPinningPoints;
    }
  }
  if (slides) {
    // The position along the free direction is not measured: keep it nominal (the part origin's component
    // along freeDir, relative to the nominal origin at (0, 0)).
    if (freeDir.x() < 0 || (freeDir.x() == 0 && freeDir.y() < 0)) freeDir = -freeDir;
    const Eigen::Vector2d o(bestPose.x, bestPose.y);
    const Eigen::Vector2d kept = o - o.dot(freeDir) * freeDir;
    bestPose.x = kept.x();
    bestPose.y = kept.y();
    finalPred = predictHole(mesh, pop, P, bestPose, params);
    st = boundaryStats(measured, finalPred.boundary);
    loc.freeDirection_depth =
        pop.frame.R_depth_plane.col(0) * freeDir.x() + pop.frame.R_depth_plane.col(1) * freeDir.y();
  }

  loc.T_depth_part = pop.T_depth_part(bestPose);
  loc.offsetM = Eigen::Vector2d(bestPose.x, bestPose.y);
  loc.yawOffsetRad = bestPose.yaw;
  loc.iterations = iterations;
  loc.converged = converged;
  loc.rmsM = st.rms;
  loc.fitness = st.fitness;
  loc.boundaryMeanM = st.mean;
  loc.boundaryStdM = st.std;
  loc.areaRatio = finalPred.areaM2 > 0 ? holeArea / finalPred.areaM2 : 0;
  job.progress(1.0, "done");

  std::ostringstream q;
  q.setf(std::ios::fixed);
  q.precision(2);
  q << "boundary RMS " << st.rms * 1000 << " mm, " << st.fitness * 100
    << " % of the hole edge within 3 mm, hole "
    << "area " << loc.areaRatio * 100 << " % of the predicted";
  if (!converged || loc.offsetM.norm() > 1.5 * params.maxOffsetM ||
      std::abs(bestPose.yaw) > 1.5 * params.maxYawRad)
    return finish(LocaliseVerdict::kNotConverged,
                  "registration did not settle within the allowed range (offset " +
                      mm(loc.offsetM.norm(), 1) + ", yaw " + deg(bestPose.yaw) + "; " + q.str() + ")");
  if (loc.areaRatio < params.minAreaRatio || loc.areaRatio > params.maxAreaRatio ||
      st.fitness < params.minInlierFraction || st.rms > params.maxRmsM)
    return finish(LocaliseVerdict::kFootprintMismatch,
                  "the hole in the table does not match the part's footprint (" + q.str() +
                      "); check that the right part is on the table and nothing else touches it" +
                      (touchesBorder ? "; the hole reaches the image border" : ""));
  if (slides) {
    const Eigen::Vector3d& f = loc.freeDirection_depth;
    std::ostringstream dir;
    dir.setf(std::ios::fixed);
    dir.precision(2);
    dir << "(" << f.x() << ", " << f.y() << ", " << f.z() << ")";
    loc.unobservable = yawAmbiguous ? "yaw,translation" : "translation";
    std::ostringstream share;
    share.setf(std::ios::fixed);
    share.precision(1);
    share << loc.translationObservability * 100;
    return finish(LocaliseVerdict::kAmbiguous,
                  "the part's footprint slides along itself: the position along " + dir.str() +
                      " in the depth frame is not observable (only " + share.str() +
                      " % of the measured hole edge constrains it; are the part's ends hidden by something "
                      "else on the table or outside the view?)" +
                      (yawAmbiguous ? "; yaw is not observable either" : "") +
                      "; position across it found, along it left at nominal (" + q.str() + ")");
  }
  if (yawAmbiguous) {
    loc.unobservable = "yaw";
    return finish(
        LocaliseVerdict::kAmbiguous,
        "the part's footprint is rotationally symmetric: yaw is not observable from the depth camera "
        "(a restart " +
            deg(worstAltYaw) + " away fits as well); position found, yaw left at nominal (" + q.str() + ")");
  }
  return finish(LocaliseVerdict::kOk, "part localised (" + q.str() + ")");
}

}  // namespace specscan::core
