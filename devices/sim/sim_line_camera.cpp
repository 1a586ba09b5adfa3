#include "devices/sim/sim_line_camera.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "core/geometry/ray_caster.h"

namespace specscan::devices {

namespace {

uint64_t splitmix64(uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Zero-mean, unit-variance noise from one 64-bit hash: the sum of four 16-bit uniforms (Irwin-Hall) is close
// enough to Gaussian for sensor noise and far cheaper than Box-Muller; keyed per pixel so threads and line
// order cannot change the image.
inline double gaussFromHash(uint64_t h) {
  const double s =
      static_cast<double>((h & 0xffff) + ((h >> 16) & 0xffff) + ((h >> 32) & 0xffff) + (h >> 48));
  return (s / 65536.0 - 2.0) * 1.7320508075688772;  // var of the sum of 4 U(0,1) is 1/3
}

inline double uniformFromHash(uint64_t h) {
  return static_cast<double>(h >> 11) * (1.0 / 9007199254740992.0);
}

struct TriangleData {
  Eigen::Vector3d a, g1, g2;   // barycentrics of a point p in the plane: u = (p-a).g1, v = (p-a).g2
  Eigen::Vector3d n;           // unit face normal
  double d = 0.0;              // n.a
  Eigen::Vector3d na, nb, nc;  // vertex normals
};

struct SimDefect {
  core::DefectType type;
  Eigen::Vector3d centre;
  double radius = 0.0;  // footprint radius or scratch half width
  std::vector<Eigen::Vector3d> points;
  Eigen::Vector3d boundCentre;
  double boundRadius = 0.0;
  double depthFactor = 1.0;
};

struct PixelHit {
  int tri = -1;
  Eigen::Vector3d p;
  double dist = 0.0;
};

}  // namespace

struct SimLineCamera::Impl {
  core::RayCaster caster;
  std::vector<TriangleData> tris;
  std::vector<SimDefect> defects;
  explicit Impl(core::RayCaster c) : caster(std::move(c)) {}
};

core::Result<std::unique_ptr<SimLineCamera>> SimLineCamera::create(std::string name, core::Mesh part,
                                                                   core::PartDefects defects,
                                                                   SimLineCameraParams params,
                                                                   std::shared_ptr<const Strobe> strobe) {
  const std::string stage = "creating simulated line camera";
  if (auto v = params.optics.validate(); !v)
    return core::Result<std::unique_ptr<SimLineCamera>>(v.error()).withContext(stage);
  if (params.limits.sensorWidthPx != params.optics.pixels)
    return core::Error(core::ErrorCode::kInvalidArgument, "limits.sensorWidthPx must equal optics.pixels")
        .withContext(stage);
  if (params.threads < 1 || params.blockPx < 1 || params.queueCapacity < 1)
    return core::Error(core::ErrorCode::kInvalidArgument, "threads, blockPx and queueCapacity must be >= 1")
        .withContext(stage);
  const DarkFieldParams& df = params.darkField;
  if (!(df.referenceExposureS > 0.0) || !(df.noiseSigma >= 0.0) || !(df.specularLobeRad > 0.0) ||
      !std::isfinite(df.lightAngleRad))
    return core::Error(core::ErrorCode::kInvalidArgument,
                       "darkField: referenceExposureS and specularLobeRad must be > 0, noiseSigma >= 0")
        .withContext(stage);
  if (auto v = core::validatePartDefects(defects); !v)
    return core::Result<std::unique_ptr<SimLineCamera>>(v.error()).withContext(stage);
  if (part.empty())
    return core::Error(core::ErrorCode::kEmpty, "the part mesh has no triangles").withContext(stage);
  if (part.faceNormals.size() != part.triangles.size() || part.vertexNormals.size() != part.vertices.size())
    part.computeNormals();

  auto caster = core::RayCaster::build(part);
  if (!caster) return core::Result<std::unique_ptr<SimLineCamera>>(caster.error()).withContext(stage);
  auto impl = std::make_unique<Impl>(std::move(*caster));

  impl->tris.resize(part.triangles.size());
  for (size_t t = 0; t < part.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = part.triangles[t];
    TriangleData& td = impl->tris[t];
    td.a = part.vertices[tri[0]];
    const Eigen::Vector3d e1 = part.vertices[tri[1]] - td.a;
    const Eigen::Vector3d e2 = part.vertices[tri[2]] - td.a;
    Eigen::Vector3d n = e1.cross(e2);
    const double len = n.norm();
    n = len > 0.0 ? Eigen::Vector3d(n / len) : Eigen::Vector3d::UnitZ();
    td.n = n;
    td.d = n.dot(td.a);
    const Eigen::Vector3d c1 = e2.cross(n), c2 = n.cross(e1);
    const double s1 = e1.dot(c1), s2 = e2.dot(c2);
    td.g1 = std::abs(s1) > 0.0 ? Eigen::Vector3d(c1 / s1) : Eigen::Vector3d::Zero();
    td.g2 = std::abs(s2) > 0.0 ? Eigen::Vector3d(c2 / s2) : Eigen::Vector3d::Zero();
    auto vn = [&](int i) {
      const Eigen::Vector3d& v = part.vertexNormals[tri[i]];
      return v.squaredNorm() > 0.5 ? v : n;
    };
    td.na = vn(0);
    td.nb = vn(1);
    td.nc = vn(2);
  }
  for (const core::PartDefect& d : defects.defects) {
    SimDefect s;
    s.type = d.type;
    s.centre = d.centre;
    s.points = d.points;
    s.radius = d.type == core::DefectType::kScratch ? 0.5 * d.width : d.radius;
    s.boundCentre = d.boundingCentre();
    s.boundRadius = d.boundingRadius();
    if (d.type == core::DefectType::kScratch) s.depthFactor = 0.6 + 0.4 * std::min(1.0, d.depth / 10.0e-6);
    impl->defects.push_back(std::move(s));
  }
  return std::unique_ptr<SimLineCamera>(new SimLineCamera(
      std::move(name), std::move(defects), std::move(params), std::move(strobe), std::move(impl)));
}

SimLineCamera::SimLineCamera(std::string name, core::PartDefects defects, SimLineCameraParams params,
                             std::shared_ptr<const Strobe> strobe, std::unique_ptr<Impl> impl)
    : name_(std::move(name)),
      defects_(std::move(defects)),
      params_(std::move(params)),
      strobe_(std::move(strobe)),
      impl_(std::move(impl)) {
  config_.widthPx = params_.limits.sensorWidthPx;
  lossP_ = params_.packetLossProbability;
  resendP_ = params_.resendSuccessProbability;
}

SimLineCamera::~SimLineCamera() {
  stop();
}

core::Result<void> SimLineCamera::connect() {
  std::lock_guard<std::mutex> lock(mutex_);
  if (failConnect_) {
    connected_ = false;
    return core::Error(core::ErrorCode::kDeviceError, "the camera does not answer (injected)")
        .withContext("connecting " + name_);
  }
  connected_ = true;
  return {};
}

void SimLineCamera::disconnect() {
  stop();
  std::lock_guard<std::mutex> lock(mutex_);
  connected_ = false;
}

DeviceStatus SimLineCamera::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  DeviceStatus s;
  if (connected_) {
    s.state = ConnectionState::kConnected;
  } else {
    s.state = ConnectionState::kDisconnected;
    s.reason = failConnect_ ? "the camera does not answer" : "not connected";
    s.nextStep = "check the camera's network cable and power";
  }
  return s;
}

core::Result<void> SimLineCamera::configure(const LineCameraConfig& config) {
  if (running_.load())
    return core::Error(core::ErrorCode::kDeviceError, "stop the acquisition before configuring")
        .withContext("configuring " + name_);
  if (auto v = validateLineCameraConfig(config, params_.limits); !v)
    return std::move(v).withContext("configuring " + name_);
  std::lock_guard<std::mutex> lock(mutex_);
  config_ = config;
  return {};
}

LineCameraConfig SimLineCamera::config() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return config_;
}

bool SimLineCamera::setPoseSource(PoseFn T_part_camera) {
  if (running_.load()) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  pose_ = std::move(T_part_camera);
  return true;
}

bool SimLineCamera::setLineTriggerSource(LineTriggerFn lineTime) {
  if (running_.load()) return false;
  std::lock_guard<std::mutex> lock(mutex_);
  lineTrigger_ = std::move(lineTime);
  return true;
}

void SimLineCamera::setAcquisitionStartTime(double timeS) {
  std::lock_guard<std::mutex> lock(mutex_);
  startTime_ = timeS;
}

void SimLineCamera::setConnectFailure(bool fail) {
  std::lock_guard<std::mutex> lock(mutex_);
  failConnect_ = fail;
}

void SimLineCamera::setPacketLoss(double lossProbability, double resendSuccessProbability) {
  std::lock_guard<std::mutex> lock(mutex_);
  lossP_ = std::clamp(lossProbability, 0.0, 1.0);
  resendP_ = std::clamp(resendSuccessProbability, 0.0, 1.0);
}

core::Result<LineFrame> SimLineCamera::renderFrame(double startTime, int lines, uint64_t frameId) const {
  LineCameraConfig cfg = config();
  if (lines <= 0) lines = cfg.linesPerFrame;
  if (lines > params_.limits.maxLinesPerFrame)
    return core::Error(core::ErrorCode::kInvalidArgument,
                       "lines " + std::to_string(lines) + " exceeds the maximum of " +
                           std::to_string(params_.limits.maxLinesPerFrame));
  std::vector<double> times(static_cast<size_t>(lines));
  for (int j = 0; j < lines; ++j) times[j] = startTime + j / cfg.lineRateHz;
  return renderFrameAt(times, frameId);
}

core::Result<LineFrame> SimLineCamera::renderFrameAt(const std::vector<double>& lineTimes,
                                                     uint64_t frameId) const {
  LineCameraConfig cfg;
  PoseFn pose;
  double lossP, resendP;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cfg = config_;
    pose = pose_;
    lossP = lossP_;
    resendP = resendP_;
  }
  if (!pose)
    return core::Error(core::ErrorCode::kInvalidArgument, "no camera pose source set")
        .withContext("rendering");
  if (lineTimes.empty())
    return core::Error(core::ErrorCode::kInvalidArgument, "zero lines").withContext("rendering");
  uint64_t resent = 0;
  return renderWith(cfg, lineTimes, pose, frameId, lossP, resendP, &resent);
}

core::Result<LineFrame> SimLineCamera::renderWith(const LineCameraConfig& cfg,
                                                  const std::vector<double>& lineTimes, const PoseFn& poseFn,
                                                  uint64_t frameId, double lossP, double resendP,
                                                  uint64_t* resentOut) const {
  const int W = cfg.widthPx;
  const int L = static_cast<int>(lineTimes.size());
  const core::CameraOptics& op = params_.optics;
  const DarkFieldParams& df = params_.darkField;
  const double f = op.focalLengthM;
  const int fullScale = linePixelFormatMax(cfg.pixelFormat);

  const size_t N = static_cast<size_t>(W) * L;
  const bool truth = params_.groundTruth;
  const bool points = truth && params_.truthPoints;
  // Every entry of the buffers is written by the render workers (lost lines included), in parallel, so a
  // recycled frame's old contents need no clearing.
  LineFrame frame = takeFrame(N, truth, points);
  frame.id = frameId;
  frame.startTime = lineTimes.front();
  frame.lineRateHz = L > 1 ? (L - 1) / std::max(1e-12, lineTimes.back() - lineTimes.front()) : cfg.lineRateHz;
  frame.width = W;
  frame.offsetX = cfg.offsetXPx;
  frame.lines = L;
  frame.pixelFormat = cfg.pixelFormat;
  frame.simulated = true;
  frame.missingLines = 0;
  frame.incomplete = false;
  const float kNaN = std::numeric_limits<float>::quiet_NaN();

  // Poses, light and packet fate per line, on this thread: the callbacks need not be thread-safe.
  std::vector<Eigen::Isometry3d, Eigen::aligned_allocator<Eigen::Isometry3d>> poses(L);
  std::vector<double> light(L);
  std::vector<char> lost(L, 0);
  const double exposureGain = cfg.exposureS / df.referenceExposureS;
  uint64_t resent = 0;
  const uint64_t frameKey = splitmix64(params_.seed ^ splitmix64(frameId + 0x1234567ULL));
  for (int j = 0; j < L; ++j) {
    poses[j] = poseFn(lineTimes[j] + 0.5 * cfg.exposureS);
    light[j] = strobe_ ? strobe_->lightFraction(lineTimes[j], cfg.exposureS) * exposureGain : 0.0;
    if (lossP > 0.0) {
      const uint64_t h =
          splitmix64(frameKey ^ (0xabcdefULL + static_cast<uint64_t>(j) * 0x9e3779b97f4a7c15ULL));
      if (uniformFromHash(h) < lossP) {
        if (uniformFromHash(splitmix64(h)) < resendP)
          ++resent;
        else
          lost[j] = 1;
      }
    }
  }
  *resentOut = resent;

  // Per-pixel constants of the lens along the line (camera frame).
  std::vector<double> ys(W), vignette(W);
  for (int i = 0; i < W; ++i) {
    const double y = (cfg.offsetXPx + i + 0.5 - 0.5 * op.pixels) * op.pixelSizeM;
    ys[i] = y;
    const double c = f / std::sqrt(f * f + y * y);
    vignette[i] = df.vignetting ? c * c * c * c : 1.0;
  }
  const Eigen::Vector3d toLightCam(std::sin(df.lightAngleRad), 0.0, -std::cos(df.lightAngleRad));
  const double invLobe2 = 1.0 / (df.specularLobeRad * df.specularLobeRad);
  const double halfFootPerM = 0.5 * op.pixelSizeM / f;  // half pixel footprint per metre of range
  const Impl& im = *impl_;
  const int block = params_.blockPx;

  auto renderLine = [&](int j, std::vector<PixelHit>& hits, std::vector<int>& cands) {
    const Eigen::Isometry3d& T = poses[j];
    const Eigen::Vector3d o = T.translation();
    const Eigen::Matrix3d R = T.linear();
    const Eigen::Vector3d dz = R.col(2) * f, dy = R.col(1);
    const Eigen::Vector3d l = R * toLightCam;
    uint16_t* out = frame.data.data() + static_cast<size_t>(j) * W;
    const uint64_t lineKey = splitmix64(frameKey + static_cast<uint64_t>(j) * 0xd1b54a32d192ed03ULL);

    float* tp = points ? frame.truthPoints.data() + 3 * static_cast<size_t>(j) * W : nullptr;
    int32_t* tid = truth ? frame.truthDefectId.data() + static_cast<size_t>(j) * W : nullptr;
    if (lost[j]) {  // delivered as zeros, no truth (nothing arrived)
      std::fill(out, out + W, uint16_t{0});
      if (tid) std::fill(tid, tid + W, -1);
      if (tp) std::fill(tp, tp + 3 * W, kNaN);
      return;
    }

    // Pass 1: where each pixel's ray meets the part. Rays are cast every `block` pixels; in between, when
    // both ends hit the same (planar, convex) triangle, every ray of the wedge hits it too: intersect its
    // plane.
    auto planeHit = [&](int i, int tri) {
      const TriangleData& td = im.tris[tri];
      const Eigen::Vector3d d = dz + ys[i] * dy;
      const double denom = td.n.dot(d);
      PixelHit h;
      if (std::abs(denom) < 1e-300) return h;
      const double t = (td.d - td.n.dot(o)) / denom;
      h.tri = tri;
      h.p = o + t * d;
      h.dist = t * d.norm();
      return h;
    };
    auto cast = [&](int i) {
      const Eigen::Vector3d d = dz + ys[i] * dy;
      const core::RayHit rh = im.caster.intersect(o, d);
      if (!rh.hit) return PixelHit{};
      return planeHit(i, rh.triangle);
    };
    // A block whose ends hit different triangles is bisected rather than cast pixel by pixel: on a finely
    // tessellated part most blocks cross an edge or two, and the halves mostly end on one triangle again.
    // Each pixel is still cast at most once, and a cast pixel's point is the same plane intersection, so the
    // result equals casting every pixel of the block wherever the wedge assumption above holds.
    auto fill = [&](auto& self, int i0, int i1) -> void {
      if (i1 - i0 < 2) return;
      const int ta = hits[i0].tri;
      if (ta >= 0 && ta == hits[i1].tri) {
        for (int i = i0 + 1; i < i1; ++i) hits[i] = planeHit(i, ta);
        return;
      }
      const int m = i0 + (i1 - i0) / 2;
      hits[m] = cast(m);
      self(self, i0, m);
      self(self, m, i1);
    };
    hits[0] = cast(0);
    for (int i0 = 0; i0 < W - 1;) {
      const int i1 = std::min(i0 + block, W - 1);
      hits[i1] = cast(i1);
      fill(fill, i0, i1);
      i0 = i1;
    }

    // Defects that can touch this line: bounding spheres against the line's hit box.
    cands.clear();
    if (!im.defects.empty()) {
      Eigen::AlignedBox3d box;
      double maxHalf = 0.0;
      for (int i = 0; i < W; ++i)
        if (hits[i].tri >= 0) {
          box.extend(hits[i].p);
          maxHalf = std::max(maxHalf, hits[i].dist * halfFootPerM);
        }
      if (!box.isEmpty())
        for (size_t k = 0; k < im.defects.size(); ++k) {
          const SimDefect& d = im.defects[k];
          if (box.exteriorDistance(d.boundCentre) <= d.boundRadius + maxHalf)
            cands.push_back(static_cast<int>(k));
        }
    }

    // Pass 2: dark-field shading.
    const double lit = light[j];
    for (int i = 0; i < W; ++i) {
      if (tid) tid[i] = -1;
      double value =
          df.blackLevel + df.noiseSigma * gaussFromHash(splitmix64(lineKey + static_cast<uint64_t>(i)));
      const PixelHit& h = hits[i];
      if (h.tri < 0 && tp) tp[3 * i] = tp[3 * i + 1] = tp[3 * i + 2] = kNaN;
      if (h.tri >= 0) {
        if (tp) {
          tp[3 * i] = static_cast<float>(h.p.x());
          tp[3 * i + 1] = static_cast<float>(h.p.y());
          tp[3 * i + 2] = static_cast<float>(h.p.z());
        }
        if (lit > 0.0 || !cands.empty()) {
          const TriangleData& td = im.tris[h.tri];
          const Eigen::Vector3d ap = h.p - td.a;
          const double u = ap.dot(td.g1), v = ap.dot(td.g2);
          Eigen::Vector3d n = (1.0 - u - v) * td.na + u * td.nb + v * td.nc;
          n.normalize();
          const Eigen::Vector3d view = -(dz + ys[i] * dy).normalized();
          if (n.dot(view) < 0.0) n = -n;  // seen from behind (inside of a shell): light the visible side
          const double ndotl = std::max(0.0, n.dot(l));
          const Eigen::Vector3d half = (l + view).normalized();
          const double cosH = std::min(1.0, n.dot(half));
          // exp(-angle^2 / 2 s^2) with angle^2 ~ 2 (1 - cos) near the lobe's centre
          // The lobe is negligible (< 1e-17) beyond exp(-40): skip the exp on the dark-field majority.
          const double lobeArg = (1.0 - cosH) * invLobe2;
          double signal =
              df.surfaceScatter * ndotl + (lobeArg < 40.0 ? df.specularGain * std::exp(-lobeArg) : 0.0);
          int bestId = -1;
          double bestSignal = 0.0;
          const double halfFoot = std::max(1e-12, h.dist * halfFootPerM);
          for (int k : cands) {
            const SimDefect& d = im.defects[k];
            double dist;
            Eigen::Vector3d tangent = Eigen::Vector3d::Zero();
            if (d.type == core::DefectType::kScratch) {
              dist = std::numeric_limits<double>::infinity();
              for (size_t s = 1; s < d.points.size(); ++s) {
                const Eigen::Vector3d ab = d.points[s] - d.points[s - 1];
                const double len2 = ab.squaredNorm();
                const double t =
                    len2 > 0.0 ? std::clamp((h.p - d.points[s - 1]).dot(ab) / len2, 0.0, 1.0) : 0.0;
                const double ds = (h.p - (d.points[s - 1] + t * ab)).norm();
                if (ds < dist) {
                  dist = ds;
                  tangent = ab;
                }
              }
            } else {
              dist = (h.p - d.centre).norm();
            }
            // Area of the pixel's footprint (half width halfFoot) covered by the defect, as a linear ramp.
            const double coverage = std::clamp(0.5 + (d.radius - dist) / (2.0 * halfFoot), 0.0, 1.0);
            if (coverage <= 0.0) continue;
            double s = 0.0;
            if (d.type == core::DefectType::kScratch) {
              Eigen::Vector3d lt = l - l.dot(n) * n;
              double orient = 1.0;
              if (lt.norm() > 1e-9 && tangent.norm() > 0.0) {
                const double c = std::abs(lt.normalized().dot(tangent.normalized()));
                orient = 0.3 + 0.7 * std::sqrt(std::max(0.0, 1.0 - c * c));
              }
              s = df.scratchGain * ndotl * orient * d.depthFactor;
            } else if (d.type == core::DefectType::kDent) {
              const double r = std::min(1.0, dist / d.radius);
              const double slope = r * (1.0 - r * r) / 0.3849001794597505;  // / max of r (1 - r^2)
              s = df.dentGain * ndotl * (0.35 + 0.65 * slope);
            } else {
              s = df.dustGain * (0.5 + 0.5 * ndotl);
            }
            s *= coverage;
            signal += s;
            // Ground truth: the pixel sees the defect when it covers at least a quarter of the footprint's
            // width (so even dust smaller than a pixel is seen by at least one pixel).
            if (coverage >= 0.25 && s >= bestSignal) {
              bestSignal = s;
              bestId = k;
            }
          }
          value += lit * vignette[i] * signal;
          if (tid) tid[i] = bestId;
        }
      }
      const double q = std::clamp(value * fullScale + 0.5, 0.0, static_cast<double>(fullScale));
      out[i] = static_cast<uint16_t>(q);  // truncation of a non-negative value + 0.5 rounds
    }
  };

  std::atomic<int> nextLine{0};
  constexpr int kChunk = 16;
  auto worker = [&]() {
    std::vector<PixelHit> hits(W);
    std::vector<int> cands;
    for (;;) {
      const int j0 = nextLine.fetch_add(kChunk);
      if (j0 >= L) break;
      const int j1 = std::min(L, j0 + kChunk);
      for (int j = j0; j < j1; ++j) renderLine(j, hits, cands);
    }
  };
  const int nThreads = std::max(1, std::min(params_.threads, (L + kChunk - 1) / kChunk));
  std::vector<std::thread> pool;
  for (int t = 1; t < nThreads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& th : pool) th.join();

  for (int j = 0; j < L; ++j) frame.missingLines += lost[j];
  frame.incomplete = frame.missingLines > 0;
  return frame;
}

LineFrame SimLineCamera::takeFrame(size_t n, bool truth, bool points) const {
  LineFrame frame;
  {
    std::lock_guard<std::mutex> lock(poolMutex_);
    if (!pool_.empty()) {
      // The one with the most room, so that a mix of frame sizes does not keep reallocating.
      auto best = std::max_element(pool_.begin(), pool_.end(), [](const LineFrame& a, const LineFrame& b) {
        return a.data.capacity() < b.data.capacity();
      });
      frame = std::move(*best);
      pool_.erase(best);
    }
  }
  // resize() keeps what fits (no writes when shrinking) and only value-initialises growth.
  frame.data.resize(n);
  frame.truthDefectId.resize(truth ? n : 0);
  frame.truthPoints.resize(points ? 3 * n : 0);
  return frame;
}

void SimLineCamera::recycleFrame(LineFrame&& frame) const {
  if (frame.data.capacity() == 0 && frame.truthDefectId.capacity() == 0) return;
  LineFrame buffers;
  buffers.data = std::move(frame.data);
  buffers.truthDefectId = std::move(frame.truthDefectId);
  buffers.truthPoints = std::move(frame.truthPoints);
  std::lock_guard<std::mutex> lock(poolMutex_);
  if (pool_.size() < kFramePoolSize) pool_.push_back(std::move(buffers));
}

core::Result<void> SimLineCamera::start() {
  const std::string stage = "starting " + name_;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!connected_) return core::Error(core::ErrorCode::kDeviceError, "not connected").withContext(stage);
    if (running_.load())
      return core::Error(core::ErrorCode::kDeviceError, "already acquiring").withContext(stage);
    if (!pose_)
      return core::Error(core::ErrorCode::kDeviceError, "no camera pose source set").withContext(stage);
    if (config_.triggerMode == LineTriggerMode::kLineStart && !lineTrigger_)
      return core::Error(core::ErrorCode::kDeviceError, "line-start trigger mode without a trigger source")
          .withContext(stage);
  }
  {
    std::lock_guard<std::mutex> lock(queueMutex_);
    stats_ = LineCameraStats{};
  }
  if (thread_.joinable()) thread_.join();
  stopRequested_.store(false);
  running_.store(true);
  thread_ = std::thread(&SimLineCamera::acquisitionLoop, this);
  return {};
}

void SimLineCamera::stop() {
  stopRequested_.store(true);
  if (thread_.joinable()) thread_.join();
  running_.store(false);
  queueCv_.notify_all();
}

void SimLineCamera::acquisitionLoop() {
  LineCameraConfig cfg;
  PoseFn pose;
  LineTriggerFn trig;
  double t0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cfg = config_;
    pose = pose_;
    trig = lineTrigger_;
    t0 = startTime_;
  }
  const auto wallStart = std::chrono::steady_clock::now();
  uint64_t line = 0;
  std::vector<double> times(static_cast<size_t>(cfg.linesPerFrame));
  for (uint64_t frameId = 0; !stopRequested_.load(); ++frameId) {
    for (int j = 0; j < cfg.linesPerFrame; ++j) {
      const uint64_t k = line + static_cast<uint64_t>(j);
      times[j] = cfg.triggerMode == LineTriggerMode::kLineStart
                     ? trig(k)
                     : t0 + static_cast<double>(k) / cfg.lineRateHz;
    }
    double lossP, resendP, rtf = params_.realTimeFactor;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      lossP = lossP_;
      resendP = resendP_;
    }
    uint64_t resent = 0;
    auto frame = renderWith(cfg, times, pose, frameId, lossP, resendP, &resent);
    line += static_cast<uint64_t>(cfg.linesPerFrame);
    if (!frame) break;  // cannot happen with a validated config; end the acquisition rather than spin
    if (rtf > 0.0) {
      // Deliver no earlier than the frame's last line would be read out on a real camera.
      const double due = (times.back() + 1.0 / cfg.lineRateHz - t0) / rtf;
      const auto dueTime = wallStart + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                           std::chrono::duration<double>(due));
      while (!stopRequested_.load() && std::chrono::steady_clock::now() < dueTime)
        std::this_thread::sleep_until(
            std::min(dueTime, std::chrono::steady_clock::now() + std::chrono::milliseconds(20)));
      if (stopRequested_.load()) break;
    }
    {
      std::lock_guard<std::mutex> lock(queueMutex_);
      stats_.lines += static_cast<uint64_t>(frame->lines);
      stats_.resentPackets += resent;
      stats_.missingPackets += static_cast<uint64_t>(frame->missingLines);
      if (queue_.size() >= params_.queueCapacity) {
        ++stats_.droppedFrames;
        recycleFrame(std::move(*frame));
      } else {
        ++stats_.frames;
        if (frame->incomplete) ++stats_.incompleteFrames;
        queue_.push_back(std::move(*frame));
      }
    }
    queueCv_.notify_one();
  }
  running_.store(false);
  queueCv_.notify_all();
}

core::Result<LineFrame> SimLineCamera::popFrame(double timeoutS) {
  std::unique_lock<std::mutex> lock(queueMutex_);
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                             std::chrono::duration<double>(std::max(0.0, timeoutS)));
  if (!queueCv_.wait_until(lock, until, [&] { return !queue_.empty(); }))
    return core::Error(core::ErrorCode::kTimeout, "no frame within the timeout")
        .withContext("popping a frame");
  LineFrame f = std::move(queue_.front());
  queue_.pop_front();
  return f;
}

LineCameraStats SimLineCamera::stats() const {
  std::lock_guard<std::mutex> lock(queueMutex_);
  return stats_;
}

}  // namespace specscan::devices
