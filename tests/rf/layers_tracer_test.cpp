// The tracer on hand-made scenes of built assemblies (docs/physics.md, "Layered materials"): a
// panel is one crossing of its stack, a shell is its stack on every face of a hollow box.
// Expected values are restated from stack_coefficients() and the TE/TM power split.
#include <gtest/gtest.h>

#include <cmath>

#include "wdt/rf/materials.hpp"
#include "wdt/rf/tracer.hpp"

namespace wdt {
namespace {

constexpr double kF = 28e9;

TracerConfig no_diffraction() {
  TracerConfig cfg;
  cfg.diffraction = false;
  return cfg;
}

StackCoefficients stack_of(Material m, double theta) {
  return stack_coefficients(material_assembly(m, kF).layers, theta, kF);
}

std::uint32_t face_at(const Scene& scene, const Tracer& tracer, const Vec3& from, const Vec3& dir) {
  const RayHit h = scene.intersect(from, dir.normalized());
  EXPECT_TRUE(h.hit);
  return tracer.triangle_faces()[h.triangle];
}

std::vector<const TracedPath*> with_kinds(const std::vector<TracedPath>& paths,
                                          std::initializer_list<Interaction> kinds) {
  std::vector<const TracedPath*> out;
  for (const TracedPath& p : paths) {
    if (p.n_interactions != static_cast<int>(kinds.size())) continue;
    bool same = true;
    int i = 0;
    for (const Interaction k : kinds) same = same && p.kinds[static_cast<std::size_t>(i++)] == k;
    if (same) out.push_back(&p);
  }
  return out;
}

int transmissions(const TracedPath& p) {
  int n = 0;
  for (int i = 0; i < p.n_interactions; ++i)
    n += p.kinds[static_cast<std::size_t>(i)] == Interaction::kTransmission;
  return n;
}

// Power of a vertically polarised ray (direction k) after coefficients c on a face of normal n:
// (E.s)^2 |c_TE|^2 + (1 - (E.s)^2) |c_TM|^2.
double split_power(const Vec3& k, const Vec3& n, Complex te, Complex tm) {
  const Vec3 e = (Vec3::UnitZ() - k.z() * k).normalized();
  const Vec3 s = k.cross(n);
  const double fs = s.norm() < 1e-12 ? 1.0 : std::pow(e.dot(s.normalized()), 2.0);
  return fs * std::norm(te) + (1.0 - fs) * std::norm(tm);
}

Scene wall_scene(double x0, double x1, Material m) {
  TriangleMesh mesh;
  mesh.add_box(Vec3(x0, -20, -5), Vec3(x1, 20, 8), m);
  return Scene(std::move(mesh));
}

TEST(PanelAssembly, DrywallWallIsOneCrossingOfItsStack) {
  // A 0.15 m thick box of drywall partition: the physics is the 12.5 | 75 | 12.5 mm stack.
  const Scene scene = wall_scene(3.0, 3.15, Material::kDrywallPartition);
  const TracerConfig cfg = no_diffraction();
  const Tracer tracer(scene, cfg);
  const Vec3 tx(0, 0, 1.5);
  for (const Vec3& rx : {Vec3(6, 0, 1.5), Vec3(6, 2, 1.0)}) {
    const auto paths = tracer.trace(tx, rx);
    // One path only: the back face is not a second interface, nothing reflects to this side.
    ASSERT_EQ(paths.size(), 1u);
    const TracedPath& p = paths[0];
    ASSERT_EQ(p.n_interactions, 1);
    EXPECT_EQ(p.kinds[0], Interaction::kTransmission);
    EXPECT_EQ(p.ids[0], face_at(scene, tracer, tx, Vec3(1, 0, 0)));
    EXPECT_NEAR(p.thickness[0], 0.100, 1e-6);  // the stack's, not the box's 0.15 m
    const Vec3 k = (rx - tx).normalized();
    const StackCoefficients c = stack_of(Material::kDrywallPartition, std::acos(k.x()));
    const double loss = -10.0 * std::log10(split_power(k, Vec3(-1, 0, 0), c.t.te, c.t.tm));
    EXPECT_NEAR(p.interaction_loss_db, loss, 1e-6);
    EXPECT_NEAR(p.length_m, (rx - tx).norm(), 1e-9);
    EXPECT_NEAR(p.snr_db, path_snr_db(cfg.radio, (rx - tx).norm(), loss), 1e-6);
    EXPECT_NEAR(p.points[1].x(), 3.0, 1e-5);
    EXPECT_EQ(make_channel(paths, cfg.radio).link_state, LinkState::kNlos1);
  }
  // Normal incidence: the measured range of a drywall wall at 28 GHz (3..8 dB).
  const auto normal = tracer.trace(tx, Vec3(6, 0, 1.5));
  EXPECT_GT(normal[0].interaction_loss_db, 3.0);
  EXPECT_LT(normal[0].interaction_loss_db, 8.0);
  EXPECT_NEAR(normal[0].interaction_loss_db,
              -20.0 * std::log10(std::abs(stack_of(Material::kDrywallPartition, 0).t.te)), 1e-9);
}

TEST(PanelAssembly, BoxThicknessDoesNotEnterThePhysics) {
  const Vec3 tx(0, 0, 1.5), rx(6, 1.5, 1.2);
  const auto thin = Tracer(wall_scene(3.0, 3.05, Material::kDoubleGlazing), no_diffraction()).trace(tx, rx);
  const auto thick = Tracer(wall_scene(3.0, 3.40, Material::kDoubleGlazing), no_diffraction()).trace(tx, rx);
  ASSERT_EQ(thin.size(), 1u);
  ASSERT_EQ(thick.size(), 1u);
  EXPECT_NEAR(thin[0].interaction_loss_db, thick[0].interaction_loss_db, 1e-9);
  EXPECT_NEAR(thick[0].thickness[0], 0.024, 1e-6);
  // While a solid's loss is its box's: a thicker glass slab costs more.
  const auto solid_thin = Tracer(wall_scene(3.0, 3.05, Material::kGlass), no_diffraction()).trace(tx, rx);
  const auto solid_thick = Tracer(wall_scene(3.0, 3.40, Material::kGlass), no_diffraction()).trace(tx, rx);
  ASSERT_EQ(solid_thin.size(), 1u);
  ASSERT_EQ(solid_thick.size(), 1u);
  EXPECT_GT(solid_thick[0].interaction_loss_db, solid_thin[0].interaction_loss_db + 20.0);
}

TEST(PanelAssembly, ReflectionOffEitherFaceUsesTheStack) {
  const Scene scene = wall_scene(3.0, 3.15, Material::kDrywallPartition);
  const Tracer tracer(scene, no_diffraction());
  // Front face x = 3 from x < 3, back face x = 3.15 from x > 3.15; horizontal paths are pure TE.
  struct Case {
    Vec3 tx, rx;
    double plane;
  };
  for (const Case& c :
       {Case{Vec3(0, 0, 1.5), Vec3(1, 3, 1.5), 3.0}, Case{Vec3(6, 0, 1.5), Vec3(5, 3, 1.5), 3.15}}) {
    const auto paths = tracer.trace(c.tx, c.rx);
    ASSERT_EQ(paths.size(), 2u);  // LOS and the reflection
    const auto refl = with_kinds(paths, {Interaction::kReflection});
    ASSERT_EQ(refl.size(), 1u);
    const Vec3 image(2.0 * c.plane - c.tx.x(), c.tx.y(), c.tx.z());
    EXPECT_NEAR(refl[0]->length_m, (image - c.rx).norm(), 1e-6);
    const Vec3 q = refl[0]->points[1];
    EXPECT_NEAR(q.x(), c.plane, 1e-6);
    const Vec3 k = (q - c.tx).normalized();
    const Complex r = stack_of(Material::kDrywallPartition, std::acos(std::abs(k.x()))).r.te;
    EXPECT_NEAR(refl[0]->interaction_loss_db, -20.0 * std::log10(std::abs(r)), 1e-6);
    // Not the half-space of plasterboard (the solid rule): the stack's internal bounces matter.
    const double half_space =
        -20.0 * std::log10(std::abs(fresnel_te(relative_permittivity(Material::kPlasterboard, kF),
                                               std::acos(std::abs(k.x())))));
    EXPECT_GT(std::abs(refl[0]->interaction_loss_db - half_space), 0.5);
  }
}

TEST(PanelAssembly, PenetrationThenReflection) {
  // As tracer_test's PenetrationThenReflection, with a wooden door leaf instead of solid board.
  TriangleMesh mesh;
  mesh.add_box(Vec3(-10, 4, -5), Vec3(20, 4.2, 8), Material::kMetal);
  mesh.add_box(Vec3(3, -20, -5), Vec3(3.1, 3.9, 8), Material::kWoodDoor);
  const Scene scene(std::move(mesh));
  const Vec3 tx(0, 0, 1.5), rx(7, 0, 1.5);
  const auto paths = Tracer(scene, no_diffraction()).trace(tx, rx);
  const auto tr = with_kinds(paths, {Interaction::kTransmission, Interaction::kReflection});
  ASSERT_EQ(tr.size(), 1u);
  const Vec3 k1 = Vec3(3.5, 4, 0).normalized();
  const Complex t = stack_of(Material::kWoodDoor, std::acos(k1.x())).t.te;
  const double r = std::abs(fresnel_te(relative_permittivity(Material::kMetal, kF), std::acos(k1.y())));
  EXPECT_NEAR(tr[0]->interaction_loss_db, -20.0 * std::log10(std::abs(t) * r), 1e-6);
  EXPECT_NEAR(tr[0]->thickness[0], 0.040, 1e-6);
}

Scene cabinet_scene() {
  // A 0.8 x 2 x 2.5 m hollow wooden carcass (18 mm panels), nothing else.
  TriangleMesh mesh;
  mesh.add_box(Vec3(2, -1, 0), Vec3(2.8, 1, 2.5), Material::kWoodShell);
  return Scene(std::move(mesh));
}

TEST(ShellAssembly, CrossingTheBoxIsTwoSkins) {
  const Scene scene = cabinet_scene();
  TracerConfig cfg = no_diffraction();
  const Tracer tracer(scene, cfg);
  const Vec3 tx(0, 0, 1.5);
  const std::uint32_t front = face_at(scene, tracer, tx, Vec3(1, 0, 0));
  for (const Vec3& rx : {Vec3(5, 0, 1.5), Vec3(5, 0.5, 1.0)}) {
    const auto paths = tracer.trace(tx, rx);
    const auto through = with_kinds(paths, {Interaction::kTransmission, Interaction::kTransmission});
    ASSERT_EQ(through.size(), 1u);
    const TracedPath& p = *through[0];
    EXPECT_EQ(p.ids[0], front);
    EXPECT_NE(p.ids[1], front);
    EXPECT_NEAR(p.points[1].x(), 2.0, 1e-5);  // entry skin
    EXPECT_NEAR(p.points[2].x(), 2.8, 1e-5);  // exit skin, reached through the hollow inside
    EXPECT_NEAR(p.length_m, (rx - tx).norm(), 1e-9);
    // Both skins have normals +-x and the ray keeps its direction: the same TE/TM split twice.
    const Vec3 k = (rx - tx).normalized();
    const StackCoefficients c = stack_of(Material::kWoodShell, std::acos(k.x()));
    const double power = split_power(k, Vec3(-1, 0, 0), c.t.te * c.t.te, c.t.tm * c.t.tm);
    EXPECT_NEAR(p.interaction_loss_db, -10.0 * std::log10(power), 1e-6);
    // No crossing of "solid wood" 0.8 m thick: every transmission is one 18 mm skin.
    EXPECT_TRUE(with_kinds(paths, {Interaction::kTransmission}).empty());
    for (const TracedPath& q : paths) {
      for (int i = 0; i < q.n_interactions; ++i) {
        if (q.kinds[static_cast<std::size_t>(i)] == Interaction::kTransmission) {
          EXPECT_NEAR(q.thickness[static_cast<std::size_t>(i)], 0.018, 1e-6);
        }
      }
    }
    EXPECT_EQ(make_channel(paths, cfg.radio).link_state, LinkState::kNlos2);
  }
  // Normal incidence: the two skins cost exactly twice one skin.
  const auto normal =
      with_kinds(tracer.trace(tx, Vec3(5, 0, 1.5)), {Interaction::kTransmission, Interaction::kTransmission});
  ASSERT_EQ(normal.size(), 1u);
  EXPECT_NEAR(normal[0]->interaction_loss_db,
              -40.0 * std::log10(std::abs(stack_of(Material::kWoodShell, 0).t.te)), 1e-9);
  // A cabinet costs two penetrations: with one allowed, nothing gets through.
  cfg.max_transmissions = 1;
  EXPECT_TRUE(Tracer(scene, cfg).trace(tx, Vec3(5, 0, 1.5)).empty());
}

TEST(ShellAssembly, ReflectionInsideUsesTheStack) {
  // Enter x = 2, reflect inside off the skin y = 1 (from inside), leave x = 2.8: the image of the
  // Tx in y = 1 is (0, 2), the line from it to the Rx (5, 0) meets y = 1 at x = 2.5.
  const Scene scene = cabinet_scene();
  const Tracer tracer(scene, no_diffraction());
  const Vec3 tx(0, 0, 1.5), rx(5, 0, 1.5);
  const auto paths = tracer.trace(tx, rx);
  const std::uint32_t side = face_at(scene, tracer, Vec3(2.4, 0, 1.5), Vec3(0, 1, 0));
  const TracedPath* found = nullptr;
  for (const TracedPath* p :
       with_kinds(paths, {Interaction::kTransmission, Interaction::kReflection, Interaction::kTransmission}))
    if (p->ids[1] == side) found = p;
  ASSERT_NE(found, nullptr);
  EXPECT_NEAR((found->points[2] - Vec3(2.5, 1, 1.5)).norm(), 0.0, 1e-6);
  EXPECT_NEAR(found->length_m, (rx - Vec3(0, 2, 1.5)).norm(), 1e-9);
  const Vec3 k1 = Vec3(2.5, 1, 0).normalized();  // towards the reflection point
  const double t_in = std::abs(stack_of(Material::kWoodShell, std::acos(k1.x())).t.te);
  const double r = std::abs(stack_of(Material::kWoodShell, std::acos(k1.y())).r.te);
  const double t_out =
      std::abs(stack_of(Material::kWoodShell, std::acos(k1.x())).t.te);  // mirrored: same angle
  EXPECT_NEAR(found->interaction_loss_db, -20.0 * std::log10(t_in * r * t_out), 1e-6);
  EXPECT_EQ(transmissions(*found), 2);
}

TEST(ShellAssembly, ReceiverInsideIsOneSkinAway) {
  const Scene scene = cabinet_scene();
  const TracerConfig cfg = no_diffraction();
  const Tracer tracer(scene, cfg);
  const Vec3 tx(0, 0, 1.5), rx(2.4, 0.3, 1.2);
  const auto paths = tracer.trace(tx, rx);
  const auto one = with_kinds(paths, {Interaction::kTransmission});
  ASSERT_EQ(one.size(), 1u);
  const Vec3 k = (rx - tx).normalized();
  const StackCoefficients c = stack_of(Material::kWoodShell, std::acos(k.x()));
  EXPECT_NEAR(one[0]->interaction_loss_db, -10.0 * std::log10(split_power(k, Vec3(-1, 0, 0), c.t.te, c.t.tm)),
              1e-6);
  EXPECT_NEAR(one[0]->points[1].x(), 2.0, 1e-5);
  EXPECT_EQ(make_channel(paths, cfg.radio).link_state, LinkState::kNlos1);
}

}  // namespace
}  // namespace wdt
