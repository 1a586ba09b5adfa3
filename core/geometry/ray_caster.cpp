#include "core/geometry/ray_caster.h"

#include <embree3/rtcore.h>

#include <cassert>
#include <cmath>
#include <limits>
#include <string>

namespace specscan::core {
namespace {

const char* embreeErrorName(RTCError e) {
  switch (e) {
    case RTC_ERROR_NONE:
      return "no error";
    case RTC_ERROR_UNKNOWN:
      return "unknown error";
    case RTC_ERROR_INVALID_ARGUMENT:
      return "invalid argument";
    case RTC_ERROR_INVALID_OPERATION:
      return "invalid operation";
    case RTC_ERROR_OUT_OF_MEMORY:
      return "out of memory";
    case RTC_ERROR_UNSUPPORTED_CPU:
      return "unsupported CPU";
    case RTC_ERROR_CANCELLED:
      return "cancelled";
  }
  return "unrecognised error";
}

// Embree reports details only through a callback; collect the last message so the Error can carry it.
void onDeviceError(void* userPtr, RTCError code, const char* str) {
  auto* message = static_cast<std::string*>(userPtr);
  if (!message) return;
  *message = std::string(embreeErrorName(code)) + (str ? std::string(": ") + str : std::string());
}

// Embree takes single-precision rays; clamp so that "no upper bound" (1e30 or +inf) stays valid in float.
float toFloatDistance(double t) {
  if (!(t < static_cast<double>(std::numeric_limits<float>::max())))
    return std::numeric_limits<float>::infinity();
  return static_cast<float>(t);
}

}  // namespace

struct RayCaster::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  // The mesh is stored relative to its bounding-box centre: float precision is then relative to the part's
  // size, not to its distance from the origin (parts placed at robot-cell coordinates keep full accuracy).
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  std::string lastError;  // written by the device error callback during build (single-threaded then)

  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (device) rtcReleaseDevice(device);
  }

  // Fills an RTCRay for origin/direction in the mesh frame; false for a degenerate direction.
  bool makeRay(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double tNear, double tFar,
               RTCRay& ray) const {
    const double len = direction.norm();
    if (!(len > 0.0) || !std::isfinite(len)) return false;
    const Eigen::Vector3d d = direction / len;
    const Eigen::Vector3d o = origin - centre;
    ray.org_x = static_cast<float>(o.x());
    ray.org_y = static_cast<float>(o.y());
    ray.org_z = static_cast<float>(o.z());
    ray.dir_x = static_cast<float>(d.x());
    ray.dir_y = static_cast<float>(d.y());
    ray.dir_z = static_cast<float>(d.z());
    ray.tnear = static_cast<float>(std::max(0.0, tNear));
    ray.tfar = toFloatDistance(tFar);
    ray.time = 0.0f;
    ray.mask = 0xFFFFFFFFu;
    ray.id = 0;
    ray.flags = 0;
    return ray.tnear <= ray.tfar;
  }
};

RayCaster::RayCaster(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
RayCaster::RayCaster(RayCaster&&) noexcept = default;
RayCaster& RayCaster::operator=(RayCaster&&) noexcept = default;
RayCaster::~RayCaster() = default;

Result<RayCaster> RayCaster::build(const Mesh& mesh) {
  if (mesh.triangles.empty() || mesh.vertices.empty())
    return Error(ErrorCode::kEmpty, "the mesh has no triangles to cast rays against")
        .withContext("building the ray caster");
  const int nv = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= nv)
        return Error(ErrorCode::kInvalidArgument,
                     "a triangle refers to vertex " + std::to_string(t[k]) + " of " + std::to_string(nv))
            .withContext("building the ray caster");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite())
      return Error(ErrorCode::kInvalidArgument, "the mesh has a non-finite vertex coordinate")
          .withContext("building the ray caster");

  auto impl = std::make_unique<Impl>();
  const auto fail = [&impl](const std::string& what) {
    std::string msg = what;
    const RTCError code = impl->device ? rtcGetDeviceError(impl->device) : rtcGetDeviceError(nullptr);
    if (!impl->lastError.empty())
      msg += " (" + impl->lastError + ")";
    else if (code != RTC_ERROR_NONE)
      msg += std::string(" (") + embreeErrorName(code) + ")";
    return Error(ErrorCode::kInternal, msg).withContext("building the ray caster");
  };

  // Default config: Embree sizes its build thread pool to the machine; queries run on the callers' threads.
  impl->device = rtcNewDevice(nullptr);
  if (!impl->device) return fail("Embree could not create a device");
  rtcSetDeviceErrorFunction(impl->device, onDeviceError, &impl->lastError);

  impl->scene = rtcNewScene(impl->device);
  if (!impl->scene) return fail("Embree could not create a scene");
  // ROBUST: watertight traversal, so a ray cannot slip through the shared edge of two triangles (that would
  // make an enclosed point look visible from outside in the exterior filter).
  rtcSetSceneFlags(impl->scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(impl->scene, RTC_BUILD_QUALITY_HIGH);

  RTCGeometry geom = rtcNewGeometry(impl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  if (!geom) return fail("Embree could not create a triangle geometry");
  const Eigen::AlignedBox3d box = mesh.bounds();
  impl->centre = box.center();
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh.vertices.size()));
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), mesh.triangles.size()));
  if (!vb || !ib) {
    rtcReleaseGeometry(geom);
    return fail("Embree could not allocate the mesh buffers");
  }
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const Eigen::Vector3d p = mesh.vertices[i] - impl->centre;
    vb[3 * i + 0] = static_cast<float>(p.x());
    vb[3 * i + 1] = static_cast<float>(p.y());
    vb[3 * i + 2] = static_cast<float>(p.z());
  }
  for (size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      ib[3 * t + static_cast<size_t>(k)] = static_cast<unsigned>(mesh.triangles[t][k]);
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl->scene, geom);  // geomID 0; the scene keeps its own reference
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl->scene);
  if (rtcGetDeviceError(impl->device) != RTC_ERROR_NONE || !impl->lastError.empty())
    return fail("Embree could not build the acceleration structure");
  // After build, errors from queries have nowhere useful to go; detach the callback from our string so
  // concurrent queries never write to it.
  rtcSetDeviceErrorFunction(impl->device, nullptr, nullptr);
  return RayCaster(std::move(impl));
}

RayHit RayCaster::intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double tNear,
                            double tFar) const {
  assert(impl_ && "use of a moved-from RayCaster");
  RayHit out;
  RTCRayHit rh;
  if (!impl_->makeRay(origin, direction, tNear, tFar, rh.ray)) return out;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.primID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcIntersect1(impl_->scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.distance = rh.ray.tfar;
  out.triangle = static_cast<int>(rh.hit.primID);
  out.u = rh.hit.u;
  out.v = rh.hit.v;
  out.point = origin + out.distance * direction.normalized();
  return out;
}

bool RayCaster::occluded(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double tNear,
                         double tFar) const {
  assert(impl_ && "use of a moved-from RayCaster");
  RTCRay ray;
  if (!impl_->makeRay(origin, direction, tNear, tFar, ray)) return false;
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  rtcOccluded1(impl_->scene, &ctx, &ray);
  // Embree marks an occluded ray by setting tfar to -inf.
  return ray.tfar < 0.0f;
}

}  // namespace specscan::core
