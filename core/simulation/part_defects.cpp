#include "core/simulation/part_defects.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/geometry/ray_caster.h"
#include "core/planning/surface_sampler.h"

namespace specscan::core {

namespace {

constexpr const char* kFormat = "specscan-defects";
constexpr int kVersion = 1;

double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  double t = len2 > 0.0 ? (p - a).dot(ab) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

bool finite3(const Eigen::Vector3d& v) {
  return v.allFinite();
}

Error invalid(const std::string& field, const std::string& what) {
  return Error(ErrorCode::kInvalidArgument, field + " " + what);
}

nlohmann::json vecToJson(const Eigen::Vector3d& v) {
  return nlohmann::json::array({v.x(), v.y(), v.z()});
}

// Reads a required field; the error names the full field path so a user can find it in the file.
Result<Eigen::Vector3d> readVec(const nlohmann::json& obj, const std::string& key, const std::string& path) {
  auto it = obj.find(key);
  if (it == obj.end()) return Error(ErrorCode::kCorruptData, path + "." + key + ": missing");
  const nlohmann::json& a = *it;
  if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number())
    return Error(ErrorCode::kCorruptData, path + "." + key + ": expected an array of 3 numbers");
  return Eigen::Vector3d(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
}

Result<double> readNumber(const nlohmann::json& obj, const std::string& key, const std::string& path) {
  auto it = obj.find(key);
  if (it == obj.end()) return Error(ErrorCode::kCorruptData, path + "." + key + ": missing");
  if (!it->is_number()) return Error(ErrorCode::kCorruptData, path + "." + key + ": expected a number");
  return it->get<double>();
}

Eigen::Vector3d faceNormal(const Mesh& mesh, int t) {
  if (static_cast<size_t>(t) < mesh.faceNormals.size() && mesh.faceNormals[t].squaredNorm() > 0.5)
    return mesh.faceNormals[t];
  const Eigen::Vector3i& tri = mesh.triangles[t];
  const Eigen::Vector3d n =
      (mesh.vertices[tri[1]] - mesh.vertices[tri[0]]).cross(mesh.vertices[tri[2]] - mesh.vertices[tri[0]]);
  const double len = n.norm();
  return len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitZ();
}

// The hit point recomputed in double precision from the triangle and barycentrics, so the stored point lies
// on the triangle to ~1e-17 m rather than Embree's float precision.
Eigen::Vector3d exactPoint(const Mesh& mesh, const RayHit& hit) {
  const Eigen::Vector3i& tri = mesh.triangles[hit.triangle];
  return (1.0 - hit.u - hit.v) * mesh.vertices[tri[0]] + hit.u * mesh.vertices[tri[1]] +
         hit.v * mesh.vertices[tri[2]];
}

double drawRange(Rng& rng, double lo, double hi) {
  return lo + (hi - lo) * rng.uniform();
}

}  // namespace

const char* defectTypeName(DefectType type) {
  switch (type) {
    case DefectType::kScratch:
      return "scratch";
    case DefectType::kDent:
      return "dent";
    case DefectType::kDust:
      return "dust";
  }
  return "unknown";
}

double PartDefect::distanceTo(const Eigen::Vector3d& p) const {
  if (type == DefectType::kScratch) {
    double best = std::numeric_limits<double>::infinity();
    if (points.size() == 1) best = (p - points[0]).norm();
    for (size_t i = 1; i < points.size(); ++i)
      best = std::min(best, pointSegmentDistance(p, points[i - 1], points[i]));
    return std::max(0.0, best - 0.5 * width);
  }
  return std::max(0.0, (p - centre).norm() - radius);
}

Eigen::Vector3d PartDefect::boundingCentre() const {
  if (type != DefectType::kScratch || points.empty()) return centre;
  Eigen::AlignedBox3d box;
  for (const auto& q : points) box.extend(q);
  return box.center();
}

double PartDefect::boundingRadius() const {
  if (type != DefectType::kScratch || points.empty()) return radius;
  const Eigen::Vector3d c = boundingCentre();
  double r = 0.0;
  for (const auto& q : points) r = std::max(r, (q - c).norm());
  return r + 0.5 * width;
}

double PartDefect::length() const {
  if (type != DefectType::kScratch) return 2.0 * radius;
  double len = 0.0;
  for (size_t i = 1; i < points.size(); ++i) len += (points[i] - points[i - 1]).norm();
  return len;
}

Result<void> validatePartDefects(const PartDefects& defects) {
  for (size_t i = 0; i < defects.defects.size(); ++i) {
    const PartDefect& d = defects.defects[i];
    const std::string f = "defects[" + std::to_string(i) + "]";
    if (d.type == DefectType::kScratch) {
      if (d.points.size() < 2) return invalid(f + ".points", "needs at least 2 points");
      for (size_t k = 0; k < d.points.size(); ++k)
        if (!finite3(d.points[k])) return invalid(f + ".points[" + std::to_string(k) + "]", "is not finite");
      if (!(d.width > 0.0) || !std::isfinite(d.width)) return invalid(f + ".width", "must be positive");
      if (!(d.depth >= 0.0) || !std::isfinite(d.depth)) return invalid(f + ".depth", "must be >= 0");
    } else {
      if (!finite3(d.centre)) return invalid(f + ".centre", "is not finite");
      if (!(d.radius > 0.0) || !std::isfinite(d.radius)) return invalid(f + ".radius", "must be positive");
      if (d.type == DefectType::kDent && (!(d.depth >= 0.0) || !std::isfinite(d.depth)))
        return invalid(f + ".depth", "must be >= 0");
    }
  }
  return {};
}

std::string partDefectsToJson(const PartDefects& defects) {
  nlohmann::json root;
  root["format"] = kFormat;
  root["version"] = kVersion;
  root["units"] = "m";
  nlohmann::json list = nlohmann::json::array();
  for (const PartDefect& d : defects.defects) {
    nlohmann::json j;
    j["type"] = defectTypeName(d.type);
    if (d.type == DefectType::kScratch) {
      nlohmann::json pts = nlohmann::json::array();
      for (const auto& p : d.points) pts.push_back(vecToJson(p));
      j["points"] = pts;
      j["width"] = d.width;
      j["depth"] = d.depth;
    } else {
      j["centre"] = vecToJson(d.centre);
      j["radius"] = d.radius;
      if (d.type == DefectType::kDent) j["depth"] = d.depth;
    }
    list.push_back(j);
  }
  root["defects"] = list;
  return root.dump(2);
}

Result<PartDefects> partDefectsFromJson(const std::string& text) {
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    return Error(ErrorCode::kCorruptData, std::string("not valid JSON: ") + e.what());
  }
  if (!root.is_object()) return Error(ErrorCode::kCorruptData, "top level: expected an object");
  auto fmt = root.find("format");
  if (fmt == root.end() || !fmt->is_string() || fmt->get<std::string>() != kFormat)
    return Error(ErrorCode::kCorruptData, "format: expected \"specscan-defects\"");
  auto ver = root.find("version");
  if (ver == root.end() || !ver->is_number_integer())
    return Error(ErrorCode::kCorruptData, "version: expected an integer");
  if (ver->get<long long>() != kVersion)
    return Error(ErrorCode::kUnsupportedFormat,
                 "version: " + std::to_string(ver->get<long long>()) + " is not supported (expected 1)");
  auto units = root.find("units");
  if (units != root.end() && (!units->is_string() || units->get<std::string>() != "m"))
    return Error(ErrorCode::kCorruptData, "units: only \"m\" is supported");
  auto list = root.find("defects");
  if (list == root.end() || !list->is_array())
    return Error(ErrorCode::kCorruptData, "defects: expected an array");

  PartDefects out;
  for (size_t i = 0; i < list->size(); ++i) {
    const nlohmann::json& j = (*list)[i];
    const std::string f = "defects[" + std::to_string(i) + "]";
    if (!j.is_object()) return Error(ErrorCode::kCorruptData, f + ": expected an object");
    auto type = j.find("type");
    if (type == j.end() || !type->is_string())
      return Error(ErrorCode::kCorruptData, f + ".type: expected \"scratch\", \"dent\" or \"dust\"");
    const std::string t = type->get<std::string>();
    PartDefect d;
    if (t == "scratch") {
      d.type = DefectType::kScratch;
      auto pts = j.find("points");
      if (pts == j.end() || !pts->is_array())
        return Error(ErrorCode::kCorruptData, f + ".points: expected an array of [x, y, z]");
      for (size_t k = 0; k < pts->size(); ++k) {
        const nlohmann::json& a = (*pts)[k];
        if (!a.is_array() || a.size() != 3 || !a[0].is_number() || !a[1].is_number() || !a[2].is_number())
          return Error(ErrorCode::kCorruptData,
                       f + ".points[" + std::to_string(k) + "]: expected an array of 3 numbers");
        d.points.emplace_back(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
      }
      auto w = readNumber(j, "width", f);
      if (!w) return w.error();
      auto dp = readNumber(j, "depth", f);
      if (!dp) return dp.error();
      d.width = *w;
      d.depth = *dp;
    } else if (t == "dent" || t == "dust") {
      d.type = t == "dent" ? DefectType::kDent : DefectType::kDust;
      auto c = readVec(j, "centre", f);
      if (!c) return c.error();
      auto r = readNumber(j, "radius", f);
      if (!r) return r.error();
      d.centre = *c;
      d.radius = *r;
      if (d.type == DefectType::kDent) {
        auto dp = readNumber(j, "depth", f);
        if (!dp) return dp.error();
        d.depth = *dp;
      }
    } else {
      return Error(ErrorCode::kCorruptData, f + ".type: \"" + t + "\" is not scratch, dent or dust");
    }
    out.defects.push_back(std::move(d));
  }
  if (auto v = validatePartDefects(out); !v) return v.error();
  return out;
}

Result<PartDefects> loadPartDefects(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::error_code ec;
    if (std::filesystem::exists(path, ec))
      return Error(ErrorCode::kUnreadable, "cannot open the defects file").withContext("loading " + path);
    return Error(ErrorCode::kNotFound, "the defects file does not exist").withContext("loading " + path);
  }
  std::stringstream ss;
  ss << in.rdbuf();
  if (in.bad())
    return Error(ErrorCode::kUnreadable, "cannot read the defects file").withContext("loading " + path);
  return partDefectsFromJson(ss.str()).withContext("loading " + path);
}

Result<void> savePartDefects(const PartDefects& defects, const std::string& path) {
  if (auto v = validatePartDefects(defects); !v) return Result<void>(v.error()).withContext("saving " + path);
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Error(ErrorCode::kIoError, "cannot create the file").withContext("saving " + path);
  out << partDefectsToJson(defects) << '\n';
  out.flush();
  if (!out) return Error(ErrorCode::kIoError, "writing failed").withContext("saving " + path);
  return {};
}

Result<PartDefects> generateRandomDefects(const Mesh& mesh, const DefectCounts& counts,
                                          const DefectSizeRanges& r, uint64_t seed) {
  const std::string stage = "generating random defects";
  if (counts.scratches < 0 || counts.dents < 0 || counts.dust < 0)
    return Error(ErrorCode::kInvalidArgument, "counts must be >= 0").withContext(stage);
  struct Range {
    const char* name;
    double lo, hi;
    bool allowZero;
  };
  const Range ranges[] = {{"scratchLength", r.scratchLengthMin, r.scratchLengthMax, false},
                          {"scratchWidth", r.scratchWidthMin, r.scratchWidthMax, false},
                          {"scratchDepth", r.scratchDepthMin, r.scratchDepthMax, true},
                          {"dentRadius", r.dentRadiusMin, r.dentRadiusMax, false},
                          {"dentDepth", r.dentDepthMin, r.dentDepthMax, true},
                          {"dustRadius", r.dustRadiusMin, r.dustRadiusMax, false}};
  for (const Range& g : ranges) {
    if (!std::isfinite(g.lo) || !std::isfinite(g.hi) || g.lo > g.hi || g.lo < 0.0 ||
        (!g.allowZero && g.lo <= 0.0))
      return Error(ErrorCode::kInvalidArgument, std::string(g.name) + ": needs 0 < min <= max (got " +
                                                    std::to_string(g.lo) + ", " + std::to_string(g.hi) + ")")
          .withContext(stage);
  }
  if (!(r.scratchStep > 0.0) || !std::isfinite(r.scratchStep))
    return Error(ErrorCode::kInvalidArgument, "scratchStep must be positive").withContext(stage);
  if (!(r.scratchMaxTurnRad >= 0.0) || !std::isfinite(r.scratchMaxTurnRad))
    return Error(ErrorCode::kInvalidArgument, "scratchMaxTurnRad must be >= 0").withContext(stage);
  if (mesh.empty()) return Error(ErrorCode::kEmpty, "the mesh has no triangles").withContext(stage);

  PartDefects out;
  const int total = counts.scratches + counts.dents + counts.dust;
  if (total == 0) return out;

  // Spare samples let a scratch that cannot grow be redrawn without changing the draws of later defects'
  // kinds.
  SamplingParams sp;
  sp.count = static_cast<size_t>(total) * 4 + 64;
  sp.seed = seed;
  auto samples = sampleSurface(mesh, sp);
  if (!samples) return Result<PartDefects>(samples.error()).withContext(stage);
  auto caster = RayCaster::build(mesh);
  if (!caster) return Result<PartDefects>(caster.error()).withContext(stage);

  Rng rng(seed ^ 0x9e3779b97f4a7c15ULL);
  size_t next = 0;
  auto nextSample = [&](Eigen::Vector3d& p, int& tri) {
    if (next >= samples->size()) return false;
    p = samples->points[next];
    tri = samples->triangles[next];
    ++next;
    return true;
  };

  for (int s = 0; s < counts.scratches; ++s) {
    PartDefect d;
    d.type = DefectType::kScratch;
    const double length = drawRange(rng, r.scratchLengthMin, r.scratchLengthMax);
    d.width = drawRange(rng, r.scratchWidthMin, r.scratchWidthMax);
    d.depth = drawRange(rng, r.scratchDepthMin, r.scratchDepthMax);
    bool placed = false;
    while (!placed) {
      Eigen::Vector3d p;
      int tri = -1;
      if (!nextSample(p, tri))
        return Error(ErrorCode::kInternal, "could not grow a scratch on the surface (too small a part?)")
            .withContext(stage);
      Eigen::Vector3d n = faceNormal(mesh, tri);
      Eigen::Vector3d u = rng.unitVector();
      Eigen::Vector3d t = u - u.dot(n) * n;
      if (t.norm() < 1e-6) t = n.unitOrthogonal();
      t.normalize();
      d.points.assign(1, p);
      double remaining = length;
      while (remaining > 1e-9) {
        const double step = std::min(r.scratchStep, remaining);
        const Eigen::Vector3d q = p + step * t;
        // Re-project along the local normal: start a step above the surface and look down two steps, so the
        // curvature over one step (far below a step for the demo parts) stays inside the search interval.
        const RayHit hit = caster->intersect(q + n * step, -n, 0.0, 2.0 * step);
        if (!hit.hit) break;
        const Eigen::Vector3d pn = exactPoint(mesh, hit);
        const double moved = (pn - p).norm();
        if (moved < 1e-9) break;
        const Eigen::Vector3d nn = faceNormal(mesh, hit.triangle);
        if (nn.dot(n) < 0.5) break;  // folded over an edge of the part: end the scratch
        const double turn = (2.0 * rng.uniform() - 1.0) * r.scratchMaxTurnRad;
        Eigen::Vector3d tn = Eigen::AngleAxisd(turn, nn) * ((pn - p) / moved);
        tn -= tn.dot(nn) * nn;
        if (tn.norm() < 1e-9) break;
        t = tn.normalized();
        n = nn;
        p = pn;
        d.points.push_back(p);
        remaining -= moved;
      }
      placed = d.points.size() >= 2;
    }
    out.defects.push_back(std::move(d));
  }
  for (int s = 0; s < counts.dents + counts.dust; ++s) {
    PartDefect d;
    int tri = -1;
    if (!nextSample(d.centre, tri))
      return Error(ErrorCode::kInternal, "ran out of surface samples").withContext(stage);
    if (s < counts.dents) {
      d.type = DefectType::kDent;
      d.radius = drawRange(rng, r.dentRadiusMin, r.dentRadiusMax);
      d.depth = drawRange(rng, r.dentDepthMin, r.dentDepthMax);
    } else {
      d.type = DefectType::kDust;
      d.radius = drawRange(rng, r.dustRadiusMin, r.dustRadiusMax);
    }
    out.defects.push_back(std::move(d));
  }
  return out;
}

}  // namespace specscan::core
