#pragma once
/// The ray tracer (docs/physics.md): LOS, specular reflections up to max_depth,
/// transmission through solid slabs and layered assemblies (up to max_transmissions per path),
/// first-order diffraction at vertical wedge edges (UTD, or the ITU-R P.526 knife edge as an
/// option) and the 2-interaction reflection-then-diffraction / diffraction-then-reflection paths,
/// on the scene's triangles through Embree. Candidate interaction sequences come from shooting-and-
/// bouncing rays (Fibonacci sphere) with reception spheres around each receiver; every candidate
/// is refined by the image method into an exact path whose segments are all checked for
/// occlusion. World frame, metres, radians, seconds, dB.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "wdt/geometry/grid2d.hpp"
#include "wdt/geometry/types.hpp"
#include "wdt/rf/channel.hpp"
#include "wdt/rf/radio.hpp"
#include "wdt/scene/material.hpp"
#include "wdt/scene/scene.hpp"

namespace wdt {

class ThreadPool;
class Progress;

/// Deepest reflection order the tracer supports (max_depth is validated against it).
inline constexpr int kMaxTraceDepth = 6;

/// Loss model of diffracted paths (docs/physics.md, "Diffraction").
enum class DiffractionModel : std::uint8_t {
  /// Kouyoumjian-Pathak UTD with Luebbers' lossy faces, shadow and lit side (default).
  kUtd = 0,
  /// ITU-R P.526 single knife edge J(nu), geometric shadow only (the former model).
  kKnifeEdge = 1,
};

/// Direction of SBR ray i of n from the Tx: the Fibonacci sphere z_i = 1 - (2i+1)/n,
/// phi_i = i pi (3 - sqrt 5) (what the tracer shoots; bench/micro/rf_lattice_cover measures it).
inline Vec3 sbr_ray_direction(int i, int n) {
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  const double z = 1.0 - (2.0 * i + 1.0) / n;
  const double rxy = std::sqrt(std::max(0.0, 1.0 - z * z));
  const double phi = golden * i;
  return Vec3(rxy * std::cos(phi), rxy * std::sin(phi), z);
}

/// Tracer settings. Part of the field cache key: change any field and cached fields are stale.
struct TracerConfig {
  RadioConfig radio;
  int max_depth = 3;              ///< maximum number of specular reflections per path (0..6)
  bool diffraction = true;        ///< first-order diffraction at vertical wedge edges
  DiffractionModel diffraction_model = DiffractionModel::kUtd;
  /// With diffraction: also Tx -> face -> edge -> Rx and Tx -> edge -> face -> Rx paths (image
  /// method; candidate faces bounded per edge, see docs/physics.md).
  bool reflection_diffraction = true;
  /// Transmission through slabs (solid and panel boxes: enter one face, leave the parallel
  /// opposite face; shell boxes: each face crossed) with the P.2040 slab or layer-stack
  /// coefficient; each penetration is one interaction. On by default (see docs/physics.md).
  bool transmission = true;
  /// Maximum penetrations per path (0..6; max_depth + max_transmissions <= 6 when on). 3: with
  /// layered walls (~5 dB a drywall partition) three crossings are often stronger than any
  /// reflection, and a cabinet alone costs two (docs/physics.md, "Layered materials").
  int max_transmissions = 3;
  /// SBR rays on the Fibonacci sphere around the Tx (50k: with transmission on, 25k..200k give
  /// the same link-state counts within 1 cell on map P; see docs/physics.md).
  int rays = 50000;
  /// Reception-sphere radius = reception_factor * (mean ray spacing, rad) * unfolded distance.
  /// False candidates are rejected by the exact refinement; a narrower sphere loses real paths
  /// (at 0.95 every field of map P changes, although the lattice's covering radius is 0.77: the
  /// nearest ray often follows another face sequence; docs/physics.md, "Speed").
  double reception_factor = 1.0;
  /// Approximate mode (docs/physics.md, "Speed"): exact paths take their reflection and
  /// assembly-transmission coefficients from per-material tables over the cosine of incidence
  /// (CoefficientTable: each polarisation within 1e-7 relative, exact where a table cell cannot
  /// meet that) instead of the Fresnel / layer-stack formulas; a solid slab's transmission stays
  /// exact. Paths, delays and angles are the exact mode's; powers agree within 1e-4 dB
  /// (rf_digest --tolerance). Off by default: the exact mode is the reference (and the tests').
  bool tabulated_coefficients = false;
  /// Throws Error naming the field if a value is out of range.
  void validate() const;
};

/// A planar reflector: coplanar, edge-connected triangles of one material merged into one face.
struct PlanarFace {
  Vec3 normal{0, 0, 1};           ///< unit, outward as the triangles are wound
  double offset = 0.0;            ///< plane: normal . x = offset
  Material material = Material::kConcrete;
  double area = 0.0;              ///< m^2
};

/// A wedge edge where diffraction is modelled: a vertical edge shared by two non-coplanar faces
/// meeting at a convex (exterior) wedge.
struct WedgeEdge {
  Vec3 a{0, 0, 0}, b{0, 0, 0};    ///< end points, m
  Vec3 n1{1, 0, 0}, n2{0, 1, 0};  ///< outward unit normals of the two faces
  std::uint32_t f1 = 0, f2 = 0;   ///< planar face ids of the two faces (their materials: UTD)
  double interior_angle = 0.0;    ///< angle inside the material between the faces, rad (0..pi)
};

/// One exact propagation path.
struct TracedPath {
  int n_interactions = 0;                               ///< 0 = LOS
  /// Tx, interaction points..., Rx (a transmission's point is where the path enters the slab).
  std::array<Vec3, kMaxTraceDepth + 2> points{};
  std::array<Interaction, kMaxTraceDepth> kinds{};     ///< kind of interaction i
  /// Face id (reflection; transmission: the entry face) or edge id (diffraction).
  std::array<std::uint32_t, kMaxTraceDepth> ids{};
  /// Thickness of each transmission, m (0 for other kinds): a solid's box along the face normal,
  /// an assembly's stack (material_assembly()).
  std::array<float, kMaxTraceDepth> thickness{};
  double length_m = 0.0;          ///< unfolded length
  double delay_s = 0.0;           ///< length / c
  double interaction_loss_db = 0.0;  ///< reflection, transmission and diffraction losses (>= 0)
  double snr_db = 0.0;            ///< link budget (RadioConfig) over length_m and the losses
  double aoa = 0.0;               ///< azimuth from the Rx back along the last segment, rad
  double aod = 0.0;               ///< azimuth of the first segment leaving the Tx, rad
};

/// Orders paths by their interaction sequence (count, then kind and id of each interaction), which
/// identifies a path within a cell; the tie-break of make_channel's order and rf_digest's matching.
inline bool interaction_sequence_less(const TracedPath& a, const TracedPath& b) {
  if (a.n_interactions != b.n_interactions) return a.n_interactions < b.n_interactions;
  for (int i = 0; i < a.n_interactions; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (a.kinds[k] != b.kinds[k]) return a.kinds[k] < b.kinds[k];
    if (a.ids[k] != b.ids[k]) return a.ids[k] < b.ids[k];
  }
  return false;
}

/// Channel from a set of paths: the max_paths strongest detected (SNR >= detection threshold),
/// total SNR as the power sum of all detected paths, link state from the fewest interactions
/// among detected paths (outage: no detected path, reads as kNlos2). Deterministic ordering
/// (SNR, then length, then interaction ids) so results never depend on input order.
Channel make_channel(std::vector<TracedPath> paths, const RadioConfig& radio);
/// make_channel() on paths the caller gives up: sorts them in place (no copy).
Channel make_channel_in_place(std::span<TracedPath> paths, const RadioConfig& radio);

/// Counters of Embree queries issued by a tracer (for the benchmark).
struct TraceCounters {
  std::uint64_t sbr_rays = 0;     ///< rtcIntersect1 calls while shooting and bouncing
  std::uint64_t check_rays = 0;   ///< intersect/occlusion calls while refining and checking
};

/// The tracer over one scene. Preprocesses the mesh (planar faces, wedge edges) once; immutable
/// afterwards and safe to use from many threads. Keeps a reference to the scene (caller keeps it
/// alive; Scene copies are cheap and share the BVH).
class Tracer {
 public:
  /// Throws Error if the config is invalid or the scene is empty.
  Tracer(const Scene& scene, const TracerConfig& config);
  ~Tracer();
  Tracer(const Tracer&) = delete;
  Tracer& operator=(const Tracer&) = delete;

  const TracerConfig& config() const;
  const std::vector<PlanarFace>& faces() const;
  /// Face id of every mesh triangle.
  const std::vector<std::uint32_t>& triangle_faces() const;
  const std::vector<WedgeEdge>& edges() const;

  /// All exact paths from tx to one receiver point (SBR restricted to that point).
  std::vector<TracedPath> trace(const Vec3& tx, const Vec3& rx) const;

  /// All exact paths from tx to the centre of every cell of a grid with mask[cell] != 0, at
  /// height rx_z. result[linear cell] is empty for masked-out cells. Deterministic for any pool
  /// size. progress (optional) is ticked once per receiver cell.
  std::vector<std::vector<TracedPath>> trace_grid(const Vec3& tx, const GridSpec& grid,
                                                  double rx_z,
                                                  const std::vector<std::uint8_t>& mask,
                                                  ThreadPool& pool, Progress* progress = nullptr,
                                                  TraceCounters* counters = nullptr) const;

  /// Receives one cell's paths (linear cell index): the visitor may reorder or consume them.
  /// Called from the pool's threads, concurrently for different cells.
  using CellVisitor = std::function<void(std::size_t cell, std::span<TracedPath> paths)>;
  /// trace_grid() without keeping every path: visit(cell, paths) once per cell with
  /// mask[cell] != 0, the same paths in the same order as trace_grid()'s result[cell] (a field
  /// needs each cell's channel only; the paths of a whole grid are tens of MB). detected_only:
  /// only those with snr_db >= radio.detection_snr_db (still in that order, bit for bit: all
  /// that make_channel() uses), and a path's loss is not evaluated past the interaction where
  /// it proves undetectable.
  void trace_grid_visit(const Vec3& tx, const GridSpec& grid, double rx_z, const std::vector<std::uint8_t>& mask,
                        ThreadPool& pool, const CellVisitor& visit, Progress* progress = nullptr,
                        TraceCounters* counters = nullptr, bool detected_only = false) const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace wdt
