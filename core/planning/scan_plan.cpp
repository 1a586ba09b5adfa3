#include "core/planning/scan_plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_set>

#include "core/common/log.h"
#include "core/geometry/ray_caster.h"
#include "core/mesh/mesh_stats.h"
#include "core/planning/coverage.h"
#include "core/planning/gap_fill.h"
#include "core/planning/normal_estimator.h"
#include "core/planning/optics.h"
#include "core/planning/point_grid.h"
#include "core/planning/surface_coverage.h"

namespace specscan::core {
namespace {

using Clock = std::chrono::steady_clock;
double seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

// Forwards a stage's progress into its share [from, to] of the whole job.
class StageJob {
 public:
  StageJob(JobContext& parent, double from, double to)
      : parent_(parent),
        from_(from),
        to_(to),
        ctx_([this](double f,
                    const std::string& stage) { parent_.progress(from_ + f * (to_ - from_), stage); },
             parent.token()) {}
  JobContext* get() { return &ctx_; }

 private:
  JobContext& parent_;
  double from_, to_;
  JobContext ctx_;
};

constexpr double kDeg = M_PI / 180.0;
// The dense sample around coverage gaps has this fraction of the planning sample spacing (16 x the density).
constexpr double kGapSampleSpacingFraction = 0.25;
// The coverage resolution (the longest edge of a piece of surface judged whole) when the plan does not set
// one: this fraction of the planning sample spacing.
constexpr double kAutoResolutionFraction = 1.0 / 16.0;
// ...but not below 50 um (a sixth of the default depth of view): a dense planning sample (1M points on the
// YCB bottle: 13 um) would otherwise multiply the pieces judged for no practical gain.
constexpr double kAutoResolutionFloorM = 50e-6;
// The first rounds judge the surface at this multiple of the resolution (then 1).
constexpr int kCoarseRounds = 2;
constexpr double kCoarseResolutionFactor[kCoarseRounds] = {4.0, 2.0};
// Gap seeds: one uncovered piece per cell of this many planning sample spacings. On the demo parts, 2 gives
// 3,760 / 1,130 / 2,280 passes (mirror, mouse, bottle) at 100 % in 7-8 rounds, against 3,882 / 1,122 / 2,295
// for 1 (the passes around one gap overlap more) and 4,669 mirror passes for 0.25.
constexpr double kGapThinningSpacings = 2.0;

// Drops the exterior points that lie on the face the part rests on: the camera cannot get under the table.
size_t dropTableContact(const Mesh& mesh, const SurfaceSamples& samples, double tolerance,
                        std::vector<int>& indices) {
  if (!(tolerance > 0.0)) return 0;
  const double zTable = mesh.bounds().min().z();
  const size_t before = indices.size();
  indices.erase(std::remove_if(indices.begin(), indices.end(),
                               [&](int i) {
                                 return samples.points[i].z() < zTable + tolerance &&
                                        mesh.faceNormals[samples.triangles[i]].z() < -0.5;
                               }),
                indices.end());
  return before - indices.size();
}

// Adds the uncovered check points to the planning cloud, each to the region of its nearest planning point
// when the region's recomputed mean normal keeps every member within gamma (otherwise the point is left out).
size_t addUncovered(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& normals,
                    const Coverage& coverage, double gamma, double spacing, ScanPlan& plan) {
  if (coverage.uncoveredIndices.empty() || !(spacing > 0.0)) return 0;
  // Nearest planning point through a hash grid of cell = spacing (the 27 neighbouring cells, then wider).
  PointGrid grid(plan.points, spacing);
  grid.insertAll();
  const double cosGamma = std::cos(gamma);
  Segmentation& seg = plan.regions;
  std::vector<Eigen::Vector3d> sums(seg.regionCount(), Eigen::Vector3d::Zero());
  for (size_t i = 0; i < plan.points.size(); ++i) sums[seg.labels[i]] += plan.normals[i];
  size_t added = 0;
  for (int u : coverage.uncoveredIndices) {
    const Eigen::Vector3d& q = points[u];
    int best = -1;
    double bestD = 1e300;
    for (int r = 1; r <= 3 && best < 0; ++r)
      grid.forEachInRings(q, r, [&](int i) {
        const double d = (plan.points[i] - q).squaredNorm();
        if (d < bestD && plan.normals[i].dot(normals[u]) > cosGamma) {
          bestD = d;
          best = i;
        }
        return true;
      });
    if (best < 0) continue;
    const int region = seg.labels[best];
    const Eigen::Vector3d mean = (sums[region] + normals[u]).normalized();
    // The new member must not push any member beyond gamma: check the new mean against the region's extremes
    // cheaply through its recorded max angle (angles move by at most the mean's own shift).
    const double shift = std::acos(std::clamp(mean.dot(seg.meanNormals[region]), -1.0, 1.0));
    if (seg.maxAngleRad[region] + shift >= gamma || normals[u].dot(mean) <= cosGamma) continue;
    sums[region] += normals[u];
    seg.meanNormals[region] = mean;
    seg.maxAngleRad[region] =
        std::max(seg.maxAngleRad[region] + shift, std::acos(std::clamp(normals[u].dot(mean), -1.0, 1.0)));
    seg.labels.push_back(region);
    ++seg.sizes[region];
    plan.points.push_back(q);
    plan.normals.push_back(normals[u]);
    ++added;
  }
  return added;
}

// A dense sample (16 x the planning density) of the exterior surface (`surface`) within `reach` of the gaps
// (points of `gaps`, on their triangles), with the mesh's normals and without the table contact. Gap passes
// are planned on it, so they hold the surface around each gap at a finer resolution than the planning sample.
Result<void> sampleAroundGaps(const Mesh& mesh, const std::vector<SurfacePiece>& surface,
                              const SurfaceSamples& gaps, double reach, double spacing, double tableTolerance,
                              uint64_t seed, std::vector<Eigen::Vector3d>& points,
                              std::vector<Eigen::Vector3d>& normals) {
  points.clear();
  normals.clear();
  if (gaps.size() == 0 || !(reach > 0.0) || !(spacing > 0.0)) return {};
  PointGrid gapGrid(gaps.points, reach);
  gapGrid.insertAll();
  // The cells of edge `reach` next to a gap: most points are far from every gap and are rejected with one
  // look-up instead of the 27 of the neighbour search.
  std::unordered_set<VoxelKey, VoxelKeyHash> nearCells;
  for (const Eigen::Vector3d& g : gaps.points) {
    const VoxelKey k = voxelOf(g, reach);
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) nearCells.insert({k.x + dx, k.y + dy, k.z + dz});
  }
  auto nearGap = [&](const Eigen::Vector3d& q) {
    return nearCells.count(voxelOf(q, reach)) > 0 && gapGrid.anyWithin(q, reach);
  };
  // The triangles the gaps lie on, and the exterior ones that come within `reach` of a gap.
  std::vector<char> marked(mesh.triangles.size(), 0);
  for (int t : gaps.triangles) marked[static_cast<size_t>(t)] = 1;
  for (const SurfacePiece& p : surface) {
    if (marked[static_cast<size_t>(p.triangle)]) continue;
    const Eigen::Vector3d c = p.centroid();
    double radius = 0.0;
    for (const auto& q : p.corners) radius = std::max(radius, (q - c).norm());
    if (gapGrid.anyWithin(c, reach + radius)) marked[static_cast<size_t>(p.triangle)] = 1;
  }
  Mesh local;
  local.vertices = mesh.vertices;
  std::vector<int> original;
  double area = 0.0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    if (marked[t]) {
      local.triangles.push_back(mesh.triangles[t]);
      original.push_back(static_cast<int>(t));
      area += mesh.triangleArea(t);
    }
  if (local.triangles.empty()) return {};
  const double fine = kGapSampleSpacingFraction * spacing;
  SamplingParams sp;
  sp.count = static_cast<size_t>(std::clamp(area / (fine * fine), 1.0, 1000000.0));
  sp.seed = seed;
  auto dense = sampleSurface(local, sp);
  if (!dense) return Error(dense.error());
  SurfaceSamples kept;
  for (size_t i = 0; i < dense->size(); ++i)
    if (nearGap(dense->points[i])) {
      kept.points.push_back(dense->points[i]);
      kept.triangles.push_back(original[dense->triangles[i]]);
    }
  std::vector<int> indices(kept.size());
  std::iota(indices.begin(), indices.end(), 0);
  dropTableContact(mesh, kept, tableTolerance, indices);
  auto n = estimateNormals(mesh, kept, indices, NormalSource::kMeshInterpolated, 0, nullptr);
  if (!n) return Error(n.error());
  for (int i : indices) points.push_back(kept.points[i]);
  normals = std::move(*n);
  return {};
}

// Counts the uncovered check points that no pass can cover (the line of sight along the point's normal meets
// the part within the working distance) and returns the others, the gaps a pass can close. Sets the
// coverable fraction.
std::vector<int> classifyVisibility(const RayCaster& caster, const std::vector<Eigen::Vector3d>& points,
                                    const std::vector<Eigen::Vector3d>& normals, double workingDistance,
                                    double spacing, Coverage& coverage) {
  std::vector<int> gaps;
  gaps.reserve(coverage.uncoveredIndices.size());
  coverage.notVisible = 0;
  // Start a little off the surface so the ray does not meet the point's own triangle (Embree is single
  // precision); a hundredth of a sample spacing, at least 1 um.
  const double tNear = std::max(1e-6, 0.01 * spacing);
  for (int u : coverage.uncoveredIndices) {
    if (caster.occluded(points[u], normals[u], tNear, workingDistance))
      ++coverage.notVisible;
    else
      gaps.push_back(u);
  }
  const size_t covered = coverage.samples - coverage.uncoveredIndices.size();
  const size_t coverable = coverage.samples - coverage.notVisible;
  coverage.coverableFraction =
      coverable > 0 ? static_cast<double>(covered) / static_cast<double>(coverable) : 1.0;
  return gaps;
}

}  // namespace

size_t automaticSampleCount(const Mesh& mesh, const CameraOptics& optics) {
  // Typical curvature: how fast vertex normals turn along the mesh edges (90th percentile, so sharp CAD
  // edges, where a line-scan pass cannot follow anyway, do not drive the density).
  std::vector<double> curvature;
  curvature.reserve(mesh.triangles.size() * 3);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      const double len = (mesh.vertices[a] - mesh.vertices[b]).norm();
      if (len <= 0.0) continue;
      const double angle = std::acos(std::clamp(mesh.vertexNormals[a].dot(mesh.vertexNormals[b]), -1.0, 1.0));
      curvature.push_back(angle / len);
    }
  double kappa = 0.0;
  if (!curvature.empty()) {
    const size_t at = curvature.size() * 9 / 10;
    std::nth_element(curvature.begin(), curvature.begin() + static_cast<std::ptrdiff_t>(at), curvature.end());
    kappa = curvature[at];
  }
  // A pass over a surface of curvature kappa can be about c = sqrt(8 V_D / kappa) wide before the surface
  // leaves the depth of view; the planner needs several samples across such a cell to see that (and keeps
  // passes overlapping by a spacing), so the spacing is a sixth of it, and at most V_F / 8.
  double spacing = optics.fieldOfViewM() / 8.0;
  if (kappa > 0.0) spacing = std::min(spacing, std::sqrt(8.0 * optics.depthOfViewM() / kappa) / 6.0);
  const double n = mesh.area() / (spacing * spacing);
  return static_cast<size_t>(std::clamp(n, 20000.0, 2000000.0));
}

Result<void> PlanParams::validate() const {
  auto angleOk = [](double rad) { return rad > 0.0 && rad < M_PI / 2 && std::isfinite(rad); };
  if (!angleOk(segmentation.gammaRad))
    return Error(ErrorCode::kInvalidArgument, "gamma must be between 0 and 90 degrees (exclusive), not " +
                                                  std::to_string(segmentation.gammaRad / kDeg));
  if (!angleOk(patches.betaRad))
    return Error(ErrorCode::kInvalidArgument, "beta must be between 0 and 90 degrees (exclusive), not " +
                                                  std::to_string(patches.betaRad / kDeg));
  if (sampling.count > 0 && sampling.count < 100)
    return Error(ErrorCode::kInvalidArgument,
                 "at least 100 samples are needed, not " + std::to_string(sampling.count));
  if (sampling.count == 0 && sampling.densityPerMm2 < 0.0)
    return Error(ErrorCode::kInvalidArgument, "the sample density must be positive");
  if (auto ok = patches.optics.validate(); !ok) return Error(ok.error());
  if (!(patches.speedMps > 0.0) || !(patches.accelerationMps2 > 0.0))
    return Error(ErrorCode::kInvalidArgument, "scan speed and acceleration must be positive");
  if (!(patches.maxScanLengthM > 0.0))
    return Error(ErrorCode::kInvalidArgument, "the maximum pass length must be positive");
  if (!(transferSpeedMps > 0.0) || !(transferAccelerationMps2 > 0.0))
    return Error(ErrorCode::kInvalidArgument, "transfer speed and acceleration must be positive");
  if (coverageSamplesPerPoint < 1)
    return Error(ErrorCode::kInvalidArgument, "coverage needs at least 1 sample per point");
  if (coverageRounds < 1 || coverageRounds > 20)
    return Error(ErrorCode::kInvalidArgument, "coverage rounds must be between 1 and 20");
  if (!std::isfinite(coverageResolutionM) || (coverageResolutionM > 0.0 && coverageResolutionM < 1e-6) ||
      coverageResolutionM > 0.1)
    return Error(ErrorCode::kInvalidArgument,
                 "the coverage resolution must be between 1 um and 100 mm (or 0 for automatic), not " +
                     std::to_string(coverageResolutionM * 1e3) + " mm");
  if (!(gapFillMaxPatchFraction >= 0.0) || !std::isfinite(gapFillMaxPatchFraction))
    return Error(ErrorCode::kInvalidArgument, "the gap-fill pass budget must be a fraction >= 0, not " +
                                                  std::to_string(gapFillMaxPatchFraction));
  if (!(gapNeighbourhoodSpacings >= 0.0) || !(gapNeighbourhoodSpacings <= 100.0))
    return Error(ErrorCode::kInvalidArgument,
                 "the gap neighbourhood must be between 0 and 100 sample spacings, not " +
                     std::to_string(gapNeighbourhoodSpacings));
  if (normals == NormalSource::kPcl && normalNeighbours < 3)
    return Error(ErrorCode::kInvalidArgument, "normal estimation needs at least 3 neighbours");
  const double rate = patches.optics.lineRateHz(patches.speedMps);
  if (rate > patches.optics.maxLineRateHz)
    return Error(ErrorCode::kInvalidArgument,
                 "the line rate for unit magnification, " + std::to_string(static_cast<int>(rate)) +
                     " lines/s, exceeds the camera's maximum of " +
                     std::to_string(static_cast<int>(patches.optics.maxLineRateHz)) +
                     " lines/s: lower the speed or increase the working distance");
  return {};
}

double tourScanTime(const std::vector<Patch>& patches, const Tour& tour, const PlanParams& params,
                    double* transferM) {
  const double v = params.patches.speedMps, a = params.patches.accelerationMps2;
  const double runUp = v * v / (2.0 * a);  // the camera reaches v before the first line
  double time = 0.0, transfer = 0.0;
  for (size_t k = 0; k < tour.order.size(); ++k) {
    time += trapezoidTime(patches[static_cast<size_t>(tour.order[k])].lengthM + 2.0 * runUp, v, a);
    if (k + 1 < tour.order.size()) {
      const double d =
          (tourStartPose(patches, tour, k + 1).translation() - tourEndPose(patches, tour, k).translation())
              .norm();
      transfer += d;
      time += trapezoidTime(d + 2.0 * runUp, params.transferSpeedMps, params.transferAccelerationMps2);
    }
  }
  if (transferM) *transferM = transfer;
  return time;
}

Result<ScanPlan> planScan(const Mesh& meshIn, const PlanParams& params, JobContext& job) {
  const auto tStart = Clock::now();
  if (auto ok = params.validate(); !ok) return Error(ok.error()).withContext("checking plan parameters");
  if (meshIn.empty()) return Error(ErrorCode::kEmpty, "the mesh has no triangles");
  Mesh mesh = meshIn;
  if (mesh.faceNormals.size() != mesh.triangles.size() || mesh.vertexNormals.size() != mesh.vertices.size())
    mesh.computeNormals();
  const MeshStats topo = computeMeshStats(mesh);
  if (!(topo.areaM2 > 0.0)) return Error(ErrorCode::kEmpty, "the mesh has zero surface area");
  if (topo.boundaryEdges > 0)
    return Error(ErrorCode::kInvalidArgument,
                 "the mesh is open (" + std::to_string(topo.boundaryEdges) +
                     " boundary edges): the planner needs a closed part to tell its outside from its inside; "
                     "close the holes in CAD or export the part as a solid");

  ScanPlan plan;
  plan.partName = mesh.name;
  plan.params = params;
  PlanStats& st = plan.stats;

  // 1. Sampling
  auto t0 = Clock::now();
  StageJob sampleJob(job, 0.0, 0.10);
  SamplingParams sampling = params.sampling;
  if (sampling.count == 0 && !(sampling.densityPerMm2 > 0.0))
    sampling.count = automaticSampleCount(mesh, params.patches.optics);
  plan.params.sampling = sampling;
  auto samples = sampleSurface(mesh, sampling, sampleJob.get());
  if (!samples) return Error(samples.error()).withContext("sampling the surface");
  st.sampled = samples->size();
  auto t1 = Clock::now();
  st.samplingS = seconds(t0, t1);

  // 2. Exterior filter
  StageJob extJob(job, 0.10, 0.25);
  auto exterior = filterExterior(mesh, *samples, params.exterior, extJob.get());
  if (!exterior) return Error(exterior.error()).withContext("filtering exterior points");
  auto t2 = Clock::now();
  st.exteriorS = seconds(t1, t2);
  st.exterior = exterior->size();
  st.onTable = dropTableContact(mesh, *samples, params.tableContactToleranceM, *exterior);
  if (exterior->empty()) return Error(ErrorCode::kEmpty, "no exterior surface is left above the table");
  plan.points.reserve(exterior->size());
  for (int i : *exterior) plan.points.push_back(samples->points[i]);

  // 3. Normals
  StageJob normalJob(job, 0.25, 0.35);
  auto normals =
      estimateNormals(mesh, *samples, *exterior, params.normals, params.normalNeighbours, normalJob.get());
  if (!normals) return Error(normals.error()).withContext("estimating normals");
  plan.normals = std::move(*normals);
  auto t3 = Clock::now();
  st.normalsS = seconds(t2, t3);

  // 4. Segmentation (+ connectivity split)
  StageJob segJob(job, 0.35, 0.55);
  auto seg = segmentByNormals(plan.normals, params.segmentation, segJob.get());
  if (!seg) return Error(seg.error()).withContext("segmenting regions");
  st.regionsBeforeSplit = seg->regionCount();
  if (params.splitDisconnected) {
    // Points closer than three mean sample spacings belong to one piece of surface.
    const double spacing = std::sqrt(topo.areaM2 / static_cast<double>(st.sampled));
    auto split = splitDisconnectedRegions(plan.points, plan.normals, *seg, 3.0 * spacing, segJob.get());
    if (!split) return Error(split.error()).withContext("splitting disconnected regions");
    seg = std::move(split);
  }
  plan.regions = std::move(*seg);
  st.regions = plan.regions.regionCount();
  auto t4 = Clock::now();
  st.segmentationS = seconds(t3, t4);

  // 5-8. Patches, coverage (+ gap passes) and tour. Coverage is judged on the mesh itself: the exterior
  // triangles are split into pieces until one pass provably holds each piece or the piece is at the coverage
  // resolution (surface_coverage.h). The pieces left over that a camera can see (between two passes' depth of
  // view, at region borders where no pass is within beta, or where the planning samples were too sparse to
  // show how the surface bends between them) get passes of their own (gap fill), and the next round judges
  // the whole surface again. The last figure is the area one; an independent random sample of the surface
  // checks it (Coverage::fraction).
  PatchPlanParams patchParams = params.patches;
  if (!(patchParams.sampleSpacingM > 0.0))
    patchParams.sampleSpacingM = std::sqrt(topo.areaM2 / static_cast<double>(st.sampled));
  auto caster = RayCaster::build(mesh);
  if (!caster) return Error(caster.error()).withContext("building the visibility check");
  // Start a visibility ray a little off the surface so it does not meet its own triangle (Embree is single
  // precision); a hundredth of a sample spacing, at least 1 um.
  const double tNear = std::max(1e-6, 0.01 * patchParams.sampleSpacingM);
  const double resolution =
      params.coverageResolutionM > 0.0
          ? params.coverageResolutionM
          : std::max(kAutoResolutionFraction * patchParams.sampleSpacingM, kAutoResolutionFloorM);
  const int rounds = std::max(1, params.coverageRounds);
  double patchesS = 0.0, tourS = 0.0, coverageS = 0.0;
  std::vector<SurfacePiece> surface;
  {
    auto tc = Clock::now();
    StageJob surfJob(job, 0.55, 0.57);
    auto pieces =
        exteriorSurface(mesh, params.exterior, std::max(0.0, params.tableContactToleranceM), surfJob.get());
    if (!pieces) return Error(pieces.error()).withContext("finding the exterior surface");
    surface = std::move(*pieces);
    coverageS += seconds(tc, Clock::now());
  }
  bool replan = true;
  double lastUncovered = std::numeric_limits<double>::infinity();
  int stalled = 0;
  for (int round = 0; round < rounds; ++round) {
    const double share = 0.36 / rounds;
    const double base = 0.57 + round * share;
    if (replan) {
      auto tp = Clock::now();
      StageJob patchJob(job, base, base + 0.5 * share);
      auto patches = planPatches(plan.points, plan.normals, plan.regions, patchParams, patchJob.get());
      if (!patches) return Error(patches.error()).withContext("planning patches");
      plan.patches = std::move(*patches);
      if (plan.patches.empty()) return Error(ErrorCode::kEmpty, "no patch could be planned");
      st.patchesBeforeGapFill = plan.patches.size();
      patchesS += seconds(tp, Clock::now());
      replan = false;
    }

    auto tc = Clock::now();
    StageJob covJob(job, base + 0.5 * share, base + 0.8 * share);
    // The first rounds judge coarser pieces (most of the surface the adaptive-ROI passes miss lies in wide
    // strips, and a coarse leaf locates a gap as well as a fine one); the last ones at the resolution.
    const double roundResolution =
        resolution * (round < kCoarseRounds ? kCoarseResolutionFactor[round] : 1.0);
    const AreaCoverage* before = (round > 0 && params.gapFill) ? &plan.coverage.area : nullptr;
    auto area = measureAreaCoverage(mesh, surface, plan.patches, params.patches, roundResolution,
                                    covJob.get(), before);
    if (!area) return Error(area.error()).withContext("measuring coverage");
    plan.coverage.area = std::move(*area);
    AreaCoverage& ac = plan.coverage.area;
    classifyAreaVisibility(*caster, mesh, params.patches.optics.workingDistanceM, tNear, ac);
    // The gaps a pass can close: the visible uncovered pieces, thinned to one per cell of two planning sample
    // spacings (the first in mesh order), as its centroid and corners (a pass holding those four
    // points holds the piece: its volume is convex). The dense sample around them carries the rest.
    std::vector<Eigen::Vector3d> gapPoints, gapNormals, centreNormals;
    SurfaceSamples gapCentres;
    {
      const double thin = kGapThinningSpacings * patchParams.sampleSpacingM;
      std::unordered_set<VoxelKey, VoxelKeyHash> taken;
      for (const UncoveredPiece& u : ac.uncovered) {
        if (!u.visible || !taken.insert(voxelOf(u.piece.centroid(), thin)).second) continue;
        const Eigen::Vector3d& face = mesh.faceNormals[static_cast<size_t>(u.piece.triangle)];
        gapCentres.points.push_back(u.piece.centroid());
        gapCentres.triangles.push_back(u.piece.triangle);
        centreNormals.push_back(u.piece.centroidNormal(mesh));
        gapPoints.push_back(u.piece.centroid());
        gapNormals.push_back(centreNormals.back());
        // Each corner with its blend of the vertex normals and, where the piece crosses a sharp edge (some
        // blend leans 60 degrees or more from the face), with the face normal too: covering such a piece
        // takes a pass for each (surface_coverage.h).
        bool sharp = false;
        for (const Eigen::Vector3d& n : u.piece.normals) sharp = sharp || !blendHolds(n, face);
        for (int k = 0; k < 3; ++k) {
          const Eigen::Vector3d& n = u.piece.normals[k];
          if (n.norm() > 1e-9) {
            gapPoints.push_back(u.piece.corners[k]);
            gapNormals.push_back(n.normalized());
          }
          if (sharp) {
            gapPoints.push_back(u.piece.corners[k]);
            gapNormals.push_back(face);
          }
        }
      }
    }
    coverageS += seconds(tc, Clock::now());
    ++st.coverageRounds;
    logDebug("coverage round " + std::to_string(round + 1) + ": " + std::to_string(plan.patches.size()) +
             " passes, " + std::to_string(ac.uncovered.size()) + " of " + std::to_string(ac.pieces) +
             " pieces judged uncovered (" + std::to_string(ac.uncoveredAreaM2 * 1e6) + " mm^2), " +
             std::to_string(gapCentres.size()) + " gap seeds");
    if (round + 1 == rounds || gapCentres.size() == 0) break;
    // Two rounds in a row that closed nothing (a sliver no pass can hold whole): more rounds would not
    // either.
    stalled = ac.uncoveredAreaM2 >= lastUncovered ? stalled + 1 : 0;
    lastUncovered = ac.uncoveredAreaM2;
    if (stalled >= 2) break;

    auto tg = Clock::now();
    if (params.gapFill) {
      StageJob gapJob(job, base + 0.8 * share, base + share);
      const auto budget = static_cast<size_t>(
          std::floor(params.gapFillMaxPatchFraction * static_cast<double>(st.patchesBeforeGapFill)));
      // The gaps first, then a dense sample of the surface around them.
      const double reach = params.gapNeighbourhoodSpacings * patchParams.sampleSpacingM;
      std::vector<int> gapIndices(gapPoints.size());
      std::iota(gapIndices.begin(), gapIndices.end(), 0);
      std::vector<Eigen::Vector3d> densePoints, denseNormals;
      if (auto ok = sampleAroundGaps(
              mesh, surface, gapCentres, reach, patchParams.sampleSpacingM, params.tableContactToleranceM,
              sampling.seed ^ (0xF111ULL + static_cast<uint64_t>(round)), densePoints, denseNormals);
          !ok)
        return Error(ok.error()).withContext("sampling around coverage gaps");
      gapPoints.insert(gapPoints.end(), densePoints.begin(), densePoints.end());
      gapNormals.insert(gapNormals.end(), denseNormals.begin(), denseNormals.end());
      // Gap passes are planned on the dense local sample: its spacing (a quarter of the planning spacing)
      // bounds the surface between its points, so their depth allowance is that much tighter and their cells
      // split less; their border overlap stays half the planning spacing, like the adaptive-ROI passes'.
      PatchPlanParams gapParams = patchParams;
      gapParams.sampleSpacingM = kGapSampleSpacingFraction * patchParams.sampleSpacingM;
      gapParams.borderOverlapM = 0.5 * patchParams.sampleSpacingM;
      auto filled =
          fillCoverageGaps(gapPoints, gapNormals, gapIndices, params.segmentation.gammaRad, reach, gapParams,
                           plan.points, plan.normals, plan.regions, plan.patches, gapJob.get(),
                           budget > st.gapFillPatches ? budget - st.gapFillPatches : 0);
      if (!filled) return Error(filled.error()).withContext("filling coverage gaps");
      const double dt = seconds(tg, Clock::now());
      patchesS += dt;
      st.gapFillS += dt;
      st.gapFillPatches += filled->patches;
      st.gapFillClusters += filled->clusters;
      st.gapFillPoints += filled->points;
      st.gapFillSkipped += filled->skippedGaps;
      st.addedPoints += filled->points;
      if (filled->patches == 0) break;
      ++st.gapFillRounds;
    } else {
      // The earlier way: the gap centres join the planning cloud and every pass is planned again.
      Coverage asPoints;
      for (size_t k = 0; k < gapCentres.size(); ++k) asPoints.uncoveredIndices.push_back(static_cast<int>(k));
      const size_t added = addUncovered(gapCentres.points, centreNormals, asPoints,
                                        params.segmentation.gammaRad, patchParams.sampleSpacingM, plan);
      st.addedPoints += added;
      if (added == 0) break;
      replan = true;
    }
  }
  // The independent check: a fresh random sample of the exterior surface, off the table, each point against
  // the passes (coverage.h).
  {
    auto tc = Clock::now();
    StageJob covJob(job, 0.93, 0.95);
    SamplingParams cs;
    cs.count = st.sampled * static_cast<size_t>(params.coverageSamplesPerPoint);
    cs.seed = sampling.seed ^ 0xC0FFEEULL;
    auto check = sampleSurface(mesh, cs, covJob.get());
    if (!check) return Error(check.error()).withContext("sampling for coverage");
    ExteriorParams ce = params.exterior;
    ce.seed ^= 0xC0FFEEULL;
    auto outer = filterExterior(mesh, *check, ce, covJob.get());
    if (!outer) return Error(outer.error()).withContext("coverage exterior");
    std::vector<int> measured = std::move(*outer);
    dropTableContact(mesh, *check, params.tableContactToleranceM, measured);
    std::vector<Eigen::Vector3d> checkNormals;
    if (auto ok = meshNormalsInto(mesh, *check, measured, NormalSource::kMeshInterpolated, checkNormals,
                                  covJob.get());
        !ok)
      return Error(ok.error()).withContext("coverage normals");
    std::vector<Eigen::Vector3d> checkPoints(measured.size());
    for (size_t k = 0; k < measured.size(); ++k) checkPoints[k] = check->points[measured[k]];
    AreaCoverage area = std::move(plan.coverage.area);
    auto sampled = measureCoverage(checkPoints, checkNormals, plan.patches, params.patches, covJob.get());
    if (!sampled) return Error(sampled.error()).withContext("measuring coverage");
    plan.coverage = std::move(*sampled);
    plan.coverage.area = std::move(area);
    classifyVisibility(*caster, checkPoints, checkNormals, params.patches.optics.workingDistanceM,
                       patchParams.sampleSpacingM, plan.coverage);
    coverageS += seconds(tc, Clock::now());
  }

  {
    auto tt = Clock::now();
    StageJob tourJob(job, 0.95, 1.0);
    auto tour = planTour(plan.patches, params.tour, tourJob.get());
    if (!tour) return Error(tour.error()).withContext("ordering the passes");
    plan.tour = std::move(*tour);
    tourS += seconds(tt, Clock::now());
  }
  st.coverageOfCoverable = plan.coverage.area.coverableFraction;
  st.sampleCoverage = plan.coverage.fraction;
  st.patches = plan.patches.size();
  st.patchesS = patchesS;
  st.tourS = tourS;
  st.coverageS = coverageS;
  st.coverage = plan.coverage.area.fraction;
  st.pathLengthM = plan.tour.transferM + plan.tour.scanM;
  st.nearestNeighbourPathLengthM = plan.tour.nearestNeighbourTransferM + plan.tour.scanM;
  st.scanTimeS = tourScanTime(plan.patches, plan.tour, params);
  auto t7 = Clock::now();
  st.totalS = seconds(tStart, t7);
  job.progress(1.0, "plan ready");
  logInfo("plan of " + plan.partName + ": N_E " + std::to_string(st.exterior) + ", N_R " +
          std::to_string(st.regions) + ", " + std::to_string(st.patches) + " passes, coverage " +
          std::to_string(st.coverage));
  return plan;
}

}  // namespace specscan::core
