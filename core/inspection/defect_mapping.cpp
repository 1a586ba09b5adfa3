#include "core/inspection/defect_mapping.h"

#include <algorithm>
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

std::vector<MappedDefect> mergeDefects(const std::vector<MappedDefect>& defects, double distanceM) {
  const size_t n = defects.size();
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double d2 = distanceM * distanceM;
  // O(n^2) is fine for the defects of one part (tens to a few thousand); a grid would serve more.
  for (size_t i = 0; i < n; ++i)
    for (size_t j = i + 1; j < n; ++j)
      if ((defects[i].position - defects[j].position).squaredNorm() < d2) parent[find(i)] = find(j);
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
