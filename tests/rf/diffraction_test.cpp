// UTD wedge diffraction against closed forms: Fresnel integrals (Abramowitz & Stegun, Table 7.7),
// the transition function's asymptotes (Kouyoumjian & Pathak, Proc. IEEE 62(11), 1974, eqs. 25-26
// region), the half-plane limit against ITU-R P.526's knife-edge asymptote, the 90 deg perfectly
// conducting wedge against Keller's GTD coefficient, and the continuity of the total field across
// the shadow and reflection boundaries.
#include "wdt/rf/diffraction.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "wdt/core/error.hpp"
#include "wdt/rf/materials.hpp"
#include "wdt/rf/radio.hpp"

namespace wdt {
namespace {

constexpr double kF = 28e9;
const double kK = 2.0 * kPi * kF / kSpeedOfLight;
const double kLambda = kSpeedOfLight / kF;

TEST(Fresnel, IntegralsMatchTables) {
  // C(x), S(x) to 10 digits (A&S Table 7.7; the same values as mpmath.fresnelc/fresnels).
  struct Row {
    double x, c, s;
  };
  for (const Row& r : {Row{0.5, 0.4923442259, 0.0647324329}, Row{1.0, 0.7798934004, 0.4382591474},
                       Row{2.0, 0.4882534061, 0.3434156784}, Row{3.0, 0.6057207893, 0.4963129990}}) {
    const Complex cs = fresnel_integrals(r.x);
    EXPECT_NEAR(cs.real(), r.c, 2e-10) << r.x;
    EXPECT_NEAR(cs.imag(), r.s, 2e-10) << r.x;
    EXPECT_NEAR(fresnel_integrals(-r.x).real(), -r.c, 2e-10);  // odd functions
  }
  // Large x: C, S -> 1/2 with C ~ 1/2 + sin(pi x^2/2)/(pi x), S ~ 1/2 - cos(pi x^2/2)/(pi x).
  const double x = 40.3;
  const Complex cs = fresnel_integrals(x);
  EXPECT_NEAR(cs.real(), 0.5 + std::sin(kPi * x * x / 2) / (kPi * x), 1e-5);
  EXPECT_NEAR(cs.imag(), 0.5 - std::cos(kPi * x * x / 2) / (kPi * x), 1e-5);
}

TEST(Fresnel, TransitionFunctionAsymptotes) {
  const Complex j(0.0, 1.0);
  const Complex e4 = std::exp(j * (kPi / 4));
  // Small argument: F(x) ~ [sqrt(pi x) - 2 x e^{j pi/4} - (2/3) x^2 e^{-j pi/4}] e^{j(pi/4 + x)}.
  for (const double x : {1e-6, 1e-4, 1e-3}) {
    const Complex want = (std::sqrt(kPi * x) - 2.0 * x * e4 - 2.0 / 3.0 * x * x / e4) * e4 * std::exp(j * x);
    EXPECT_LT(std::abs(utd_transition(x) - want) / std::abs(want), 1e-4) << x;
  }
  // Large argument: F(x) ~ 1 + j/(2x) - 3/(4x^2) - j 15/(8x^3) + 75/(16x^4).
  for (const double x : {50.0, 200.0, 2e4, 2e8}) {  // next term ~ 30/x^5
    const Complex want =
        1.0 + j / (2 * x) - 3.0 / (4 * x * x) - j * 15.0 / (8 * x * x * x) + 75.0 / (16 * x * x * x * x);
    EXPECT_LT(std::abs(utd_transition(x) - want), 1e-6) << x;
  }
  // Continuous across the switch from the series to the continued fraction (z = 1.5).
  const double xs = 0.5 * kPi * 1.5 * 1.5;
  EXPECT_LT(std::abs(utd_transition(xs * (1 - 1e-12)) - utd_transition(xs * (1 + 1e-12))), 1e-9);
  EXPECT_EQ(utd_transition(0.0), Complex(0.0, 0.0));
}

TEST(Fresnel, TransitionFunctionBoundUsedForRejection) {
  // utd_coefficient_bound() relies on |F(x)| <= min(1, sqrt(pi x)) for every x >= 0.
  for (int i = 0; i <= 4000; ++i) {
    const double x = std::pow(10.0, -10.0 + 20.0 * i / 4000.0);
    EXPECT_LE(std::abs(utd_transition(x)), std::min(1.0, std::sqrt(kPi * x)) * (1.0 + 1e-12)) << x;
  }
}

TEST(Wedge, FrameOfABoxCorner) {
  // Box corner at the origin, material in x < 0, y < 0: faces x = 0 (normal +x), y = 0 (+y).
  const WedgeFrame f = make_wedge_frame(Vec3(0, 0, 2), Vec3(1, 0, 0), Vec3(0, 1, 0));
  EXPECT_NEAR(f.n, 1.5, 1e-12);
  EXPECT_NEAR(f.angle(Vec3(0, -1, 0)), 0.0, 1e-12);        // along face 0 (x = 0, y < 0)
  EXPECT_NEAR(f.angle(Vec3(-1, 0, 0)), 1.5 * kPi, 1e-12);  // along face n
  EXPECT_NEAR(f.angle(Vec3(1, 1, 0)), 0.75 * kPi, 1e-12);  // the bisector of the air
  EXPECT_GT(f.angle(Vec3(-1, -1, 0)), 1.5 * kPi);          // inside the material
  EXPECT_NEAR(wedge_n(0.0), 2.0, 1e-12);
  EXPECT_THROW(make_wedge_frame(Vec3(0, 0, 1), Vec3(1, 0, 0), Vec3(-1, 0, 0)), Error);
}

// A half-plane (n = 2) along +x from the z axis, its two sides facing +y (angle 0) and -y.
WedgeFrame half_plane() {
  WedgeFrame f;
  f.edge = Vec3(0, 0, 1);
  f.face0_dir = Vec3(1, 0, 0);
  f.normal0 = Vec3(0, 1, 0);
  f.n = 2.0;
  return f;
}
UtdWedge perfect(double n) {
  UtdWedge w;
  w.n = n;
  w.face0.perfect = w.facen.perfect = true;
  return w;
}

TEST(Utd, HalfPlaneShadowMatchesKnifeEdgeAsymptote) {
  // Source at phi' = 90 deg, 100 m from the edge; observer 100 m away just past the shadow
  // boundary (phi = 270 deg + delta). P.526: J(nu) ~ 12.953 + 20 log10(nu) for large nu; the
  // knife edge is the Kirchhoff half-plane, the UTD half-plane agrees far from the reflection
  // boundary (the second term is O(delta) of the first, < 0.5 dB here) for both polarisations.
  const WedgeFrame f = half_plane();
  const double d = 100.0;
  const Vec3 src(0, d, 0);
  for (const double nu_want : {3.0, 5.0, 10.0}) {
    const double delta = nu_want / std::sqrt(2.0 * d * d / (kLambda * 2 * d));
    const double phi = 1.5 * kPi + delta;
    const Vec3 obs(d * std::cos(phi), d * std::sin(phi), 0);
    const Vec3 dir = (obs - src).normalized();
    const double h = (-src - (-src).dot(dir) * dir).norm();  // edge clearance over the direct line
    const double nu = fresnel_kirchhoff_nu(h, d, d, kLambda);
    EXPECT_NEAR(nu, nu_want, 0.05 * nu_want);
    const double asymptote = 12.953 + 20.0 * std::log10(nu);
    for (const bool soft : {true, false}) {
      // Soft: E along the edge; hard: E perpendicular to the edge (and to the ray).
      const Vec3 k_in = (Vec3::Zero() - src).normalized();
      const Vec3 e = soft ? Vec3(0, 0, 1) : Vec3(k_in.cross(Vec3::UnitZ()));
      Vec3c out;
      ASSERT_TRUE(utd_edge_field(f, perfect(2.0), src, Vec3::Zero(), obs, e.cast<Complex>(), kK, out));
      const double loss = -10.0 * std::log10(out.squaredNorm());
      EXPECT_NEAR(loss, asymptote, 1.0) << "nu " << nu << (soft ? " soft" : " hard");
      EXPECT_NEAR(loss, knife_edge_loss_db(nu), 1.0) << "nu " << nu;
    }
  }
}

TEST(Utd, RightAnglePerfectWedgeMatchesKellerGtd) {
  // Keller's GTD coefficient of a perfectly conducting wedge (Kouyoumjian & Pathak 1974, eq. 2;
  // McNamara, Pistorius & Malherbe, "Introduction to the UTD", eq. 4.19): far from the shadow and
  // reflection boundaries F -> 1 and
  //   D = e^{-j pi/4} sin(pi/n) / (n sqrt(2 pi k) sin b0)
  //       [1/(cos(pi/n) - cos((phi - phi')/n)) -+ 1/(cos(pi/n) - cos((phi + phi')/n))].
  const double n = 1.5;
  const Complex e4 = std::exp(Complex(0.0, -kPi / 4));
  auto gtd = [&](double phi, double phip, double b0, double sign) {
    const double c = std::cos(kPi / n);
    return e4 * std::sin(kPi / n) / (n * std::sqrt(2 * kPi * kK) * std::sin(b0)) *
           (1.0 / (c - std::cos((phi - phip) / n)) + sign / (c - std::cos((phi + phip) / n)));
  };
  const double l = 1e5;  // kL ~ 6e7: F = 1 within 1e-8 at these angles
  for (const double phip : {0.2 * kPi, 0.4 * kPi})
    for (const double phi : {0.1 * kPi, 0.5 * kPi, 1.0 * kPi, 1.45 * kPi})
      for (const double b0 : {0.5 * kPi, 0.3 * kPi}) {
        const UtdCoefficients d = utd_coefficients(perfect(n), phi, phip, b0, l, kK);
        const Complex soft = gtd(phi, phip, b0, -1.0), hard = gtd(phi, phip, b0, +1.0);
        EXPECT_LT(std::abs(d.soft - soft) / std::abs(soft), 1e-4) << phi << " " << phip;
        EXPECT_LT(std::abs(d.hard - hard) / std::abs(hard), 1e-4) << phi << " " << phip;
      }
}

// 2D scene (beta0 = 90 deg) around a right-angle wedge: point source at phi' = 45 deg, 3 m from
// the edge; observer 2 m from the edge at angle phi. Total field = geometrical optics (incident
// where phi < pi + phi', reflected by face 0 where phi < pi - phi') + the UTD diffracted field.
struct Scene2d {
  WedgeFrame frame;
  UtdWedge wedge;
  double phip = 0.25 * kPi, sp = 3.0, s = 2.0;
  Vec3 src() const { return sp * Vec3(std::cos(phip), std::sin(phip), 0); }
  Vec3 obs(double phi) const { return s * Vec3(std::cos(phi), std::sin(phi), 0); }
  Complex spherical(double r) const { return std::exp(Complex(0.0, -kK * r)) / r; }
  // Reflection coefficient of face 0 (the plane y = 0) for the ray image -> observer.
  Complex face0_r(double phi, bool soft) const {
    const Vec3 im(src().x(), -src().y(), 0);
    const Vec3 k = (obs(phi) - im).normalized();
    const double theta = std::acos(std::abs(k.y()));
    if (wedge.face0.perfect) return soft ? -1.0 : 1.0;
    return soft ? fresnel_te(wedge.face0.eta, theta) : fresnel_tm(wedge.face0.eta, theta);
  }
  Complex go(double phi, bool soft) const {
    Complex u = 0.0;
    if (phi < kPi + phip) u += spherical((obs(phi) - src()).norm());
    if (phi < kPi - phip)
      u += face0_r(phi, soft) * spherical((obs(phi) - Vec3(src().x(), -src().y(), 0)).norm());
    return u;
  }
  Complex diffracted(double phi, bool soft) const {
    if (soft) {  // the whole vector chain: E along the edge
      Vec3c out;
      EXPECT_TRUE(utd_edge_field(frame, wedge, src(), Vec3::Zero(), obs(phi), Vec3c(0, 0, 1), kK, out));
      return out.z() * spherical(s + sp);
    }
    const UtdCoefficients d = utd_coefficients(wedge, phi, phip, 0.5 * kPi, s * sp / (s + sp), kK);
    return d.hard * spherical(sp) * std::sqrt(sp / (s * (s + sp))) * std::exp(Complex(0.0, -kK * s));
  }
  double total_db(double phi, bool soft) const {
    return 20.0 * std::log10(std::abs(go(phi, soft) + diffracted(phi, soft)));
  }
  double go_db(double phi, bool soft) const { return 20.0 * std::log10(std::abs(go(phi, soft)) + 1e-30); }
};

TEST(Utd, TotalFieldContinuousAcrossShadowAndReflectionBoundaries) {
  Scene2d sc;
  sc.frame.edge = Vec3(0, 0, 1);
  sc.frame.face0_dir = Vec3(1, 0, 0);
  sc.frame.normal0 = Vec3(0, 1, 0);
  sc.frame.n = 1.5;  // material in x > 0, y < 0
  for (const bool lossy : {false, true}) {
    sc.wedge.n = 1.5;
    sc.wedge.face0.perfect = sc.wedge.facen.perfect = !lossy;
    sc.wedge.face0.eta = sc.wedge.facen.eta = relative_permittivity(Material::kPlasterboard, kF);
    for (const bool soft : {true, false}) {
      const std::string what = std::string(lossy ? "plasterboard" : "perfect") + (soft ? " soft" : " hard");
      const double eps = 1e-7;
      for (const double boundary : {kPi + sc.phip, kPi - sc.phip}) {
        const double lit = sc.total_db(boundary - eps, soft), dark = sc.total_db(boundary + eps, soft);
        EXPECT_LT(std::abs(lit - dark), 1.0) << what << " at " << boundary;
        // As complex fields: the total is continuous to 1e-3 of its size, while geometrical
        // optics alone jumps by a whole incident or reflected field there.
        const auto total = [&](double phi) { return sc.go(phi, soft) + sc.diffracted(phi, soft); };
        const double size = std::abs(total(boundary));
        EXPECT_LT(std::abs(total(boundary - eps) - total(boundary + eps)), 1e-3 * size) << what;
        EXPECT_GT(std::abs(sc.go(boundary - eps, soft) - sc.go(boundary + eps, soft)), 0.05 * size) << what;
      }
      // Deep in the shadow the diffracted field decays; on the lit side it stays below GO.
      EXPECT_LT(sc.total_db(1.45 * kPi, soft), sc.total_db(1.25 * kPi + 0.05, soft));
    }
  }
}

TEST(Utd, NoRayInsideTheWedgeOrAlongTheEdge) {
  Scene2d sc;
  sc.frame.edge = Vec3(0, 0, 1);
  sc.frame.face0_dir = Vec3(1, 0, 0);
  sc.frame.normal0 = Vec3(0, 1, 0);
  sc.frame.n = sc.wedge.n = 1.5;
  sc.wedge.face0.eta = sc.wedge.facen.eta = relative_permittivity(Material::kPlasterboard, kF);
  sc.sp = sc.s = 3.0;
  Vec3c out;
  EXPECT_TRUE(
      utd_edge_field(sc.frame, sc.wedge, sc.src(), Vec3::Zero(), sc.obs(1.4 * kPi), Vec3c(0, 0, 1), kK, out));
  // Inside the wedge: no diffracted ray.
  EXPECT_FALSE(
      utd_edge_field(sc.frame, sc.wedge, sc.src(), Vec3::Zero(), Vec3(1, -1, 0), Vec3c(0, 0, 1), kK, out));
  // Along the edge (caustic of the Keller cone): none either.
  EXPECT_FALSE(utd_edge_field(sc.frame, sc.wedge, Vec3(0, 0, -2), Vec3::Zero(), Vec3(0, 0, 3), Vec3c(1, 0, 0),
                              kK, out));
}

TEST(Utd, CoefficientBoundHoldsEverywhere) {
  // The bound is >= |D_s|, |D_h| for perfect and lossy faces at any angles, near boundaries too.
  UtdWedge lossy;
  lossy.n = 1.5;
  lossy.face0.eta = lossy.facen.eta = relative_permittivity(Material::kPlasterboard, kF);
  for (const UtdWedge& w : {perfect(1.5), perfect(2.0), lossy})
    for (int i = 0; i <= 60; ++i)
      for (int j = 0; j <= 60; ++j)
        for (const double l : {0.01, 1.0, 30.0}) {
          const double phi = w.n * kPi * i / 60.0, phip = w.n * kPi * j / 60.0;
          const UtdCoefficients d = utd_coefficients(w, phi, phip, 0.4 * kPi, l, kK);
          const double b = utd_coefficient_bound(w.n, phi, phip, 0.4 * kPi, l, kK);
          EXPECT_LE(std::max(std::abs(d.soft), std::abs(d.hard)), b * (1.0 + 1e-9)) << phi << " " << phip;
        }
}

TEST(Utd, CoarseBoundIsAtLeastTheBound) {
  // The coarse bound (polynomial cotangent and sine bounds) decides rejections before the exact
  // bound: it must never be below it, near shadow and reflection boundaries included (the
  // cotangents' poles: angles on a fine grid plus offsets of 1e-12 .. 1e-2 around each
  // boundary). Also tight enough to reject: away from the boundaries each term within 2 % or
  // 0.03 (the cotangent bound's value at pi/2, where cot is 0) of its own.
  int far_from_boundary = 0, tight = 0;
  for (const double n : {1.0, 1.25, 1.5, 1.75, 2.0}) {
    std::vector<double> angles;
    for (int i = 0; i <= 90; ++i) angles.push_back(n * kPi * i / 90.0);
    for (const double b : {kPi, 2.0 * kPi * n - kPi, kPi - 0.0, n * kPi - kPi})
      for (const double d : {1e-12, 1e-9, 1e-6, 1e-3, 1e-2})
        for (const double sg : {-1.0, 1.0}) angles.push_back(std::clamp(b + sg * d, 0.0, n * kPi));
    for (const double phi : angles)
      for (int j = 0; j <= 45; ++j)
        for (const double l : {1e-4, 0.01, 1.0, 30.0})
          for (const double beta0 : {0.05, 0.4 * kPi, 0.5 * kPi}) {
            const double phip = n * kPi * j / 45.0;
            const double exact = utd_coefficient_bound(n, phi, phip, beta0, l, kK);
            const double coarse = utd_coefficient_coarse_bound(n, phi, phip, std::sin(beta0), l, kK);
            ASSERT_GE(coarse, exact) << n << " " << phi << " " << phip << " " << l << " " << beta0;
            // Away from every boundary (|cot| < 1 for all four terms, large kL): nearly equal.
            const double scale = 1.0 / (2.0 * n * std::sqrt(2.0 * kPi * kK) * std::sin(beta0));
            if (exact < 2.0 * scale && l >= 1.0) {
              ++far_from_boundary;
              if (coarse <= 1.02 * exact + 4 * 0.03 * scale) ++tight;
            }
          }
  }
  ASSERT_GT(far_from_boundary, 1000);
  EXPECT_EQ(tight, far_from_boundary);
}

}  // namespace
}  // namespace wdt
