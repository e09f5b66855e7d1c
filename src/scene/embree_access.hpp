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
/// The committed Embree scene (valid while the Scene lives). Thread-safe to query.
inline RTCScene embree_scene(const Scene& s) { return s.impl().rtc; }
/// Per-triangle unit normals, indexed by Embree primID.
inline const std::vector<Vec3>& triangle_normals(const Scene& s) { return s.impl().normals; }
}  // namespace detail

}  // namespace wdt
