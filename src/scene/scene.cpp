#include "wdt/scene/scene.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include "scene/embree_access.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {

Scene::Impl::~Impl() {
  if (rtc != nullptr) rtcReleaseScene(rtc);
  if (device != nullptr) rtcReleaseDevice(device);
}

namespace {
std::uint64_t mesh_hash(const TriangleMesh& m) {
  std::uint64_t h = hash64(m.vertices.data(), m.vertices.size() * sizeof(Eigen::Vector3f));
  h = hash64(m.triangles.data(), m.triangles.size() * sizeof(Eigen::Vector3i), h);
  return hash64(m.materials.data(), m.materials.size() * sizeof(Material), h);
}
}  // namespace

Scene::Scene(TriangleMesh mesh) {
  if (mesh.triangles.empty()) throw Error("scene has no triangles");
  if (mesh.materials.size() != mesh.triangles.size()) throw Error("scene: one material per triangle needed");
  for (const auto& v : mesh.vertices)
    if (!v.allFinite()) throw Error("scene has a NaN or infinite vertex");
  const auto nv = static_cast<int>(mesh.vertices.size());
  for (const auto& t : mesh.triangles)
    if ((t.array() < 0).any() || (t.array() >= nv).any()) throw Error("scene: triangle index out of range");

  auto impl = std::make_shared<Impl>();
  // One device per scene keeps scenes independent; Embree's own threads are not used for builds
  // of this size (threads=1 keeps the build deterministic and cheap).
  impl->device = rtcNewDevice("threads=1");
  if (impl->device == nullptr) throw Error("cannot create the Embree device");
  impl->rtc = rtcNewScene(impl->device);
  rtcSetSceneBuildQuality(impl->rtc, RTC_BUILD_QUALITY_HIGH);
  RTCGeometry geom = rtcNewGeometry(impl->device, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* vb = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                         3 * sizeof(float), mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    vb[3 * i + 0] = mesh.vertices[i].x();
    vb[3 * i + 1] = mesh.vertices[i].y();
    vb[3 * i + 2] = mesh.vertices[i].z();
  }
  auto* ib = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                            3 * sizeof(unsigned), mesh.triangles.size()));
  impl->normals.resize(mesh.triangles.size());
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
    const auto& t = mesh.triangles[i];
    for (int k = 0; k < 3; ++k) ib[3 * i + static_cast<std::size_t>(k)] = static_cast<unsigned>(t[k]);
    const Vec3 a = mesh.vertices[static_cast<std::size_t>(t[0])].cast<double>();
    const Vec3 b = mesh.vertices[static_cast<std::size_t>(t[1])].cast<double>();
    const Vec3 c = mesh.vertices[static_cast<std::size_t>(t[2])].cast<double>();
    const Vec3 n = (b - a).cross(c - a);
    impl->normals[i] = n.norm() > 0 ? Vec3(n.normalized()) : Vec3(0, 0, 1);
  }
  rtcCommitGeometry(geom);
  rtcAttachGeometry(impl->rtc, geom);
  rtcReleaseGeometry(geom);
  rtcCommitScene(impl->rtc);
  impl->bounds = mesh.bounds();
  impl->hash = mesh_hash(mesh);
  impl->mesh = std::move(mesh);
  impl_ = std::move(impl);
}

const TriangleMesh& Scene::mesh() const { return impl_->mesh; }
const Aabb3& Scene::bounds() const { return impl_->bounds; }
std::uint64_t Scene::content_hash() const { return impl_->hash; }

RayHit Scene::intersect(const Vec3& origin, const Vec3& dir, double tnear, double tfar) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  const float far = tfar >= 1e30 ? std::numeric_limits<float>::infinity() : static_cast<float>(tfar);
  RTCRayHit rh = detail::make_ray_hit(origin, dir, static_cast<float>(tnear), far);
  rtcIntersect1(impl_->rtc, &ctx, &rh);
  RayHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.t = rh.ray.tfar;
  out.triangle = rh.hit.primID;
  out.normal = impl_->normals[rh.hit.primID];
  out.material = impl_->mesh.materials[rh.hit.primID];
  return out;
}

bool Scene::occluded(const Vec3& origin, const Vec3& dir, double tnear, double tfar) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  const float far = tfar >= 1e30 ? std::numeric_limits<float>::infinity() : static_cast<float>(tfar);
  RTCRay ray = detail::make_ray(origin, dir, static_cast<float>(tnear), far);
  rtcOccluded1(impl_->rtc, &ctx, &ray);
  // Embree sets tfar to -inf when the ray is occluded.
  return ray.tfar < 0.0f;
}

bool Scene::segment_blocked(const Vec3& a, const Vec3& b, double eps) const {
  const Vec3 d = b - a;
  const double len = d.norm();
  if (len <= 2 * eps) return false;
  return occluded(a, d / len, eps, len - eps);
}

}  // namespace wdt
