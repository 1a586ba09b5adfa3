#include "core/planning/surface_sampler.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/planning/parallel_chunks.h"

namespace specscan::core {
namespace {

constexpr size_t kMaxSamples = 50'000'000;

uint64_t splitmix64(uint64_t& x) {
  uint64_t z = (x += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

inline uint64_t rotl(uint64_t x, int k) {
  return (x << k) | (x >> (64 - k));
}

}  // namespace

Rng::Rng(uint64_t seed) {
  for (auto& s : s_) s = splitmix64(seed);
}

uint64_t Rng::next() {
  const uint64_t result = rotl(s_[1] * 5, 7) * 9;
  const uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = rotl(s_[3], 45);
  return result;
}

double Rng::uniform() {
  return static_cast<double>(next() >> 11) * 0x1.0p-53;
}

Eigen::Vector3d Rng::unitVector() {
  // Archimedes: z uniform in [-1, 1] and an azimuth give a uniform point on the sphere.
  const double z = 2.0 * uniform() - 1.0;
  const double phi = 2.0 * M_PI * uniform();
  const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
  return {r * std::cos(phi), r * std::sin(phi), z};
}

Result<void> sampleSurfaceInto(const Mesh& mesh, const SamplingParams& params, SurfaceSamples& out,
                               JobContext* job) {
  if (mesh.triangles.empty()) return Error(ErrorCode::kEmpty, "the mesh has no triangles to sample");
  std::vector<double> prefix(mesh.triangles.size());
  double total = 0.0;
  for (size_t t = 0; t < mesh.triangles.size(); ++t) {
    total += mesh.triangleArea(t);
    prefix[t] = total;
  }
  if (!(total > 0.0)) return Error(ErrorCode::kEmpty, "the mesh has zero surface area");

  size_t count = params.count;
  if (count == 0) {
    if (!(params.densityPerMm2 > 0.0) || !std::isfinite(params.densityPerMm2))
      return Error(ErrorCode::kInvalidArgument,
                   "give a positive sample count or a positive density (points/mm^2)");
    const double n = std::ceil(params.densityPerMm2 * total * 1e6);
    if (n > static_cast<double>(kMaxSamples))
      return Error(ErrorCode::kInvalidArgument, "a density of " + std::to_string(params.densityPerMm2) +
                                                    " points/mm^2 gives more than 50 million points");
    count = static_cast<size_t>(n);
  }
  if (count > kMaxSamples)
    return Error(ErrorCode::kInvalidArgument, "more than 50 million sample points requested");

  // The triangle of a draw is the first whose cumulative area exceeds it (upper_bound over the prefix sums).
  // A table of equal-width buckets over [0, total) narrows that search to the few triangles a bucket spans;
  // the answer is checked against its neighbours and searched in full when rounding put it outside, so the
  // draws and their triangles are exactly those of a plain binary search.
  const size_t buckets = std::max<size_t>(1, std::min(prefix.size(), size_t{1} << 22));
  const double bucketScale = static_cast<double>(buckets) / total;
  std::vector<size_t> bucketBegin(buckets + 1);
  for (size_t b = 0; b <= buckets; ++b)
    bucketBegin[b] =
        std::min(prefix.size(), static_cast<size_t>(std::upper_bound(prefix.begin(), prefix.end(),
                                                                     static_cast<double>(b) / bucketScale) -
                                                    prefix.begin()));
  const auto triangleOf = [&](double pick) -> size_t {
    const size_t b = std::min(buckets - 1, static_cast<size_t>(std::max(0.0, pick * bucketScale)));
    const size_t lo = bucketBegin[b], hi = std::min(prefix.size(), bucketBegin[b + 1] + 1);
    const size_t t =
        static_cast<size_t>(std::upper_bound(prefix.begin() + static_cast<std::ptrdiff_t>(lo),
                                             prefix.begin() + static_cast<std::ptrdiff_t>(hi), pick) -
                            prefix.begin());
    const bool valid = (t < hi || hi == prefix.size()) && (t == 0 || prefix[t - 1] <= pick);
    if (valid) return t;
    return static_cast<size_t>(std::upper_bound(prefix.begin(), prefix.end(), pick) - prefix.begin());
  };

  out.points.resize(count);
  out.triangles.resize(count);
  Rng rng(params.seed);
  // In batches: the draws (one stream, in order, so the cloud is the seed's on every machine) on this
  // thread, then the triangle look-ups and points, each sample from its own draws only, over the cores.
  constexpr size_t kBatch = size_t{1} << 16;
  std::vector<std::array<double, 3>> draws(std::min(count, kBatch));
  for (size_t first = 0; first < count; first += kBatch) {
    if (job) {
      if (job->cancelled()) return JobContext::cancelledError("sampling the surface");
      job->progress(static_cast<double>(first) / static_cast<double>(count), "sampling");
    }
    const size_t n = std::min(kBatch, count - first);
    for (size_t j = 0; j < n; ++j) {
      const double pick = rng.uniform() * total;
      const double r1 = rng.uniform();
      draws[j] = {pick, r1, rng.uniform()};
    }
    parallelChunks(n, 8192, [&](size_t begin, size_t end) {
      for (size_t j = begin; j < end; ++j) {
        const size_t t = std::min<size_t>(triangleOf(draws[j][0]), prefix.size() - 1);
        double r1 = draws[j][1], r2 = draws[j][2];
        if (r1 + r2 > 1.0) {  // reflect into the triangle: uniform barycentric coordinates
          r1 = 1.0 - r1;
          r2 = 1.0 - r2;
        }
        const auto& tri = mesh.triangles[t];
        const Eigen::Vector3d& a = mesh.vertices[tri[0]];
        out.points[first + j] = a + r1 * (mesh.vertices[tri[1]] - a) + r2 * (mesh.vertices[tri[2]] - a);
        out.triangles[first + j] = static_cast<int>(t);
      }
      return true;
    });
  }
  if (job) job->progress(1.0, "sampling");
  return {};
}

Result<SurfaceSamples> sampleSurface(const Mesh& mesh, const SamplingParams& params, JobContext* job) {
  SurfaceSamples out;
  if (auto ok = sampleSurfaceInto(mesh, params, out, job); !ok) return ok.error();
  return out;
}

}  // namespace specscan::core
