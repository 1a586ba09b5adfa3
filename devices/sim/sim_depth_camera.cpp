#include "devices/sim/sim_depth_camera.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "core/geometry/ray_caster.h"
#include "core/planning/surface_sampler.h"

namespace specscan::devices {

namespace {

constexpr double kPi = 3.14159265358979323846;
// Offset along a shadow ray so it does not hit the surface it starts on: well above Embree's single-precision
// error (~1e-7 of the scene size) and well below any feature that could cast a shadow.
constexpr double kShadowEpsM = 1e-4;

core::Error invalid(const std::string& what) {
  return core::makeError(core::ErrorCode::kInvalidArgument, "simulated depth camera config: " + what);
}

bool isRigid(const Eigen::Isometry3d& T) {
  const Eigen::Matrix3d R = T.linear();
  if (!R.allFinite() || !T.translation().allFinite()) return false;
  return (R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-6 && R.determinant() > 0.0;
}

uint64_t mix64(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

double gaussian(core::Rng& rng) {
  // Box-Muller; 1 - uniform() lies in (0, 1], so the log is finite.
  const double u1 = 1.0 - rng.uniform();
  const double u2 = rng.uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * kPi * u2);
}

core::Mesh makeBoxMesh(const Eigen::Vector3d& size) {
  core::Mesh m;
  m.name = "clutter box";
  const double hx = size.x() / 2, hy = size.y() / 2, h = size.z();
  for (int i = 0; i < 8; ++i)
    m.vertices.emplace_back((i & 1) ? hx : -hx, (i & 2) ? hy : -hy, (i & 4) ? h : 0.0);
  // Quads with outward counter-clockwise winding.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    m.triangles.emplace_back(q[0], q[1], q[2]);
    m.triangles.emplace_back(q[0], q[2], q[3]);
  }
  m.computeNormals();
  return m;
}

core::Mesh makeCylinderMesh(const Eigen::Vector3d& size, int segments = 64) {
  core::Mesh m;
  m.name = "clutter cylinder";
  const double r = size.x() / 2, h = size.z();
  for (int i = 0; i < segments; ++i) {
    const double a = 2.0 * kPi * i / segments;
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    m.vertices.emplace_back(r * std::cos(a), r * std::sin(a), h);
  }
  const int bottom = static_cast<int>(m.vertices.size());
  m.vertices.emplace_back(0.0, 0.0, 0.0);
  const int top = bottom + 1;
  m.vertices.emplace_back(0.0, 0.0, h);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int b0 = 2 * i, t0 = 2 * i + 1, b1 = 2 * j, t1 = 2 * j + 1;
    m.triangles.emplace_back(b0, b1, t1);
    m.triangles.emplace_back(b0, t1, t0);
    m.triangles.emplace_back(bottom, b1, b0);
    m.triangles.emplace_back(top, t0, t1);
  }
  m.computeNormals();
  return m;
}

// One mesh object in its own frame, so moving it only changes the pose.
struct SceneObject {
  core::Mesh mesh;
  core::RayCaster caster;
  Eigen::Isometry3d T_world_object;
  SimDepthSurface surface;
};

struct Hit {
  double t = 1e30;  // metres along the unit world ray
  Eigen::Vector3d normal_world = Eigen::Vector3d::UnitZ();
  SimDepthSurface surface = SimDepthSurface::kNothing;
};

}  // namespace

std::vector<uint8_t> SimDepthGroundTruth::partMask() const {
  std::vector<uint8_t> mask(surface.size(), 0);
  for (size_t i = 0; i < surface.size(); ++i) mask[i] = surface[i] == SimDepthSurface::kPart ? 1 : 0;
  return mask;
}

core::Result<void> validateSimDepthCameraConfig(const SimDepthCameraConfig& c) {
  if (auto r = validateIntrinsics(c.intrinsics); !r)
    return core::Error(r.error()).withContext("simulated depth camera config");
  if (!isRigid(c.T_world_camera)) return invalid("T_world_camera is not a rigid transform");
  if (!isRigid(c.T_world_table)) return invalid("T_world_table is not a rigid transform");
  if (!isRigid(c.T_world_part)) return invalid("T_world_part is not a rigid transform");
  if (!std::isfinite(c.tableSizeXM) || !std::isfinite(c.tableSizeYM))
    return invalid("table size must be finite");
  if (!(std::isfinite(c.noiseK) && c.noiseK >= 0.0)) return invalid("noiseK must be >= 0");
  if (!(std::isfinite(c.quantStepAt1mM) && c.quantStepAt1mM >= 0.0))
    return invalid("quantStepAt1mM must be >= 0");
  if (!(c.maxIncidenceRad > 0.0 && c.maxIncidenceRad <= kPi / 2))
    return invalid("maxIncidenceRad must lie in (0, pi/2]");
  if (!(std::isfinite(c.frameRateHz) && c.frameRateHz > 0.0)) return invalid("frameRateHz must be > 0");
  if (c.threads < 1) return invalid("threads must be >= 1");
  if (!c.t_camera_projector.allFinite()) return invalid("t_camera_projector must be finite");
  for (size_t i = 0; i < c.clutter.size(); ++i) {
    const auto& o = c.clutter[i];
    if (!(o.sizeM.minCoeff() > 0.0) || !o.sizeM.allFinite())
      return invalid("clutter object " + std::to_string(i) + " needs positive finite sizes");
    if (!isRigid(o.T_world_object))
      return invalid("clutter object " + std::to_string(i) + ": T_world_object is not a rigid transform");
  }
  return {};
}

struct SimDepthCamera::Impl {
  SimDepthCameraConfig config;
  std::vector<SceneObject> objects;  // [0] is the part when partIndex == 0
  int partIndex = -1;

  mutable std::mutex mutex;  // guards the fields below and the part pose in objects
  DeviceStatus status;
  uint64_t nextFrame = 0;
  std::mutex captureMutex;  // serialises captures

  Hit firstHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
               const std::vector<Eigen::Isometry3d>& T_wo) const;
  bool projectorBlocked(const Eigen::Vector3d& p, const Eigen::Vector3d& projector,
                        const std::vector<Eigen::Isometry3d>& T_wo) const;
  SimDepthCapture render(uint64_t frameIndex) const;
};

Hit SimDepthCamera::Impl::firstHit(const Eigen::Vector3d& o, const Eigen::Vector3d& d,
                                   const std::vector<Eigen::Isometry3d>& T_wo) const {
  Hit best;
  // The table is an exact plane, not a mesh: no tessellation error in the depth of most pixels.
  const Eigen::Vector3d n = config.T_world_table.linear().col(2);
  const double denom = n.dot(d);
  if (std::abs(denom) > 1e-12) {
    const double t = n.dot(config.T_world_table.translation() - o) / denom;
    if (t > 0.0) {
      const Eigen::Vector3d local = config.T_world_table.inverse() * (o + t * d);
      const bool inX = config.tableSizeXM <= 0.0 || std::abs(local.x()) <= config.tableSizeXM / 2;
      const bool inY = config.tableSizeYM <= 0.0 || std::abs(local.y()) <= config.tableSizeYM / 2;
      if (inX && inY) {
        best.t = t;
        best.normal_world = n;
        best.surface = SimDepthSurface::kTable;
      }
    }
  }
  for (size_t i = 0; i < objects.size(); ++i) {
    const Eigen::Isometry3d T_ow = T_wo[i].inverse();
    const core::RayHit h = objects[i].caster.intersect(T_ow * o, T_ow.linear() * d, 0.0, best.t);
    if (h.hit && h.distance < best.t) {
      best.t = h.distance;
      best.normal_world = T_wo[i].linear() * objects[i].mesh.faceNormals[h.triangle];
      best.surface = objects[i].surface;
    }
  }
  return best;
}

bool SimDepthCamera::Impl::projectorBlocked(const Eigen::Vector3d& p, const Eigen::Vector3d& projector,
                                            const std::vector<Eigen::Isometry3d>& T_wo) const {
  const Eigen::Vector3d seg = projector - p;
  const double len = seg.norm();
  if (len <= 2 * kShadowEpsM) return false;
  const Eigen::Vector3d d = seg / len;
  // The table blocks the projector only for points on the other side of it (e.g. a projector below the
  // table).
  const Eigen::Vector3d n = config.T_world_table.linear().col(2);
  const double sp = n.dot(p - config.T_world_table.translation());
  const double sq = n.dot(projector - config.T_world_table.translation());
  if (sp > kShadowEpsM && sq < -kShadowEpsM) return true;
  for (size_t i = 0; i < objects.size(); ++i) {
    const Eigen::Isometry3d T_ow = T_wo[i].inverse();
    if (objects[i].caster.occluded(T_ow * p, T_ow.linear() * d, kShadowEpsM, len - kShadowEpsM)) return true;
  }
  return false;
}

SimDepthCapture SimDepthCamera::Impl::render(uint64_t frameIndex) const {
  const auto start = std::chrono::steady_clock::now();
  std::vector<Eigen::Isometry3d> T_wo(objects.size());
  Eigen::Isometry3d T_world_part;
  {
    std::lock_guard<std::mutex> lock(mutex);
    for (size_t i = 0; i < objects.size(); ++i) T_wo[i] = objects[i].T_world_object;
    T_world_part = config.T_world_part;
  }
  const DepthIntrinsics& in = config.intrinsics;
  const size_t n = static_cast<size_t>(in.width) * in.height;
  SimDepthCapture out;
  out.frame.time = static_cast<double>(frameIndex) / config.frameRateHz;
  out.frame.width = in.width;
  out.frame.height = in.height;
  out.frame.depthM.assign(n, kNoDepth);
  out.truth.surface.assign(n, SimDepthSurface::kNothing);
  out.truth.drop.assign(n, SimDepthDrop::kNoSurface);
  out.truth.trueDepthM.assign(n, 0.0f);
  out.truth.incidenceRad.assign(n, 0.0f);
  out.truth.T_world_camera = config.T_world_camera;
  out.truth.T_world_part = T_world_part;

  const Eigen::Vector3d origin = config.T_world_camera.translation();
  const Eigen::Matrix3d R_wc = config.T_world_camera.linear();
  const Eigen::Vector3d projector = config.T_world_camera * config.t_camera_projector;
  const double cosMax = std::cos(config.maxIncidenceRad);
  const uint64_t frameSeed = mix64(config.seed ^ mix64(frameIndex + 0x5851F42D4C957F2Dull));

  auto renderRow = [&](int v) {
    // One generator per row seeded by (seed, frame, row): the noise does not depend on the thread split.
    core::Rng rng(mix64(frameSeed + static_cast<uint64_t>(v)));
    for (int u = 0; u < in.width; ++u) {
      const size_t idx = static_cast<size_t>(v) * in.width + u;
      const double noiseDraw =
          gaussian(rng);  // drawn for every pixel so pixels do not shift each other's noise
      const Eigen::Vector3d dirCam((u - in.cx) / in.fx, (v - in.cy) / in.fy, 1.0);
      const double len = dirCam.norm();
      const Eigen::Vector3d d = R_wc * (dirCam / len);
      const Hit hit = firstHit(origin, d, T_wo);
      if (hit.surface == SimDepthSurface::kNothing) continue;
      const double z = hit.t / len;  // depth = z in the camera frame, not the ray length
      const double cosInc = std::min(1.0, std::abs(hit.normal_world.dot(d)));
      out.truth.surface[idx] = hit.surface;
      out.truth.trueDepthM[idx] = static_cast<float>(z);
      out.truth.incidenceRad[idx] = static_cast<float>(std::acos(cosInc));
      SimDepthDrop& drop = out.truth.drop[idx];
      if (hit.surface == SimDepthSurface::kPart) {
        drop = SimDepthDrop::kSpecular;
      } else if (z < in.minDepthM || z > in.maxDepthM) {
        drop = SimDepthDrop::kOutOfRange;
      } else if (cosInc < cosMax) {
        drop = SimDepthDrop::kGrazing;
      } else if (config.projectorShadows && projectorBlocked(origin + hit.t * d, projector, T_wo)) {
        drop = SimDepthDrop::kShadow;
      } else {
        drop = SimDepthDrop::kKept;
        double zn = z + config.noiseK * z * z * noiseDraw;
        if (config.quantStepAt1mM > 0.0 && zn > 0.0) {
          // Quantise in inverse depth: equal disparity steps give depth steps growing with z^2.
          const double s = config.quantStepAt1mM;
          zn = 1.0 / (std::max(1.0, std::round(1.0 / zn / s)) * s);
        }
        out.frame.depthM[idx] = zn > 0.0 ? static_cast<float>(zn) : kNoDepth;
        if (zn <= 0.0) drop = SimDepthDrop::kOutOfRange;
      }
    }
  };

  const int threads = std::max(1, std::min(config.threads, in.height));
  if (threads == 1) {
    for (int v = 0; v < in.height; ++v) renderRow(v);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(threads);
    // Interleaved rows balance the load: the part and clutter sit in the middle of the image.
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (int v = t; v < in.height; v += threads) renderRow(v);
      });
    for (auto& th : pool) th.join();
  }
  out.renderSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

core::Result<std::unique_ptr<SimDepthCamera>> SimDepthCamera::create(SimDepthCameraConfig config) {
  if (auto r = validateSimDepthCameraConfig(config); !r) return r.error();
  auto impl = std::make_unique<Impl>();
  auto addObject = [&](core::Mesh mesh, const Eigen::Isometry3d& T,
                       SimDepthSurface surface) -> core::Result<void> {
    if (mesh.faceNormals.size() != mesh.triangles.size()) mesh.computeNormals();
    auto caster = core::RayCaster::build(mesh);
    if (!caster)
      return core::Error(caster.error()).withContext("building the simulated depth camera's scene");
    impl->objects.push_back(SceneObject{std::move(mesh), std::move(caster.value()), T, surface});
    return {};
  };
  if (!config.partMesh.empty()) {
    impl->partIndex = 0;
    if (auto r = addObject(config.partMesh, config.T_world_part, SimDepthSurface::kPart); !r)
      return r.error();
  }
  for (const auto& c : config.clutter) {
    core::Mesh m =
        c.shape == SimClutterObject::Shape::kBox ? makeBoxMesh(c.sizeM) : makeCylinderMesh(c.sizeM);
    if (auto r = addObject(std::move(m), c.T_world_object, SimDepthSurface::kClutter); !r) return r.error();
  }
  config.partMesh = core::Mesh{};  // the scene object holds the copy used for rendering
  impl->config = std::move(config);
  impl->status =
      DeviceStatus{ConnectionState::kDisconnected, "not connected", "connect the simulated depth camera"};
  return std::unique_ptr<SimDepthCamera>(new SimDepthCamera(std::move(impl)));
}

SimDepthCamera::SimDepthCamera(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SimDepthCamera::~SimDepthCamera() = default;

std::string SimDepthCamera::name() const {
  return impl_->config.name;
}

core::Result<void> SimDepthCamera::connect() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->status = DeviceStatus{ConnectionState::kConnected, "", ""};
  return {};
}

void SimDepthCamera::disconnect() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->status =
      DeviceStatus{ConnectionState::kDisconnected, "disconnected", "connect the simulated depth camera"};
}

DeviceStatus SimDepthCamera::status() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->status;
}

DepthIntrinsics SimDepthCamera::intrinsics() const {
  return impl_->config.intrinsics;
}

core::Result<SimDepthCapture> SimDepthCamera::captureWithTruth(double timeoutS) {
  if (!(timeoutS > 0.0))
    return core::makeError(core::ErrorCode::kInvalidArgument, "depth capture timeout must be > 0 s");
  std::lock_guard<std::mutex> captureLock(impl_->captureMutex);
  uint64_t frameIndex = 0;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->status.state != ConnectionState::kConnected)
      return core::makeError(core::ErrorCode::kDeviceError, "simulated depth camera is not connected")
          .withContext("capturing a depth frame");
    frameIndex = impl_->nextFrame++;
  }
  return impl_->render(frameIndex);
}

core::Result<DepthFrame> SimDepthCamera::capture(double timeoutS) {
  auto r = captureWithTruth(timeoutS);
  if (!r) return r.error();
  return std::move(r.value().frame);
}

SimDepthCapture SimDepthCamera::render(uint64_t frameIndex) const {
  return impl_->render(frameIndex);
}

void SimDepthCamera::setPartPose(const Eigen::Isometry3d& T_world_part) {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  impl_->config.T_world_part = T_world_part;
  if (impl_->partIndex >= 0) impl_->objects[impl_->partIndex].T_world_object = T_world_part;
}

Eigen::Isometry3d SimDepthCamera::groundTruthT_world_part() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->config.T_world_part;
}

Eigen::Isometry3d SimDepthCamera::T_world_camera() const {
  return impl_->config.T_world_camera;
}

}  // namespace specscan::devices
