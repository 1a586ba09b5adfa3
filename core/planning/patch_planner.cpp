#include "core/planning/patch_planner.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>

namespace specscan::core {
namespace {

constexpr double kTiny = 1e-12;

// Any unit vector perpendicular to n.
Eigen::Vector3d anyPerpendicular(const Eigen::Vector3d& n) {
  const Eigen::Vector3d a = std::abs(n.x()) < 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY();
  return n.cross(a).cross(n).normalized();
}

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

// Andrew's monotone chain; counter-clockwise, no repeated last point.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> p) {
  std::sort(p.begin(), p.end(),
            [](const auto& a, const auto& b) { return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y()); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  std::vector<Eigen::Vector2d> h(2 * p.size());
  size_t k = 0;
  for (size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross2(h[k - 2], h[k - 1], p[i]) <= 0) --k;
    h[k++] = p[i];
  }
  for (size_t i = p.size() - 1, t = k + 1; i > 0; --i) {
    while (k >= t && cross2(h[k - 2], h[k - 1], p[i - 1]) <= 0) --k;
    h[k++] = p[i - 1];
  }
  h.resize(k - 1);
  return h;
}

// The travel direction of a region (R_p): a unit vector perpendicular to the region normal z.
Eigen::Vector3d travelAxis(const std::vector<Eigen::Vector3d>& points, const std::vector<int>& members,
                           const Eigen::Vector3d& z, ScanDirection mode) {
  const Eigen::Vector3d u = anyPerpendicular(z);
  const Eigen::Vector3d v = z.cross(u);
  std::vector<Eigen::Vector2d> flat;
  flat.reserve(members.size());
  for (int i : members) flat.emplace_back(points[i].dot(u), points[i].dot(v));
  const auto hull = convexHull(std::move(flat));
  if (hull.size() < 2) return u;
  Eigen::Vector2d best(1, 0);
  if (mode == ScanDirection::kPaperShortestEdge) {
    double shortest = std::numeric_limits<double>::max();
    for (size_t i = 0; i < hull.size(); ++i) {
      const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - hull[i];
      const double len = e.norm();
      if (len > kTiny && len < shortest) {
        shortest = len;
        best = e / len;
      }
    }
  } else {
    // Rotating calipers over hull edge directions: the minimum-area enclosing rectangle has a side on the
    // hull.
    double bestArea = std::numeric_limits<double>::max();
    for (size_t i = 0; i < hull.size(); ++i) {
      Eigen::Vector2d e = hull[(i + 1) % hull.size()] - hull[i];
      const double len = e.norm();
      if (len <= kTiny) continue;
      e /= len;
      const Eigen::Vector2d nrm(-e.y(), e.x());
      double a0 = 1e300, a1 = -1e300, b0 = 1e300, b1 = -1e300;
      for (const auto& q : hull) {
        a0 = std::min(a0, q.dot(e));
        a1 = std::max(a1, q.dot(e));
        b0 = std::min(b0, q.dot(nrm));
        b1 = std::max(b1, q.dot(nrm));
      }
      const double area = (a1 - a0) * (b1 - b0);
      if (area < bestArea) {
        bestArea = area;
        best = (a1 - a0) >= (b1 - b0) ? e : nrm;  // travel along the long side
      }
    }
  }
  return (best.x() * u + best.y() * v).normalized();
}

// The region frame: rows are the x (travel), y and z (region normal) axes.
struct RegionFrame {
  Eigen::Matrix3d R;  // region coordinates = R * part coordinates
};

// A candidate patch: the points whose region-frame (x, y) lie in the cell grown by `margin`.
struct Cell {
  double x0, x1, y0, y1;
  double margin;
  std::vector<int> members;  // points inside the grown cell
  int ownCount = 0;          // of which inside the cell itself
  double curvature =
      0.0;  // largest curvature (1/m) seen in this cell or its parents, for the sag between samples
};

struct Evaluated {
  Patch patch;
  double ratio = 0.0;  // largest violation, <= 1 fits (angle strictly < beta)
  bool angleOk = true;
  double curvature = 0.0;
};

class Planner {
 public:
  Planner(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
          const PatchPlanParams& params)
      : points_(points),
        normals_(normals),
        params_(params),
        fov_(params.optics.fieldOfViewM()),
        dov_(params.optics.depthOfViewM()),
        cosBeta_(std::cos(params.betaRad)),
        halfSpacing_(0.5 * params.sampleSpacingM),
        overlap_(params.borderOverlapM < 0.0 ? 0.5 * params.sampleSpacingM : params.borderOverlapM) {}

  // Builds the patch of a cell: its normal from the cell's points (eq. 4), and a pass long and wide enough
  // for the whole grown cell (not only its sample points), so the surface between samples is scanned too.
  Evaluated evaluate(const Cell& cell, const RegionFrame& frame, const Eigen::Vector3d& regionX,
                     int region) const {
    const std::vector<int>& members = cell.members;
    Evaluated out;
    Patch& p = out.patch;
    p.region = region;
    p.points = members;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i : members) sum += normals_[i];
    p.normal = sum.norm() > kTiny ? Eigen::Vector3d(sum.normalized()) : normals_[members.front()];
    const Eigen::Vector3d z = p.normal;
    Eigen::Vector3d x = regionX - regionX.dot(z) * z;
    x = x.norm() > 1e-6 ? Eigen::Vector3d(x.normalized()) : anyPerpendicular(z);
    const Eigen::Vector3d y = z.cross(x);
    double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300, zmin = 1e300, zmax = -1e300;
    double minCos = 1.0;
    // No surface of the cell is farther than its half-diagonal from a sample; usually a spacing is the bound.
    const double cellReach =
        0.5 * std::hypot(cell.x1 - cell.x0 + 2.0 * cell.margin, cell.y1 - cell.y0 + 2.0 * cell.margin);
    const double gap = std::min(halfSpacing_, cellReach);
    for (int i : members) {
      const Eigen::Vector3d& q = points_[i];
      const double a = q.dot(x), b = q.dot(y), c = q.dot(z);
      const double cosA = std::clamp(normals_[i].dot(z), -1.0, 1.0);
      // The surface between samples: it leaves the point along its own slope, so over half the sample
      // spacing its depth can differ by up to tan(alpha) * spacing / 2 from the point's.
      const double slope = std::sqrt(std::max(0.0, 1.0 - cosA * cosA)) / std::max(cosA, 0.02);
      const double reach = slope * gap;
      xmin = std::min(xmin, a);
      xmax = std::max(xmax, a);
      ymin = std::min(ymin, b);
      ymax = std::max(ymax, b);
      zmin = std::min(zmin, c - reach);
      zmax = std::max(zmax, c + reach);
      minCos = std::min(minCos, cosA);
    }
    // The grown cell's corners, in the plane of its points' mean depth, widen the pass to the whole cell.
    double depth = 0.0;
    for (int i : members) depth += frame.R.row(2).dot(points_[i]);
    depth /= static_cast<double>(members.size());
    for (double cx : {cell.x0 - cell.margin, cell.x1 + cell.margin})
      for (double cy : {cell.y0 - cell.margin, cell.y1 + cell.margin}) {
        const Eigen::Vector3d corner = frame.R.transpose() * Eigen::Vector3d(cx, cy, depth);
        xmin = std::min(xmin, corner.dot(x));
        xmax = std::max(xmax, corner.dot(x));
        ymin = std::min(ymin, corner.dot(y));
        ymax = std::max(ymax, corner.dot(y));
      }
    // Curvature from how fast the normals turn away from the patch normal with distance from the centre; the
    // surface between two samples sags by about curvature * spacing^2 / 2 from the chord through them.
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int i : members) centre += points_[i];
    centre /= static_cast<double>(members.size());
    double curvature = cell.curvature;
    for (int i : members) {
      const Eigen::Vector3d d = points_[i] - centre;
      const double lateral = (d - d.dot(z) * z).norm();
      const double angle = std::acos(std::clamp(normals_[i].dot(z), -1.0, 1.0));
      curvature = std::max(curvature, angle / std::max(lateral, halfSpacing_));
    }
    out.curvature = curvature;
    // Away from its tangent plane the surface bends by curvature * d^2 / 2 at distance d from the sample.
    const double sag = 0.5 * curvature * gap * gap;
    zmin -= sag;
    zmax += sag;
    p.maxAngleRad = std::acos(std::clamp(minCos, -1.0, 1.0));
    p.lengthM = xmax - xmin;
    p.widthM = ymax - ymin;
    p.depthM = zmax - zmin;
    out.angleOk = p.maxAngleRad < params_.betaRad;
    out.ratio = std::max({p.lengthM / params_.maxScanLengthM, p.widthM / fov_, p.depthM / dov_,
                          p.maxAngleRad / params_.betaRad});
    // The border overlap, within V_L and within V_F less the ROI's two guard pixels (the fit is judged on the
    // cell without it).
    const double kappa = params_.optics.pixelFootprintM();
    const int n = params_.optics.pixels;
    const double ox = std::clamp(0.5 * (params_.maxScanLengthM - p.lengthM), 0.0, overlap_);
    const double oy = std::clamp(0.5 * ((n - 2) * kappa - p.widthM), 0.0, overlap_);
    xmin -= ox;
    xmax += ox;
    ymin -= oy;
    ymax += oy;
    p.lengthM = xmax - xmin;
    p.widthM = ymax - ymin;

    // The centre line runs along x at the middle of the width, in the focal plane at the middle of the depth.
    const double yc = 0.5 * (ymin + ymax), zc = 0.5 * (zmin + zmax);
    Eigen::Matrix3d R;
    R.col(0) = x;
    R.col(1) = y;
    R.col(2) = z;
    p.T_part_patch.linear() = R;
    p.T_part_patch.translation() = xmin * x + yc * y + zc * z;
    const double w = params_.optics.workingDistanceM;
    Eigen::Matrix3d Rc;  // camera: +z looks at the surface (eta = -r), +x travels (tau), +y = z x x
    Rc.col(0) = x;
    Rc.col(1) = -y;
    Rc.col(2) = -z;
    p.T_part_cameraStart.linear() = Rc;
    p.T_part_cameraStart.translation() = p.T_part_patch.translation() + w * z;
    p.T_part_cameraEnd.linear() = Rc;
    p.T_part_cameraEnd.translation() = p.T_part_cameraStart.translation() + p.lengthM * x;
    p.lineRateHz = params_.optics.lineRateHz(params_.speedMps);
    // ROI across the line: the patch width plus one pixel each side, in steps of 8 px (GigE cameras'
    // increment).
    int roi = static_cast<int>(std::ceil(p.widthM / kappa)) + 2;
    roi = std::min(n, ((roi + 7) / 8) * 8);
    // The offset must be a multiple of 8 too: a centred ROI whose offset falls on 4 px grows by 8 px.
    if (((n - roi) / 2) % 8 != 0) roi = std::min(n, roi + 8);
    p.roiWidthPx = roi;
    p.roiOffsetPx = ((n - roi) / 2) / 8 * 8;
    p.lines = std::max(1, static_cast<int>(std::ceil(p.lengthM / kappa)));
    return out;
  }

  bool fits(const Evaluated& e) const { return e.angleOk && e.ratio <= 1.0; }

  // Adaptive refinement: splits a cell that does not fit along x or y, whichever lowers the worst child most.
  void refine(Cell cell, const RegionFrame& frame, const Eigen::Vector3d& regionX, int region,
              std::vector<Patch>& out, JobContext* job) {
    if (cancelled_) return;
    if (job && (++checks_ % 256) == 0 && job->cancelled()) {
      cancelled_ = true;
      return;
    }
    if (cell.ownCount == 0) return;  // nothing of the surface here
    Evaluated e = evaluate(cell, frame, regionX, region);
    // A cell below a micrometre is accepted as it is: the guard that makes refinement finish on any input.
    const bool tiny = std::max(cell.x1 - cell.x0, cell.y1 - cell.y0) < 1e-6 || depth_ > 200;
    if (fits(e) || tiny) {
      out.push_back(std::move(e.patch));
      return;
    }
    cell.curvature = e.curvature;
    std::array<std::array<Cell, 2>, 2> splits;
    double best = std::numeric_limits<double>::max();
    int bestAxis = (cell.x1 - cell.x0) >= (cell.y1 - cell.y0) ? 0 : 1;
    for (int axis = 0; axis < 2; ++axis) {
      // An axis already below the size guard is not split again: halving it would never end.
      if ((axis == 0 ? cell.x1 - cell.x0 : cell.y1 - cell.y0) < 1e-6) continue;
      splits[axis] = split(cell, frame, axis);
      double worst = 0.0;
      for (const Cell& c : splits[axis]) {
        if (c.ownCount == 0 || c.members.empty()) continue;
        worst = std::max(worst, evaluate(c, frame, regionX, region).ratio);
      }
      if (worst < best) {
        best = worst;
        bestAxis = axis;
      }
    }
    ++depth_;
    for (Cell& c : splits[bestAxis]) refine(std::move(c), frame, regionX, region, out, job);
    --depth_;
  }

  Cell makeCell(double x0, double x1, double y0, double y1, double margin, const std::vector<int>& candidates,
                const RegionFrame& frame) const {
    Cell c{x0, x1, y0, y1, margin, {}, 0};
    for (int i : candidates) {
      const Eigen::Vector3d q = frame.R * points_[i];
      const bool inGrown =
          q.x() >= x0 - margin && q.x() <= x1 + margin && q.y() >= y0 - margin && q.y() <= y1 + margin;
      if (!inGrown) continue;
      c.members.push_back(i);
      // Half-open cells, closed at the far edge of the region, so every point is owned by exactly one cell.
      if (q.x() >= x0 && q.x() <= x1 && q.y() >= y0 && q.y() <= y1) ++c.ownCount;
    }
    return c;
  }

  // Halves a cell. Passes keep overlapping by a sample spacing, so no surface falls between two of them;
  // below a sample spacing the margin goes, so refinement always ends (a lone point fits).
  std::array<Cell, 2> split(const Cell& c, const RegionFrame& frame, int axis) const {
    std::array<Cell, 2> halves = splitCells(c, frame, axis);
    for (Cell& h : halves) h.curvature = c.curvature;
    return halves;
  }

  std::array<Cell, 2> splitCells(const Cell& c, const RegionFrame& frame, int axis) const {
    const double size = 0.5 * (axis == 0 ? (c.x1 - c.x0) : (c.y1 - c.y0));
    const double margin =
        size < 4.0 * halfSpacing_ ? 0.0 : std::min(c.margin, std::max(2.0 * halfSpacing_, 0.125 * size));
    if (axis == 0) {
      const double m = 0.5 * (c.x0 + c.x1);
      return {makeCell(c.x0, m, c.y0, c.y1, margin, c.members, frame),
              makeCell(std::nextafter(m, 1e300), c.x1, c.y0, c.y1, margin, c.members, frame)};
    }
    const double m = 0.5 * (c.y0 + c.y1);
    return {makeCell(c.x0, c.x1, c.y0, m, margin, c.members, frame),
            makeCell(c.x0, c.x1, std::nextafter(m, 1e300), c.y1, margin, c.members, frame)};
  }

  bool cancelled() const { return cancelled_; }
  double fov() const { return fov_; }

 private:
  const std::vector<Eigen::Vector3d>& points_;
  const std::vector<Eigen::Vector3d>& normals_;
  const PatchPlanParams& params_;
  double fov_, dov_, cosBeta_, halfSpacing_, overlap_;
  bool cancelled_ = false;
  size_t checks_ = 0;
  int depth_ = 0;  // recursion depth of refine(), bounded as a last guard
};

}  // namespace

Result<std::vector<Patch>> planPatches(const std::vector<Eigen::Vector3d>& points,
                                       const std::vector<Eigen::Vector3d>& normals,
                                       const Segmentation& regions, const PatchPlanParams& params,
                                       JobContext* job, PatchPlanStats* stats) {
  if (points.size() != normals.size() || regions.labels.size() != points.size())
    return Error(ErrorCode::kInvalidArgument, "points, normals and region labels differ in size");
  if (!(params.betaRad > 0.0) || !(params.betaRad < M_PI / 2))
    return Error(ErrorCode::kInvalidArgument, "beta must be between 0 and 90 degrees");
  if (!(params.maxScanLengthM > 0.0))
    return Error(ErrorCode::kInvalidArgument, "the maximum scan length must be positive");
  if (!(params.speedMps > 0.0) || !(params.accelerationMps2 > 0.0))
    return Error(ErrorCode::kInvalidArgument, "scan speed and acceleration must be positive");
  if (auto ok = params.optics.validate(); !ok)
    return Error(ok.error()).withContext("checking the camera optics");

  std::vector<std::vector<int>> members(regions.regionCount());
  for (size_t i = 0; i < regions.labels.size(); ++i) {
    const int r = regions.labels[i];
    if (r < 0 || r >= static_cast<int>(members.size()))
      return Error(ErrorCode::kInvalidArgument, "point " + std::to_string(i) + " has no valid region");
    members[r].push_back(static_cast<int>(i));
  }

  PatchPlanParams effective = params;
  if (!(effective.sampleSpacingM > 0.0)) {
    // Without a given spacing, estimate it from the cloud's extent and size (a surface: ~ sqrt(area / N)).
    Eigen::AlignedBox3d box;
    for (const auto& q : points) box.extend(q);
    const Eigen::Vector3d e = box.sizes();
    const double area = 2.0 * (e.x() * e.y() + e.y() * e.z() + e.x() * e.z());
    effective.sampleSpacingM = points.empty() ? 0.0 : std::sqrt(area / static_cast<double>(points.size()));
  }
  Planner planner(points, normals, effective);
  const double fov = params.optics.fieldOfViewM();
  // Neighbouring patches overlap by 5% of the field of view (at least one sample spacing), so that the
  // surface between sample points and between regions is seen.
  const double margin = std::max(0.05 * fov, effective.sampleSpacingM);
  std::vector<Patch> patches;
  PatchPlanStats localStats;
  for (size_t r = 0; r < members.size(); ++r) {
    if (job) {
      if (job->cancelled()) return JobContext::cancelledError("planning patches");
      job->progress(static_cast<double>(r) / members.size(), "planning patches");
    }
    if (members[r].empty()) continue;
    const Eigen::Vector3d z = regions.meanNormals[r].normalized();
    const Eigen::Vector3d x = travelAxis(points, members[r], z, params.direction);
    RegionFrame frame;
    frame.R.row(0) = x.transpose();
    frame.R.row(1) = z.cross(x).transpose();
    frame.R.row(2) = z.transpose();
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    for (int i : members[r]) {
      const Eigen::Vector3d q = frame.R * points[i];
      x0 = std::min(x0, q.x());
      x1 = std::max(x1, q.x());
      y0 = std::min(y0, q.y());
      y1 = std::max(y1, q.y());
    }
    const double usableWidth = fov - 2.0 * margin;
    const double usableLength = params.maxScanLengthM - 2.0 * margin;
    const int bands = std::max(1, static_cast<int>(std::ceil((y1 - y0) / usableWidth)));  // eq. 8
    const size_t before = patches.size();

    auto gridCells = [&](int slices, double cellMargin) {
      std::vector<Cell> cells;
      const double dx = (x1 - x0) / slices, dy = (y1 - y0) / bands;
      for (int s = 0; s < slices; ++s)
        for (int b = 0; b < bands; ++b) {
          const double cx0 = x0 + s * dx, cx1 = s + 1 == slices ? x1 : x0 + (s + 1) * dx;
          const double cy0 = y0 + b * dy, cy1 = b + 1 == bands ? y1 : y0 + (b + 1) * dy;
          cells.push_back(planner.makeCell(s == 0 ? cx0 : std::nextafter(cx0, 1e300), cx1,
                                           b == 0 ? cy0 : std::nextafter(cy0, 1e300), cy1, cellMargin,
                                           members[r], frame));
        }
      return cells;
    };

    bool done = false;
    if (params.paperUniformSplit) {
      // The paper: k_j slices along x, Omega^y bands along y, k_j increased until every patch fits.
      for (int k = 1; k <= 64 && !done; ++k) {
        if (job && job->cancelled()) return JobContext::cancelledError("planning patches");
        std::vector<Patch> trial;
        bool all = true;
        for (Cell& c : gridCells(k, 0.0)) {
          if (c.ownCount == 0) continue;
          Evaluated e = planner.evaluate(c, frame, x, static_cast<int>(r));
          if (!planner.fits(e)) {
            all = false;
            break;
          }
          trial.push_back(std::move(e.patch));
        }
        if (all) {
          patches.insert(patches.end(), std::make_move_iterator(trial.begin()),
                         std::make_move_iterator(trial.end()));
          done = true;
          ++localStats.uniformSplitRegions;
        }
      }
      if (!done) ++localStats.fallbackRegions;
    }
    if (!done) {
      const int slices = std::max(1, static_cast<int>(std::ceil((x1 - x0) / usableLength)));
      for (Cell& c : gridCells(slices, margin))
        planner.refine(std::move(c), frame, x, static_cast<int>(r), patches, job);
      if (planner.cancelled()) return JobContext::cancelledError("planning patches");
    }
    (void)before;
  }
  if (job) job->progress(1.0, "planning patches");
  if (stats) *stats = localStats;
  return patches;
}

double patchFitRatio(const Patch& patch, const std::vector<Eigen::Vector3d>& points,
                     const std::vector<Eigen::Vector3d>& normals, const PatchPlanParams& params) {
  const Eigen::Isometry3d T_patch_part = patch.T_part_patch.inverse();
  const double fov = params.optics.fieldOfViewM(), dov = params.optics.depthOfViewM();
  double worst = 0.0;
  for (int i : patch.points) {
    const Eigen::Vector3d q = T_patch_part * points[i];
    const double along = q.x() < 0 ? -q.x() : std::max(0.0, q.x() - patch.lengthM);
    worst = std::max({worst, along > 0.0 ? 1.0 + along / params.maxScanLengthM : 0.0,
                      std::abs(q.y()) / (0.5 * fov), std::abs(q.z()) / (0.5 * dov)});
    worst = std::max(worst, std::acos(std::clamp(normals[i].dot(patch.normal), -1.0, 1.0)) / params.betaRad);
  }
  return worst;
}

}  // namespace specscan::core
