#include "core/mesh/demo_parts.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace specscan::core {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kDefaultResolution = 96;
constexpr int kMinResolution = 16;
constexpr int kMaxResolution = 1024;  // the bottle has ~2.9 M triangles at 1024
constexpr const char* kDemoPrefix = "demo:";

using Ring = std::vector<Eigen::Vector3d>;

// sign(v) * |v|^e: the superellipse parametrisation, odd in v so the outline stays symmetric.
double signedPow(double v, double e) {
  return std::copysign(std::pow(std::abs(v), e), v);
}

/// Closes a stack of rings (all of the same size, counter-clockwise seen from +z) between two pole
/// vertices into a sphere-like watertight mesh. Rings run from the bottom pole to the top pole, so
/// (along-ring) x (along-stack) points outward for every part we build here.
Mesh stitchRingStack(std::string name, const Eigen::Vector3d& bottomPole, const std::vector<Ring>& rings,
                     const Eigen::Vector3d& topPole) {
  assert(!rings.empty());
  const int n = static_cast<int>(rings.front().size());
  const int ringCount = static_cast<int>(rings.size());
  Mesh mesh;
  mesh.name = std::move(name);
  mesh.vertices.reserve(static_cast<size_t>(ringCount) * static_cast<size_t>(n) + 2);
  mesh.triangles.reserve(2 * static_cast<size_t>(ringCount) * static_cast<size_t>(n));

  mesh.vertices.push_back(bottomPole);
  for (const Ring& ring : rings) {
    assert(static_cast<int>(ring.size()) == n);
    mesh.vertices.insert(mesh.vertices.end(), ring.begin(), ring.end());
  }
  const int top = static_cast<int>(mesh.vertices.size());
  mesh.vertices.push_back(topPole);

  auto at = [n](int ring, int j) { return 1 + ring * n + (j % n); };
  // The bottom pole looks down (-z), so its fan runs clockwise seen from above.
  for (int j = 0; j < n; ++j) mesh.triangles.emplace_back(0, at(0, j + 1), at(0, j));
  for (int r = 0; r + 1 < ringCount; ++r) {
    for (int j = 0; j < n; ++j) {
      const int a = at(r, j), b = at(r, j + 1), c = at(r + 1, j + 1), d = at(r + 1, j);
      // Split each quad along its shorter diagonal: keeps slivers out of the strongly sheared
      // quads near the rim where the rings run almost vertically.
      const Eigen::Vector3d& va = mesh.vertices[static_cast<size_t>(a)];
      const Eigen::Vector3d& vb = mesh.vertices[static_cast<size_t>(b)];
      const Eigen::Vector3d& vc = mesh.vertices[static_cast<size_t>(c)];
      const Eigen::Vector3d& vd = mesh.vertices[static_cast<size_t>(d)];
      if ((vc - va).squaredNorm() <= (vd - vb).squaredNorm()) {
        mesh.triangles.emplace_back(a, b, c);
        mesh.triangles.emplace_back(a, c, d);
      } else {
        mesh.triangles.emplace_back(a, b, d);
        mesh.triangles.emplace_back(b, c, d);
      }
    }
  }
  for (int j = 0; j < n; ++j)
    mesh.triangles.emplace_back(at(ringCount - 1, j), at(ringCount - 1, j + 1), top);

  mesh.computeNormals();
  return mesh;
}

/// Parameters of a dome part: a superellipse footprint, height profile z = height * (1 - s^p)^(1/q)
/// over rings scaled by s about the apex point.
struct DomeSpec {
  double lengthX = 0.0;        ///< footprint extent along x, m
  double widthY = 0.0;         ///< footprint extent along y, m
  double height = 0.0;         ///< apex height, m
  double superellipseN = 2.0;  ///< 2 = ellipse, larger = squarer
  double taper = 0.0;          ///< relative width change per unit x/a: > 0 makes the +x end wider
  double apexX = 0.0;          ///< apex x as a fraction of the half length (negative = towards -x)
  double profileP = 2.0;
  double profileQ = 2.0;  ///< > 1 gives a vertical tangent at the rim
};

/// Footprint outline with `n` points spaced evenly by arc length, counter-clockwise from +x,
/// normalised so its bounding box is exactly lengthX x widthY centred on the origin.
std::vector<Eigen::Vector2d> footprintOutline(const DomeSpec& spec, int n) {
  // Even arc-length spacing matters: the superellipse parameter bunches points at the flanks
  // and leaves long edges at the corners, which would give needle triangles on the rim.
  const int dense = 64 * n;
  std::vector<Eigen::Vector2d> raw(static_cast<size_t>(dense) + 1);
  const double e = 2.0 / spec.superellipseN;
  for (int i = 0; i <= dense; ++i) {
    const double t = 2.0 * kPi * i / dense;
    const double x = signedPow(std::cos(t), e);
    const double y = signedPow(std::sin(t), e) * (1.0 + spec.taper * x);
    raw[static_cast<size_t>(i)] = Eigen::Vector2d(x, y);
  }
  std::vector<double> cumulative(raw.size(), 0.0);
  for (size_t i = 1; i < raw.size(); ++i) cumulative[i] = cumulative[i - 1] + (raw[i] - raw[i - 1]).norm();
  const double total = cumulative.back();

  std::vector<Eigen::Vector2d> outline(static_cast<size_t>(n));
  size_t seg = 1;
  for (int j = 0; j < n; ++j) {
    const double target = total * j / n;
    while (seg + 1 < raw.size() && cumulative[seg] < target) ++seg;
    const double span = cumulative[seg] - cumulative[seg - 1];
    const double f = span > 0.0 ? (target - cumulative[seg - 1]) / span : 0.0;
    outline[static_cast<size_t>(j)] = raw[seg - 1] + f * (raw[seg] - raw[seg - 1]);
  }

  Eigen::Vector2d lo = outline.front(), hi = outline.front();
  for (const auto& p : outline) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const Eigen::Vector2d centre = 0.5 * (lo + hi);
  const Eigen::Vector2d scale(spec.lengthX / (hi.x() - lo.x()), spec.widthY / (hi.y() - lo.y()));
  for (auto& p : outline) p = (p - centre).cwiseProduct(scale);
  return outline;
}

/// A convex dome over a flat base at z = 0. Each ring is the outline scaled by s towards the apex
/// point; a convex footprint scaled about an interior point keeps the rings nested, and a concave
/// decreasing height over that (convex) gauge keeps the solid convex.
Mesh makeDome(std::string name, const DomeSpec& spec, int resolution) {
  const int n = resolution;
  const std::vector<Eigen::Vector2d> outline = footprintOutline(spec, n);
  const Eigen::Vector2d apex(spec.apexX * 0.5 * spec.lengthX, 0.0);
  const int baseRings = std::max(2, n / 8);  // flat face: rings at s = 1/baseRings ... 1
  const int domeRings = std::max(4, n / 4);  // shell: rings from the rim up towards the apex

  auto ringAt = [&](double s, double z) {
    Ring ring(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
      const Eigen::Vector2d p = apex + s * (outline[static_cast<size_t>(j)] - apex);
      ring[static_cast<size_t>(j)] = Eigen::Vector3d(p.x(), p.y(), z);
    }
    return ring;
  };

  std::vector<Ring> rings;
  rings.reserve(static_cast<size_t>(baseRings + domeRings));
  for (int k = 1; k <= baseRings; ++k) rings.push_back(ringAt(static_cast<double>(k) / baseRings, 0.0));
  // Substituting s = sin(phi)^(2/p) turns the profile into z = H cos(phi)^(2/q): uniform phi then
  // spaces the rings evenly along the curve, dense near the steep rim where z changes fastest
  // with s, instead of leaving one tall sliver band there.
  for (int k = domeRings - 1; k >= 1; --k) {
    const double phi = 0.5 * kPi * k / domeRings;
    const double s = std::pow(std::sin(phi), 2.0 / spec.profileP);
    const double z = spec.height * std::pow(std::cos(phi), 2.0 / spec.profileQ);
    rings.push_back(ringAt(s, z));
  }
  return stitchRingStack(std::move(name), Eigen::Vector3d(apex.x(), apex.y(), 0.0), rings,
                         Eigen::Vector3d(apex.x(), apex.y(), spec.height));
}

/// Appends `segments` profile points (r, z) sampled from f(t), t in (0, 1] (the start point is
/// the previous section's end and is not repeated).
template <typename F>
void appendSection(std::vector<Eigen::Vector2d>& profile, int segments, F f) {
  for (int i = 1; i <= segments; ++i) profile.push_back(f(static_cast<double>(i) / segments));
}

int segmentsFor(double length, double spacing, int minimum) {
  return std::max(minimum, static_cast<int>(std::lround(length / spacing)));
}

}  // namespace

std::vector<std::string> demoPartNames() {
  return {"mirror", "mouse", "bottle", "ycb-bottle"};
}

bool isDemoSource(const std::string& source) {
  return source.rfind(kDemoPrefix, 0) == 0;
}

Mesh makeMirrorHousing(int resolution) {
  assert(resolution >= kMinResolution);
  resolution = std::max(resolution, kMinResolution);
  DomeSpec spec;
  spec.lengthX = 0.200;
  spec.widthY = 0.120;
  spec.height = 0.080;
  spec.superellipseN = 3.0;  // rounded-rectangle outline of a mirror glass
  spec.taper = 0.18;         // the outer (+x) end is wider than the end at the door
  spec.apexX = 0.10;         // the deepest point of the shell sits slightly towards the outer end
  spec.profileP = 2.5;       // fuller than an ellipsoid, but still convex
  spec.profileQ = 2.0;       // vertical side where the shell meets the mounting face
  return makeDome("demo:mirror", spec, resolution);
}

Mesh makeMouseShell(int resolution) {
  assert(resolution >= kMinResolution);
  resolution = std::max(resolution, kMinResolution);
  DomeSpec spec;
  spec.lengthX = 0.110;
  spec.widthY = 0.060;
  spec.height = 0.035;
  spec.superellipseN = 2.2;
  spec.taper = -0.10;  // front (+x) is the narrow end where the buttons sit; the palm end is wider
  spec.apexX = -0.30;  // the hump is towards the back (-x)
  spec.profileP = 2.0;
  spec.profileQ = 1.6;  // > 1: steep side walls meeting the flat bottom
  return makeDome("demo:mouse", spec, resolution);
}

Mesh makeBottle(int resolution) {
  assert(resolution >= kMinResolution);
  resolution = std::max(resolution, kMinResolution);
  const int n = resolution;

  constexpr double kBodyRadius = 0.035;
  constexpr double kNeckRadius = 0.0135;
  constexpr double kHeight = 0.250;
  constexpr double kHeelRadius = 0.006;
  constexpr double kCapEdgeRadius = 0.0015;  // a real cap edge is never knife-sharp
  constexpr double kShoulderStart = 0.165;
  constexpr double kShoulderEnd = 0.215;

  // Keep profile steps close to the spacing around the body so the quads are roughly square.
  const double spacing = 2.0 * kPi * kBodyRadius / n;
  std::vector<Eigen::Vector2d> profile;  // (r, z) from the bottom centre (excluded) to the top centre

  const double bottomFlat = kBodyRadius - kHeelRadius;
  appendSection(profile, segmentsFor(bottomFlat, spacing, 2),
                [&](double t) { return Eigen::Vector2d(bottomFlat * t, 0.0); });
  appendSection(profile, segmentsFor(0.5 * kPi * kHeelRadius, spacing, 4), [&](double t) {
    const double a = -0.5 * kPi + 0.5 * kPi * t;
    return Eigen::Vector2d(bottomFlat + kHeelRadius * std::cos(a), kHeelRadius + kHeelRadius * std::sin(a));
  });
  appendSection(profile, segmentsFor(kShoulderStart - kHeelRadius, spacing, 4), [&](double t) {
    return Eigen::Vector2d(kBodyRadius, kHeelRadius + (kShoulderStart - kHeelRadius) * t);
  });
  // Cosine blend: vertical tangent at both ends, so body, shoulder and neck join without a crease.
  appendSection(profile, segmentsFor(1.3 * (kShoulderEnd - kShoulderStart), spacing, 8), [&](double t) {
    const double r = kNeckRadius + (kBodyRadius - kNeckRadius) * 0.5 * (1.0 + std::cos(kPi * t));
    return Eigen::Vector2d(r, kShoulderStart + (kShoulderEnd - kShoulderStart) * t);
  });
  const double neckTop = kHeight - kCapEdgeRadius;
  appendSection(profile, segmentsFor(neckTop - kShoulderEnd, spacing, 4), [&](double t) {
    return Eigen::Vector2d(kNeckRadius, kShoulderEnd + (neckTop - kShoulderEnd) * t);
  });
  appendSection(profile, segmentsFor(0.5 * kPi * kCapEdgeRadius, spacing, 2), [&](double t) {
    const double a = 0.5 * kPi * t;
    return Eigen::Vector2d(kNeckRadius - kCapEdgeRadius + kCapEdgeRadius * std::cos(a),
                           neckTop + kCapEdgeRadius * std::sin(a));
  });
  const double capFlat = kNeckRadius - kCapEdgeRadius;
  // The last cap ring stays off the axis (t < 1): the top pole closes it.
  const int capSegments = segmentsFor(capFlat, spacing, 2);
  for (int i = 1; i < capSegments; ++i)
    profile.emplace_back(capFlat * (1.0 - static_cast<double>(i) / capSegments), kHeight);

  std::vector<Ring> rings;
  rings.reserve(profile.size());
  for (const auto& rz : profile) {
    Ring ring(static_cast<size_t>(n));
    for (int j = 0; j < n; ++j) {
      const double a = 2.0 * kPi * j / n;
      ring[static_cast<size_t>(j)] = Eigen::Vector3d(rz.x() * std::cos(a), rz.x() * std::sin(a), rz.y());
    }
    rings.push_back(std::move(ring));
  }
  return stitchRingStack("demo:bottle", Eigen::Vector3d::Zero(), rings, Eigen::Vector3d(0.0, 0.0, kHeight));
}

Result<Mesh> makeGeneratedDemoPart(const std::string& name, int resolution) {
  // Callers may pass the source string as typed ("demo:mirror") or the bare name.
  const std::string bare =
      isDemoSource(name) ? name.substr(std::char_traits<char>::length(kDemoPrefix)) : name;
  const bool generated = bare == "mirror" || bare == "mouse" || bare == "bottle";
  if (!generated) {
    if (bare == "ycb-bottle") {
      return makeError(
          ErrorCode::kNotFound,
          "demo part 'ycb-bottle' is not generated: it is a shipped file loaded by the mesh loader");
    }
    std::string valid;
    for (const auto& n : demoPartNames()) valid += (valid.empty() ? "" : ", ") + n;
    return makeError(ErrorCode::kNotFound, "unknown demo part '" + bare + "'; valid names: " + valid +
                                               " (ycb-bottle is a shipped file loaded by the mesh loader)");
  }
  // The name is checked first so a typo is reported as such even with a bad resolution.
  if (resolution == 0) resolution = kDefaultResolution;
  if (resolution < kMinResolution || resolution > kMaxResolution) {
    return makeError(ErrorCode::kInvalidArgument,
                     "demo part resolution " + std::to_string(resolution) + " is outside " +
                         std::to_string(kMinResolution) + ".." + std::to_string(kMaxResolution) +
                         " segments (0 = default " + std::to_string(kDefaultResolution) + ")");
  }
  if (bare == "mirror") return makeMirrorHousing(resolution);
  if (bare == "mouse") return makeMouseShell(resolution);
  return makeBottle(resolution);
}

}  // namespace specscan::core
