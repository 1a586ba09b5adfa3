#include "core/planning/gap_fill.h"

#include <algorithm>
#include <cmath>

#include "core/planning/point_grid.h"

namespace specscan::core {

Result<GapFillStats> fillCoverageGaps(const std::vector<Eigen::Vector3d>& checkPoints,
                                      const std::vector<Eigen::Vector3d>& checkNormals,
                                      const std::vector<int>& gapIndices, double gammaRad,
                                      double neighbourhoodM, const PatchPlanParams& params,
                                      std::vector<Eigen::Vector3d>& points,
                                      std::vector<Eigen::Vector3d>& normals, Segmentation& regions,
                                      std::vector<Patch>& patches, JobContext* job, size_t maxPatches) {
  if (checkPoints.size() != checkNormals.size())
    return Error(ErrorCode::kInvalidArgument, "check points and normals differ in size");
  if (points.size() != normals.size() || regions.labels.size() != points.size())
    return Error(ErrorCode::kInvalidArgument, "points, normals and region labels differ in size");
  if (!(gammaRad > 0.0) || !(gammaRad < M_PI / 2))
    return Error(ErrorCode::kInvalidArgument, "gamma must be between 0 and 90 degrees");
  if (!(params.betaRad > 0.0) || !(params.betaRad < M_PI / 2))
    return Error(ErrorCode::kInvalidArgument, "beta must be between 0 and 90 degrees");
  if (!(neighbourhoodM >= 0.0) || !std::isfinite(neighbourhoodM))
    return Error(ErrorCode::kInvalidArgument, "the gap neighbourhood must be a finite distance >= 0, not " +
                                                  std::to_string(neighbourhoodM));
  if (auto ok = params.optics.validate(); !ok) return Error(ok.error()).withContext("checking the optics");
  for (int g : gapIndices)
    if (g < 0 || static_cast<size_t>(g) >= checkPoints.size())
      return Error(ErrorCode::kInvalidArgument, "gap index " + std::to_string(g) + " is outside the " +
                                                    std::to_string(checkPoints.size()) + " check points");
  GapFillStats stats;
  stats.gaps = gapIndices.size();
  if (gapIndices.empty()) return stats;

  std::vector<int> gaps = gapIndices;
  std::sort(gaps.begin(), gaps.end());
  gaps.erase(std::unique(gaps.begin(), gaps.end()), gaps.end());

  // A cluster spans at most about one band of a pass (V_F / 2 around its seed) and a cone of normals about
  // the seed's normal whose half angle keeps every member within beta and gamma of the cluster's mean normal
  // (the mean lies in the cone too). A wider cone (up to gamma / 2) gives fewer clusters but more passes:
  // planPatches() then splits them for depth and beta.
  const double radius = 0.45 * params.optics.fieldOfViewM();
  const double cosCone = std::cos(0.5 * std::min(params.betaRad, gammaRad));
  PointGrid gapGrid(checkPoints, radius);
  gapGrid.insertAll(gaps);
  const double reach = std::max(neighbourhoodM, 1e-9);
  PointGrid nearGrid(checkPoints, reach);
  if (neighbourhoodM > 0.0) nearGrid.insertAll();

  // Sub-cloud of every cluster (a check point may serve several clusters: it is copied into each, so every
  // copy belongs to exactly one region).
  std::vector<Eigen::Vector3d> subPoints, subNormals;
  Segmentation sub;
  std::vector<char> assigned(checkPoints.size(), 0);
  std::vector<int> stamp(checkPoints.size(), -1);
  std::vector<size_t> clusterGaps;  // gap points of each cluster
  for (int seed : gaps) {
    if (assigned[seed]) continue;
    if (job && job->cancelled()) return JobContext::cancelledError("filling coverage gaps");
    const int cluster = static_cast<int>(sub.meanNormals.size());
    const Eigen::Vector3d& n0 = checkNormals[seed];
    const Eigen::Vector3d& p0 = checkPoints[seed];
    std::vector<int> members;
    gapGrid.forEachWithin(p0, radius, [&](int i) {
      if (!assigned[i] && checkNormals[i].dot(n0) > cosCone) members.push_back(i);
      return true;
    });
    std::sort(members.begin(), members.end());
    clusterGaps.push_back(members.size());
    std::vector<int> cloud;
    for (int i : members) {
      assigned[i] = 1;
      if (stamp[i] != cluster) {
        stamp[i] = cluster;
        cloud.push_back(i);
      }
      if (neighbourhoodM <= 0.0) continue;
      nearGrid.forEachWithin(checkPoints[i], neighbourhoodM, [&](int j) {
        if (stamp[j] != cluster && checkNormals[j].dot(n0) > cosCone) {
          stamp[j] = cluster;
          cloud.push_back(j);
        }
        return true;
      });
    }
    std::sort(cloud.begin(), cloud.end());
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (int i : cloud) {
      subPoints.push_back(checkPoints[i]);
      subNormals.push_back(checkNormals[i]);
      sub.labels.push_back(cluster);
      sum += checkNormals[i];
    }
    const Eigen::Vector3d mean = sum.norm() > 1e-12 ? Eigen::Vector3d(sum.normalized()) : n0;
    double maxAngle = 0.0;
    for (int i : cloud)
      maxAngle = std::max(maxAngle, std::acos(std::clamp(checkNormals[i].dot(mean), -1.0, 1.0)));
    sub.meanNormals.push_back(mean);
    sub.maxAngleRad.push_back(maxAngle);
    sub.sizes.push_back(static_cast<int>(cloud.size()));
  }

  auto planned = planPatches(subPoints, subNormals, sub, params, job);
  if (!planned) return Error(planned.error()).withContext("planning passes over coverage gaps");

  // Within the pass budget, the clusters that close the most gap points per pass first (a cluster on a sharp
  // edge or a rough facet can need many tiny passes); the gaps of the others stay uncovered and are counted.
  const size_t nc = sub.meanNormals.size();
  std::vector<size_t> passes(nc, 0);
  for (const Patch& p : *planned) ++passes[p.region];
  std::vector<int> order(nc);
  for (size_t c = 0; c < nc; ++c) order[c] = static_cast<int>(c);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return clusterGaps[a] * std::max<size_t>(1, passes[b]) > clusterGaps[b] * std::max<size_t>(1, passes[a]);
  });
  std::vector<char> keep(nc, 0);
  size_t used = 0;
  for (int c : order)
    if (used + passes[c] <= maxPatches) {
      keep[c] = 1;
      used += passes[c];
    } else {
      stats.skippedGaps += clusterGaps[c];
    }

  std::vector<int> regionOf(nc, -1);
  for (size_t c = 0; c < nc; ++c)
    if (keep[c]) {
      regionOf[c] = static_cast<int>(regions.meanNormals.size());
      regions.meanNormals.push_back(sub.meanNormals[c]);
      regions.maxAngleRad.push_back(sub.maxAngleRad[c]);
      regions.sizes.push_back(sub.sizes[c]);
      ++stats.clusters;
    }
  std::vector<int> globalOf(subPoints.size(), -1);
  for (size_t i = 0; i < subPoints.size(); ++i) {
    const int c = sub.labels[i];
    if (!keep[c]) continue;
    globalOf[i] = static_cast<int>(points.size());
    points.push_back(subPoints[i]);
    normals.push_back(subNormals[i]);
    regions.labels.push_back(regionOf[c]);
    ++stats.points;
  }
  for (Patch& p : *planned) {
    if (!keep[p.region]) continue;
    for (int& i : p.points) i = globalOf[i];
    p.region = regionOf[p.region];
    patches.push_back(std::move(p));
    ++stats.patches;
  }
  return stats;
}

}  // namespace specscan::core
