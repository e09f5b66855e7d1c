#include "wdt/rf/materials.hpp"

#include <cassert>
#include <cmath>

namespace wdt {

P2040Params p2040_params(Material m) {
  switch (m) {
    case Material::kConcrete: return {5.24, 0.0, 0.0462, 0.7822};
    case Material::kBrick: return {3.91, 0.0, 0.0238, 0.16};
    case Material::kPlasterboard: return {2.73, 0.0, 0.0085, 0.9395};
    case Material::kWood: return {1.99, 0.0, 0.0047, 1.0718};
    case Material::kGlass: return {6.31, 0.0, 0.0036, 1.3394};
    case Material::kCeilingBoard: return {1.48, 0.0, 0.0011, 1.075};
    case Material::kMetal: return {1.0, 0.0, 1e7, 0.0};
    // Assemblies: the parameters of their main layer (the stack model is in material_assembly()).
    case Material::kDrywallPartition: return p2040_params(Material::kPlasterboard);
    case Material::kSingleGlazing:
    case Material::kDoubleGlazing: return p2040_params(Material::kGlass);
    case Material::kWoodDoor:
    case Material::kWoodShell: return p2040_params(Material::kWood);
  }
  assert(false && "unknown material");
  return {};
}

Complex relative_permittivity(Material m, double frequency_hz) {
  const P2040Params p = p2040_params(m);
  const double f_ghz = frequency_hz * 1e-9;
  const double eps_r = p.a * std::pow(f_ghz, p.b);
  const double sigma = p.c * std::pow(f_ghz, p.d);
  // P.2040 eq. (9b): eta'' = sigma / (2 pi f eps0) = 17.98 sigma / f_GHz.
  return {eps_r, -17.98 * sigma / f_ghz};
}

namespace {
Complex root_term(Complex eta, double theta) {
  const double s = std::sin(theta);
  // Principal root: Re >= 0, and Im <= 0 for lossy media (eta'' < 0), i.e. a decaying wave.
  return std::sqrt(eta - s * s);
}
}  // namespace

Complex fresnel_te(Complex eta, double theta) {
  const double c = std::cos(theta);
  const Complex r = root_term(eta, theta);
  return (c - r) / (c + r);
}

Complex fresnel_tm(Complex eta, double theta) {
  const double c = std::cos(theta);
  const Complex r = root_term(eta, theta);
  return (eta * c - r) / (eta * c + r);
}

Complex slab_reflection(Complex r, Complex eta, double theta, double thickness_m,
                        double frequency_hz) {
  const double lambda = 299792458.0 / frequency_hz;
  const Complex q = (2.0 * kPi * thickness_m / lambda) * root_term(eta, theta);
  const Complex e = std::exp(Complex(0.0, -2.0) * q);
  return r * (1.0 - e) / (1.0 - r * r * e);
}

Complex slab_transmission(Complex r, Complex eta, double theta, double thickness_m,
                          double frequency_hz) {
  const double k0 = 2.0 * kPi * frequency_hz / 299792458.0;
  const Complex q = (k0 * thickness_m) * root_term(eta, theta);
  const Complex e2 = std::exp(Complex(0.0, -2.0) * q);
  // Multiple internal bounces summed: t01 t10 e^{-jq} sum (r^2 e^{-j2q})^n with t01 t10 = 1 - r^2;
  // e^{+j k0 d cos t} refers the phase to the straight free-space crossing (power unaffected).
  const Complex phase = std::exp(Complex(0.0, -1.0) * (q - k0 * thickness_m * std::cos(theta)));
  return (1.0 - r * r) * phase / (1.0 - r * r * e2);
}

double magnitude_db(Complex c) { return 20.0 * std::log10(std::abs(c)); }

Vec3 vertical_polarisation(const Vec3& k) {
  Vec3 e = Vec3::UnitZ() - k.z() * k;
  if (e.squaredNorm() < 1e-20) e = Vec3::UnitX() - k.x() * k;
  return e.normalized();
}

Vec3c reflect_field(const Vec3c& e_in, const Vec3& k_in, const Vec3& n, Complex eta) {
  const double cos_t = std::min(1.0, std::abs(k_in.dot(n)));
  const double theta = std::acos(cos_t);
  Vec3 s = k_in.cross(n);
  if (s.squaredNorm() < 1e-24) {
    // Normal incidence: any direction normal to k_in is "perpendicular".
    s = k_in.unitOrthogonal();
  } else {
    s.normalize();
  }
  const Vec3 k_out = k_in - 2.0 * k_in.dot(n) * n;
  const Vec3 p_in = s.cross(k_in);
  const Vec3 p_out = s.cross(k_out);
  const Complex e_s = e_in.dot(s.cast<Complex>());  // Eigen's dot conjugates the first argument
  const Complex e_p = e_in.dot(p_in.cast<Complex>());
  // Real basis vectors, so conj(dot) recovers the plain projection.
  const Complex a_s = std::conj(e_s) * fresnel_te(eta, theta);
  const Complex a_p = std::conj(e_p) * fresnel_tm(eta, theta);
  return a_s * s.cast<Complex>() + a_p * p_out.cast<Complex>();
}

Vec3c transmit_field(const Vec3c& e_in, const Vec3& k, const Vec3& n, Complex eta,
                     double thickness_m, double frequency_hz) {
  const double cos_t = std::min(1.0, std::abs(k.dot(n)));
  const double theta = std::acos(cos_t);
  Vec3 s = k.cross(n);
  if (s.squaredNorm() < 1e-24) s = k.unitOrthogonal();  // normal incidence: T_TE = T_TM
  else s.normalize();
  const Vec3 p = s.cross(k);
  const Complex e_s = std::conj(e_in.dot(s.cast<Complex>()));
  const Complex e_p = std::conj(e_in.dot(p.cast<Complex>()));
  const Complex t_s = slab_transmission(fresnel_te(eta, theta), eta, theta, thickness_m, frequency_hz);
  const Complex t_p = slab_transmission(fresnel_tm(eta, theta), eta, theta, thickness_m, frequency_hz);
  return (e_s * t_s) * s.cast<Complex>() + (e_p * t_p) * p.cast<Complex>();
}

double vertical_reflection_loss_db(const Vec3& k_in, const Vec3& n, Complex eta) {
  const Vec3c e = vertical_polarisation(k_in).cast<Complex>();
  const Vec3c out = reflect_field(e, k_in, n, eta);
  return -10.0 * std::log10(out.squaredNorm() / e.squaredNorm());
}

}  // namespace wdt
