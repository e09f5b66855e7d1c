#include "wdt/rf/tracer.hpp"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <mutex>
#include <numeric>
#include <string>
#include <tuple>
#include <unordered_map>

#include "scene/embree_access.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/progress.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/rf/coefficient_table.hpp"
#include "wdt/rf/diffraction.hpp"
#include "wdt/rf/materials.hpp"
#include "wdt/rf/power_bounds.hpp"

namespace wdt {

void TracerConfig::validate() const {
  radio.validate();
  require(max_depth >= 0 && max_depth <= kMaxTraceDepth, "", "tracer.max_depth",
          "must be in 0.." + std::to_string(kMaxTraceDepth));
  require(rays >= 16 && rays <= 100000000, "", "tracer.rays", "must be in 16..1e8");
  require(max_transmissions >= 0 && max_transmissions <= kMaxTraceDepth, "",
          "tracer.max_transmissions", "must be in 0.." + std::to_string(kMaxTraceDepth));
  require(!transmission || max_depth + max_transmissions <= kMaxTraceDepth, "",
          "tracer.max_transmissions",
          "max_depth + max_transmissions must be <= " + std::to_string(kMaxTraceDepth));
  require(reception_factor > 0.0 && reception_factor <= 10.0, "", "tracer.reception_factor",
          "must be in (0, 10]");
  require(diffraction_model == DiffractionModel::kUtd || diffraction_model == DiffractionModel::kKnifeEdge,
          "", "tracer.diffraction_model", "must be utd or knife_edge");
}

namespace {

constexpr double kSegEps = 1e-4;      // m: start/end shrink of occlusion segments
constexpr double kHitTol = 1e-3;      // m: a refined point must be hit within this distance
constexpr double kEdgePush = 1e-3;    // m: diffraction point pushed off the wedge into the air
constexpr std::uint32_t kNoFace = 0xFFFFFFFFu;
constexpr double kMaxSlab = 1.0;      // m: thickest slab a path may pass through
constexpr double kPruneMarginDb = 6.0;  // dB: SBR keeps branches whose bound is within this
// dB: a passive interaction's loss is >= 0 up to rounding (~1e-15 dB); a branch whose lossless
// bound misses the pruning bound by more than this is pruned by the exact test as well.
constexpr double kLosslessSlackDb = 1e-9;
constexpr std::uint32_t kMaxFaces = 0xFFFFFu;  // face ids fit 20 bits of a SeqKey slot
// Reflection + diffraction search bound: per edge, the kMaxEdgeFaces faces nearest to the edge
// (horizontal distance of their bounding boxes, at most kEdgeFaceRadius) facing it.
constexpr double kEdgeFaceRadius = 4.0;  // m
constexpr std::size_t kMaxEdgeFaces = 8;

struct RawHit {
  bool hit = false;
  double t = 0.0;
  std::uint32_t prim = 0;
};

inline RawHit raw_intersect(RTCScene scene, const Vec3& o, const Vec3& d, double tnear,
                            double tfar) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh = detail::make_ray_hit(o, d, static_cast<float>(tnear), static_cast<float>(tfar));
  rtcIntersect1(scene, &ctx, &rh);
  RawHit out;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return out;
  out.hit = true;
  out.t = rh.ray.tfar;
  out.prim = rh.hit.primID;
  return out;
}

inline bool raw_occluded(RTCScene scene, const Vec3& o, const Vec3& d, double tnear, double tfar) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRay ray = detail::make_ray(o, d, static_cast<float>(tnear), static_cast<float>(tfar));
  rtcOccluded1(scene, &ctx, &ray);
  return ray.tfar < 0.0f;
}

/// Candidate interaction sequence: up to kMaxTraceDepth interactions packed 21 bits each into
/// two words: bits 0..19 = face id + 1 (0 = none), bit 20 = transmission (else reflection);
/// ordered so that sorting groups equal sequences.
struct SeqKey {
  std::uint64_t lo = 0, hi = 0;
  bool operator==(const SeqKey&) const = default;
  bool operator<(const SeqKey& o) const { return std::tie(hi, lo) < std::tie(o.hi, o.lo); }
  void set(int i, std::uint32_t face, bool transmission = false) {
    const std::uint64_t v = (static_cast<std::uint64_t>(face) + 1u) | (transmission ? (1ull << 20) : 0ull);
    if (i < 3) lo |= v << (21 * i);
    else hi |= v << (21 * (i - 3));
  }
  std::uint32_t slot(int i) const {
    const std::uint64_t w = i < 3 ? lo >> (21 * i) : hi >> (21 * (i - 3));
    return static_cast<std::uint32_t>(w & 0x1FFFFFu);
  }
  std::uint32_t get(int i) const {
    const std::uint32_t v = slot(i);
    return v == 0 ? kNoFace : (v & 0xFFFFFu) - 1u;
  }
  bool is_transmission(int i) const { return (slot(i) >> 20) != 0; }
  int size() const {
    int n = 0;
    while (n < kMaxTraceDepth && slot(n) != 0) ++n;
    return n;
  }
};

bool in_box(const Aabb3& b, const Vec3& p, double tol) {
  return (p.array() >= b.lo.array() - tol).all() && (p.array() <= b.hi.array() + tol).all();
}

/// One transmission on a straight leg: the point where the ray meets the face, the face, and the
/// thickness (solid: the box's along the normal; assembly: its stack's).
struct SlabHit {
  Vec3 p{0, 0, 0};
  std::uint32_t face = 0;
  double thickness = 0.0;
};

struct Deposit {
  std::uint32_t cell;
  SeqKey key;
};

}  // namespace

struct Tracer::Impl {
  Scene scene;
  RTCScene rtc = nullptr;
  TracerConfig config;
  std::vector<PlanarFace> faces;
  std::vector<std::uint32_t> tri_face;
  std::vector<WedgeEdge> edges;
  std::array<Complex, kMaterialCount> eta{};
  std::array<Assembly, kMaterialCount> assembly;  // per material: solid, panel or shell and its stack
  std::vector<std::uint8_t> transmissible;  // per face: may be penetrated (not floor/ceiling)
  // Diffraction models per edge, and the reflectors searched for reflection + diffraction.
  std::vector<WedgeFrame> edge_frames;
  std::vector<UtdWedge> edge_utd;
  std::vector<Vec3> edge_push;                        // kEdgePush along the wedge's bisector
  std::vector<Aabb3> face_boxes;
  std::vector<std::vector<std::uint32_t>> edge_faces;  // candidate reflectors near each edge

  /// A (edge, face) pair for Tx -> face -> edge paths, found once per Tx.
  struct EdgeFace {
    std::uint32_t edge, face;
  };

  const Assembly& assembly_of(std::uint32_t face) const {
    return assembly[static_cast<std::size_t>(faces[face].material)];
  }
  /// Reflection coefficients of a face at incidence theta: half-space Fresnel for a solid (its
  /// back side is another face), the stack's R for an assembly (internal bounces included).
  TeTm reflection(std::uint32_t face, double theta) const;
  /// Transmission coefficients of one crossing at incidence theta: the slab of the box's
  /// thickness for a solid, the stack's T for an assembly.
  TeTm transmission(std::uint32_t face, double theta, double thickness_m) const;
  /// stop_below > 0: returns 0 as soon as the field's power after an interaction is below it
  /// (every later interaction is passive: the path's power can only be lower).
  Vec3c path_field(const TracedPath& p, double stop_below = 0.0) const;
  /// With detected_only, the power below which a path of p's unfolded length is surely not
  /// detected (path_field()'s stop_below; 1e-6 of margin over rounding), else 0.
  double stop_power(const TracedPath& p, bool detected_only) const;

  void build_faces();
  void build_edge_models();

  std::uint32_t face_of(std::uint32_t prim) const { return tri_face[prim]; }
  bool blocked(const Vec3& a, const Vec3& b) const {
    const Vec3 d = b - a;
    const double len = d.norm();
    if (len <= 2 * kSegEps) return false;
    return raw_occluded(rtc, a, d / len, kSegEps, len - kSegEps);
  }

  /// Bounds of the SBR's loss terms per material (reflection; transmission of assemblies).
  struct SbrLoss {
    explicit SbrLoss(const Impl& im);
    std::array<PowerBoundTable, kMaterialCount> reflection, transmission;
  };
  std::unique_ptr<SbrLoss> sbr_loss;
  /// tabulated_coefficients: per material, the reflection and (assemblies) transmission tables
  /// path_field() reads; null in the exact mode.
  struct Tables {
    std::array<std::shared_ptr<const CoefficientTable>, kMaterialCount> reflection, transmission;
  };
  std::unique_ptr<Tables> tables;
  void build_tables();
  /// The coefficients of interaction i of p at cosine of incidence c: tabulated, or exact at
  /// theta = acos(c) (incidence_angle()'s, bit for bit).
  TeTm interaction_coefficients(const TracedPath& p, std::size_t i, double c) const;

  void shoot(const Vec3& tx, const GridSpec& grid, double rx_z, const std::vector<std::uint8_t>& mask,
             int ray_begin, int ray_end, std::vector<Deposit>& out, std::uint64_t& rays) const;
  void deposit_segment(const Vec3& o, const Vec3& u, double len, double d0, double alpha,
                       const GridSpec& grid, double rx_z, const std::vector<std::uint8_t>& mask,
                       SeqKey key, std::vector<Deposit>& out) const;
  bool refine(const Vec3& tx, const Vec3& rx, SeqKey key, TracedPath& path, bool detected_only,
              std::uint64_t& checks) const;
  /// Whether a candidate whose reflection points are rpt (image method) can reach the detection
  /// threshold: its power is at most the polarisation-tracked product of the bound tables' upper
  /// bounds of |c_TE| and |c_TM| at each interaction's exact incidence (1 for a solid's slab,
  /// whose thickness the Embree walk finds). False only where path_field() would stop the path
  /// anyway, so the Embree walk and the exact coefficients of a hopeless candidate are skipped.
  bool may_be_detected(const Vec3& tx, const Vec3& rx, SeqKey key, int n, const Vec3* rpt) const;
  bool walk_leg(const Vec3& a, const Vec3& b, std::uint32_t end_face, bool from_tx,
                const std::uint32_t* expected, int n_expected, int max_new, SlabHit* out,
                int& n_out, std::uint64_t& checks) const;
  bool direct_through(const Vec3& tx, const Vec3& rx, TracedPath& path, bool detected_only,
                      std::uint64_t& checks) const;
  // path_snr_db()'s terms that do not depend on the path, once: snr_db() is path_snr_db() bit for
  // bit, (((tx_power + array_gain) - free-space loss) - interaction loss) - noise.
  double snr_base_db = 0.0, noise_dbm = 0.0;
  double fsl_db(double length) const { return free_space_loss_db(length, config.radio.frequency_hz); }
  double snr_with_fsl(double fsl, double loss_db) const { return snr_base_db - fsl - loss_db - noise_dbm; }
  double snr_db(double length, double loss_db) const { return snr_with_fsl(fsl_db(length), loss_db); }
  double snr_bound(double travelled, double loss_db) const { return snr_db(std::max(travelled, 1e-3), loss_db); }
  bool keller_point(const WedgeEdge& e, const Vec3& a, const Vec3& b, Vec3& q) const;
  bool edge_field(std::uint32_t edge_id, const Vec3& source, const Vec3& q, const Vec3& observer,
                  const Vec3c& e_in, Vec3c& out, double min_power = 0.0) const;
  /// edge_field()'s cheap part: false where edge_field(..., min_power) would be false (UTD: the
  /// geometry and utd_coefficient_bound(); knife edge: outside the geometric shadow). Paths test
  /// occlusion between this and the full coefficient, which few candidates then need.
  bool edge_may_reach(std::uint32_t edge_id, const Vec3& source, const Vec3& q, const Vec3& observer,
                      const Vec3c& e_in, double min_power) const;
  bool knife_shadowed(std::uint32_t edge_id, const Vec3& source, const Vec3& q, const Vec3& observer,
                      Vec3& v) const;
  bool detectable(double length, double loss_db) const {
    return snr_db(length, loss_db) >= config.radio.detection_snr_db;
  }
  /// |E|^2 (relative to free space) a path of this unfolded length needs to be detected.
  double detectable_power(double length) const {
    return std::pow(10.0, (config.radio.detection_snr_db - snr_db(length, 0.0)) / 10.0);
  }
  /// detectable_power(1 m): detectable_power(l) is this times l^2 (free space) up to rounding, for
  /// decisions with margins far above it (may_be_detected()).
  double detectable_power_1m = 0.0;
  /// At most detectable_power(length), without its logarithm and power: the l^2 law is exact up
  /// to rounding (~1e-15 relative), 1e-9 of margin below it. For early rejections only (bounds
  /// and path_field()'s early stop), each followed by the exact test on what it keeps, so a
  /// lower threshold keeps more candidates but the same paths.
  double detectable_power_floor(double length) const {
    return detectable_power_1m * length * length * (1.0 - 1e-9);
  }
  bool hits_face_at(const Vec3& from, const Vec3& p, std::uint32_t face, std::uint64_t& checks) const;
  bool diffract(const Vec3& tx, const Vec3& rx, std::uint32_t edge_id, TracedPath& path,
                std::uint64_t& checks) const;
  bool reflect_diffract(const Vec3& tx, const Vec3& rx, EdgeFace ef, TracedPath& path,
                        std::uint64_t& checks) const;
  bool diffract_reflect(const Vec3& tx, const Vec3& rx, EdgeFace ef, TracedPath& path,
                        std::uint64_t& checks) const;
  std::vector<std::uint32_t> visible_edges(const Vec3& tx, double rx_z, std::uint64_t& checks) const;
  std::vector<EdgeFace> reflecting_edges(const Vec3& tx, double rx_z, std::uint64_t& checks) const;
  void finish(TracedPath& p) const;
  void trace_cell(const Vec3& tx, const Vec3& rx, const SeqKey* keys, std::size_t n_keys,
                  const std::vector<std::uint32_t>& vis_edges,
                  const std::vector<EdgeFace>& refl_edges, bool detected_only,
                  std::vector<TracedPath>& out, std::uint64_t& checks) const;
};

// ---- preprocessing ---------------------------------------------------------------------------

namespace {
struct UnionFind {
  std::vector<std::uint32_t> parent;
  explicit UnionFind(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0u); }
  std::uint32_t find(std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) parent[b] = a;  // smallest index is the root: ids independent of edge order
    else parent[a] = b;
  }
};

struct EdgeKeyHash {
  std::size_t operator()(std::uint64_t k) const { return std::hash<std::uint64_t>()(k * 0x9E3779B97F4A7C15ull); }
};

/// Welds vertices closer than 1e-5 m (meshes often duplicate corners per face or per box).
struct WeldKeyHash {
  std::size_t operator()(const std::array<std::int64_t, 3>& k) const {
    std::uint64_t h = 0x9E3779B97F4A7C15ull;
    for (const std::int64_t v : k) h = (h ^ static_cast<std::uint64_t>(v)) * 0x100000001B3ull;
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};
std::vector<std::uint32_t> weld_vertices(const TriangleMesh& mesh) {
  std::unordered_map<std::array<std::int64_t, 3>, std::uint32_t, WeldKeyHash> ids;
  std::vector<std::uint32_t> out(mesh.vertices.size());
  ids.reserve(mesh.vertices.size() * 2);
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const auto& v = mesh.vertices[i];
    auto q = [](float c) { return static_cast<std::int64_t>(std::llround(static_cast<double>(c) * 1e5)); };
    auto [it, inserted] = ids.emplace(std::array<std::int64_t, 3>{q(v.x()), q(v.y()), q(v.z())},
                                      static_cast<std::uint32_t>(i));
    out[i] = it->second;
  }
  return out;
}
}  // namespace

void Tracer::Impl::build_faces() {
  const TriangleMesh& mesh = scene.mesh();
  const auto& normals = detail::triangle_normals(scene);
  const std::size_t nt = mesh.triangles.size();
  const std::vector<std::uint32_t> weld = weld_vertices(mesh);
  auto vid = [&](std::size_t t, int k) { return weld[static_cast<std::size_t>(mesh.triangles[t][k])]; };
  auto vpos = [&](std::size_t t, int k) {
    return Vec3(mesh.vertices[static_cast<std::size_t>(mesh.triangles[t][k])].cast<double>());
  };

  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>, EdgeKeyHash> edge_tris;
  edge_tris.reserve(nt * 3);
  for (std::size_t t = 0; t < nt; ++t) {
    for (int k = 0; k < 3; ++k) {
      std::uint32_t a = vid(t, k), b = vid(t, (k + 1) % 3);
      if (a == b) continue;
      if (a > b) std::swap(a, b);
      edge_tris[(static_cast<std::uint64_t>(a) << 32) | b].push_back(static_cast<std::uint32_t>(t));
    }
  }
  UnionFind uf(nt);
  for (const auto& [key, tris] : edge_tris) {
    for (std::size_t i = 0; i < tris.size(); ++i) {
      for (std::size_t j = i + 1; j < tris.size(); ++j) {
        const std::uint32_t t1 = tris[i], t2 = tris[j];
        if (mesh.materials[t1] != mesh.materials[t2]) continue;
        if (normals[t1].dot(normals[t2]) < 1.0 - 1e-6) continue;
        bool coplanar = true;
        for (int k = 0; k < 3; ++k)
          coplanar = coplanar && std::abs(normals[t1].dot(vpos(t2, k) - vpos(t1, 0))) < 1e-5;
        if (coplanar) uf.unite(t1, t2);
      }
    }
  }
  // Face ids in order of each group's smallest triangle index.
  tri_face.assign(nt, kNoFace);
  std::vector<std::uint32_t> root_face(nt, kNoFace);
  std::vector<Vec3> nsum;
  std::vector<Vec3> csum;
  for (std::size_t t = 0; t < nt; ++t) {
    const std::uint32_t r = uf.find(static_cast<std::uint32_t>(t));
    if (root_face[r] == kNoFace) {
      root_face[r] = static_cast<std::uint32_t>(faces.size());
      faces.push_back(PlanarFace{});
      faces.back().material = mesh.materials[t];
      nsum.emplace_back(Vec3::Zero());
      csum.emplace_back(Vec3::Zero());
    }
    const std::uint32_t f = root_face[r];
    tri_face[t] = f;
    const Vec3 a = vpos(t, 0), b = vpos(t, 1), c = vpos(t, 2);
    const Vec3 cr = (b - a).cross(c - a);
    const double area = 0.5 * cr.norm();
    faces[f].area += area;
    nsum[f] += area * normals[t];
    csum[f] += area * (a + b + c) / 3.0;
  }
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const double area = faces[f].area;
    faces[f].normal = nsum[f].norm() > 0 ? Vec3(nsum[f].normalized()) : Vec3(0, 0, 1);
    const Vec3 centroid = area > 0 ? Vec3(csum[f] / area) : Vec3::Zero();
    faces[f].offset = faces[f].normal.dot(centroid);
  }

  // Wedge edges: vertical, exactly two triangles of different faces, convex.
  std::vector<std::pair<std::uint64_t, WedgeEdge>> found;
  for (const auto& [key, tris] : edge_tris) {
    if (tris.size() != 2) continue;
    const std::uint32_t t1 = tris[0], t2 = tris[1];
    if (tri_face[t1] == tri_face[t2]) continue;
    const auto a_id = static_cast<std::uint32_t>(key >> 32), b_id = static_cast<std::uint32_t>(key & 0xFFFFFFFFu);
    const Vec3 a = mesh.vertices[a_id].cast<double>(), b = mesh.vertices[b_id].cast<double>();
    const Vec3 d = b - a;
    if (d.norm() < 1e-3 || std::abs(d.z()) < 0.99 * d.norm()) continue;
    const Vec3& n1 = normals[t1];
    const Vec3& n2 = normals[t2];
    if (n1.dot(n2) > 1.0 - 1e-6) continue;  // coplanar (different material): no wedge
    // Convex: the other triangle's vertices lie behind the first triangle's plane.
    double behind = 0.0;
    for (int k = 0; k < 3; ++k) behind = std::min(behind, n1.dot(vpos(t2, k) - a));
    if (behind > -1e-6) continue;
    WedgeEdge e;
    e.a = a.z() <= b.z() ? a : b;
    e.b = a.z() <= b.z() ? b : a;
    e.n1 = n1;
    e.n2 = n2;
    e.f1 = tri_face[t1];
    e.f2 = tri_face[t2];
    e.interior_angle = kPi - std::acos(std::clamp(n1.dot(n2), -1.0, 1.0));
    found.emplace_back(key, e);
  }
  // Deterministic order (hash-map iteration order is not).
  std::sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  for (auto& [key, e] : found) edges.push_back(e);
}

void Tracer::Impl::build_edge_models() {
  const TriangleMesh& mesh = scene.mesh();
  face_boxes.assign(faces.size(), Aabb3{});
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k)
      face_boxes[tri_face[t]].extend(
          mesh.vertices[static_cast<std::size_t>(mesh.triangles[t][k])].cast<double>());
  for (const WedgeEdge& e : edges) {
    edge_frames.push_back(make_wedge_frame(e.b - e.a, e.n1, e.n2));
    UtdWedge w;
    w.n = edge_frames.back().n;
    w.face0.eta = eta[static_cast<std::size_t>(faces[e.f1].material)];
    w.facen.eta = eta[static_cast<std::size_t>(faces[e.f2].material)];
    edge_utd.push_back(w);
    edge_push.push_back(kEdgePush * (e.n1 + e.n2).normalized());
    // Candidate reflectors: facing the edge, near it, not its own two faces (UTD's reflection
    // terms already hold those), not wholly inside the wedge's interior angle.
    const WedgeFrame& fr = edge_frames.back();
    const Vec3 mid = 0.5 * (e.a + e.b);
    std::vector<std::pair<double, std::uint32_t>> near;
    for (std::uint32_t f = 0; f < faces.size(); ++f) {
      if (f == e.f1 || f == e.f2) continue;
      const PlanarFace& pf = faces[f];
      const Aabb3& box = face_boxes[f];
      if (pf.normal.dot(mid) - pf.offset < 1e-3) continue;
      if (box.hi.z() < e.a.z() - 1e-3 || box.lo.z() > e.b.z() + 1e-3) continue;
      const double dx = std::max({box.lo.x() - mid.x(), 0.0, mid.x() - box.hi.x()});
      const double dy = std::max({box.lo.y() - mid.y(), 0.0, mid.y() - box.hi.y()});
      const double d = std::hypot(dx, dy);
      if (d > kEdgeFaceRadius) continue;
      if (std::abs(pf.normal.z()) < 0.5 && d > 1e-6) {
        bool outside = false;
        for (int c = 0; c < 4 && !outside; ++c) {
          const Vec3 corner((c & 1) ? box.hi.x() : box.lo.x(), (c & 2) ? box.hi.y() : box.lo.y(), mid.z());
          outside = fr.angle(corner - mid) <= fr.n * kPi;
        }
        if (!outside) continue;
      }
      near.emplace_back(d, f);
    }
    std::sort(near.begin(), near.end());
    if (near.size() > kMaxEdgeFaces) near.resize(kMaxEdgeFaces);
    edge_faces.emplace_back();
    for (const auto& [d, f] : near) edge_faces.back().push_back(f);
  }
}

Tracer::Tracer(const Scene& scene, const TracerConfig& config) : impl_(std::make_unique<Impl>()) {
  config.validate();
  if (!scene.valid()) throw Error("tracer: the scene is empty");
  impl_->scene = scene;
  impl_->rtc = detail::embree_scene(scene);
  impl_->config = config;
  impl_->snr_base_db = config.radio.tx_power_dbm + config.radio.array_gain_db;
  impl_->noise_dbm = config.radio.noise_dbm();
  impl_->detectable_power_1m = impl_->detectable_power(1.0);
  for (int m = 0; m < kMaterialCount; ++m) {
    const auto mat = static_cast<Material>(m);
    impl_->eta[static_cast<std::size_t>(m)] = relative_permittivity(mat, config.radio.frequency_hz);
    impl_->assembly[static_cast<std::size_t>(m)] = material_assembly(mat, config.radio.frequency_hz);
  }
  impl_->build_faces();
  if (impl_->faces.size() >= kMaxFaces) throw Error("tracer: more than 2^20 planar faces");
  impl_->build_edge_models();
  impl_->sbr_loss = std::make_unique<Impl::SbrLoss>(*impl_);
  if (config.tabulated_coefficients) impl_->build_tables();
  // Floor and ceiling slabs are not penetrated: nothing is traced on their far side. A shell's
  // faces are thin skins of a hollow box (a cabinet's top included): all penetrable.
  impl_->transmissible.resize(impl_->faces.size());
  for (std::size_t f = 0; f < impl_->faces.size(); ++f) {
    const bool shell = impl_->assembly_of(static_cast<std::uint32_t>(f)).kind == AssemblyKind::kShell;
    impl_->transmissible[f] = shell || std::abs(impl_->faces[f].normal.z()) < 0.5 ? 1 : 0;
  }
}

Tracer::~Tracer() = default;
const TracerConfig& Tracer::config() const { return impl_->config; }
const std::vector<PlanarFace>& Tracer::faces() const { return impl_->faces; }
const std::vector<std::uint32_t>& Tracer::triangle_faces() const { return impl_->tri_face; }
const std::vector<WedgeEdge>& Tracer::edges() const { return impl_->edges; }

// ---- shooting and bouncing -------------------------------------------------------------------

void Tracer::Impl::deposit_segment(const Vec3& o, const Vec3& u, double len, double d0,
                                   double alpha, const GridSpec& grid, double rx_z,
                                   const std::vector<std::uint8_t>& mask, SeqKey key,
                                   std::vector<Deposit>& out) const {
  const double k = config.reception_factor * alpha;
  const double r_max = k * (d0 + len);
  // Part of the segment within r_max of the receiver plane.
  double s0 = 0.0, s1 = len;
  if (std::abs(u.z()) > 1e-12) {
    double a = (rx_z - r_max - o.z()) / u.z(), b = (rx_z + r_max - o.z()) / u.z();
    if (a > b) std::swap(a, b);
    s0 = std::max(s0, a);
    s1 = std::min(s1, b);
  } else if (std::abs(o.z() - rx_z) > r_max) {
    return;
  }
  if (s0 > s1) return;
  const double ay = o.y() + s0 * u.y(), by = o.y() + s1 * u.y();
  const double inv = 1.0 / grid.cell;
  const int iy0 = std::max(0, static_cast<int>(std::floor((std::min(ay, by) - r_max - grid.origin.y()) * inv - 0.5)));
  const int iy1 = std::min(grid.height - 1, static_cast<int>(std::ceil((std::max(ay, by) + r_max - grid.origin.y()) * inv - 0.5)));
  for (int iy = iy0; iy <= iy1; ++iy) {
    const double cy = grid.origin.y() + (iy + 0.5) * grid.cell;
    // s-range of the sub-segment whose y is within r_max of this row.
    double t0 = s0, t1 = s1;
    if (std::abs(u.y()) > 1e-12) {
      double a = (cy - r_max - o.y()) / u.y(), b = (cy + r_max - o.y()) / u.y();
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      if (t0 > t1) continue;
    } else if (std::abs(o.y() - cy) > r_max) {
      continue;
    }
    const double x0 = std::min(o.x() + t0 * u.x(), o.x() + t1 * u.x()) - r_max;
    const double x1 = std::max(o.x() + t0 * u.x(), o.x() + t1 * u.x()) + r_max;
    const int ix0 = std::max(0, static_cast<int>(std::floor((x0 - grid.origin.x()) * inv - 0.5)));
    const int ix1 = std::min(grid.width - 1, static_cast<int>(std::ceil((x1 - grid.origin.x()) * inv - 0.5)));
    for (int ix = ix0; ix <= ix1; ++ix) {
      const std::size_t lin = static_cast<std::size_t>(iy) * static_cast<std::size_t>(grid.width) + static_cast<std::size_t>(ix);
      if (mask[lin] == 0) continue;
      const Vec3 c(grid.origin.x() + (ix + 0.5) * grid.cell, cy, rx_z);
      const double s = std::clamp((c - o).dot(u), 0.0, len);
      const double dist2 = (o + s * u - c).squaredNorm();
      const double r = k * (d0 + s);
      if (dist2 <= r * r) out.push_back(Deposit{static_cast<std::uint32_t>(lin), key});
    }
  }
}

TeTm Tracer::Impl::reflection(std::uint32_t face, double theta) const {
  const Assembly& a = assembly_of(face);
  if (a.kind != AssemblyKind::kSolid) return stack_reflection(a.layers, theta, config.radio.frequency_hz);
  return fresnel_coefficients(eta[static_cast<std::size_t>(faces[face].material)], theta);
}

TeTm Tracer::Impl::transmission(std::uint32_t face, double theta, double thickness_m) const {
  const Assembly& a = assembly_of(face);
  const double f = config.radio.frequency_hz;
  if (a.kind != AssemblyKind::kSolid) return stack_transmission(a.layers, theta, f);
  return slab_transmission_coefficients(eta[static_cast<std::size_t>(faces[face].material)], theta,
                                        thickness_m, f);
}

namespace {
/// Power of the stronger polarisation after an interaction with coefficients c: an optimistic
/// bound for pruning, since any field is a power mix of the two.
double power_bound(const TeTm& c) { return std::max(std::norm(c.te), std::norm(c.tm)); }
double loss_of(double power) { return pruning_loss_db(power); }

/// One interaction's term of an SBR branch's loss bound: loss_of(power_bound(c)) of the face's
/// coefficients c at the hit's cosine of incidence, or already evaluated (exact >= 0).
struct LossTerm {
  double cos_i = 1.0;
  double exact = -1.0;
  std::uint32_t face = 0;
  bool transmission = false;
};

/// An SBR branch's loss bound, the sum (in interaction order, as doubles) of its terms: known
/// exactly for the first n_known terms, bounded by [lo, hi] with all of them.
struct LazyLoss {
  double known = 0.0, lo = 0.0, hi = 0.0;
  int n_known = 0, n_terms = 0;
  std::array<LossTerm, kMaxTraceDepth> terms{};
};

/// A ray of the SBR tree waiting to be traced.
struct RayNode {
  Vec3 o, d;
  double travelled = 0.0;
  LazyLoss loss;
  SeqKey key;
  int n = 0, n_refl = 0, n_trans = 0;
};
}  // namespace

Tracer::Impl::SbrLoss::SbrLoss(const Impl& im) {
  const double f = im.config.radio.frequency_hz;
  std::array<bool, kMaterialCount> used{};
  for (const PlanarFace& pf : im.faces) used[static_cast<std::size_t>(pf.material)] = true;
  for (int m = 0; m < kMaterialCount; ++m) {
    if (!used[static_cast<std::size_t>(m)]) continue;  // tables only for the scene's materials
    const Assembly& as = im.assembly[static_cast<std::size_t>(m)];
    const Complex eta = im.eta[static_cast<std::size_t>(m)];
    if (as.kind == AssemblyKind::kSolid) {
      reflection[static_cast<std::size_t>(m)] =
          PowerBoundTable([&](double theta) { return fresnel_coefficients(eta, theta); });
    } else {
      reflection[static_cast<std::size_t>(m)] =
          PowerBoundTable([&](double theta) { return stack_reflection(as.layers, theta, f); });
      transmission[static_cast<std::size_t>(m)] =
          PowerBoundTable([&](double theta) { return stack_transmission(as.layers, theta, f); });
    }
  }
}

namespace {
/// The exact term: the coefficients as the exact paths evaluate them (reflection(),
/// transmission(): a stack's R or T alone is bit for bit its stack_coefficients() R or T).
double exact_term(const Tracer::Impl& im, const LossTerm& t) {
  const double theta = std::acos(t.cos_i);
  return loss_of(power_bound(t.transmission ? im.transmission(t.face, theta, 0.0) : im.reflection(t.face, theta)));
}

void resolve(const Tracer::Impl& im, LazyLoss& l) {
  for (; l.n_known < l.n_terms; ++l.n_known) {
    LossTerm& t = l.terms[static_cast<std::size_t>(l.n_known)];
    if (t.exact < 0.0) t.exact = exact_term(im, t);
    l.known = l.known + t.exact;
  }
  l.lo = l.hi = l.known;
}

/// Adds to a branch's bound one more term of loss in [lo, hi] (lo == hi: exact), in place (a
/// child starts as a copy of its parent on the SBR stack: no further copies).
void add_term(LazyLoss& c, const LossTerm& t, double lo, double hi) {
  c.terms[static_cast<std::size_t>(c.n_terms++)] = t;
  if (t.exact >= 0.0 && c.n_known + 1 == c.n_terms) {
    c.known = c.known + t.exact;
    c.n_known = c.n_terms;
    c.lo = c.hi = c.known;
  } else {
    // Rounding is monotone: lo + lo' <= exact + exact' <= hi + hi' in doubles too.
    c.lo = c.lo + lo;
    c.hi = c.hi + hi;
  }
}

/// Whether snr_with_fsl(fsl, the branch's exact loss) >= threshold. snr_with_fsl() is monotone
/// (non-increasing) in the loss: the bounds decide unless they straddle the threshold, and only
/// then are the exact terms evaluated.
bool snr_at_least(const Tracer::Impl& im, LazyLoss& l, double fsl, double threshold) {
  if (im.snr_with_fsl(fsl, l.hi) >= threshold) return true;
  if (im.snr_with_fsl(fsl, l.lo) < threshold) return false;
  resolve(im, l);
  return im.snr_with_fsl(fsl, l.known) >= threshold;
}
}  // namespace

void Tracer::Impl::shoot(const Vec3& tx, const GridSpec& grid, double rx_z,
                         const std::vector<std::uint8_t>& mask, int ray_begin, int ray_end,
                         std::vector<Deposit>& out, std::uint64_t& rays) const {
  const int n = config.rays;
  const double alpha = std::sqrt(4.0 * kPi / n);  // mean angular spacing of the rays, rad
  const Aabb3& box = scene.bounds();
  const double far = 2.0 * (box.hi - box.lo).norm() + 1.0;
  const int max_t = config.transmission ? config.max_transmissions : 0;
  const double keep = config.radio.detection_snr_db - kPruneMarginDb;
  auto table_term = [](const PowerBoundTable& t, double c, double& lo, double& hi) { t.loss_bounds(c, lo, hi); };
  std::vector<RayNode> stack;
  stack.reserve(64);
  for (int i = ray_begin; i < ray_end; ++i) {
    stack.clear();
    RayNode root;
    root.o = tx;
    root.d = sbr_ray_direction(i, n);
    stack.push_back(root);
    // Depth-first over the tree of reflected and transmitted continuations.
    while (!stack.empty()) {
      RayNode nd = stack.back();
      stack.pop_back();
      const RawHit h = raw_intersect(rtc, nd.o, nd.d, nd.n == 0 ? 0.0 : kSegEps, far);
      ++rays;
      const double len = h.hit ? h.t : far;
      // Transmission-only sequences are found exactly per cell (direct_through), not here.
      if (nd.n_refl > 0) deposit_segment(nd.o, nd.d, len, nd.travelled, alpha, grid, rx_z, mask, nd.key, out);
      if (!h.hit || nd.n >= kMaxTraceDepth) continue;
      const double trav = nd.travelled + len;
      const double fsl_trav = fsl_db(std::max(trav, 1e-3));  // snr_bound(trav, .)'s, once per hit
      // Every continuation loses power (|R|, |T| <= 1) and travels at least as far: when the
      // distance alone puts it below the pruning bound, none is kept (exactly the test below, with
      // a slack far above rounding), and its coefficients and exit-face ray are not needed.
      if (!snr_at_least(*this, nd.loss, fsl_trav, keep - kLosslessSlackDb)) continue;
      const std::uint32_t f = face_of(h.prim);
      const PlanarFace& pf = faces[f];
      const Vec3 p = nd.o + len * nd.d;
      const double cos_i = std::min(1.0, std::abs(nd.d.dot(pf.normal)));
      const auto mat = static_cast<std::size_t>(pf.material);
      const Assembly& as = assembly_of(f);
      const bool shell = as.kind == AssemblyKind::kShell;
      LossTerm term;
      term.face = f;
      term.cos_i = cos_i;
      double lo = 0.0, hi = 0.0;
      if (nd.n_trans < max_t && transmissible[f] != 0 && shell && cos_i > 1e-3) {
        // A shell's skin, entered or left: one transmission, going on from the hit point.
        term.transmission = true;
        table_term(sbr_loss->transmission[mat], cos_i, lo, hi);
        RayNode& c = stack.emplace_back(nd);
        add_term(c.loss, term, lo, hi);
        if (snr_at_least(*this, c.loss, fsl_trav, keep)) {
          c.o = p;
          c.travelled = trav;
          c.key.set(nd.n, f, true);
          ++c.n;
          ++c.n_trans;
        } else {
          stack.pop_back();
        }
      } else if (!shell && nd.n_trans < max_t && transmissible[f] != 0 && nd.d.dot(pf.normal) < -1e-3) {
        // Solid or panel: enter here, leave through the parallel opposite face.
        const RawHit x = raw_intersect(rtc, p, nd.d, kSegEps, kMaxSlab / cos_i + kSegEps);
        ++rays;
        if (x.hit && faces[face_of(x.prim)].normal.dot(pf.normal) < -0.999) {
          term.transmission = true;
          if (as.kind == AssemblyKind::kSolid) {
            // A slab's coefficient depends on its thickness too: evaluated here, exactly.
            term.exact = loss_of(power_bound(transmission(f, std::acos(cos_i), x.t * cos_i)));
            lo = hi = term.exact;
          } else {
            table_term(sbr_loss->transmission[mat], cos_i, lo, hi);
          }
          RayNode& c = stack.emplace_back(nd);
          add_term(c.loss, term, lo, hi);
          if (snr_at_least(*this, c.loss, fsl_db(std::max(trav + x.t, 1e-3)), keep)) {
            c.o = p + x.t * nd.d;
            c.travelled = trav + x.t;
            c.key.set(nd.n, f, true);
            ++c.n;
            ++c.n_trans;
          } else {
            stack.pop_back();
          }
        }
      }
      if (nd.n_refl < config.max_depth) {
        LossTerm r = term;
        r.transmission = false;
        r.exact = -1.0;
        table_term(sbr_loss->reflection[mat], cos_i, lo, hi);
        RayNode& c = stack.emplace_back(nd);
        add_term(c.loss, r, lo, hi);
        if (snr_at_least(*this, c.loss, fsl_trav, keep)) {
          c.o = p;
          c.d = nd.d - 2.0 * nd.d.dot(pf.normal) * pf.normal;
          c.travelled = trav;
          c.key.set(nd.n, f, false);
          ++c.n;
          ++c.n_refl;
        } else {
          stack.pop_back();
        }
      }
    }
  }
}

// ---- exact paths -----------------------------------------------------------------------------

void Tracer::Impl::finish(TracedPath& p) const {
  const int n = p.n_interactions;
  double len = 0.0;
  for (int i = 0; i <= n; ++i) len += (p.points[static_cast<std::size_t>(i + 1)] - p.points[static_cast<std::size_t>(i)]).norm();
  p.length_m = len;
  p.delay_s = len / kSpeedOfLight;
  p.snr_db = snr_db(len, p.interaction_loss_db);
  p.aod = azimuth(Vec3(p.points[1] - p.points[0]));
  p.aoa = azimuth(Vec3(p.points[static_cast<std::size_t>(n)] - p.points[static_cast<std::size_t>(n + 1)]));
}

bool Tracer::Impl::walk_leg(const Vec3& a, const Vec3& b, std::uint32_t end_face, bool from_tx,
                            const std::uint32_t* expected, int n_expected, int max_new,
                            SlabHit* out, int& n_out, std::uint64_t& checks) const {
  // The straight leg a -> b must end exactly on end_face at b (a reflection point), or, with
  // end_face == kNoFace, reach b unobstructed. Whatever it hits on the way must be a slab it
  // crosses: the faces expected[0..n_expected) in order, or (expected == nullptr) any
  // penetrable slabs, at most max_new. The penetrated faces themselves are not occluders.
  n_out = 0;
  const Vec3 dv = b - a;
  const double len = dv.norm();
  if (len < 1e-6) return false;
  const Vec3 u = dv / len;
  const bool discover = expected == nullptr;
  Vec3 cur = a;
  double done = 0.0;
  double tnear = from_tx ? 0.0 : kSegEps;
  for (;;) {
    const double rem = len - done;
    const bool more = !discover && n_out < n_expected;
    ++checks;
    if (end_face == kNoFace && !more && !discover)  // nothing may be in the way any more
      return !(rem > 2 * kSegEps && raw_occluded(rtc, cur, u, kSegEps, rem - kSegEps));
    const double tfar = end_face == kNoFace ? rem - kSegEps : rem + kHitTol;
    const RawHit h = tfar > tnear ? raw_intersect(rtc, cur, u, tnear, tfar) : RawHit{};
    if (!h.hit) return end_face == kNoFace && !more;
    const std::uint32_t f = face_of(h.prim);
    if (end_face != kNoFace && f == end_face && !more && h.t >= rem - kHitTol - 1e-5 * len) return true;
    if (discover ? n_out >= max_new : (!more || f != expected[n_out])) return false;
    const PlanarFace& pf = faces[f];
    const Assembly& as = assembly_of(f);
    const double c = -u.dot(pf.normal);  // cosine of incidence; > 0 when entering from outside
    const Vec3 p = cur + h.t * u;
    if (as.kind == AssemblyKind::kShell) {
      // A skin of a hollow box, entered (c > 0) or left (c < 0): the leg goes on from p.
      if (std::abs(c) < 1e-3) return false;
      done += h.t;
      out[n_out++] = SlabHit{p, f, as.thickness_m()};
      cur = p;
      tnear = kSegEps;
      continue;
    }
    if (transmissible[f] == 0 || c < 1e-3) return false;
    ++checks;
    const RawHit x = raw_intersect(rtc, p, u, kSegEps, kMaxSlab / c + kSegEps);
    if (!x.hit || faces[face_of(x.prim)].normal.dot(pf.normal) > -0.999) return false;
    done += h.t + x.t;
    if (done >= len - kSegEps) return false;  // the end point would be inside the slab
    // A panel's crossing is its stack; the box's geometric thickness does not enter the physics.
    out[n_out++] = SlabHit{p, f, as.kind == AssemblyKind::kPanel ? as.thickness_m() : x.t * c};
    cur = p + x.t * u;
    tnear = kSegEps;
  }
}

void Tracer::Impl::build_tables() {
  // Tables depend on the material and the frequency only: built once per process and shared by
  // every tracer (a field's tracer is built per trace_field(scene, ...) call).
  static std::mutex mutex;
  static std::map<std::pair<int, double>, std::shared_ptr<const CoefficientTable>> cache;
  const double f = config.radio.frequency_hz;
  tables = std::make_unique<Tables>();
  std::array<bool, kMaterialCount> used{};
  for (const PlanarFace& pf : faces) used[static_cast<std::size_t>(pf.material)] = true;
  const std::lock_guard<std::mutex> lock(mutex);
  for (int m = 0; m < kMaterialCount; ++m) {
    if (!used[static_cast<std::size_t>(m)]) continue;
    const Assembly as = assembly[static_cast<std::size_t>(m)];
    const Complex e = eta[static_cast<std::size_t>(m)];
    auto get = [&](int slot, std::function<TeTm(double)> fn) {
      auto& t = cache[{2 * m + slot, f}];
      if (!t) t = std::make_shared<const CoefficientTable>(std::move(fn));
      return t;
    };
    if (as.kind == AssemblyKind::kSolid) {
      tables->reflection[static_cast<std::size_t>(m)] =
          get(0, [e](double theta) { return fresnel_coefficients(e, theta); });
    } else {
      tables->reflection[static_cast<std::size_t>(m)] =
          get(0, [as, f](double theta) { return stack_reflection(as.layers, theta, f); });
      tables->transmission[static_cast<std::size_t>(m)] =
          get(1, [as, f](double theta) { return stack_transmission(as.layers, theta, f); });
    }
  }
}

TeTm Tracer::Impl::interaction_coefficients(const TracedPath& p, std::size_t i, double c) const {
  const std::uint32_t f = p.ids[i];
  const bool trans = p.kinds[i] == Interaction::kTransmission;
  if (tables != nullptr) {
    const auto mat = static_cast<std::size_t>(faces[f].material);
    if (!trans) return tables->reflection[mat]->at(c);
    if (assembly_of(f).kind != AssemblyKind::kSolid) return tables->transmission[mat]->at(c);
  }
  const double theta = std::acos(c);
  return trans ? transmission(f, theta, p.thickness[i]) : reflection(f, theta);
}

/// Field after the path's interactions, tracked from the Tx's vertical dipole (|E_in| = 1).
Vec3c Tracer::Impl::path_field(const TracedPath& p, double stop_below) const {
  Vec3 k = (p.points[1] - p.points[0]).normalized();
  Vec3c e = vertical_polarisation(k).cast<Complex>();
  for (int i = 0; i < p.n_interactions; ++i) {
    const auto ii = static_cast<std::size_t>(i);
    const Vec3& n = faces[p.ids[ii]].normal;
    const double c = std::min(1.0, std::abs(k.dot(n)));  // incidence_angle(k, n) = acos(c)
    const TeTm coefficients = interaction_coefficients(p, ii, c);
    if (p.kinds[ii] == Interaction::kTransmission)
      e = transmit_field(e, k, n, coefficients);
    else
      e = reflect_field(e, k, n, coefficients);
    if (stop_below > 0.0 && e.squaredNorm() < stop_below) return Vec3c::Zero();
    k = (p.points[ii + 2] - p.points[ii + 1]).normalized();
  }
  return e;
}

double Tracer::Impl::stop_power(const TracedPath& p, bool detected_only) const {
  if (!detected_only) return 0.0;
  double len = 0.0;  // finish()'s length
  for (int i = 0; i <= p.n_interactions; ++i)
    len += (p.points[static_cast<std::size_t>(i + 1)] - p.points[static_cast<std::size_t>(i)]).norm();
  return detectable_power_floor(len) * (1.0 - 1e-6);
}

bool Tracer::Impl::may_be_detected(const Vec3& tx, const Vec3& rx, SeqKey key, int n,
                                   const Vec3* rpt) const {
  // The field is bounded as E = x1 u1 + x2 u2 on a real orthonormal basis (u1, u2) transverse to
  // the ray, |x1| <= a1, |x2| <= a2. An interaction decomposes E on its (s, p) as path_field()
  // does: |E.s| <= a1 |u1.s| + a2 |u2.s| (likewise p), then scales each by the table's bound of
  // |c_TE| or |c_TM|. Near normal incidence the TE direction is ill-conditioned; there both
  // components take the larger bound, which holds on any basis.
  std::array<Vec3, kMaxTraceDepth + 2> pts;  // Tx, reflection points, Rx
  int n_pts = 0;
  pts[static_cast<std::size_t>(n_pts++)] = tx;
  int r = 0;
  for (int j = 0; j < n; ++j)
    if (!key.is_transmission(j)) pts[static_cast<std::size_t>(n_pts++)] = rpt[r++];
  pts[static_cast<std::size_t>(n_pts++)] = rx;
  double len = 0.0;
  Vec3 k = pts[1] - pts[0];
  {
    const double l = k.norm();
    if (!(l > 0.0)) return true;  // degenerate: let the walk decide
    len += l;
    k /= l;
  }
  Vec3 u1 = vertical_polarisation(k), u2 = k.cross(u1);
  double a1 = 1.0, a2 = 0.0;
  int leg = 0;
  for (int j = 0; j < n; ++j) {
    const std::uint32_t f = key.get(j);
    const PlanarFace& pf = faces[f];
    const auto mat = static_cast<std::size_t>(pf.material);
    const double c = std::min(1.0, std::abs(k.dot(pf.normal)));
    const bool trans = key.is_transmission(j);
    double te_hi = 1.0, tm_hi = 1.0;  // a solid's slab: |T| <= 1 (its thickness is not known yet)
    if (!trans) sbr_loss->reflection[mat].polarisation_hi(c, te_hi, tm_hi);
    else if (assembly_of(f).kind != AssemblyKind::kSolid) sbr_loss->transmission[mat].polarisation_hi(c, te_hi, tm_hi);
    Vec3 s = k.cross(pf.normal);
    const double s2 = s.squaredNorm();
    if (s2 < 1e-6) {
      const double m = std::max(te_hi, tm_hi);
      te_hi = tm_hi = m;
      s = k.unitOrthogonal();
    } else {
      s /= std::sqrt(s2);
    }
    const Vec3 p_in = s.cross(k);
    const double xs = a1 * std::abs(u1.dot(s)) + a2 * std::abs(u2.dot(s));
    const double xp = a1 * std::abs(u1.dot(p_in)) + a2 * std::abs(u2.dot(p_in));
    a1 = std::sqrt(te_hi) * xs;
    a2 = std::sqrt(tm_hi) * xp;
    u1 = s;
    u2 = p_in;
    if (!trans) {  // the next leg
      ++leg;
      Vec3 d = pts[static_cast<std::size_t>(leg + 1)] - pts[static_cast<std::size_t>(leg)];
      const double l = d.norm();
      if (!(l > 0.0)) return true;
      len += l;
      k = d / l;
      u2 = s.cross(k);  // p_out = s x k_out
    }
  }
  // Margins far above rounding and the tables' verified error: a doubt keeps the candidate.
  return (a1 * a1 + a2 * a2) * (1.0 + 1e-3) >= detectable_power_1m * len * len * (1.0 - 1e-6);
}

bool Tracer::Impl::refine(const Vec3& tx, const Vec3& rx, SeqKey key, TracedPath& path,
                          bool detected_only, std::uint64_t& checks) const {
  const int n = key.size();
  // Reflections determine the geometry (image method); transmissions are points on the
  // straight legs between them.
  std::array<int, kMaxTraceDepth> refl{};
  int m = 0;
  for (int j = 0; j < n; ++j)
    if (!key.is_transmission(j)) refl[static_cast<std::size_t>(m++)] = j;
  if (m == 0) return false;  // transmissions only: direct_through() finds those
  std::array<Vec3, kMaxTraceDepth + 1> img;
  img[0] = tx;
  for (int r = 0; r < m; ++r) {
    const std::uint32_t f = key.get(refl[static_cast<std::size_t>(r)]);
    if (r > 0 && f == key.get(refl[static_cast<std::size_t>(r - 1)])) return false;  // same plane twice
    const PlanarFace& pf = faces[f];
    const Vec3& p = img[static_cast<std::size_t>(r)];
    img[static_cast<std::size_t>(r + 1)] = p - 2.0 * (pf.normal.dot(p) - pf.offset) * pf.normal;
  }
  std::array<Vec3, kMaxTraceDepth> rpt;
  Vec3 target = rx;
  for (int r = m; r >= 1; --r) {
    const PlanarFace& pf = faces[key.get(refl[static_cast<std::size_t>(r - 1)])];
    const Vec3& im = img[static_cast<std::size_t>(r)];
    const double da = pf.normal.dot(target) - pf.offset;
    const double db = pf.normal.dot(im) - pf.offset;
    if (da * db >= 0.0 || std::abs(da - db) < 1e-12) return false;  // not on opposite sides
    const double t = da / (da - db);
    target = target + t * (im - target);
    rpt[static_cast<std::size_t>(r - 1)] = target;
  }
  // A reflection point off its face's bounding box fails its leg's hit test in walk_leg(): the
  // hit lies on the face and within kHitTol + 1e-5 leg lengths of the point along the leg (the
  // float rays' rounding, ~1e-5 m, is far inside the further kHitTol). Rejected here without
  // the walk's Embree queries: the same candidates fail, the same paths pass.
  for (int r = 0; r < m; ++r) {
    const auto rr = static_cast<std::size_t>(r);
    const double leg = (rpt[rr] - (r == 0 ? tx : rpt[rr - 1])).norm();
    if (!in_box(face_boxes[key.get(refl[rr])], rpt[rr], 2.0 * kHitTol + 1e-5 * leg)) return false;
  }
  if (detected_only && !may_be_detected(tx, rx, key, n, rpt.data())) return false;
  path.n_interactions = n;
  path.points[0] = tx;
  path.points[static_cast<std::size_t>(n + 1)] = rx;
  // Every leg: the slabs of the sequence crossed in order (entering and leaving parallel faces),
  // nothing else in the way, and the next reflection face hit exactly at the refined point.
  int j = 0;  // next interaction index
  for (int leg = 0; leg <= m; ++leg) {
    const Vec3 a = leg == 0 ? tx : rpt[static_cast<std::size_t>(leg - 1)];
    const bool last = leg == m;
    const Vec3 b = last ? rx : rpt[static_cast<std::size_t>(leg)];
    const int j_end = last ? n : refl[static_cast<std::size_t>(leg)];
    std::array<std::uint32_t, kMaxTraceDepth> exp{};
    const int n_exp = j_end - j;
    for (int q = 0; q < n_exp; ++q) exp[static_cast<std::size_t>(q)] = key.get(j + q);
    std::array<SlabHit, kMaxTraceDepth> slabs;
    int n_slabs = 0;
    const std::uint32_t end_face = last ? kNoFace : key.get(j_end);
    if (!walk_leg(a, b, end_face, leg == 0, exp.data(), n_exp, 0, slabs.data(), n_slabs, checks))
      return false;
    for (int q = 0; q < n_slabs; ++q, ++j) {
      const auto jj = static_cast<std::size_t>(j);
      path.points[jj + 1] = slabs[static_cast<std::size_t>(q)].p;
      path.kinds[jj] = Interaction::kTransmission;
      path.ids[jj] = slabs[static_cast<std::size_t>(q)].face;
      path.thickness[jj] = static_cast<float>(slabs[static_cast<std::size_t>(q)].thickness);
    }
    if (!last) {
      const auto jj = static_cast<std::size_t>(j);
      path.points[jj + 1] = b;
      path.kinds[jj] = Interaction::kReflection;
      path.ids[jj] = end_face;
      path.thickness[jj] = 0.0f;
      ++j;
    }
  }
  // Polarisation-tracked interaction loss (vertical dipole at the Tx, docs/physics.md).
  const double power = path_field(path, stop_power(path, detected_only)).squaredNorm();
  if (!(power > 0.0)) return false;
  path.interaction_loss_db = -10.0 * std::log10(power);
  finish(path);
  return true;
}

bool Tracer::Impl::direct_through(const Vec3& tx, const Vec3& rx, TracedPath& path,
                                  bool detected_only, std::uint64_t& checks) const {
  std::array<SlabHit, kMaxTraceDepth> slabs;
  int n = 0;
  if (!walk_leg(tx, rx, kNoFace, true, nullptr, 0, config.max_transmissions, slabs.data(), n, checks) || n == 0)
    return false;
  path.n_interactions = n;
  path.points[0] = tx;
  for (int q = 0; q < n; ++q) {
    const auto qq = static_cast<std::size_t>(q);
    path.points[qq + 1] = slabs[qq].p;
    path.kinds[qq] = Interaction::kTransmission;
    path.ids[qq] = slabs[qq].face;
    path.thickness[qq] = static_cast<float>(slabs[qq].thickness);
  }
  path.points[static_cast<std::size_t>(n + 1)] = rx;
  const double power = path_field(path, stop_power(path, detected_only)).squaredNorm();
  if (!(power > 0.0)) return false;
  path.interaction_loss_db = -10.0 * std::log10(power);
  finish(path);
  return true;
}

bool Tracer::Impl::keller_point(const WedgeEdge& e, const Vec3& a, const Vec3& b, Vec3& q) const {
  const Vec3 axis = e.b - e.a;
  const double elen = axis.norm();
  const Vec3 u = axis / elen;
  const double ta = (a - e.a).dot(u), tb = (b - e.a).dot(u);
  const double ra = (a - e.a - ta * u).norm(), rb = (b - e.a - tb * u).norm();
  if (ra + rb < 1e-9 || ra < 1e-6 || rb < 1e-6) return false;
  // Keller's law: equal angles with the edge <=> the unfolded straight line.
  const double t = ta + (tb - ta) * ra / (ra + rb);
  if (t < 1e-3 || t > elen - 1e-3) return false;
  q = e.a + t * u;
  return true;
}

bool Tracer::Impl::edge_field(std::uint32_t edge_id, const Vec3& source, const Vec3& q,
                              const Vec3& observer, const Vec3c& e_in, Vec3c& out,
                              double min_power) const {
  if (config.diffraction_model == DiffractionModel::kUtd)
    return utd_edge_field(edge_frames[edge_id], edge_utd[edge_id], source, q, observer, e_in,
                          2.0 * kPi / config.radio.wavelength_m(), out, min_power);
  Vec3 v;
  if (!knife_shadowed(edge_id, source, q, observer, v)) return false;
  const double d1 = (q - source).norm(), d2 = (observer - q).norm();
  const double nu = fresnel_kirchhoff_nu(v.norm(), d1, d2, config.radio.wavelength_m());
  const double a = std::pow(10.0, -knife_edge_loss_db(nu) / 20.0);
  out = diffract_field(e_in, (q - source) / d1, (observer - q) / d2, edge_frames[edge_id].edge, a, a);
  return true;
}

bool Tracer::Impl::knife_shadowed(std::uint32_t edge_id, const Vec3& source, const Vec3& q,
                                  const Vec3& observer, Vec3& v) const {
  // Knife edge: only in the wedge's geometric shadow (the direct line passes through the wedge).
  const WedgeEdge& e = edges[edge_id];
  const Vec3 dl = observer - source;
  const double s = std::clamp((q - source).dot(dl) / dl.squaredNorm(), 0.0, 1.0);
  v = source + s * dl - q;
  return e.n1.dot(v) < 0.0 && e.n2.dot(v) < 0.0;
}

bool Tracer::Impl::edge_may_reach(std::uint32_t edge_id, const Vec3& source, const Vec3& q,
                                  const Vec3& observer, const Vec3c& e_in, double min_power) const {
  if (config.diffraction_model == DiffractionModel::kUtd)
    return utd_edge_may_reach(edge_frames[edge_id], edge_utd[edge_id], source, q, observer, e_in.squaredNorm(),
                              2.0 * kPi / config.radio.wavelength_m(), min_power);
  Vec3 v;
  return knife_shadowed(edge_id, source, q, observer, v);
}

bool Tracer::Impl::hits_face_at(const Vec3& from, const Vec3& p, std::uint32_t face,
                                std::uint64_t& checks) const {
  const Vec3 d = p - from;
  const double len = d.norm();
  if (len < 1e-6) return false;
  ++checks;
  const RawHit h = raw_intersect(rtc, from, d / len, kSegEps, len + kHitTol);
  return h.hit && face_of(h.prim) == face && h.t >= len - kHitTol;
}

bool Tracer::Impl::diffract(const Vec3& tx, const Vec3& rx, std::uint32_t edge_id, TracedPath& path,
                            std::uint64_t& checks) const {
  Vec3 q;
  if (!keller_point(edges[edge_id], tx, rx, q)) return false;
  const Vec3 k_in = (q - tx).normalized();
  // UTD paths exist on the lit side too: skip the Embree checks (and, by a bound, the full
  // coefficient) of undetectable ones.
  const bool utd = config.diffraction_model == DiffractionModel::kUtd;
  const double len = (q - tx).norm() + (rx - q).norm();
  const Vec3c e_in = vertical_polarisation(k_in).cast<Complex>();
  if (!edge_may_reach(edge_id, tx, q, rx, e_in, utd ? detectable_power_floor(len) : 0.0)) return false;
  // The Rx leg first: it is the one blocked (~4/5 of the candidates here on map P); the Tx leg
  // almost never is (the edge is visible from the Tx at some height).
  const Vec3 q_air = q + edge_push[edge_id];
  checks += 1;
  if (blocked(q_air, rx)) return false;
  checks += 1;
  if (blocked(tx, q_air)) return false;
  Vec3c e;
  if (!edge_field(edge_id, tx, q, rx, e_in, e)) return false;
  const double power = e.squaredNorm();
  if (!(power > 0.0)) return false;
  const double loss = -10.0 * std::log10(power);
  if (utd && !detectable(len, loss)) return false;
  path.n_interactions = 1;
  path.points[0] = tx;
  path.points[1] = q;
  path.points[2] = rx;
  path.kinds[0] = Interaction::kDiffraction;
  path.ids[0] = edge_id;
  path.interaction_loss_db = loss;
  finish(path);
  return true;
}

bool Tracer::Impl::reflect_diffract(const Vec3& tx, const Vec3& rx, EdgeFace ef, TracedPath& path,
                                    std::uint64_t& checks) const {
  // Image method: mirror the Tx in the face, Keller point for the image, reflection point where
  // the image -> edge line crosses the face plane.
  const PlanarFace& pf = faces[ef.face];
  const double dt = pf.normal.dot(tx) - pf.offset;
  if (dt <= 1e-6) return false;
  const Vec3 img = tx - 2.0 * dt * pf.normal;
  Vec3 q;
  if (!keller_point(edges[ef.edge], img, rx, q)) return false;
  const double dq = pf.normal.dot(q) - pf.offset;
  if (dq <= 1e-6) return false;
  const Vec3 p = img + dt / (dt + dq) * (q - img);
  if (!in_box(face_boxes[ef.face], p, kHitTol)) return false;
  const Vec3 k0 = (p - tx).normalized();
  const Vec3c e1 = reflect_field(vertical_polarisation(k0).cast<Complex>(), k0, pf.normal,
                                 eta[static_cast<std::size_t>(pf.material)]);
  const double len = (q - img).norm() + (rx - q).norm();
  if (!edge_may_reach(ef.edge, img, q, rx, e1, detectable_power_floor(len))) return false;
  // The three legs, the one most often blocked first (edge -> Rx: ~2/3 on map P).
  const Vec3 q_air = q + edge_push[ef.edge];
  ++checks;
  if (blocked(q_air, rx)) return false;
  if (!hits_face_at(tx, p, ef.face, checks)) return false;
  ++checks;
  if (blocked(p, q_air)) return false;
  Vec3c e2;
  if (!edge_field(ef.edge, img, q, rx, e1, e2)) return false;
  const double power = e2.squaredNorm();
  if (!(power > 0.0)) return false;
  const double loss = -10.0 * std::log10(power);
  if (!detectable(len, loss)) return false;
  path.n_interactions = 2;
  path.points[0] = tx;
  path.points[1] = p;
  path.points[2] = q;
  path.points[3] = rx;
  path.kinds[0] = Interaction::kReflection;
  path.kinds[1] = Interaction::kDiffraction;
  path.ids[0] = ef.face;
  path.ids[1] = ef.edge;
  path.thickness[0] = path.thickness[1] = 0.0f;
  path.interaction_loss_db = loss;
  finish(path);
  return true;
}

bool Tracer::Impl::diffract_reflect(const Vec3& tx, const Vec3& rx, EdgeFace ef, TracedPath& path,
                                    std::uint64_t& checks) const {
  // Image method on the Rx side: mirror the Rx in the face, Keller point for Tx -> image.
  const PlanarFace& pf = faces[ef.face];
  const double dr = pf.normal.dot(rx) - pf.offset;
  if (dr <= 1e-6) return false;
  const Vec3 img = rx - 2.0 * dr * pf.normal;
  Vec3 q;
  if (!keller_point(edges[ef.edge], tx, img, q)) return false;
  const double dq = pf.normal.dot(q) - pf.offset;
  if (dq <= 1e-6) return false;
  const Vec3 p = q + dq / (dq + dr) * (img - q);
  if (!in_box(face_boxes[ef.face], p, kHitTol)) return false;
  const Vec3 k_in = (q - tx).normalized();
  const double len = (q - tx).norm() + (img - q).norm();
  // The reflection after the edge loses power (|R| <= 1): the edge's bound holds for the path.
  const Vec3c e_in = vertical_polarisation(k_in).cast<Complex>();
  if (!edge_may_reach(ef.edge, tx, q, img, e_in, detectable_power_floor(len))) return false;
  // The three legs, the one most often blocked first (face -> Rx: ~3/4 on map P).
  const Vec3 q_air = q + edge_push[ef.edge];
  ++checks;
  if (blocked(p, rx)) return false;
  if (!hits_face_at(q_air, p, ef.face, checks)) return false;
  ++checks;
  if (blocked(tx, q_air)) return false;
  Vec3c e1;
  if (!edge_field(ef.edge, tx, q, img, e_in, e1)) return false;
  const Vec3c e2 = reflect_field(e1, (img - q).normalized(), pf.normal,
                                 eta[static_cast<std::size_t>(pf.material)]);
  const double power = e2.squaredNorm();
  if (!(power > 0.0)) return false;
  const double loss = -10.0 * std::log10(power);
  if (!detectable(len, loss)) return false;
  path.n_interactions = 2;
  path.points[0] = tx;
  path.points[1] = q;
  path.points[2] = p;
  path.points[3] = rx;
  path.kinds[0] = Interaction::kDiffraction;
  path.kinds[1] = Interaction::kReflection;
  path.ids[0] = ef.edge;
  path.ids[1] = ef.face;
  path.thickness[0] = path.thickness[1] = 0.0f;
  path.interaction_loss_db = loss;
  finish(path);
  return true;
}

std::vector<std::uint32_t> Tracer::Impl::visible_edges(const Vec3& tx, double rx_z,
                                                        std::uint64_t& checks) const {
  std::vector<std::uint32_t> out;
  if (!config.diffraction) return out;
  const double zlo = std::min(tx.z(), rx_z), zhi = std::max(tx.z(), rx_z);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const WedgeEdge& e = edges[i];
    if (e.b.z() < zlo || e.a.z() > zhi) continue;  // Keller points lie between the two heights
    const Vec3& push = edge_push[i];
    bool vis = false;
    for (int k = 0; k <= 4 && !vis; ++k) {
      const double z = std::clamp(zlo + (zhi - zlo) * k / 4.0, e.a.z() + 1e-3, e.b.z() - 1e-3);
      const Vec3 q(e.a.x(), e.a.y(), z);
      ++checks;
      vis = !blocked(tx, q + push);
    }
    if (vis) out.push_back(static_cast<std::uint32_t>(i));
  }
  return out;
}

std::vector<Tracer::Impl::EdgeFace> Tracer::Impl::reflecting_edges(const Vec3& tx, double rx_z,
                                                                    std::uint64_t& checks) const {
  // (edge, face) pairs where the Tx's reflection in the face reaches the edge, tested at five
  // heights of the Keller point as visible_edges(); the exact path is built per cell.
  std::vector<EdgeFace> out;
  if (!config.diffraction || !config.reflection_diffraction) return out;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const WedgeEdge& e = edges[i];
    for (const std::uint32_t f : edge_faces[i]) {
      const PlanarFace& pf = faces[f];
      const double dt = pf.normal.dot(tx) - pf.offset;
      if (dt <= 1e-6) continue;
      const Vec3 img = tx - 2.0 * dt * pf.normal;
      // The Keller point of the image lies between the image's and the Rx's heights.
      const double lo = std::min(img.z(), rx_z), hi = std::max(img.z(), rx_z);
      if (e.b.z() < lo || e.a.z() > hi) continue;
      bool vis = false;
      for (int k = 0; k <= 4 && !vis; ++k) {
        const double z = std::clamp(lo + (hi - lo) * k / 4.0, e.a.z() + 1e-3, e.b.z() - 1e-3);
        const Vec3 q = Vec3(e.a.x(), e.a.y(), z) + edge_push[i];
        const double dq = pf.normal.dot(q) - pf.offset;
        if (dq <= 1e-6) continue;
        const Vec3 p = img + dt / (dt + dq) * (q - img);
        if (!in_box(face_boxes[f], p, kHitTol)) continue;
        if (!hits_face_at(tx, p, f, checks)) continue;
        ++checks;
        vis = !blocked(p, q);
      }
      if (vis) out.push_back(EdgeFace{static_cast<std::uint32_t>(i), f});
    }
  }
  return out;
}

void Tracer::Impl::trace_cell(const Vec3& tx, const Vec3& rx, const SeqKey* keys, std::size_t n_keys,
                              const std::vector<std::uint32_t>& vis_edges,
                              const std::vector<EdgeFace>& refl_edges, bool detected_only,
                              std::vector<TracedPath>& out, std::uint64_t& checks) const {
  TracedPath p;
  ++checks;
  if (!blocked(tx, rx)) {
    p.n_interactions = 0;
    p.points[0] = tx;
    p.points[1] = rx;
    p.interaction_loss_db = 0.0;
    finish(p);
    out.push_back(p);
  } else if (config.transmission && config.max_transmissions > 0) {
    if (direct_through(tx, rx, p, detected_only, checks)) out.push_back(p);
  }
  for (std::size_t i = 0; i < n_keys; ++i) {
    if (i > 0 && keys[i] == keys[i - 1]) continue;
    TracedPath r;
    if (refine(tx, rx, keys[i], r, detected_only, checks)) out.push_back(r);
  }
  for (const std::uint32_t e : vis_edges) {
    TracedPath d;
    if (diffract(tx, rx, e, d, checks)) out.push_back(d);
    if (!config.reflection_diffraction) continue;
    for (const std::uint32_t f : edge_faces[e]) {
      TracedPath dr;
      if (diffract_reflect(tx, rx, EdgeFace{e, f}, dr, checks)) out.push_back(dr);
    }
  }
  for (const EdgeFace& ef : refl_edges) {
    TracedPath rd;
    if (reflect_diffract(tx, rx, ef, rd, checks)) out.push_back(rd);
  }
  if (detected_only)
    std::erase_if(out, [&](const TracedPath& q) { return !(q.snr_db >= config.radio.detection_snr_db); });
}

std::vector<std::vector<TracedPath>> Tracer::trace_grid(const Vec3& tx, const GridSpec& grid,
                                                        double rx_z,
                                                        const std::vector<std::uint8_t>& mask,
                                                        ThreadPool& pool, Progress* progress,
                                                        TraceCounters* counters) const {
  if (mask.size() != grid.size()) throw Error("trace_grid: mask size does not match the grid");
  std::vector<std::vector<TracedPath>> result(grid.size());
  trace_grid_visit(tx, grid, rx_z, mask, pool,
                   [&](std::size_t cell, std::span<TracedPath> paths) {
                     result[cell].assign(paths.begin(), paths.end());  // one allocation of the exact size
                   },
                   progress, counters, false);
  return result;
}

void Tracer::trace_grid_visit(const Vec3& tx, const GridSpec& grid, double rx_z,
                              const std::vector<std::uint8_t>& mask, ThreadPool& pool,
                              const CellVisitor& visit, Progress* progress, TraceCounters* counters,
                              bool detected_only) const {
  const Impl& im = *impl_;
  if (mask.size() != grid.size()) throw Error("trace_grid: mask size does not match the grid");
  if (!tx.allFinite()) throw Error("trace_grid: transmitter position is not finite");

  // 1. Shoot and bounce, in fixed chunks of rays (results independent of the thread count); each
  // chunk counts its deposits per cell as it finishes.
  std::vector<std::vector<Deposit>> chunks;
  std::vector<std::uint64_t> sbr_counts;
  std::vector<std::atomic<std::uint32_t>> per_cell(grid.size());
  if (im.config.max_depth > 0) {  // transmission-only sequences need no SBR
    constexpr int kChunk = 512;
    const int n_chunks = (im.config.rays + kChunk - 1) / kChunk;
    chunks.resize(static_cast<std::size_t>(n_chunks));
    sbr_counts.assign(static_cast<std::size_t>(n_chunks), 0);
    pool.parallel_for(static_cast<std::size_t>(n_chunks), [&](std::size_t c) {
      const int b = static_cast<int>(c) * kChunk;
      // The deposits and the ray count of a chunk grow in this thread's own memory: neighbouring
      // elements of chunks and sbr_counts share cache lines with the chunk another thread runs.
      std::vector<Deposit> deposits;
      std::uint64_t rays = 0;
      im.shoot(tx, grid, rx_z, mask, b, std::min(im.config.rays, b + kChunk), deposits, rays);
      for (const Deposit& d : deposits) per_cell[d.cell].fetch_add(1, std::memory_order_relaxed);
      sbr_counts[c] = rays;
      chunks[c] = std::move(deposits);
    });
  }
  // 2. Bucket candidates per cell (counting sort), in parallel over the chunks: the order within
  // a cell depends on the threads' timing, but each cell's keys are sorted (a total order) and
  // made unique before use, so the candidates are the same.
  std::vector<std::size_t> offset(grid.size() + 1, 0);
  for (std::size_t i = 0; i < grid.size(); ++i)
    offset[i + 1] = offset[i] + per_cell[i].load(std::memory_order_relaxed);
  const std::size_t n_keys = offset[grid.size()];
  std::vector<SeqKey> keys(n_keys);
  for (std::size_t i = 0; i < grid.size(); ++i) per_cell[i].store(0, std::memory_order_relaxed);
  pool.parallel_for(chunks.size(), [&](std::size_t c) {
    for (const Deposit& d : chunks[c])
      keys[offset[d.cell] + per_cell[d.cell].fetch_add(1, std::memory_order_relaxed)] = d.key;
    std::vector<Deposit>().swap(chunks[c]);  // freed in parallel too
  });
  chunks.clear();

  // 3. Refine per receiver cell.
  std::uint64_t vis_edge_checks = 0;
  const std::vector<std::uint32_t> vis = im.visible_edges(tx, rx_z, vis_edge_checks);
  const std::vector<Impl::EdgeFace> refl_edges = im.reflecting_edges(tx, rx_z, vis_edge_checks);
  std::vector<std::size_t> cells;
  for (std::size_t i = 0; i < grid.size(); ++i)
    if (mask[i] != 0) cells.push_back(i);
  std::vector<std::uint64_t> checks(cells.size(), 0);
  pool.parallel_for(cells.size(), [&](std::size_t j) {
    const std::size_t lin = cells[j];
    const Vec2 c = grid.center(grid.unlinear(lin));
    SeqKey* kb = keys.data() + offset[lin];
    SeqKey* ke = keys.data() + offset[lin + 1];
    std::sort(kb, ke);
    // Paths gather in a per-thread buffer, reused from cell to cell.
    thread_local std::vector<TracedPath> cell_paths;
    cell_paths.clear();
    std::uint64_t n_checks = 0;  // counted locally, stored once (checks[j] shares cache lines)
    im.trace_cell(tx, Vec3(c.x(), c.y(), rx_z), kb, static_cast<std::size_t>(ke - kb), vis,
                  refl_edges, detected_only, cell_paths, n_checks);
    checks[j] = n_checks;
    visit(lin, std::span<TracedPath>(cell_paths));
    if (progress != nullptr) progress->tick();
  }, 16);
  if (counters != nullptr) {
    counters->sbr_rays += std::accumulate(sbr_counts.begin(), sbr_counts.end(), std::uint64_t{0});
    counters->check_rays += std::accumulate(checks.begin(), checks.end(), std::uint64_t{0}) +
                            static_cast<std::uint64_t>(vis_edge_checks);
  }
}

std::vector<TracedPath> Tracer::trace(const Vec3& tx, const Vec3& rx) const {
  GridSpec g;
  g.cell = 1.0;
  g.origin = Vec2(rx.x() - 0.5, rx.y() - 0.5);
  g.width = 1;
  g.height = 1;
  ThreadPool pool(1);
  auto r = trace_grid(tx, g, rx.z(), std::vector<std::uint8_t>(1, 1), pool);
  return std::move(r[0]);
}

// ---- channel ---------------------------------------------------------------------------------

Channel make_channel(std::vector<TracedPath> paths, const RadioConfig& radio) {
  return make_channel_in_place(paths, radio);
}

Channel make_channel_in_place(std::span<TracedPath> paths, const RadioConfig& radio) {
  auto key_less = [](const TracedPath& a, const TracedPath& b) {
    if (a.snr_db != b.snr_db) return a.snr_db > b.snr_db;
    if (a.length_m != b.length_m) return a.length_m < b.length_m;
    return interaction_sequence_less(a, b);
  };
  std::sort(paths.begin(), paths.end(), key_less);
  Channel ch;
  double power = 0.0;
  int fewest = 1000;
  int detected = 0;
  for (const TracedPath& p : paths) {
    if (!(p.snr_db >= radio.detection_snr_db)) continue;
    power += std::pow(10.0, p.snr_db / 10.0);
    fewest = std::min(fewest, p.n_interactions);
    if (detected < radio.max_paths && detected < kMaxPaths) {
      Path& q = ch.paths[static_cast<std::size_t>(detected)];
      q.snr_db = static_cast<float>(p.snr_db);
      q.aoa = static_cast<float>(p.aoa);
      q.aod = static_cast<float>(p.aod);
      q.delay_s = static_cast<float>(p.delay_s);
      q.length_m = static_cast<float>(p.length_m);
      set_path_kinds(q, p.kinds.data(), p.n_interactions);
    }
    ++detected;
  }
  ch.n_paths = static_cast<std::uint8_t>(std::min({detected, radio.max_paths, kMaxPaths}));
  ch.n_detected = static_cast<std::uint16_t>(std::min(detected, 65535));
  ch.outage = detected == 0;
  if (ch.outage) {
    ch.link_state = LinkState::kNlos2;
    ch.total_snr_db = -100.0f;
  } else {
    ch.total_snr_db = static_cast<float>(10.0 * std::log10(power));
    ch.link_state = fewest == 0 ? LinkState::kLos : fewest == 1 ? LinkState::kNlos1 : LinkState::kNlos2;
  }
  return ch;
}

}  // namespace wdt
