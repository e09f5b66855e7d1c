#pragma once
/// The immutable scene: a triangle mesh and its Embree BVH. Cheap to copy (shared), safe to
/// query from many threads at once. Embree itself stays behind this header
/// (src/scene/embree_access.hpp gives in-library modules the raw RTCScene for batched queries).
#include <cstdint>
#include <memory>

#include "wdt/geometry/types.hpp"
#include "wdt/scene/mesh.hpp"

namespace wdt {

/// Result of a ray query. t is in units of the direction's length (pass unit directions).
struct RayHit {
  bool hit = false;
  double t = 0.0;                 ///< distance along the ray
  std::uint32_t triangle = 0;     ///< index into mesh().triangles
  Vec3 normal{0, 0, 1};           ///< unit geometric normal, as stored (not flipped toward the ray)
  Material material = Material::kConcrete;
};

class Scene {
 public:
  Scene() = default;
  /// Builds the Embree BVH. Throws Error if the mesh is empty or has non-finite vertices.
  explicit Scene(TriangleMesh mesh);

  const TriangleMesh& mesh() const;
  const Aabb3& bounds() const;
  /// xxHash64 over vertices, triangles and materials: keys caches (wireless fields).
  std::uint64_t content_hash() const;
  bool valid() const { return impl_ != nullptr; }

  /// Closest hit along origin + t dir, t in (tnear, tfar).
  RayHit intersect(const Vec3& origin, const Vec3& dir, double tnear = 0.0,
                   double tfar = 1e30) const;
  /// True if anything lies along origin + t dir for t in (tnear, tfar).
  bool occluded(const Vec3& origin, const Vec3& dir, double tnear = 0.0, double tfar = 1e30) const;
  /// True if the open segment a -> b (shrunk by eps at both ends) is blocked.
  bool segment_blocked(const Vec3& a, const Vec3& b, double eps = 1e-4) const;

  struct Impl;
  const Impl& impl() const { return *impl_; }

 private:
  std::shared_ptr<const Impl> impl_;
};

}  // namespace wdt
