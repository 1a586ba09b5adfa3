#include "core/inspection/defect_mapping.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace specscan::core {

std::function<Eigen::Isometry3d(double)> constantSpeedPass(const Eigen::Isometry3d& T_part_cameraStart,
                                                           double speedMps, double lineRateHz) {
  const double step = speedMps / lineRateHz;  // metres of travel per line
  return [T_part_cameraStart, step](double line) {
    Eigen::Isometry3d T = T_part_cameraStart;
    T.translation() += line * step * T_part_cameraStart.linear().col(0);
    return T;
  };
}

Result<SurfacePoint> mapPixelExact(const PassGeometry& pass, const RayCaster& caster, const Mesh& mesh,
                                   double column, double line) {
  const CameraOptics& o = pass.optics;
  const Eigen::Isometry3d T = pass.T_part_camera(line);
  const double s = (pass.roiOffsetPx + column + 0.5 - 0.5 * o.pixels) * o.pixelSizeM;
  const Eigen::Vector3d dir = T.linear() * Eigen::Vector3d(0.0, s, o.focalLengthM);
  const RayHit hit = caster.intersect(T.translation(), dir);
  if (!hit.hit)
    return Error(ErrorCode::kNotFound, "the ray of pixel (" + std::to_string(column) + ", " +
                                           std::to_string(line) + ") misses the part");
  SurfacePoint p;
  p.position = hit.point;
  p.triangle = hit.triangle;
  p.normal = hit.triangle < static_cast<int>(mesh.faceNormals.size()) ? mesh.faceNormals[hit.triangle]
                                                                      : Eigen::Vector3d(-dir.normalized());
  return p;
}

Eigen::Vector3d mapPixelPaper(const PassGeometry& pass, double column, double line) {
  const CameraOptics& o = pass.optics;
  const double kappa = o.pixelFootprintM();
  const double iy = pass.roiOffsetPx + column + 0.5;
  const Eigen::Vector3d mu(line * kappa, (iy - 0.5 * o.pixels) * kappa, o.workingDistanceM);
  return pass.T_part_camera(0.0) * mu;
}

Result<MappedDefect> mapDetection(const PassGeometry& pass, const RayCaster& caster, const Mesh& mesh,
                                  const Detection& detection, int passIndex, int detectionIndex) {
  const PixelBox& b = detection.box;
  const double boxX = b.x + 0.5 * b.width - 0.5, boxY = b.y + 0.5 * b.height - 0.5;
  const double r = detection.circleRadiusPx;
  // A dent's fitted centre may lie beyond the image's side; where its ray misses the part, the box's centre.
  Result<SurfacePoint> centre = Error(ErrorCode::kNotFound, "no fitted centre");
  if (r > 0.0) centre = mapPixelExact(pass, caster, mesh, detection.centreX, detection.centreY);
  if (!centre) centre = mapPixelExact(pass, caster, mesh, boxX, boxY);
  if (!centre) return Error(centre.error()).withContext("mapping a detection");
  MappedDefect d;
  d.position = centre->position;
  d.normal = centre->normal;
  d.defectClass = detection.defectClass;
  d.score = detection.score;
  d.passes = {passIndex};
  d.detections = {detectionIndex};
  auto span = [&](double x0, double y0, double x1, double y1) {
    auto p0 = mapPixelExact(pass, caster, mesh, x0, y0);
    auto p1 = mapPixelExact(pass, caster, mesh, x1, y1);
    return p0 && p1 ? (p0->position - p1->position).norm() : 0.0;
  };
  if (r > 0.0) {
    // The fitted circle's diameters along the line and across it: the dent's whole size, where the image's
    // side cut it.
    const double cx = detection.centreX, cy = detection.centreY;
    d.sizeM = std::max(span(cx - r, cy, cx + r, cy), span(cx, cy - r, cx, cy + r));
  }
  d.endA = d.endB = d.position;
  if (detection.defectClass == DefectClass::kScratch && detection.orientedBox.length > 0.0) {
    const Detection::OrientedBox& o = detection.orientedBox;
    const double hx = 0.5 * o.length * std::cos(o.angle), hy = 0.5 * o.length * std::sin(o.angle);
    auto a = mapPixelExact(pass, caster, mesh, o.cx - hx, o.cy - hy);
    auto e = mapPixelExact(pass, caster, mesh, o.cx + hx, o.cy + hy);
    if (a && e) {
      d.endA = a->position;
      d.endB = e->position;
    }
  }
  if (d.sizeM <= 0.0) {
    std::vector<Eigen::Vector3d> corners;
    for (double x : {static_cast<double>(b.x), static_cast<double>(b.right() - 1)})
      for (double y : {static_cast<double>(b.y), static_cast<double>(b.bottom() - 1)}) {
        auto c = mapPixelExact(pass, caster, mesh, x, y);
        if (c) corners.push_back(c->position);
      }
    for (size_t i = 0; i < corners.size(); ++i)
      for (size_t j = i + 1; j < corners.size(); ++j)
        d.sizeM = std::max(d.sizeM, (corners[i] - corners[j]).norm());
  }
  return d;
}

namespace {

// Distance between segments [p0, p1] and [q0, q1] (either may be a point).
double segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                       const Eigen::Vector3d& q1) {
  const Eigen::Vector3d u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.squaredNorm(), b = u.dot(v), c = v.squaredNorm(), d = u.dot(w), e = v.dot(w);
  auto clamp01 = [](double t) { return std::clamp(t, 0.0, 1.0); };
  double s = 0.0, t = 0.0;
  const double den = a * c - b * b;
  if (a <= 0.0 && c <= 0.0) return w.norm();
  if (a <= 0.0) {
    t = clamp01(e / c);
  } else if (c <= 0.0) {
    s = clamp01(-d / a);
  } else {
    s = den > 1e-18 * a * c ? clamp01((b * e - c * d) / den) : 0.0;
    t = (b * s + e) / c;
    if (t < 0.0) {
      t = 0.0;
      s = clamp01(-d / a);
    } else if (t > 1.0) {
      t = 1.0;
      s = clamp01((b - d) / a);
    }
  }
  return (w + s * u - t * v).norm();
}

}  // namespace

std::vector<MappedDefect> mergeDefects(const std::vector<MappedDefect>& defects, double distanceM,
                                       double scratchOffsetM) {
  const size_t n = defects.size();
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double d2 = distanceM * distanceM;
  const double cosMax = std::cos(30.0 * M_PI / 180.0);
  auto oneDefect = [&](const MappedDefect& a, const MappedDefect& b) {
    if (a.defectClass == DefectClass::kScratch && b.defectClass == DefectClass::kScratch) {
      const Eigen::Vector3d ua = a.endB - a.endA, ub = b.endB - b.endA;
      const bool longA = ua.norm() >= distanceM, longB = ub.norm() >= distanceM;
      if (longA && longB)
        return std::abs(ua.normalized().dot(ub.normalized())) >= cosMax &&
               segmentDistance(a.endA, a.endB, b.endA, b.endB) < scratchOffsetM;
      if (longA || longB) {
        const MappedDefect& l = longA ? a : b;
        const MappedDefect& s = longA ? b : a;
        return segmentDistance(l.endA, l.endB, s.position, s.position) < scratchOffsetM;
      }
    }
    return (a.position - b.position).squaredNorm() < d2;
  };
  // O(n^2) is fine for the defects of one part (tens to a few thousand); a grid would serve more.
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if (oneDefect(defects[i], defects[j])) parent[find(i)] = find(j);
  std::vector<std::vector<size_t>> groups(n);
  for (size_t i = 0; i < n; ++i) groups[find(i)].push_back(i);
  std::vector<MappedDefect> out;
  for (const auto& g : groups) {
    if (g.empty()) continue;
    MappedDefect m;
    m.position.setZero();
    m.normal.setZero();
    double weights = 0.0;
    size_t best = g.front();
    for (size_t i : g) {
      const MappedDefect& d = defects[i];
      const double w = std::max(d.score, 1e-6);
      m.position += w * d.position;
      m.normal += w * d.normal;
      weights += w;
      m.sizeM = std::max(m.sizeM, d.sizeM);
      if (d.score > defects[best].score) best = i;
      m.passes.insert(m.passes.end(), d.passes.begin(), d.passes.end());
      m.detections.insert(m.detections.end(), d.detections.begin(), d.detections.end());
    }
    m.position /= weights;
    // A scratch's extent: the two farthest of its pieces' ends.
    m.endA = m.endB = m.position;
    std::vector<Eigen::Vector3d> ends;
    for (size_t i : g)
      if (defects[i].defectClass == DefectClass::kScratch) {
        ends.push_back(defects[i].endA);
        ends.push_back(defects[i].endB);
      }
    double farthest = -1.0;
    for (size_t i = 0; i < ends.size(); ++i)
      for (size_t j = i + 1; j < ends.size(); ++j)
        if ((ends[i] - ends[j]).norm() > farthest) {
          farthest = (ends[i] - ends[j]).norm();
          m.endA = ends[i];
          m.endB = ends[j];
        }
    m.sizeM = std::max(m.sizeM, farthest);
    if (m.normal.norm() > 0) m.normal.normalize();
    m.score = defects[best].score;
    m.defectClass = defects[best].defectClass;
    std::sort(m.passes.begin(), m.passes.end());
    m.passes.erase(std::unique(m.passes.begin(), m.passes.end()), m.passes.end());
    std::sort(m.detections.begin(), m.detections.end());
    out.push_back(std::move(m));
  }
  // Stable order: by the first detection each came from.
  std::sort(out.begin(), out.end(), [](const MappedDefect& a, const MappedDefect& b) {
    return a.detections.front() < b.detections.front();
  });
  return out;
}

}  // namespace specscan::core
