#include "core/planning/exterior_filter.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <string>
#include <system_error>
#include <thread>

#include "core/geometry/ray_caster.h"

namespace specscan::core {
namespace {

constexpr const char* kStage = "exterior filter";
constexpr double kPi = 3.14159265358979323846;
constexpr long long kMaxLines = 1LL << 22;  // 4 M lines (~150 MB of per-line state): 0.125 deg spacing
constexpr int kMaxRaysPerPoint = 1 << 16;

Error invalid(const std::string& msg) {
  return Error(ErrorCode::kInvalidArgument, msg).withContext(kStage);
}

Result<void> validate(const Mesh& mesh, const SurfaceSamples& samples, const ExteriorParams& p) {
  if (p.mode == ExteriorMode::kLineEjection) {
    if (p.polarSteps < 4 || p.azimuthSteps < 4)
      return invalid("line ejection needs at least 4 polar and 4 azimuth steps");
    if (static_cast<long long>(p.polarSteps) * p.azimuthSteps > kMaxLines)
      return invalid("line ejection grid of " + std::to_string(p.polarSteps) + " x " +
                     std::to_string(p.azimuthSteps) + " lines is too large");
    if (!(p.lineToleranceRad > 0.0 && p.lineToleranceRad < kPi / 4.0))
      return invalid("line tolerance must lie in (0, pi/4) rad");
  } else if (p.mode == ExteriorMode::kRayCast) {
    if (p.raysPerPoint < 1 || p.raysPerPoint > kMaxRaysPerPoint)
      return invalid("rays per point must lie in [1, " + std::to_string(kMaxRaysPerPoint) + "]");
  } else {
    return invalid("unknown exterior filter mode");
  }
  if (samples.points.size() != samples.triangles.size())
    return invalid("the samples have " + std::to_string(samples.points.size()) + " points but " +
                   std::to_string(samples.triangles.size()) + " triangle indices");
  const int nt = static_cast<int>(mesh.triangles.size());
  for (size_t i = 0; i < samples.size(); ++i) {
    const int t = samples.triangles[i];
    if (t < 0 || t >= nt)
      return invalid("sample " + std::to_string(i) + " refers to triangle " + std::to_string(t) + " of " +
                     std::to_string(nt));
    if (!samples.points[i].allFinite()) return invalid("sample " + std::to_string(i) + " is not finite");
  }
  return {};
}

// ---------------------------------------------------------------------------------------------------------
// Line ejection (paper, eqs. 1-3).
//
// Grid: theta_j = (j + 1/2) pi / polarSteps, phi_k = 2 pi k / azimuthSteps (cell centres in theta, so no
// line sits on a pole where all azimuths would coincide). Line (j, k) has index j * azimuthSteps + k.
// Point i is on line l when q_i = m_i - c is non-zero and dot(q_i / |q_i|, l) > cos(tolerance); each line
// keeps the on-line point of largest |q_i|^2, the lowest index on a tie. The result is the sorted set of
// kept points. Instead of testing every point against every line (O(N * lines)), each point visits only
// the lines whose direction can lie within the tolerance cone: |theta - theta_j| < tol bounds the rows, and
// the cap's azimuthal half-width asin(sin tol / sin theta) bounds the columns (all columns when the cap
// touches a pole). Candidates then go through the exact predicate, so the result equals the brute force.
// ---------------------------------------------------------------------------------------------------------

Result<std::vector<int>> lineEjection(const SurfaceSamples& samples, const ExteriorParams& p,
                                      JobContext* job) {
  const size_t n = samples.size();
  // Sequential sum in index order: the centroid, hence every predicate below, is reproducible bit for bit.
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& m : samples.points) c += m;
  c /= static_cast<double>(n);

  const int np = p.polarSteps;
  const int na = p.azimuthSteps;
  const double tol = p.lineToleranceRad;
  const double cosTol = std::cos(tol);
  const double dTheta = kPi / np;
  const double dPhi = 2.0 * kPi / na;

  // Cancellation is polled by work done, not by point count: near a pole a single point can visit a whole
  // row of lines, so "every k points" would not bound the interval on fine grids.
  auto lastCheck = std::chrono::steady_clock::now();
  size_t work = 0;
  const auto checkpoint = [&](double fraction) -> bool {
    if (!job || work < (size_t(1) << 16)) return true;
    work = 0;
    const auto now = std::chrono::steady_clock::now();
    if (now - lastCheck < std::chrono::milliseconds(20)) return true;
    lastCheck = now;
    if (job->cancelled()) return false;
    job->progress(fraction, kStage);
    return true;
  };

  std::vector<Eigen::Vector3d> lines(static_cast<size_t>(np) * static_cast<size_t>(na));
  for (int j = 0; j < np; ++j) {
    const double theta = (j + 0.5) * dTheta;
    for (int k = 0; k < na; ++k) {
      const double phi = k * dPhi;
      lines[static_cast<size_t>(j) * na + k] =
          Eigen::Vector3d(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
    }
    work += static_cast<size_t>(na);
    if (!checkpoint(0.0)) return JobContext::cancelledError(kStage);
  }
  std::vector<int> best(lines.size(), -1);
  std::vector<double> bestD2(lines.size(), -1.0);

  // A small safety margin on the candidate ranges: they only need to be a superset of the true neighbours.
  const double margin = 1e-7;
  for (size_t i = 0; i < n; ++i) {
    ++work;
    if (!checkpoint(0.95 * static_cast<double>(i) / static_cast<double>(n)))
      return JobContext::cancelledError(kStage);
    const Eigen::Vector3d q = samples.points[i] - c;
    const double d2 = q.squaredNorm();
    if (!(d2 > 0.0)) continue;  // at the centroid: no direction, on no line
    const Eigen::Vector3d u = q / std::sqrt(d2);
    // atan2 rather than acos(z): acos loses ~1e-8 rad near the poles, atan2 stays at ~1e-16.
    const double theta = std::atan2(std::hypot(u.x(), u.y()), u.z());
    const double phi = std::atan2(u.y(), u.x());

    // Rows j with |theta_j - theta| < tol.
    const int j0 = std::max(0, static_cast<int>(std::floor((theta - tol - margin) / dTheta - 0.5)));
    const int j1 = std::min(np - 1, static_cast<int>(std::ceil((theta + tol + margin) / dTheta - 0.5)));
    const bool nearPole = theta - tol - margin <= 0.0 || theta + tol + margin >= kPi;
    int k0 = 0, kCount = na;
    if (!nearPole) {
      const double s = std::sin(tol) / std::sin(theta);
      const double half = s >= 1.0 ? kPi : std::asin(s) + margin;
      const int kLo = static_cast<int>(std::floor((phi - half) / dPhi));
      const int kHi = static_cast<int>(std::ceil((phi + half) / dPhi));
      if (kHi - kLo + 1 < na) {
        k0 = kLo;
        kCount = kHi - kLo + 1;
      }
    }
    work += static_cast<size_t>(kCount) * static_cast<size_t>(std::max(0, j1 - j0 + 1));
    for (int j = j0; j <= j1; ++j) {
      const size_t row = static_cast<size_t>(j) * na;
      for (int kk = 0; kk < kCount; ++kk) {
        const int k = ((k0 + kk) % na + na) % na;
        const size_t l = row + static_cast<size_t>(k);
        if (u.dot(lines[l]) > cosTol && d2 > bestD2[l]) {
          bestD2[l] = d2;
          best[l] = static_cast<int>(i);
        }
      }
    }
  }

  // "Several points will inevitably appear multiple times": sort + unique removes them.
  std::vector<int> kept;
  kept.reserve(std::min(lines.size(), n));
  for (int b : best)
    if (b >= 0) kept.push_back(b);
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

// ---------------------------------------------------------------------------------------------------------
// Ray cast.
// ---------------------------------------------------------------------------------------------------------

uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

// Any orthonormal pair completing n (unit) to a right-handed frame (Duff et al. 2017, branchless).
void basis(const Eigen::Vector3d& n, Eigen::Vector3d& t, Eigen::Vector3d& b) {
  const double sign = std::copysign(1.0, n.z());
  const double a = -1.0 / (sign + n.z());
  const double bb = n.x() * n.y() * a;
  t = Eigen::Vector3d(1.0 + sign * n.x() * n.x() * a, sign * bb, -sign * n.x());
  b = Eigen::Vector3d(bb, sign + n.y() * n.y() * a, -n.y());
}

struct RayCastSetup {
  const RayCaster* caster;
  const SurfaceSamples* samples;
  const std::vector<Eigen::Vector3d>* normals;
  double offset;
  int rays;
  uint64_t seed;
};

// True when one of the rays leaves the mesh. Directions: uniform by solid angle over the hemisphere,
// stratified (ray k in the k-th band of equal solid angle, cos(angle to normal) from 1 down to 0, azimuths
// on a golden-angle spiral), with a per-point random rotation and jitter. Uniform rather than
// cosine-weighted, because what decides "visible from outside" for a cup's inner wall is often a grazing
// direction up through the opening. Ray 0 runs along the normal: on an exterior surface it nearly always
// escapes, so most points cost one ray. The Rng is seeded from (seed, point index), so the answer does not
// depend on how points are split between threads.
bool escapes(const RayCastSetup& s, size_t i) {
  const int tri = s.samples->triangles[i];
  const Eigen::Vector3d& n = (*s.normals)[static_cast<size_t>(tri)];
  const Eigen::Vector3d& p = s.samples->points[i];
  Rng rng(mix64(s.seed ^ mix64(static_cast<uint64_t>(i) + 0x9E3779B97F4A7C15ULL)));
  constexpr double kGolden = 2.39996322972865332;  // pi (3 - sqrt 5)
  if (!(n.squaredNorm() > 0.25)) {
    // Degenerate source face (no normal): try the whole sphere from the point itself, skipping the face.
    for (int k = 0; k < s.rays; ++k)
      if (!s.caster->occluded(p, rng.unitVector(), s.offset)) return true;
    return false;
  }
  Eigen::Vector3d t, b;
  basis(n, t, b);
  const Eigen::Vector3d origin = p + s.offset * n;
  const double rot = 2.0 * kPi * rng.uniform();
  for (int k = 0; k < s.rays; ++k) {
    const double cz = k == 0 ? 1.0 : 1.0 - (k + rng.uniform()) / s.rays;
    const double r = std::sqrt(std::max(0.0, 1.0 - cz * cz));
    const double a = rot + kGolden * k;
    const Eigen::Vector3d d = cz * n + r * std::cos(a) * t + r * std::sin(a) * b;
    if (!s.caster->occluded(origin, d)) return true;
  }
  return false;
}

Result<std::vector<int>> rayCast(const Mesh& mesh, const SurfaceSamples& samples, const ExteriorParams& p,
                                 JobContext* job) {
  if (job) job->progress(0.0, kStage);
  auto built = RayCaster::build(mesh);
  if (!built.ok()) return std::move(built).withContext(kStage).error();
  const RayCaster caster = std::move(built).value();
  if (job && job->cancelled()) return JobContext::cancelledError(kStage);

  std::vector<Eigen::Vector3d> localNormals;
  const std::vector<Eigen::Vector3d>* normals = &mesh.faceNormals;
  if (mesh.faceNormals.size() != mesh.triangles.size()) {
    localNormals.resize(mesh.triangles.size());
    for (size_t t = 0; t < mesh.triangles.size(); ++t) {
      const auto& f = mesh.triangles[t];
      const Eigen::Vector3d nn =
          (mesh.vertices[f[1]] - mesh.vertices[f[0]]).cross(mesh.vertices[f[2]] - mesh.vertices[f[0]]);
      const double len = nn.norm();
      localNormals[t] = len > 0.0 ? Eigen::Vector3d(nn / len) : Eigen::Vector3d::Zero();
    }
    normals = &localNormals;
  }

  // Offset of the ray origin along the outward normal. Sample points lie on the double-precision triangle;
  // Embree holds the triangle in float (relative to the box centre, see RayCaster), so the plane it tests
  // is off by up to ~0.5 ulp of the part size (~6e-8 of the diagonal) plus a few ulps of intersection
  // arithmetic. 1e-6 of the diagonal is ~15x that, so a ray never re-hits its own face, yet it is far below
  // any wall thickness a real part has (0.3 um on a 300 mm part), so it cannot step through a wall.
  const double diag = mesh.bounds().diagonal().norm();
  const double offset = 1e-6 * diag;

  const RayCastSetup setup{&caster, &samples, normals, offset, p.raysPerPoint, p.seed};
  const size_t n = samples.size();
  std::vector<char> exterior(n, 0);

  // Workers pull chunks from a shared counter; the calling thread only reports progress every 20 ms, since
  // progress() belongs to the job's thread. A chunk costs at most chunk * rays rays (~128 * 64 * ~1 us, i.e.
  // ~10 ms on an all-interior chunk), and workers check the cancel token between chunks.
  constexpr size_t kChunk = 128;
  std::atomic<size_t> next{0};
  std::atomic<size_t> done{0};
  // Workers read the (atomic) cancel token themselves, so even the single-thread fallback stops.
  const std::shared_ptr<CancelToken> token = job ? job->token() : nullptr;
  std::mutex mutex;
  std::condition_variable finished;
  unsigned running = 0;

  const auto work = [&]() {
    while (!(token && token->isCancelled())) {
      const size_t begin = next.fetch_add(kChunk, std::memory_order_relaxed);
      if (begin >= n) break;
      const size_t end = std::min(n, begin + kChunk);
      for (size_t i = begin; i < end; ++i) exterior[i] = escapes(setup, i) ? 1 : 0;
      done.fetch_add(end - begin, std::memory_order_relaxed);
    }
    std::lock_guard<std::mutex> lock(mutex);
    --running;
    finished.notify_all();
  };

  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const unsigned workers = static_cast<unsigned>(std::min<size_t>(hw, (n + kChunk - 1) / kChunk));
  std::vector<std::thread> threads;
  threads.reserve(workers);
  for (unsigned w = 0; w < workers; ++w) {
    std::lock_guard<std::mutex> lock(mutex);
    ++running;
    try {
      threads.emplace_back(work);
    } catch (const std::system_error&) {
      --running;  // out of threads: the ones that started (or this thread, below) take the whole range
      break;
    }
  }
  if (threads.empty()) {
    {
      std::lock_guard<std::mutex> lock(mutex);
      ++running;
    }
    work();
  }

  {
    std::unique_lock<std::mutex> lock(mutex);
    while (running > 0) {
      finished.wait_for(lock, std::chrono::milliseconds(20));
      if (running == 0 || !job) continue;
      lock.unlock();
      job->progress(
          0.05 + 0.95 * static_cast<double>(done.load(std::memory_order_relaxed)) / static_cast<double>(n),
          kStage);
      lock.lock();
    }
  }
  for (auto& t : threads) t.join();
  if (token && token->isCancelled()) return JobContext::cancelledError(kStage);

  std::vector<int> kept;
  for (size_t i = 0; i < n; ++i)
    if (exterior[i]) kept.push_back(static_cast<int>(i));
  return kept;
}

}  // namespace

Result<std::vector<int>> filterExterior(const Mesh& mesh, const SurfaceSamples& samples,
                                        const ExteriorParams& params, JobContext* job) {
  if (auto v = validate(mesh, samples, params); !v.ok()) return v.error();
  if (samples.size() == 0)
    return Error(ErrorCode::kEmpty, "there are no sample points to filter").withContext(kStage);
  if (job && job->cancelled()) return JobContext::cancelledError(kStage);
  auto r = params.mode == ExteriorMode::kLineEjection ? lineEjection(samples, params, job)
                                                      : rayCast(mesh, samples, params, job);
  if (!r.ok()) return r;
  if (r->empty())
    return Error(ErrorCode::kEmpty, "no sample point lies on the exterior surface").withContext(kStage);
  if (job) job->progress(1.0, kStage);
  return r;
}

}  // namespace specscan::core
