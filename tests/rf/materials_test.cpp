// Closed-form checks of the material and link-budget formulas (docs/physics.md).
#include <gtest/gtest.h>

#include <cmath>

#include "wdt/rf/materials.hpp"
#include "wdt/rf/radio.hpp"

namespace wdt {
namespace {

constexpr double kF = 28e9;

TEST(Radio, NoiseFloorIsMinus81) {
  RadioConfig r;
  EXPECT_NEAR(r.noise_dbm(), -174.0 + 10.0 * std::log10(400e6) + 7.0, 1e-12);
  EXPECT_NEAR(r.noise_dbm(), -81.0, 0.05);
}

TEST(Radio, FreeSpaceAnchors) {
  EXPECT_NEAR(free_space_loss_db(1.0, kF), 61.4, 0.05);
  EXPECT_NEAR(free_space_loss_db(10.0, kF), 81.4, 0.05);
}

TEST(Radio, SnrFollowsFriis) {
  RadioConfig r;
  const double lambda = kSpeedOfLight / kF;
  for (const double d : {0.5, 1.0, 3.7, 10.0, 42.0}) {
    // Friis: Pr = Pt G (lambda / 4 pi d)^2, in mW.
    const double pt_mw = std::pow(10.0, 23.0 / 10.0);
    const double g = std::pow(10.0, 20.0 / 10.0);
    const double pr_mw = pt_mw * g * std::pow(lambda / (4.0 * std::numbers::pi * d), 2.0);
    const double noise_mw = std::pow(10.0, r.noise_dbm() / 10.0);
    EXPECT_NEAR(path_snr_db(r, d, 0.0), 10.0 * std::log10(pr_mw / noise_mw), 1e-9) << d;
    EXPECT_NEAR(path_snr_db(r, d, 7.5), path_snr_db(r, d, 0.0) - 7.5, 1e-12);
  }
  // 20 dB per decade, and the 1 m value: 23 + 20 - 61.4 + 81.0.
  EXPECT_NEAR(path_snr_db(r, 1.0, 0) - path_snr_db(r, 10.0, 0), 20.0, 1e-9);
  EXPECT_NEAR(path_snr_db(r, 1.0, 0), 62.6, 0.1);
}

TEST(Materials, P2040Permittivity) {
  // Concrete at 28 GHz: eps' = 5.24, sigma = 0.0462 * 28^0.7822.
  const Complex eta = relative_permittivity(Material::kConcrete, kF);
  EXPECT_NEAR(eta.real(), 5.24, 1e-12);
  EXPECT_NEAR(eta.imag(), -17.98 * 0.0462 * std::pow(28.0, 0.7822) / 28.0, 1e-12);
  // Metal: huge loss term.
  EXPECT_LT(relative_permittivity(Material::kMetal, kF).imag(), -1e6);
}

TEST(Materials, FresnelCheckValues) {
  const Complex concrete = relative_permittivity(Material::kConcrete, kF);
  const Complex plaster = relative_permittivity(Material::kPlasterboard, kF);
  EXPECT_NEAR(magnitude_db(fresnel_te(concrete, 0.0)), -8.1, 0.05);
  EXPECT_NEAR(magnitude_db(fresnel_te(plaster, 0.0)), -12.2, 0.05);
  // TE and TM coincide in magnitude at normal incidence (opposite sign in this convention).
  EXPECT_NEAR(std::abs(fresnel_tm(concrete, 0.0) + fresnel_te(concrete, 0.0)), 0.0, 1e-12);
  const double t45 = std::numbers::pi / 4.0;
  EXPECT_NEAR(magnitude_db(fresnel_te(concrete, t45)), -5.8, 0.05);
  EXPECT_NEAR(magnitude_db(fresnel_tm(concrete, t45)), -11.7, 0.05);
  // Grazing incidence reflects totally; metal reflects totally at any angle.
  EXPECT_NEAR(std::abs(fresnel_te(concrete, std::numbers::pi / 2.0)), 1.0, 1e-9);
  EXPECT_NEAR(std::abs(fresnel_te(relative_permittivity(Material::kMetal, kF), 0.3)), 1.0, 1e-3);
}

TEST(Materials, FresnelLossless) {
  // eta = 4 at normal incidence: r = (1 - 2) / (1 + 2) = -1/3.
  const Complex r = fresnel_te(Complex(4.0, 0.0), 0.0);
  EXPECT_NEAR(r.real(), -1.0 / 3.0, 1e-15);
  EXPECT_NEAR(r.imag(), 0.0, 1e-15);
  // Brewster angle: r_TM = 0 at tan t = sqrt(eps).
  EXPECT_NEAR(std::abs(fresnel_tm(Complex(4.0, 0.0), std::atan(2.0))), 0.0, 1e-12);
}

TEST(Materials, SlabReflection) {
  const Complex eta(4.0, 0.0);
  const double lambda = kSpeedOfLight / kF;
  const Complex r = fresnel_te(eta, 0.0);
  // Half-wave slab inside the material (d = lambda / (2 sqrt(eps))): q = pi, e^{-j2q} = 1 -> R = 0.
  EXPECT_NEAR(std::abs(slab_reflection(r, eta, 0.0, lambda / 4.0, kF)), 0.0, 1e-12);
  // Quarter-wave: e^{-j2q} = -1 -> R = 2r / (1 + r^2).
  const Complex quarter = slab_reflection(r, eta, 0.0, lambda / 8.0, kF);
  EXPECT_NEAR(std::abs(quarter - 2.0 * r / (1.0 + r * r)), 0.0, 1e-12);
  // A very thick lossy slab tends to the half-space.
  const Complex c = relative_permittivity(Material::kConcrete, kF);
  const Complex rc = fresnel_te(c, 0.4);
  EXPECT_NEAR(std::abs(slab_reflection(rc, c, 0.4, 2.0, kF) - rc), 0.0, 1e-6);
}

TEST(Materials, SlabTransmissionLosslessHalfWave) {
  const double lambda = kSpeedOfLight / kF;
  const Complex eta(4.0, 0.0);
  // Normal incidence, d = lambda / (2 sqrt(eps)): q = pi, the slab is transparent.
  const double d0 = lambda / 4.0;
  EXPECT_NEAR(std::abs(slab_transmission(fresnel_te(eta, 0.0), eta, 0.0, d0, kF)), 1.0, 1e-12);
  // Oblique (40 deg): half wave along the normal inside, d = lambda / (2 sqrt(eta - sin^2)).
  const double t = 40.0 * kPi / 180.0;
  const double d1 = lambda / (2.0 * std::sqrt(4.0 - std::sin(t) * std::sin(t)));
  EXPECT_NEAR(std::abs(slab_transmission(fresnel_te(eta, t), eta, t, d1, kF)), 1.0, 1e-12);
  EXPECT_NEAR(std::abs(slab_transmission(fresnel_tm(eta, t), eta, t, d1, kF)), 1.0, 1e-12);
  // Quarter wave: |T|^2 = 1 - |R|^2 with R = 2r / (1 + r^2) (closed form, normal incidence).
  const Complex r = fresnel_te(eta, 0.0);  // -1/3
  const double rq = std::norm(2.0 * r / (1.0 + r * r));
  EXPECT_NEAR(std::norm(slab_transmission(r, eta, 0.0, d0 / 2.0, kF)), 1.0 - rq, 1e-12);
}

TEST(Materials, SlabTransmissionConservesPowerWhenLossless) {
  const Complex eta(2.73, 0.0);
  for (const double t : {0.0, 0.3, 0.9, 1.3}) {
    for (const double d : {0.013, 0.1, 0.237}) {
      for (const bool te : {true, false}) {
        const Complex r = te ? fresnel_te(eta, t) : fresnel_tm(eta, t);
        const double sum = std::norm(slab_reflection(r, eta, t, d, kF)) +
                           std::norm(slab_transmission(r, eta, t, d, kF));
        EXPECT_NEAR(sum, 1.0, 1e-12) << "t " << t << " d " << d << " te " << te;
      }
    }
  }
}

TEST(Materials, SlabTransmissionThickLossyLimit) {
  // Thick lossy slab: the internal bounces die out, |T|^2 -> (1 - |r|^2)^2 e^{-2 alpha d / cos t'}
  // (alpha = k0 |Im sqrt(eta)| the field attenuation, t' the refraction angle; low-loss form).
  const Complex eta = relative_permittivity(Material::kPlasterboard, kF);
  const double k0 = 2.0 * kPi * kF / kSpeedOfLight;
  const double d = 0.3;
  for (const double t : {0.0, 0.5}) {
    const Complex r = fresnel_te(eta, t);
    const double alpha = k0 * std::abs(std::sqrt(eta).imag());
    const double sin_tp = std::sin(t) / std::sqrt(eta.real());
    const double cos_tp = std::sqrt(1.0 - sin_tp * sin_tp);
    const double expected = std::pow(1.0 - std::norm(r), 2.0) * std::exp(-2.0 * alpha * d / cos_tp);
    const double got = std::norm(slab_transmission(r, eta, t, d, kF));
    EXPECT_GT(-10.0 * std::log10(got), 30.0);  // about 60 dB/m in plasterboard at 28 GHz
    EXPECT_NEAR(10.0 * std::log10(got / expected), 0.0, 0.1) << "t " << t;
  }
}

TEST(Materials, TransmitFieldSplitsTeTm) {
  const Complex eta = relative_permittivity(Material::kGlass, kF);
  const double d = 0.01;
  // Horizontal incidence on a vertical wall: the vertical field is pure TE.
  const Vec3 n(1, 0, 0);
  const Vec3 k = Vec3(1, 0.5, 0).normalized();
  const double t = std::acos(k.dot(n));
  const Vec3c e = vertical_polarisation(k).cast<Complex>();
  const Vec3c out = transmit_field(e, k, n, eta, d, kF);
  EXPECT_NEAR(out.squaredNorm(), std::norm(slab_transmission(fresnel_te(eta, t), eta, t, d, kF)), 1e-12);
  // Field stays transverse to k.
  EXPECT_NEAR(std::abs(out.dot(k.cast<Complex>())), 0.0, 1e-12);
  // A tilted ray: power splits by (E.s)^2 into TE and the rest into TM.
  const Vec3 k2 = Vec3(1, 0.4, -0.3).normalized();
  const double t2 = std::acos(k2.dot(n));
  const Vec3 e2 = vertical_polarisation(k2);
  const double fs = std::pow(e2.dot(k2.cross(n).normalized()), 2.0);
  const double expect = fs * std::norm(slab_transmission(fresnel_te(eta, t2), eta, t2, d, kF)) +
                        (1.0 - fs) * std::norm(slab_transmission(fresnel_tm(eta, t2), eta, t2, d, kF));
  EXPECT_GT(fs, 0.5);
  EXPECT_LT(fs, 0.999);
  EXPECT_NEAR(transmit_field(e2.cast<Complex>(), k2, -n, eta, d, kF).squaredNorm(), expect, 1e-12);
}

TEST(Materials, VerticalPolarisationMapsToTeOnWallsAndTmOnFloor) {
  const Complex c = relative_permittivity(Material::kConcrete, kF);
  const double t = 0.7;
  // Horizontal ray hitting the wall x = const (normal -x): E vertical is perpendicular to the
  // (horizontal) plane of incidence -> TE.
  const Vec3 k_wall(std::cos(t), std::sin(t), 0.0);
  EXPECT_NEAR(vertical_reflection_loss_db(k_wall, Vec3(-1, 0, 0), c),
              -20.0 * std::log10(std::abs(fresnel_te(c, t))), 1e-9);
  // Ray hitting the floor at incidence t: the plane of incidence is vertical and holds E -> TM.
  const Vec3 k_floor(std::sin(t), 0.0, -std::cos(t));
  EXPECT_NEAR(vertical_reflection_loss_db(k_floor, Vec3(0, 0, 1), c),
              -20.0 * std::log10(std::abs(fresnel_tm(c, t))), 1e-9);
  // Oblique wall hit with a downward component: a power mix of TE and TM, strictly between.
  const Vec3 k_mix = Vec3(std::cos(t), std::sin(t), -0.5).normalized();
  const Vec3 n(-1, 0, 0);
  const double th = std::acos(std::abs(k_mix.dot(n)));
  const Vec3 e = vertical_polarisation(k_mix);
  const Vec3 s = k_mix.cross(n).normalized();
  const double fs = std::pow(e.dot(s), 2.0);
  const double expect = -10.0 * std::log10(fs * std::norm(fresnel_te(c, th)) +
                                           (1.0 - fs) * std::norm(fresnel_tm(c, th)));
  EXPECT_NEAR(vertical_reflection_loss_db(k_mix, n, c), expect, 1e-9);
  EXPECT_GT(fs, 0.5);
  EXPECT_LT(fs, 1.0);
}

TEST(Diffraction, KnifeEdge) {
  EXPECT_NEAR(knife_edge_loss_db(0.0), 6.9 + 20.0 * std::log10(std::sqrt(1.01) - 0.1), 1e-12);
  EXPECT_NEAR(knife_edge_loss_db(0.0), 6.0, 0.1);
  EXPECT_EQ(knife_edge_loss_db(-0.8), 0.0);
  // nu = 1: 6.9 + 20 log10(sqrt(0.81 + 1) + 0.9) = 6.9 + 20 log10(2.2454) = 13.93 dB.
  EXPECT_NEAR(knife_edge_loss_db(1.0), 13.926, 0.001);
  // nu = 10: sqrt(9.9^2 + 1) + 9.9 = 19.8504; close to P.526's asymptote 13 + 20 log10(nu).
  EXPECT_NEAR(knife_edge_loss_db(10.0), 6.9 + 20.0 * std::log10(19.8504), 0.001);
  EXPECT_NEAR(knife_edge_loss_db(10.0), 13.0 + 20.0, 0.2);
  // nu from geometry: h = 1 m, d1 = d2 = 10 m, lambda = 0.01 m -> sqrt(2 * 20 / (0.01 * 100)) = sqrt(40).
  EXPECT_NEAR(fresnel_kirchhoff_nu(1.0, 10.0, 10.0, 0.01), std::sqrt(40.0), 1e-12);
}

}  // namespace
}  // namespace wdt
