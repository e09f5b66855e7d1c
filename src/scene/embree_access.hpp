#pragma once
// In-library access to the scene's Embree objects, for modules that issue batched or packet
// queries (rf tracer, sim sensors). Not part of the public API.
#include <embree3/rtcore.h>

#include <vector>

#include "wdt/scene/scene.hpp"

namespace wdt {

struct Scene::Impl {
  RTCDevice device = nullptr;
  RTCScene rtc = nullptr;
  TriangleMesh mesh;
  Aabb3 bounds;
  std::uint64_t hash = 0;
  std::vector<Vec3> normals;  ///< unit geometric normal per triangle

  Impl() = default;
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;
  ~Impl();
};

namespace detail {
/// An Embree ray origin + t dir, t in (tnear, tfar), every other field in its neutral state.
inline RTCRay make_ray(const Vec3& o, const Vec3& d, float tnear, float tfar) {
  RTCRay r{};
  r.org_x = static_cast<float>(o.x());
  r.org_y = static_cast<float>(o.y());
  r.org_z = static_cast<float>(o.z());
  r.dir_x = static_cast<float>(d.x());
  r.dir_y = static_cast<float>(d.y());
  r.dir_z = static_cast<float>(d.z());
  r.tnear = tnear;
  r.tfar = tfar;
  r.mask = 0xFFFFFFFFu;
  return r;
}
/// The same ray with an empty hit record, ready for rtcIntersect1.
inline RTCRayHit make_ray_hit(const Vec3& o, const Vec3& d, float tnear, float tfar) {
  RTCRayHit rh{};
  rh.ray = make_ray(o, d, tnear, tfar);
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  return rh;
}
/// The committed Embree scene (valid while the Scene lives). Thread-safe to query.
inline RTCScene embree_scene(const Scene& s) { return s.impl().rtc; }
/// Per-triangle unit normals, indexed by Embree primID.
inline const std::vector<Vec3>& triangle_normals(const Scene& s) { return s.impl().normals; }
}  // namespace detail

}  // namespace wdt
