#include "core/planning/surface_coverage.h"

#include <algorithm>
#include <cmath>
#include <thread>

#include "core/geometry/ray_caster.h"
#include "core/planning/normal_estimator.h"
#include "core/planning/parallel_chunks.h"
#include "core/planning/pass_grid.h"

namespace specscan::core {
namespace {

// Roots handed to a thread at a time.
constexpr size_t kRootChunk = 64;

SurfacePiece wholeTriangle(const Mesh& mesh, size_t t) {
  SurfacePiece p;
  const auto& tri = mesh.triangles[t];
  for (int k = 0; k < 3; ++k) {
    p.corners[k] = mesh.vertices[tri[k]];
    p.normals[k] = mesh.vertexNormals[tri[k]];
  }
  p.triangle = static_cast<int>(t);
  return p;
}

// The four halves-of-edges pieces of p (corner pieces first, the middle one last).
std::array<SurfacePiece, 4> split4(const SurfacePiece& p) {
  std::array<Eigen::Vector3d, 3> mc, mn;  // midpoints of edges 01, 12, 20
  for (int k = 0; k < 3; ++k) {
    mc[k] = 0.5 * (p.corners[k] + p.corners[(k + 1) % 3]);
    mn[k] = 0.5 * (p.normals[k] + p.normals[(k + 1) % 3]);
  }
  std::array<SurfacePiece, 4> out;
  const auto set = [&](SurfacePiece& q, const Eigen::Vector3d& a, const Eigen::Vector3d& na,
                       const Eigen::Vector3d& b, const Eigen::Vector3d& nb, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& nc) {
    q.corners = {a, b, c};
    q.normals = {na, nb, nc};
    q.triangle = p.triangle;
  };
  set(out[0], p.corners[0], p.normals[0], mc[0], mn[0], mc[2], mn[2]);
  set(out[1], mc[0], mn[0], p.corners[1], p.normals[1], mc[1], mn[1]);
  set(out[2], mc[2], mn[2], mc[1], mn[1], p.corners[2], p.normals[2]);
  set(out[3], mc[0], mn[0], mc[1], mn[1], mc[2], mn[2]);
  return out;
}

double longestEdge(const SurfacePiece& p) {
  return std::sqrt(
      std::max({(p.corners[1] - p.corners[0]).squaredNorm(), (p.corners[2] - p.corners[1]).squaredNorm(),
                (p.corners[0] - p.corners[2]).squaredNorm()}));
}

// How the normals of a piece are decided (see SurfacePiece::normals).
enum class NormalRule { kBlend, kFace, kMixed };

NormalRule normalRule(const SurfacePiece& p, const Eigen::Vector3d& face) {
  int blend = 0;
  for (const auto& n : p.normals)
    if (blendHolds(n, face)) ++blend;
  return blend == 3 ? NormalRule::kBlend : blend == 0 ? NormalRule::kFace : NormalRule::kMixed;
}

bool insideVolume(const PassVolume& v, const Eigen::Vector3d& q, double halfDepth) {
  return q.x() >= -PassGrid::kEdge && q.x() <= v.length + PassGrid::kEdge && std::abs(q.y()) <= v.halfWidth &&
         std::abs(q.z()) <= halfDepth;
}

struct RootResult {
  double covered = 0.0;
  size_t pieces = 0;
  std::uint8_t state = 0;  // AreaCoverage::rootState
};

}  // namespace

double SurfacePiece::area() const {
  return 0.5 * (corners[1] - corners[0]).cross(corners[2] - corners[0]).norm();
}

Eigen::Vector3d SurfacePiece::centroid() const {
  return (corners[0] + corners[1] + corners[2]) / 3.0;
}

Eigen::Vector3d SurfacePiece::centroidNormal(const Mesh& mesh) const {
  return blendOrFaceNormal(normals[0] + normals[1] + normals[2],
                           mesh.faceNormals[static_cast<size_t>(triangle)]);
}

Result<std::vector<SurfacePiece>> exteriorSurface(const Mesh& mesh, const ExteriorParams& exterior,
                                                  double tableToleranceM, JobContext* job) {
  if (mesh.faceNormals.size() != mesh.triangles.size() || mesh.vertexNormals.size() != mesh.vertices.size())
    return Error(ErrorCode::kInvalidArgument, "the mesh has no normals (call Mesh::computeNormals)");
  if (!(tableToleranceM >= 0.0) || !std::isfinite(tableToleranceM))
    return Error(
        ErrorCode::kInvalidArgument,
        "the table contact tolerance must be a finite distance >= 0, not " + std::to_string(tableToleranceM));
  std::vector<SurfacePiece> out;
  if (mesh.empty()) return out;
  const double zTable = mesh.bounds().min().z();
  // Four test points per candidate triangle.
  std::vector<int> candidates;
  SurfaceSamples tests;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!(mesh.triangleArea(t) > 0.0)) continue;
    const SurfacePiece p = wholeTriangle(mesh, t);
    if (mesh.faceNormals[t].z() < -0.5 && p.centroid().z() < zTable + tableToleranceM) continue;
    candidates.push_back(static_cast<int>(t));
    tests.points.push_back(p.centroid());
    for (int k = 0; k < 3; ++k)
      tests.points.push_back((4.0 * p.corners[k] + p.corners[(k + 1) % 3] + p.corners[(k + 2) % 3]) / 6.0);
    for (int k = 0; k < 4; ++k) tests.triangles.push_back(static_cast<int>(t));
  }
  ExteriorParams exact = exterior;
  exact.mode = ExteriorMode::kRayCast;
  auto outer = filterExterior(mesh, tests, exact, job);
  if (!outer) return Error(outer.error()).withContext("judging which triangles are exterior");
  std::vector<int> votes(candidates.size(), 0);
  for (int i : *outer) ++votes[static_cast<size_t>(i) / 4];

  // The triangles the four tests disagree on: 16 pieces each, judged at their centroids.
  std::vector<SurfacePiece> mixed;
  SurfaceSamples mixedTests;
  for (size_t c = 0; c < candidates.size(); ++c) {
    if (votes[c] == 0) continue;
    const SurfacePiece whole = wholeTriangle(mesh, static_cast<size_t>(candidates[c]));
    if (votes[c] == 4) {
      out.push_back(whole);
      continue;
    }
    for (const SurfacePiece& q : split4(whole))
      for (const SurfacePiece& r : split4(q)) {
        mixed.push_back(r);
        mixedTests.points.push_back(r.centroid());
        mixedTests.triangles.push_back(r.triangle);
      }
  }
  if (!mixed.empty()) {
    auto mixedOuter = filterExterior(mesh, mixedTests, exact, job);
    if (!mixedOuter) return Error(mixedOuter.error()).withContext("judging which pieces are exterior");
    for (int i : *mixedOuter) out.push_back(mixed[static_cast<size_t>(i)]);
    // Back in mesh order (the pieces of one triangle stay in their split order).
    std::stable_sort(out.begin(), out.end(),
                     [](const SurfacePiece& a, const SurfacePiece& b) { return a.triangle < b.triangle; });
  }
  return out;
}

Result<AreaCoverage> measureAreaCoverage(const Mesh& mesh, const std::vector<SurfacePiece>& pieces,
                                         const std::vector<Patch>& patches, const PatchPlanParams& params,
                                         double resolutionM, JobContext* job, const AreaCoverage* previous) {
  if (!(resolutionM > 0.0) || !std::isfinite(resolutionM))
    return Error(ErrorCode::kInvalidArgument,
                 "the coverage resolution must be a finite length > 0, not " + std::to_string(resolutionM));
  if (mesh.faceNormals.size() != mesh.triangles.size())
    return Error(ErrorCode::kInvalidArgument, "the mesh has no normals (call Mesh::computeNormals)");
  for (const SurfacePiece& p : pieces)
    if (p.triangle < 0 || static_cast<size_t>(p.triangle) >= mesh.triangles.size())
      return Error(ErrorCode::kInvalidArgument, "a surface piece names triangle " +
                                                    std::to_string(p.triangle) + " of a mesh with " +
                                                    std::to_string(mesh.triangles.size()));
  AreaCoverage out;
  out.resolutionM = resolutionM;
  if (pieces.empty()) {
    out.fraction = out.coverableFraction = 1.0;
    return out;
  }
  Eigen::AlignedBox3d extent;
  for (const SurfacePiece& p : pieces)
    for (const auto& c : p.corners) extent.extend(c);
  const PassGrid grid(patches, params, extent, pieces.size());
  const double halfDepth = grid.halfDepth();
  const double cosBeta = grid.cosBeta();

  // Whether the passes provably see all of p. A pass holds p when its volume holds the three corners. With
  // the blend rule throughout (kBlend), one pass holding p whose cone of normals within beta holds the
  // corners' blends sees every point (both are convex). A leaf judged by its face (kFace) needs one holding
  // pass with the face normal in its cone. A leaf where the rule changes (kMixed: a sharp edge runs through
  // it, each point has either the face normal or a blend of the corners') needs both: a holding pass with the
  // face in its cone and one with every corner's blend in its cone.
  const auto certified = [&](const SurfacePiece& p, bool leaf) {
    const Eigen::Vector3d& face = mesh.faceNormals[static_cast<size_t>(p.triangle)];
    const NormalRule rule = normalRule(p, face);
    if (rule != NormalRule::kBlend && !leaf) return 0;
    std::array<Eigen::Vector3d, 3> blend;
    bool blendOk = true;
    for (int k = 0; k < 3; ++k) {
      const double len = p.normals[k].norm();
      blendOk = blendOk && len > 1e-9;
      blend[k] = len > 1e-9 ? Eigen::Vector3d(p.normals[k] / len) : face;
    }
    const bool needFace = rule != NormalRule::kBlend;
    const bool needBlend = rule != NormalRule::kFace;
    if (needBlend && !blendOk) return 0;
    bool faceSeen = !needFace, blendSeen = !needBlend;
    const Eigen::Vector3d c = p.centroid();
    for (const int k : grid.near(c)) {
      const PassVolume& v = grid.pass(k);
      bool holds = true;
      for (int j = 0; j < 3 && holds; ++j) holds = insideVolume(v, v.toPatch * p.corners[j], halfDepth);
      if (!holds) continue;
      if (!faceSeen) faceSeen = face.dot(v.normal) > cosBeta;
      if (!blendSeen)
        blendSeen = blend[0].dot(v.normal) > cosBeta && blend[1].dot(v.normal) > cosBeta &&
                    blend[2].dot(v.normal) > cosBeta;
      if (faceSeen && blendSeen) return rule == NormalRule::kFace ? 2 : 1;
    }
    return 0;
  };
  // Whether some pass's volume can meet p (its bounding sphere about the centroid); only asked when p lies in
  // one grid cell, whose list then holds every pass meeting p.
  const auto meetsAPass = [&](const SurfacePiece& p) {
    const Eigen::Vector3d c = p.centroid();
    double radius = 0.0;
    for (const auto& q : p.corners) radius = std::max(radius, (q - c).norm());
    for (const int k : grid.near(c)) {
      const PassVolume& v = grid.pass(k);
      const Eigen::Vector3d q = v.toPatch * c;
      const Eigen::Vector3d d(std::max({0.0, -q.x(), q.x() - v.length}),
                              std::max(0.0, std::abs(q.y()) - v.halfWidth),
                              std::max(0.0, std::abs(q.z()) - halfDepth));
      if (d.norm() <= radius + PassGrid::kEdge) return true;
    }
    return false;
  };
  // The reason a leaf is not covered, at its centroid (the point test of measureCoverage()).
  const auto gapOf = [&](const SurfacePiece& p) {
    switch (grid.judge(p.centroid(), p.centroidNormal(mesh))) {
      case PointVerdict::kCovered:
        return PieceGap::kStraddling;
      case PointVerdict::kOutOfFocus:
        return PieceGap::kOutOfFocus;
      case PointVerdict::kTooOblique:
        return PieceGap::kTooOblique;
      case PointVerdict::kOutside:
        break;
    }
    return PieceGap::kOutside;
  };

  const size_t nRoots = pieces.size();
  const size_t nChunks = (nRoots + kRootChunk - 1) / kRootChunk;
  std::vector<RootResult> roots(nRoots);
  // The roots to judge: all, or those `previous` left partly uncovered.
  std::vector<char> open(nRoots, 1);
  if (previous && previous->rootState.size() == nRoots) {
    const bool sameResolution = previous->resolutionM == resolutionM;
    for (size_t r = 0; r < nRoots; ++r) {
      const std::uint8_t st = previous->rootState[r];
      open[r] = st == 2 || (st == 1 && !sameResolution);
      roots[r].state = open[r] ? 0 : st;
    }
  }
  std::vector<std::vector<UncoveredPiece>> leaves(nChunks);
  const std::shared_ptr<CancelToken> token = job ? job->token() : nullptr;
  const std::thread::id caller = std::this_thread::get_id();
  const bool finished = parallelChunks(nRoots, kRootChunk, [&](size_t begin, size_t end) {
    if (token && token->isCancelled()) return false;
    if (job && std::this_thread::get_id() == caller)
      job->progress(static_cast<double>(begin) / static_cast<double>(nRoots), "area coverage");
    std::vector<UncoveredPiece>& mine = leaves[begin / kRootChunk];
    std::vector<SurfacePiece> stack;
    for (size_t r = begin; r < end; ++r) {
      RootResult& result = roots[r];
      if (!open[r]) {
        result.covered = pieces[r].area();
        continue;
      }
      stack.assign(1, pieces[r]);
      while (!stack.empty()) {
        const SurfacePiece p = stack.back();
        stack.pop_back();
        ++result.pieces;
        const double area = p.area();
        if (!(area > 0.0)) continue;
        const bool leaf = longestEdge(p) <= resolutionM;
        if (const int how = certified(p, leaf)) {
          result.covered += area;
          if (how == 2) result.state = std::max<std::uint8_t>(result.state, 1);
          continue;
        }
        const size_t cell = grid.cellOf(p.corners[0]);
        const bool oneCell = grid.cellOf(p.corners[1]) == cell && grid.cellOf(p.corners[2]) == cell;
        if (leaf || (oneCell && !meetsAPass(p))) {
          UncoveredPiece u;
          result.state = 2;
          u.piece = p;
          u.areaM2 = area;
          u.gap = gapOf(p);
          mine.push_back(u);
          continue;
        }
        for (const SurfacePiece& q : split4(p)) stack.push_back(q);
      }
    }
    return true;
  });
  if (!finished || (token && token->isCancelled()))
    return JobContext::cancelledError("measuring the area coverage");

  for (const SurfacePiece& p : pieces) out.exteriorAreaM2 += p.area();
  out.rootState.resize(nRoots);
  for (size_t r = 0; r < nRoots; ++r) {
    out.coveredAreaM2 += roots[r].covered;
    out.pieces += roots[r].pieces;
    out.rootState[r] = roots[r].state;
  }
  size_t leafCount = 0;
  for (const auto& chunk : leaves) leafCount += chunk.size();
  out.uncovered.reserve(leafCount);
  for (auto& chunk : leaves)
    for (UncoveredPiece& u : chunk) {
      out.uncoveredAreaM2 += u.areaM2;
      switch (u.gap) {
        case PieceGap::kOutside:
          out.outsideAreaM2 += u.areaM2;
          break;
        case PieceGap::kOutOfFocus:
          out.outOfFocusAreaM2 += u.areaM2;
          break;
        case PieceGap::kTooOblique:
          out.tooObliqueAreaM2 += u.areaM2;
          break;
        case PieceGap::kStraddling:
          out.straddlingAreaM2 += u.areaM2;
          break;
      }
      out.uncovered.push_back(std::move(u));
    }
  out.fraction = out.exteriorAreaM2 > 0.0 ? std::min(1.0, out.coveredAreaM2 / out.exteriorAreaM2) : 1.0;
  out.coverableFraction = out.fraction;
  if (job) job->progress(1.0, "area coverage");
  return out;
}

void classifyAreaVisibility(const RayCaster& caster, const Mesh& mesh, double workingDistanceM, double tNearM,
                            AreaCoverage& coverage) {
  coverage.notVisibleAreaM2 = 0.0;
  for (UncoveredPiece& u : coverage.uncovered) {
    u.visible = !caster.occluded(u.piece.centroid(), u.piece.centroidNormal(mesh), tNearM, workingDistanceM);
    if (!u.visible) coverage.notVisibleAreaM2 += u.areaM2;
  }
  const double coverable = coverage.exteriorAreaM2 - coverage.notVisibleAreaM2;
  coverage.coverableFraction = coverable > 0.0 ? std::min(1.0, coverage.coveredAreaM2 / coverable) : 1.0;
}

}  // namespace specscan::core
