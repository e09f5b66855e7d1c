// Tracer checks against closed forms: image method, Fresnel loss, UTD and knife-edge diffraction
// (Kouyoumjian-Pathak / Luebbers via wdt/rf/diffraction.hpp, ITU-R P.526), reflection +
// diffraction paths by the image method, link state.
#include <gtest/gtest.h>

#include <cmath>

#include "wdt/core/thread_pool.hpp"
#include "wdt/rf/diffraction.hpp"
#include "wdt/rf/materials.hpp"
#include "wdt/rf/tracer.hpp"

namespace wdt {
namespace {

constexpr double kF = 28e9;

Scene make_scene(const std::vector<std::pair<Vec3, Vec3>>& boxes, Material m) {
  TriangleMesh mesh;
  for (const auto& [lo, hi] : boxes) mesh.add_box(lo, hi, m);
  return Scene(std::move(mesh));
}

std::uint32_t face_at(const Scene& scene, const Tracer& tracer, const Vec3& from, const Vec3& dir) {
  const RayHit h = scene.intersect(from, dir.normalized());
  EXPECT_TRUE(h.hit);
  return tracer.triangle_faces()[h.triangle];
}

const TracedPath* find_path(const std::vector<TracedPath>& paths,
                            std::initializer_list<std::uint32_t> faces) {
  for (const TracedPath& p : paths) {
    if (p.n_interactions != static_cast<int>(faces.size())) continue;
    bool same = true;
    int i = 0;
    for (const std::uint32_t f : faces) {
      same = same && p.kinds[static_cast<std::size_t>(i)] == Interaction::kReflection &&
             p.ids[static_cast<std::size_t>(i)] == f;
      ++i;
    }
    if (same) return &p;
  }
  return nullptr;
}

double expected_vertical_loss(const Vec3& k, const Vec3& n, Complex eta) {
  // Independent restatement: power split of the vertical E-field into TE (along k x n) and TM.
  const Vec3 e = (Vec3::UnitZ() - k.z() * k).normalized();
  const double fs = std::pow(e.dot(k.cross(n).normalized()), 2.0);
  const double th = std::acos(std::abs(k.dot(n)));
  return -10.0 * std::log10(fs * std::norm(fresnel_te(eta, th)) +
                            (1.0 - fs) * std::norm(fresnel_tm(eta, th)));
}

TEST(Tracer, FacesMergeCoplanarTriangles) {
  const Scene scene = make_scene({{Vec3(5, -10, 0), Vec3(5.2, 10, 3)}}, Material::kConcrete);
  const Tracer tracer(scene, TracerConfig{});
  EXPECT_EQ(tracer.faces().size(), 6u);  // a box: 12 triangles, 6 planar faces
  // A box has 4 vertical edges, all convex wedges.
  EXPECT_EQ(tracer.edges().size(), 4u);
  for (const PlanarFace& f : tracer.faces()) EXPECT_NEAR(f.normal.norm(), 1.0, 1e-12);
}

TEST(Tracer, LosMatchesFriis) {
  const Scene scene = make_scene({{Vec3(50, 50, 0), Vec3(51, 51, 3)}}, Material::kConcrete);
  const Tracer tracer(scene, TracerConfig{});
  const Vec3 tx(0, 0, 1.5), rx(3, 4, 1.0);
  const auto paths = tracer.trace(tx, rx);
  ASSERT_EQ(paths.size(), 1u);
  const TracedPath& p = paths[0];
  EXPECT_EQ(p.n_interactions, 0);
  const double d = (rx - tx).norm();
  EXPECT_NEAR(p.length_m, d, 1e-12);
  EXPECT_NEAR(p.delay_s, d / kSpeedOfLight, 1e-18);
  EXPECT_NEAR(p.snr_db, path_snr_db(RadioConfig{}, d, 0.0), 1e-9);
  EXPECT_NEAR(p.aod, std::atan2(4.0, 3.0), 1e-12);
  EXPECT_NEAR(p.aoa, std::atan2(-4.0, -3.0), 1e-12);
}

class OneWall : public ::testing::TestWithParam<double> {};

TEST_P(OneWall, ReflectionEqualsImageMethodAndFresnel) {
  const Scene scene = make_scene({{Vec3(5, -10, 0), Vec3(5.2, 10, 3)}}, Material::kConcrete);
  const Tracer tracer(scene, TracerConfig{});
  const Vec3 tx(0, 0, 1.5), rx(1, 3, GetParam());
  const auto paths = tracer.trace(tx, rx);
  const std::uint32_t wall = face_at(scene, tracer, tx, Vec3(1, 0, 0));
  const TracedPath* p = find_path(paths, {wall});
  ASSERT_NE(p, nullptr);
  // Image of the Tx in the plane x = 5, and the point where rx -> image crosses it.
  const Vec3 image(10, 0, 1.5);
  const double len = (image - rx).norm();
  const double s = (5.0 - rx.x()) / (image.x() - rx.x());
  const Vec3 q = rx + s * (image - rx);
  EXPECT_NEAR(p->length_m, len, 1e-6);
  EXPECT_NEAR(p->delay_s, len / kSpeedOfLight, 1e-15);
  EXPECT_NEAR((p->points[1] - q).norm(), 0.0, 1e-6);
  EXPECT_NEAR(p->aoa, std::atan2(q.y() - rx.y(), q.x() - rx.x()), 1e-6);
  EXPECT_NEAR(p->aod, std::atan2(q.y() - tx.y(), q.x() - tx.x()), 1e-6);
  const Complex eta = relative_permittivity(Material::kConcrete, kF);
  const Vec3 k = (q - tx).normalized();
  const double loss = expected_vertical_loss(k, Vec3(-1, 0, 0), eta);
  EXPECT_NEAR(p->interaction_loss_db, loss, 1e-6);
  if (GetParam() == tx.z()) {
    // Horizontal incidence on a vertical wall: vertical polarisation is pure TE.
    const double theta = std::acos(std::abs(k.x()));
    EXPECT_NEAR(p->interaction_loss_db, -20.0 * std::log10(std::abs(fresnel_te(eta, theta))), 1e-6);
  }
  EXPECT_NEAR(p->snr_db, path_snr_db(RadioConfig{}, len, loss), 1e-6);
  // Exactly one LOS and one reflection: nothing else exists with a single wall and no floor.
  EXPECT_EQ(paths.size(), 2u);
}
INSTANTIATE_TEST_SUITE_P(RxHeights, OneWall, ::testing::Values(1.0, 1.5));

// A finite plate reflects only where the image method's point lies on it: receivers whose
// specular point is just inside its edge get the reflection, those just outside (candidates the
// SBR still deposits, its reception spheres being generous) do not, whether the walk rejects
// them (1 mm off: inside the pre-walk bounding-box test's tolerance) or that test does.
TEST(Tracer, FinitePlateReflectsOnlyOnThePlate) {
  const Scene scene = make_scene({{Vec3(5, -1, 0), Vec3(5.2, 1, 3)}}, Material::kConcrete);
  const Tracer tracer(scene, TracerConfig{});
  const Vec3 tx(0, 0, 1.5);
  const std::uint32_t plate = face_at(scene, tracer, tx, Vec3(1, 0, 0));
  // Rx at x = 1: the point crosses x = 5 at 4/9 of the way to the image (10, 0, 1.5), so its
  // y is 5/9 of the Rx's.
  for (const double y_point : {0.9, 0.999, 1.001, 1.01, 1.05}) {
    const Vec3 rx(1, y_point * 9.0 / 5.0, 1.0);
    const auto paths = tracer.trace(tx, rx);
    const TracedPath* p = find_path(paths, {plate});
    if (y_point < 1.0) {
      ASSERT_NE(p, nullptr) << "y " << y_point;
      EXPECT_NEAR(p->points[1].y(), y_point, 1e-9);
    } else {
      EXPECT_EQ(p, nullptr) << "y " << y_point;
    }
  }
}

// The SBR's reception spheres, against an independent restatement: a wall plate, 400 rays
// (alpha = 0.18 rad) and reception_factor 0.5, so that the tubes leave holes between them and
// many cells lie near a tube's edge. A cell gets the plate's reflection exactly where some
// lattice ray hitting the plate, reflected, passes within 0.5 alpha x (unfolded distance) of it
// (docs/physics.md, "The tracer" 2.): a scan of too few cells misses some, a looser test adds.
TEST(Tracer, ReflectionCandidatesAreTheCellsInsideSomeRaysReceptionSphere) {
  const Scene scene = make_scene({{Vec3(5, -20, 0), Vec3(5.2, 20, 3)}}, Material::kConcrete);
  TracerConfig cfg;
  cfg.rays = 400;
  cfg.reception_factor = 0.5;
  cfg.max_depth = 1;
  cfg.transmission = false;
  cfg.diffraction = false;
  const Tracer tracer(scene, cfg);
  const Vec3 tx(0, 0, 1.5);
  const double rx_z = 1.0;
  const std::uint32_t plate = face_at(scene, tracer, tx, Vec3(1, 0, 0));
  GridSpec grid;
  grid.origin = Vec2(0.5, -4.0);
  grid.cell = 0.1;
  grid.width = 40;
  grid.height = 80;
  ThreadPool pool(2);
  const auto paths = tracer.trace_grid(tx, grid, rx_z, std::vector<std::uint8_t>(grid.size(), 1), pool);
  // The lattice and the deposit rule restated: ray i hits the plate's front (x = 5) at d0 from
  // the Tx, leaves with its x mirrored, and deposits where a point s along it lies within
  // k (d0 + s) of the cell.
  const int n = cfg.rays;
  const double k = cfg.reception_factor * std::sqrt(4.0 * M_PI / n), golden = M_PI * (3.0 - std::sqrt(5.0));
  std::vector<std::pair<Vec3, Vec3>> reflected;  // hit point, direction
  std::vector<double> d0;
  for (int i = 0; i < n; ++i) {
    const double z = 1.0 - (2.0 * i + 1.0) / n, rxy = std::sqrt(1.0 - z * z);
    const Vec3 u(rxy * std::cos(golden * i), rxy * std::sin(golden * i), z);
    if (u.x() <= 0.0) continue;
    const Vec3 p = tx + (5.0 / u.x()) * u;
    if (std::abs(p.y()) > 20.0 || p.z() < 0.0 || p.z() > 3.0) continue;
    reflected.emplace_back(p, Vec3(-u.x(), u.y(), u.z()));
    d0.push_back((p - tx).norm());
  }
  int found = 0, missed = 0, near_edge = 0;
  for (std::size_t cell = 0; cell < grid.size(); ++cell) {
    const Vec2 c2 = grid.center(grid.unlinear(cell));
    const Vec3 c(c2.x(), c2.y(), rx_z);
    bool inside = false, ambiguous = false;
    for (std::size_t r = 0; r < reflected.size(); ++r) {
      const auto& [p, u] = reflected[r];
      const double s = std::max(0.0, (c - p).dot(u));
      const double margin = (p + s * u - c).norm() - k * (d0[r] + s);
      inside = inside || margin < 0.0;
      ambiguous = ambiguous || std::abs(margin) < 1e-4;  // the SBR's hits are float
    }
    if (ambiguous) {
      ++near_edge;
      continue;
    }
    const bool has = find_path(paths[cell], {plate}) != nullptr;
    EXPECT_EQ(has, inside) << "cell " << c.transpose();
    (inside ? found : missed) += 1;
  }
  // Both kinds are common, and the tubes' edges cross many cells: the test can fail both ways.
  EXPECT_GT(found, 1000);
  EXPECT_GT(missed, 300);
  EXPECT_LT(near_edge, 40);
}

// Why the reception sphere cannot be narrowed to the lattice's covering radius (0.77 alpha)
// without losing paths: near a face's edge the ray nearest to a reflection's direction can miss
// the face while one further out, inside the wider sphere, hits it (it takes a lattice row
// nearly parallel to the edge, so 25 Tx positions). A 2 m plate, 2000 rays, receivers whose
// specular points run across the plate's edge: the spheres nest (every path of factor 0.77 is
// one of factor 1.0, the same bits), and factor 1.0 finds reflections 0.77 does not, all with
// their specular point within one tube width of the edge.
TEST(Tracer, NarrowerReceptionSphereLosesReflectionsNearAFacesEdge) {
  const Scene scene = make_scene({{Vec3(5, -1, 0), Vec3(5.2, 1, 3)}}, Material::kConcrete);
  TracerConfig wide;
  wide.rays = 2000;
  wide.max_depth = 1;
  wide.transmission = false;
  wide.diffraction = false;
  TracerConfig narrow = wide;
  narrow.reception_factor = 0.77;
  const Tracer tw(scene, wide), tn(scene, narrow);
  const double rx_z = 1.0, alpha = std::sqrt(4.0 * M_PI / wide.rays);
  GridSpec grid;  // x in [1, 4], y in [0.8, 2.6]: specular points from y = 0.5 to past the edge
  grid.origin = Vec2(1.0, 0.8);
  grid.cell = 0.05;
  grid.width = 60;
  grid.height = 36;
  ThreadPool pool(2);
  const std::vector<std::uint8_t> mask(grid.size(), 1);
  int both = 0, lost = 0;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) {
      const Vec3 tx(0, -0.4 + 0.2 * a, 1.2 + 0.15 * b);
      const std::uint32_t plate = face_at(scene, tw, tx, Vec3(1, 0, 0));
      const auto pw = tw.trace_grid(tx, grid, rx_z, mask, pool);
      const auto pn = tn.trace_grid(tx, grid, rx_z, mask, pool);
      for (std::size_t cell = 0; cell < grid.size(); ++cell) {
        const TracedPath* w = find_path(pw[cell], {plate});
        const TracedPath* n = find_path(pn[cell], {plate});
        EXPECT_FALSE(n != nullptr && w == nullptr) << "cell " << cell;  // the spheres nest
        if (w == nullptr) continue;
        if (n != nullptr) {
          ++both;
          EXPECT_EQ(n->snr_db, w->snr_db);  // the same exact path
          continue;
        }
        ++lost;
        // A tube's half width at the plate is alpha x the distance to it: the lost reflections
        // lie within it of the edge y = 1 (the plate's other edges are out of reach here).
        const Vec3& p = w->points[1];
        EXPECT_LT(1.0 - p.y(), alpha * (p - tx).norm()) << "cell " << cell;
      }
    }
  EXPECT_GT(both, 10000);
  EXPECT_GT(lost, 0);
}

TEST(Tracer, CornerDoubleReflection) {
  const Scene scene = make_scene({{Vec3(5, -1, 0), Vec3(5.2, 5.2, 3)},    // wall A: x = 5
                                  {Vec3(-10, 5, 0), Vec3(5, 5.2, 3)}},   // wall B: y = 5
                                 Material::kConcrete);
  const Tracer tracer(scene, TracerConfig{});
  const Vec3 tx(0, 0, 1.5), rx(2, 1, 1.5);
  const auto paths = tracer.trace(tx, rx);
  const std::uint32_t a = face_at(scene, tracer, tx, Vec3(1, 0, 0));
  const std::uint32_t b = face_at(scene, tracer, tx, Vec3(0, 1, 0));
  ASSERT_NE(a, b);
  // The double image is (10, 10) for either order (a right-angle corner). Order A then B would
  // put its second point at rx + 4/9 (image - rx) = (5.56, 5), beyond wall B's end (x <= 5): it
  // must not exist. Order B then A hits A at (5, 4.375) and B at (4.44, 5).
  const Vec3 image(10, 10, 1.5);
  EXPECT_EQ(find_path(paths, {a, b}), nullptr);
  for (const auto& order : {std::pair{b, a}}) {
    const TracedPath* p = find_path(paths, {order.first, order.second});
    ASSERT_NE(p, nullptr);
    EXPECT_NEAR(p->length_m, (image - rx).norm(), 1e-6);
    // Last reflection point: where rx -> image crosses the last wall.
    const bool last_is_b = order.second == b;
    const double s = last_is_b ? (5.0 - rx.y()) / (image.y() - rx.y())
                               : (5.0 - rx.x()) / (image.x() - rx.x());
    const Vec3 q2 = rx + s * (image - rx);
    EXPECT_NEAR((p->points[2] - q2).norm(), 0.0, 1e-6);
    EXPECT_NEAR(p->aoa, std::atan2(q2.y() - rx.y(), q2.x() - rx.x()), 1e-6);
    // Both interactions are TE (horizontal paths, vertical walls).
    const Complex eta = relative_permittivity(Material::kConcrete, kF);
    const Vec3 k1 = (p->points[1] - tx).normalized();
    const Vec3 k2 = (p->points[2] - p->points[1]).normalized();
    // First hit on B (normal along y), second on A (normal along x).
    const double l1 = -20.0 * std::log10(std::abs(fresnel_te(eta, std::acos(std::abs(k1.y())))));
    const double l2 = -20.0 * std::log10(std::abs(fresnel_te(eta, std::acos(std::abs(k2.x())))));
    EXPECT_NEAR((p->points[1] - Vec3(5.0 - 5.0 / 9.0, 5, 1.5)).norm(), 0.0, 1e-6);
    EXPECT_NEAR(p->interaction_loss_db, l1 + l2, 1e-6);
  }
}

TEST(Tracer, OccluderRemovesLos) {
  const Vec3 tx(0, 0, 1.5), rx(6, 0, 1.0);
  const Scene open = make_scene({{Vec3(3, 20, 0), Vec3(3.2, 21, 3)}}, Material::kConcrete);
  const Scene blocked = make_scene({{Vec3(3, -1, 0), Vec3(3.2, 1, 3)}}, Material::kConcrete);
  const auto with_los = Tracer(open, TracerConfig{}).trace(tx, rx);
  const auto without = Tracer(blocked, TracerConfig{}).trace(tx, rx);
  auto has_los = [](const std::vector<TracedPath>& ps) {
    for (const auto& p : ps)
      if (p.n_interactions == 0) return true;
    return false;
  };
  EXPECT_TRUE(has_los(with_los));
  EXPECT_FALSE(has_los(without));
  // Around a 2 m wide, 3 m high block with no other surfaces: the only paths are edge
  // diffractions (one per vertical edge the rays can wrap around) and the penetration of the
  // 0.2 m concrete block, which is far below detection (concrete absorbs ~ 400 dB/m at 28 GHz).
  for (const auto& p : without) {
    if (p.kinds[0] == Interaction::kTransmission) {
      EXPECT_EQ(p.n_interactions, 1);
      EXPECT_LT(p.snr_db, -30.0);
    } else {
      EXPECT_EQ(p.kinds[0], Interaction::kDiffraction);
    }
  }
}

TEST(Tracer, KnifeEdgeOptionDiffractsInShadowOnly) {
  // A half-wall ending at x = 0 (edge along z at (0, 0)); metal so that nothing depends on
  // the material. Tx below the wall, Rx beyond its end but in its geometric shadow.
  const Scene scene = make_scene({{Vec3(-10, 0, 0), Vec3(0, 0.1, 3)}}, Material::kMetal);
  TracerConfig cfg;
  cfg.diffraction_model = DiffractionModel::kKnifeEdge;
  cfg.reflection_diffraction = false;
  const Tracer tracer(scene, cfg);
  const Vec3 tx(-1, -3, 1.5), rx(0.3, 3, 1.5);
  ASSERT_TRUE(scene.segment_blocked(tx, rx));
  const auto paths = tracer.trace(tx, rx);
  const TracedPath* d = nullptr;
  for (const auto& p : paths)
    if (p.n_interactions == 1 && p.kinds[0] == Interaction::kDiffraction) d = &p;
  ASSERT_NE(d, nullptr);
  const Vec3 edge(0, 0, 1.5);
  EXPECT_NEAR((d->points[1] - edge).norm(), 0.0, 1e-9);
  const double d1 = (edge - tx).norm(), d2 = (rx - edge).norm();
  EXPECT_NEAR(d->length_m, d1 + d2, 1e-9);
  // Clearance of the edge over the direct line (2D, both at 1.5 m).
  const Vec3 dir = (rx - tx).normalized();
  const double h = ((edge - tx) - (edge - tx).dot(dir) * dir).norm();
  const double lambda = kSpeedOfLight / kF;
  const double nu = h * std::sqrt(2.0 * (d1 + d2) / (lambda * d1 * d2));
  const double j = 6.9 + 20.0 * std::log10(std::sqrt((nu - 0.1) * (nu - 0.1) + 1.0) + nu - 0.1);
  EXPECT_GT(nu, 0.0);
  EXPECT_NEAR(d->interaction_loss_db, j, 1e-6);
  EXPECT_NEAR(d->snr_db, path_snr_db(cfg.radio, d1 + d2, j), 1e-6);
  EXPECT_NEAR(d->aoa, std::atan2(-3.0, -0.3), 1e-9);
  EXPECT_NEAR(d->aod, std::atan2(3.0, 1.0), 1e-9);
  for (const auto& p : paths) EXPECT_NE(p.n_interactions, 0);
  // On the lit side (LOS present) the model adds no diffracted path.
  const auto lit = tracer.trace(tx, Vec3(1.5, 3, 1.5));
  for (const auto& p : lit) EXPECT_NE(p.kinds[0], Interaction::kDiffraction);
  // Switched off: no diffraction at all.
  cfg.diffraction = false;
  const auto off = Tracer(scene, cfg).trace(tx, rx);
  for (const auto& p : off) EXPECT_NE(p.kinds[0], Interaction::kDiffraction);
}

const TracedPath* find_kinds(const std::vector<TracedPath>& paths,
                             std::initializer_list<Interaction> kinds);

// Independent restatement of the UTD loss of a horizontal ray (beta0 = 90 deg, E along the
// vertical edge: soft) at the metal half-wall's corner (0, 0): material in x < 0, 0 < y < 0.1;
// face 0 = the side y = 0 (angles from -x towards -y), face n = the end x = 0 (n = 1.5).
double expected_corner_utd_db(const Vec3& source, const Vec3& rx) {
  auto angle = [](const Vec3& d) {
    const double a = std::atan2(-d.y(), -d.x());
    return a < 0 ? a + 2 * kPi : a;
  };
  const Vec3 q(0, 0, source.z());
  const double sp = (q - source).norm(), s = (rx - q).norm();
  UtdWedge w;
  w.n = 1.5;
  w.face0.eta = w.facen.eta = relative_permittivity(Material::kMetal, kF);
  const double k = 2 * kPi * kF / kSpeedOfLight;
  const UtdCoefficients d =
      utd_coefficients(w, angle(rx - q), angle(source - q), kPi / 2, s * sp / (s + sp), k);
  return -20.0 * std::log10(std::abs(d.soft) * std::sqrt((s + sp) / (s * sp)));
}

TEST(Tracer, UtdWedgeDiffractionShadowAndLitSide) {
  const Scene scene = make_scene({{Vec3(-10, 0, 0), Vec3(0, 0.1, 3)}}, Material::kMetal);
  TracerConfig cfg;
  ASSERT_EQ(cfg.diffraction_model, DiffractionModel::kUtd);  // the default
  const Tracer tracer(scene, cfg);
  const Vec3 tx(-1, -3, 1.5);
  const Vec3 edge(0, 0, 1.5);
  // Shadow (no LOS) and lit side (LOS present): a diffracted path at the edge point either way,
  // with the UTD loss; the lit-side one is far weaker but still detected here.
  for (const Vec3& rx : {Vec3(0.3, 3, 1.5), Vec3(1.5, 3, 1.5)}) {
    const auto paths = tracer.trace(tx, rx);
    const TracedPath* d = find_kinds(paths, {Interaction::kDiffraction});
    ASSERT_NE(d, nullptr) << rx.transpose();
    EXPECT_NEAR((d->points[1] - edge).norm(), 0.0, 1e-9);
    const double len = (edge - tx).norm() + (rx - edge).norm();
    EXPECT_NEAR(d->length_m, len, 1e-9);
    const double loss = expected_corner_utd_db(tx, rx);
    EXPECT_NEAR(d->interaction_loss_db, loss, 1e-6);
    EXPECT_NEAR(d->snr_db, path_snr_db(cfg.radio, len, loss), 1e-6);
    EXPECT_NEAR(d->aoa, std::atan2(-rx.y(), -rx.x()), 1e-9);
    EXPECT_NEAR(d->aod, std::atan2(3.0, 1.0), 1e-9);
  }
  const bool lit_has_los = find_kinds(tracer.trace(tx, Vec3(1.5, 3, 1.5)), {}) != nullptr;
  EXPECT_TRUE(lit_has_los);
  // The right-angle metal corner loses more than the knife edge in the shadow.
  const Vec3 rx(0.3, 3, 1.5);
  const Vec3 dir = (rx - tx).normalized();
  const double h = ((edge - tx) - (edge - tx).dot(dir) * dir).norm();
  const double nu = fresnel_kirchhoff_nu(h, (edge - tx).norm(), (rx - edge).norm(), kSpeedOfLight / kF);
  EXPECT_GT(expected_corner_utd_db(tx, rx), knife_edge_loss_db(nu));
}

TEST(Tracer, ReflectionAndDiffractionAroundACorner) {
  // The metal half-wall of the test above, a concrete mirror x = -3 on the Tx side and a
  // concrete mirror y = 2 on the Rx side (no floor: only these surfaces). Both images lie in
  // the corner's shadow, away from the metal faces (where the soft field vanishes).
  TriangleMesh mesh;
  mesh.add_box(Vec3(-10, 0, 0), Vec3(0, 0.1, 3), Material::kMetal);
  mesh.add_box(Vec3(-3.2, -8, 0), Vec3(-3, -0.5, 3), Material::kConcrete);
  mesh.add_box(Vec3(-1.5, 2, 0), Vec3(3, 2.2, 3), Material::kConcrete);
  const Scene scene(std::move(mesh));
  const Tracer tracer(scene, TracerConfig{});
  const Vec3 tx(-1, -3, 1.5), rx(0.6, 0.6, 1.5), edge(0, 0, 1.5);
  const Complex concrete = relative_permittivity(Material::kConcrete, kF);
  const auto paths = tracer.trace(tx, rx);
  {
    // Tx -> mirror x = -3 -> edge -> Rx: image (-5, -3); the image -> edge line crosses x = -3
    // at t = 2/5, y = -1.8.
    const TracedPath* p = find_kinds(paths, {Interaction::kReflection, Interaction::kDiffraction});
    ASSERT_NE(p, nullptr);
    const Vec3 img(-5, -3, 1.5), refl(-3, -1.8, 1.5);
    EXPECT_NEAR((p->points[1] - refl).norm(), 0.0, 1e-9);
    EXPECT_NEAR((p->points[2] - edge).norm(), 0.0, 1e-9);
    EXPECT_NEAR(p->length_m, (edge - img).norm() + (rx - edge).norm(), 1e-9);
    EXPECT_NEAR(p->aod, std::atan2(refl.y() - tx.y(), refl.x() - tx.x()), 1e-9);
    EXPECT_NEAR(p->aoa, std::atan2(-rx.y(), -rx.x()), 1e-9);
    // Horizontal: TE at the mirror (incidence angle from its normal x), soft at the edge.
    const Vec3 k = (refl - tx).normalized();
    const double refl_db = -20.0 * std::log10(std::abs(fresnel_te(concrete, std::acos(std::abs(k.x())))));
    EXPECT_NEAR(p->interaction_loss_db, refl_db + expected_corner_utd_db(img, rx), 1e-6);
    EXPECT_EQ(tracer.faces()[p->ids[0]].material, Material::kConcrete);
    EXPECT_EQ(p->ids[1], find_kinds(paths, {Interaction::kDiffraction})->ids[0]);
  }
  {
    // Tx -> edge -> mirror y = 2 -> Rx: Rx image (0.6, 3.4); edge -> image crosses y = 2 at
    // t = 2 / 3.4.
    const TracedPath* p = find_kinds(paths, {Interaction::kDiffraction, Interaction::kReflection});
    ASSERT_NE(p, nullptr);
    const Vec3 img(0.6, 3.4, 1.5), refl(0.6 * 2.0 / 3.4, 2, 1.5);
    EXPECT_NEAR((p->points[1] - edge).norm(), 0.0, 1e-9);
    EXPECT_NEAR((p->points[2] - refl).norm(), 0.0, 1e-9);
    EXPECT_NEAR(p->length_m, (edge - tx).norm() + (img - edge).norm(), 1e-9);
    EXPECT_NEAR(p->aod, std::atan2(3.0, 1.0), 1e-9);
    EXPECT_NEAR(p->aoa, std::atan2(refl.y() - rx.y(), refl.x() - rx.x()), 1e-9);
    const Vec3 k = (refl - edge).normalized();
    const double refl_db = -20.0 * std::log10(std::abs(fresnel_te(concrete, std::acos(std::abs(k.y())))));
    EXPECT_NEAR(p->interaction_loss_db, expected_corner_utd_db(tx, img) + refl_db, 1e-6);
  }
  // Two interactions: 2+-NLOS if they were the only detected paths; switched off they vanish.
  TracerConfig cfg;
  cfg.reflection_diffraction = false;
  const auto off = Tracer(scene, cfg).trace(tx, rx);
  EXPECT_EQ(find_kinds(off, {Interaction::kReflection, Interaction::kDiffraction}), nullptr);
  EXPECT_EQ(find_kinds(off, {Interaction::kDiffraction, Interaction::kReflection}), nullptr);
  EXPECT_NE(find_kinds(off, {Interaction::kDiffraction}), nullptr);
}

TracedPath fake(int n, double snr) {
  TracedPath p;
  p.n_interactions = n;
  p.snr_db = snr;
  p.length_m = 10.0 + n;
  return p;
}

TEST(Channel, LinkStateAndTopN) {
  RadioConfig r;
  // LOS detected -> 0 even if weaker than a reflection.
  Channel c = make_channel({fake(1, 30), fake(0, 10), fake(2, 20)}, r);
  EXPECT_EQ(c.link_state, LinkState::kLos);
  EXPECT_FALSE(c.outage);
  EXPECT_EQ(c.n_paths, 3);
  EXPECT_FLOAT_EQ(c.paths[0].snr_db, 30.0f);  // strongest first
  EXPECT_FLOAT_EQ(c.paths[2].snr_db, 10.0f);
  // LOS below the detection threshold does not count: fewest detected is 1.
  c = make_channel({fake(0, -3), fake(1, 5), fake(3, 25)}, r);
  EXPECT_EQ(c.link_state, LinkState::kNlos1);
  EXPECT_EQ(c.n_paths, 2);
  EXPECT_NEAR(c.total_snr_db, 10.0 * std::log10(std::pow(10.0, 0.5) + std::pow(10.0, 2.5)), 1e-4);
  c = make_channel({fake(2, 5), fake(3, 25)}, r);
  EXPECT_EQ(c.link_state, LinkState::kNlos2);
  EXPECT_FALSE(c.outage);
  c = make_channel({fake(0, -1), fake(1, -20)}, r);
  EXPECT_TRUE(c.outage);
  EXPECT_EQ(c.link_state, LinkState::kNlos2);
  EXPECT_EQ(c.n_paths, 0);
  // Top 5 of 8, total over all 8.
  std::vector<TracedPath> many;
  double sum = 0;
  for (int i = 0; i < 8; ++i) {
    many.push_back(fake(2, 10.0 + i));
    sum += std::pow(10.0, (10.0 + i) / 10.0);
  }
  c = make_channel(many, r);
  EXPECT_EQ(c.n_paths, kMaxPaths);
  EXPECT_FLOAT_EQ(c.paths[0].snr_db, 17.0f);
  EXPECT_FLOAT_EQ(c.paths[4].snr_db, 13.0f);
  EXPECT_NEAR(c.total_snr_db, 10.0 * std::log10(sum), 1e-4);
  r.detection_snr_db = 15.0;
  c = make_channel(many, r);
  EXPECT_EQ(c.n_paths, 3);
}

TEST(Tracer, LinkStateOnHandMadeScenes) {
  // Tx and Rx behind a free-standing block, with a wall on one side: 1-NLOS via the wall.
  const Scene scene = make_scene({{Vec3(3, -1, 0), Vec3(3.2, 1, 3)},      // blocker
                                  {Vec3(-5, 4, 0), Vec3(15, 4.2, 3)}},    // wall y = 4
                                 Material::kConcrete);
  TracerConfig cfg;
  cfg.diffraction = false;
  const Tracer tracer(scene, cfg);
  const Vec3 tx(0, 0, 1.5);
  EXPECT_EQ(make_channel(tracer.trace(tx, Vec3(6, 0, 1.0)), cfg.radio).link_state, LinkState::kNlos1);
  EXPECT_EQ(make_channel(tracer.trace(tx, Vec3(0, 3, 1.0)), cfg.radio).link_state, LinkState::kLos);
}

const TracedPath* find_kinds(const std::vector<TracedPath>& paths,
                             std::initializer_list<Interaction> kinds) {
  for (const TracedPath& p : paths) {
    if (p.n_interactions != static_cast<int>(kinds.size())) continue;
    bool same = true;
    int i = 0;
    for (const Interaction k : kinds) same = same && p.kinds[static_cast<std::size_t>(i++)] == k;
    if (same) return &p;
  }
  return nullptr;
}

// Slab power transmission of a vertically polarised ray (independent restatement of the split).
double expected_slab_loss(const Vec3& k, const Vec3& n, Complex eta, double d) {
  const Vec3 e = (Vec3::UnitZ() - k.z() * k).normalized();
  const Vec3 s = k.cross(n);
  const double fs = s.norm() < 1e-12 ? 1.0 : std::pow(e.dot(s.normalized()), 2.0);
  const double th = std::acos(std::min(1.0, std::abs(k.dot(n))));
  return -10.0 * std::log10(fs * std::norm(slab_transmission(fresnel_te(eta, th), eta, th, d, kF)) +
                            (1.0 - fs) * std::norm(slab_transmission(fresnel_tm(eta, th), eta, th, d, kF)));
}

TEST(Transmission, SingleWallSlabLoss) {
  // A 0.1 m plasterboard wall x in [3, 3.1], far wider and higher than the link: nothing else.
  const Scene scene = make_scene({{Vec3(3, -20, -5), Vec3(3.1, 20, 8)}}, Material::kPlasterboard);
  TracerConfig cfg;
  cfg.diffraction = false;
  const Tracer tracer(scene, cfg);
  const Complex eta = relative_permittivity(Material::kPlasterboard, kF);
  const Vec3 tx(0, 0, 1.5);
  for (const Vec3& rx : {Vec3(6, 0, 1.5), Vec3(6, 2, 1.0)}) {
    ASSERT_TRUE(scene.segment_blocked(tx, rx));
    const auto paths = tracer.trace(tx, rx);
    const TracedPath* p = find_kinds(paths, {Interaction::kTransmission});
    ASSERT_NE(p, nullptr);
    const Vec3 k = (rx - tx).normalized();
    const double loss = expected_slab_loss(k, Vec3(-1, 0, 0), eta, 0.1);
    EXPECT_GT(loss, 3.0);
    EXPECT_NEAR(p->interaction_loss_db, loss, 1e-4);
    EXPECT_NEAR(p->thickness[0], 0.1, 1e-5);
    EXPECT_NEAR(p->length_m, (rx - tx).norm(), 1e-9);
    EXPECT_NEAR(p->snr_db, path_snr_db(cfg.radio, (rx - tx).norm(), loss), 1e-4);
    EXPECT_NEAR(p->points[1].x(), 3.0, 1e-5);  // entry point on the near face
    EXPECT_NEAR(p->aoa, azimuth(Vec3(tx - rx)), 1e-9);
    // Nothing else reaches the receiver: the link state is 1 (one penetration).
    const Channel ch = make_channel(paths, cfg.radio);
    EXPECT_FALSE(ch.outage);
    EXPECT_EQ(ch.link_state, LinkState::kNlos1);
    EXPECT_EQ(ch.paths[0].interactions, 1);
  }
  // Transmission off: no path at all, outage.
  cfg.transmission = false;
  const auto off = Tracer(scene, cfg).trace(tx, Vec3(6, 0, 1.5));
  EXPECT_TRUE(off.empty());
  EXPECT_TRUE(make_channel(off, cfg.radio).outage);
}

TEST(Transmission, TwoWallsTwoPenetrations) {
  // Plasterboard 0.1 m at x = 2 and brick 0.2 m at x = 4.
  TriangleMesh mesh;
  mesh.add_box(Vec3(2, -20, -5), Vec3(2.1, 20, 8), Material::kPlasterboard);
  mesh.add_box(Vec3(4, -20, -5), Vec3(4.2, 20, 8), Material::kBrick);
  const Scene scene(std::move(mesh));
  TracerConfig cfg;
  cfg.diffraction = false;
  const Vec3 tx(0, 0, 1.5), rx(6, 1, 1.5);
  const Vec3 k = (rx - tx).normalized();
  const double loss = expected_slab_loss(k, Vec3(-1, 0, 0), relative_permittivity(Material::kPlasterboard, kF), 0.1) +
                      expected_slab_loss(k, Vec3(-1, 0, 0), relative_permittivity(Material::kBrick, kF), 0.2);
  const auto paths = Tracer(scene, cfg).trace(tx, rx);
  const TracedPath* p = find_kinds(paths, {Interaction::kTransmission, Interaction::kTransmission});
  ASSERT_NE(p, nullptr);
  EXPECT_NE(p->ids[0], p->ids[1]);
  EXPECT_NEAR(p->thickness[0], 0.1, 1e-5);
  EXPECT_NEAR(p->thickness[1], 0.2, 1e-5);
  // Horizontal path: pure TE through both, so the losses add.
  EXPECT_NEAR(p->interaction_loss_db, loss, 1e-4);
  EXPECT_NEAR(p->length_m, (rx - tx).norm(), 1e-9);
  EXPECT_EQ(make_channel(paths, cfg.radio).link_state, LinkState::kNlos2);
  // At most one penetration allowed: the path is gone.
  cfg.max_transmissions = 1;
  const auto one = Tracer(scene, cfg).trace(tx, rx);
  EXPECT_EQ(find_kinds(one, {Interaction::kTransmission, Interaction::kTransmission}), nullptr);
}

/// Metal mirror y in [4, 4.2]; plasterboard wall x in [3, 3.1] for y < 3.9.
Scene mirror_behind_a_wall() {
  TriangleMesh mesh;
  mesh.add_box(Vec3(-10, 4, -5), Vec3(20, 4.2, 8), Material::kMetal);
  mesh.add_box(Vec3(3, -20, -5), Vec3(3.1, 3.9, 8), Material::kPlasterboard);
  return Scene(std::move(mesh));
}

TEST(Transmission, PenetrationThenReflection) {
  const Scene scene = mirror_behind_a_wall();
  TracerConfig cfg;
  cfg.diffraction = false;
  const Vec3 tx(0, 0, 1.5), rx(7, 0, 1.5);
  const auto paths = Tracer(scene, cfg).trace(tx, rx);
  // Image of the Tx in y = 4 is (0, 8): the reflection point is (3.5, 4); the leg Tx -> (3.5, 4)
  // crosses the wall at y = 4 * 3 / 3.5 = 3.43 < 3.9: penetration first, then the mirror.
  const TracedPath* tr = find_kinds(paths, {Interaction::kTransmission, Interaction::kReflection});
  ASSERT_NE(tr, nullptr);
  EXPECT_NEAR(tr->length_m, (rx - Vec3(0, 8, 1.5)).norm(), 1e-9);
  EXPECT_NEAR(tr->points[1].x(), 3.0, 1e-5);
  EXPECT_NEAR(tr->points[1].y(), 4.0 * 3.0 / 3.5, 1e-5);
  EXPECT_NEAR(tr->points[2].x(), 3.5, 1e-9);
  EXPECT_NEAR(tr->points[2].y(), 4.0, 1e-9);
  const Vec3 k1 = Vec3(3.5, 4, 0).normalized();
  const double loss =
      expected_slab_loss(k1, Vec3(-1, 0, 0), relative_permittivity(Material::kPlasterboard, kF), 0.1) -
      10.0 * std::log10(std::norm(fresnel_te(relative_permittivity(Material::kMetal, kF), std::acos(k1.y()))));
  EXPECT_NEAR(tr->interaction_loss_db, loss, 1e-4);
  // The direct penetration exists too; the mirror alone does not (the wall is in the way).
  EXPECT_NE(find_kinds(paths, {Interaction::kTransmission}), nullptr);
  EXPECT_EQ(find_kinds(paths, {Interaction::kReflection}), nullptr);
}

TEST(Channel, PathsRecordTheirKinds) {
  // Same scene as PenetrationThenReflection: the channel keeps, per path, what it went through.
  const Scene scene = mirror_behind_a_wall();
  TracerConfig cfg;
  cfg.diffraction = false;
  cfg.radio.detection_snr_db = -200.0;  // keep every path, however weak
  const auto paths = Tracer(scene, cfg).trace(Vec3(0, 0, 1.5), Vec3(7, 0, 1.5));
  cfg.radio.max_paths = kMaxPaths;
  const Channel ch = make_channel(paths, cfg.radio);
  EXPECT_EQ(ch.n_detected, paths.size());
  bool seen_tr = false, seen_t = false;
  for (int i = 0; i < ch.n_paths; ++i) {
    const Path& p = ch.paths[static_cast<std::size_t>(i)];
    EXPECT_EQ(p.reflections + p.transmissions + p.diffractions, p.interactions);
    if (p.interactions == 2 && p.kind(0) == Interaction::kTransmission && p.kind(1) == Interaction::kReflection) {
      EXPECT_EQ(p.transmissions, 1);
      EXPECT_EQ(p.reflections, 1);
      seen_tr = true;
    }
    if (p.interactions == 1 && p.kind(0) == Interaction::kTransmission) seen_t = p.transmissions == 1;
  }
  EXPECT_TRUE(seen_tr);
  EXPECT_TRUE(seen_t);
  // The packing itself: a reflection, a diffraction, two transmissions.
  Path q;
  const Interaction seq[] = {Interaction::kReflection, Interaction::kDiffraction, Interaction::kTransmission,
                             Interaction::kTransmission};
  set_path_kinds(q, seq, 4);
  EXPECT_EQ(q.interactions, 4);
  EXPECT_EQ(q.reflections, 1);
  EXPECT_EQ(q.diffractions, 1);
  EXPECT_EQ(q.transmissions, 2);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(q.kind(i), seq[i]);
}

}  // namespace
}  // namespace wdt
