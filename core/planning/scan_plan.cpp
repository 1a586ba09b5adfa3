#include "core/planning/scan_plan.h"

#include <algorithm>
#include <chrono>
#include <cmath>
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
// The coverage samples of the rounds before the last (those that find gaps for the gap fill) are this much
// denser than the last one (the figure reported). A gap is a sliver of surface a few micrometres to a sample
// spacing wide; each round's sample finds those it happens to hit, so the last, independent sample finds
// fewer when the earlier ones were denser. 3: on the demo parts 0 / 0 / 2 check points are left (mirror,
// mouse, bottle), against 6 / 1 / 8 with 1 and 1 / 0 / 4 with 2, for 11-15 % more passes.
constexpr size_t kGapSearchDensityFactor = 3;
// ...but never more than this many points (unless the last round's own sample is larger): the denser search
// matters when the planning sample is coarse (its holes are wide); a planning sample of 1M points (4M check
// points) is already finer than any search sample of the demo parts (at most 0.48M: the bottle), and
// multiplying it would cost 12M points a round for slivers a few micrometres wide. The demo parts stay below
// the cap, so their plans do not change.
constexpr size_t kGapSearchMaxSamples = 1'000'000;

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

// A dense sample (16 x the planning density) of the surface within `reach` of the gaps (indices into the
// check points), with the mesh's normals and without the table contact. Gap passes are planned on it, so
// they hold the surface around each gap at a finer resolution than any check sample, and a fresh sample finds
// no sliver of it left over. `checkExterior` maps the check points to samples of `check`: the exterior ones,
// or, with `classify`, candidates whose exterior test is still to be done (those near a gap get it here, with
// those parameters, so the triangles marked are the same).
Result<void> sampleAroundGaps(const Mesh& mesh, const SurfaceSamples& check,
                              const std::vector<int>& checkExterior, const ExteriorParams* classify,
                              const std::vector<int>& gaps, double reach, double spacing,
                              double tableTolerance, uint64_t seed, std::vector<Eigen::Vector3d>& points,
                              std::vector<Eigen::Vector3d>& normals) {
  points.clear();
  normals.clear();
  if (gaps.empty() || !(reach > 0.0) || !(spacing > 0.0)) return {};
  PointGrid gapGrid(check.points, reach);
  for (int g : gaps) gapGrid.insert(checkExterior[g]);
  // The cells of edge `reach` next to a gap: most points are far from every gap and are rejected with one
  // look-up instead of the 27 of the neighbour search.
  std::unordered_set<VoxelKey, VoxelKeyHash> nearCells;
  for (int g : gaps) {
    const VoxelKey k = voxelOf(check.points[checkExterior[g]], reach);
    for (int64_t dx = -1; dx <= 1; ++dx)
      for (int64_t dy = -1; dy <= 1; ++dy)
        for (int64_t dz = -1; dz <= 1; ++dz) nearCells.insert({k.x + dx, k.y + dy, k.z + dz});
  }
  auto nearGap = [&](const Eigen::Vector3d& q) {
    return nearCells.count(voxelOf(q, reach)) > 0 && gapGrid.anyWithin(q, reach);
  };
  // The triangles under the exterior check points near a gap.
  std::vector<char> marked(mesh.triangles.size(), 0);
  if (classify) {
    std::vector<int> near;
    for (int i : checkExterior)
      if (nearGap(check.points[i])) near.push_back(i);
    std::sort(near.begin(), near.end());
    auto exterior = filterExteriorSubset(mesh, check, near, *classify);
    if (!exterior) return Error(exterior.error());
    for (int i : *exterior) marked[check.triangles[i]] = 1;
  } else {
    for (int i : checkExterior)
      if (!marked[check.triangles[i]] && nearGap(check.points[i])) marked[check.triangles[i]] = 1;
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

  // 5-8. Patches, coverage (+ gap passes) and tour. Coverage is measured on an independent, denser sample of
  // the exterior surface. Where that sample finds surface no pass sees (between two passes' depth of view, at
  // region borders where no pass is within beta, or where the planning samples were too sparse to show how
  // the surface bends between them), the visible ones among those points get passes of their own (gap fill);
  // the next round measures on a fresh sample (another seed), so the figure reported never comes from points
  // the planner has seen.
  PatchPlanParams patchParams = params.patches;
  if (!(patchParams.sampleSpacingM > 0.0))
    patchParams.sampleSpacingM = std::sqrt(topo.areaM2 / static_cast<double>(st.sampled));
  auto caster = RayCaster::build(mesh);
  if (!caster) return Error(caster.error()).withContext("building the visibility check");
  const int rounds = std::max(1, params.coverageRounds);
  double patchesS = 0.0, tourS = 0.0, coverageS = 0.0;
  bool replan = true;
  // The check samples' buffers, reused from round to round (fresh pages cost more than the sampling).
  SurfaceSamples coverSampleBuffer;
  std::vector<Eigen::Vector3d> coverPoints, coverNormalBuffer;
  for (int round = 0; round < rounds; ++round) {
    const double share = 0.40 / rounds;
    const double base = 0.55 + round * share;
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
    const bool last = round + 1 == rounds;
    SamplingParams cs;
    // The rounds before the last search for gaps on a denser sample than the figure is measured on, so the
    // last round's fresh sample finds (almost) no sliver that no earlier sample hit.
    const size_t checkCount = st.sampled * static_cast<size_t>(params.coverageSamplesPerPoint);
    cs.count =
        last ? checkCount
             : std::max(checkCount, std::min(checkCount * kGapSearchDensityFactor, kGapSearchMaxSamples));
    cs.seed = sampling.seed ^ (0xC0FFEEULL + static_cast<uint64_t>(round));
    SurfaceSamples* coverSamples = &coverSampleBuffer;
    if (auto ok = sampleSurfaceInto(mesh, cs, coverSampleBuffer, covJob.get()); !ok)
      return Error(ok.error()).withContext("sampling for coverage");
    ExteriorParams ce = params.exterior;
    ce.seed ^= 0xC0FFEEULL + static_cast<uint64_t>(round);
    // A search round only needs the gaps, the uncovered exterior points: it measures every sample off the
    // table first and ray-casts the exterior test on the uncovered ones only (most of a search sample is
    // covered; an interior point costs the test's 64 rays). The ray-cast test of a point does not depend on
    // the others, so the gaps are those of the full filter. The last round, the figure, classifies all.
    const bool search = !last && ce.mode == ExteriorMode::kRayCast;
    std::vector<int> coverExterior;  // the samples measured (search: off the table; otherwise: exterior)
    if (search) {
      coverExterior.resize(coverSamples->size());
      std::iota(coverExterior.begin(), coverExterior.end(), 0);
    } else {
      auto all = filterExterior(mesh, *coverSamples, ce, covJob.get());
      if (!all) return Error(all.error()).withContext("coverage exterior");
      coverExterior = std::move(*all);
    }
    dropTableContact(mesh, *coverSamples, params.tableContactToleranceM, coverExterior);
    // At most one check point per sample: a later round of the same size then reuses the buffers as they are.
    coverPoints.reserve(coverSamples->size());
    coverNormalBuffer.reserve(coverSamples->size());
    std::vector<Eigen::Vector3d>* coverNormals = &coverNormalBuffer;
    if (auto ok = meshNormalsInto(mesh, *coverSamples, coverExterior, NormalSource::kMeshInterpolated,
                                  coverNormalBuffer, covJob.get());
        !ok)
      return Error(ok.error()).withContext("coverage normals");
    coverPoints.resize(coverExterior.size());
    for (size_t k = 0; k < coverExterior.size(); ++k) coverPoints[k] = coverSamples->points[coverExterior[k]];
    auto coverage = measureCoverage(coverPoints, *coverNormals, plan.patches, params.patches, covJob.get());
    if (!coverage) return Error(coverage.error()).withContext("measuring coverage");
    plan.coverage = std::move(*coverage);
    if (search) {
      // Keep the exterior ones among the uncovered points (their figures are not reported: the last round's
      // are).
      std::vector<int> uncoveredSamples;
      uncoveredSamples.reserve(plan.coverage.uncoveredIndices.size());
      for (int u : plan.coverage.uncoveredIndices) uncoveredSamples.push_back(coverExterior[u]);
      auto outer = filterExteriorSubset(mesh, *coverSamples, uncoveredSamples, ce, covJob.get());
      if (!outer) return Error(outer.error()).withContext("coverage exterior");
      std::vector<int> kept;
      kept.reserve(outer->size());
      size_t e = 0;
      for (size_t k = 0; k < uncoveredSamples.size() && e < outer->size(); ++k)
        if (uncoveredSamples[k] == (*outer)[e]) {
          kept.push_back(plan.coverage.uncoveredIndices[k]);
          ++e;
        }
      plan.coverage.uncoveredIndices = std::move(kept);
    }
    const std::vector<int> gaps =
        classifyVisibility(*caster, coverPoints, *coverNormals, params.patches.optics.workingDistanceM,
                           patchParams.sampleSpacingM, plan.coverage);
    coverageS += seconds(tc, Clock::now());
    ++st.coverageRounds;
    logDebug(std::string(search ? "gap search round " : "coverage round ") + std::to_string(round + 1) +
             ": " + std::to_string(plan.patches.size()) + " passes, " +
             std::to_string(plan.coverage.uncoveredIndices.size()) + " of " +
             std::to_string(plan.coverage.samples) + " check points uncovered (" +
             std::to_string(plan.coverage.outsideEveryPass) + " outside, " +
             std::to_string(plan.coverage.outOfFocus) + " out of focus, " +
             std::to_string(plan.coverage.tooOblique) + " too oblique, " +
             std::to_string(plan.coverage.notVisible) + " not visible)");
    if (last) break;
    // A search round that finds nothing to fill goes straight to the last round, whose fresh sample gives
    // the figure (a search round's is not one: its sample was not all classified).
    const auto toLastRound = [&]() {
      if (!search) return false;
      round = rounds - 2;
      return true;
    };
    if (gaps.empty()) {
      if (toLastRound()) continue;
      break;
    }

    auto tg = Clock::now();
    if (params.gapFill) {
      StageJob gapJob(job, base + 0.8 * share, base + share);
      const auto budget = static_cast<size_t>(
          std::floor(params.gapFillMaxPatchFraction * static_cast<double>(st.patchesBeforeGapFill)));
      // The gaps first, then a dense sample of the surface around them.
      const double reach = params.gapNeighbourhoodSpacings * patchParams.sampleSpacingM;
      std::vector<Eigen::Vector3d> gapPoints, gapNormals, densePoints, denseNormals;
      std::vector<int> gapIndices;
      for (int g : gaps) {
        gapIndices.push_back(static_cast<int>(gapPoints.size()));
        gapPoints.push_back(coverPoints[g]);
        gapNormals.push_back((*coverNormals)[g]);
      }
      if (auto ok = sampleAroundGaps(mesh, *coverSamples, coverExterior, search ? &ce : nullptr, gaps, reach,
                                     patchParams.sampleSpacingM, params.tableContactToleranceM,
                                     sampling.seed ^ (0xF111ULL + static_cast<uint64_t>(round)), densePoints,
                                     denseNormals);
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
      if (filled->patches == 0) {
        if (toLastRound()) continue;
        break;
      }
      ++st.gapFillRounds;
    } else {
      const size_t added = addUncovered(coverPoints, *coverNormals, plan.coverage,
                                        params.segmentation.gammaRad, patchParams.sampleSpacingM, plan);
      st.addedPoints += added;
      replan = true;
      if (added == 0) {
        replan = false;
        if (toLastRound()) continue;
        break;
      }
    }
  }

  {
    auto tt = Clock::now();
    StageJob tourJob(job, 0.95, 1.0);
    auto tour = planTour(plan.patches, params.tour, tourJob.get());
    if (!tour) return Error(tour.error()).withContext("ordering the passes");
    plan.tour = std::move(*tour);
    tourS += seconds(tt, Clock::now());
  }
  st.coverageOfCoverable = plan.coverage.coverableFraction;
  st.patches = plan.patches.size();
  st.patchesS = patchesS;
  st.tourS = tourS;
  st.coverageS = coverageS;
  st.coverage = plan.coverage.fraction;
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
