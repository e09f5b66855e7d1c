#include "wdt/rf/materials.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <utility>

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
    // Assemblies are stacks of the solids above and air (material_assembly()); these are the
    // parameters of their main layer, used by nothing in the tracer.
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

TeTm fresnel_coefficients(Complex eta, double theta) {
  const double c = std::cos(theta);
  const Complex r = root_term(eta, theta);
  return TeTm{(c - r) / (c + r), (eta * c - r) / (eta * c + r)};
}

TeTm slab_transmission_coefficients(Complex eta, double theta, double thickness_m, double frequency_hz) {
  // The expressions of fresnel_te/tm and slab_transmission, evaluated once for both.
  const double c = std::cos(theta);
  const Complex root = root_term(eta, theta);
  const Complex r_te = (c - root) / (c + root), r_tm = (eta * c - root) / (eta * c + root);
  const double k0 = 2.0 * kPi * frequency_hz / 299792458.0;
  const Complex q = (k0 * thickness_m) * root;
  const Complex e2 = std::exp(Complex(0.0, -2.0) * q);
  const Complex phase = std::exp(Complex(0.0, -1.0) * (q - k0 * thickness_m * std::cos(theta)));
  auto slab = [&](Complex r) { return (1.0 - r * r) * phase / (1.0 - r * r * e2); };
  return TeTm{slab(r_te), slab(r_tm)};
}

double magnitude_db(Complex c) { return 20.0 * std::log10(std::abs(c)); }

namespace {
/// |c| < limit without a hypot in the common case: |c| >= max(|re|, |im|), so only a value
/// with both parts below the limit needs the exact modulus (same answer as std::abs(c) < limit).
bool modulus_below(Complex c, double limit) {
  return std::abs(c.real()) < limit && std::abs(c.imag()) < limit && std::abs(c) < limit;
}

/// Reflection and transmission of a stack for one polarisation, given each medium's transverse
/// index w (w[0] and w[n+1] the air half-spaces) and each layer's round-trip and one-way phase
/// factors e2[i] = e^{-j2 delta_i}, e1[i] = e^{-j delta_i}, delta_i = k0 d_i sqrt(eta_i - sin^2 t)
/// (index 0 unused; shared by both polarisations, so computed once per call). Without
/// kTransmission only the reflection is computed (e1 unused, t returned as 0); without
/// kReflection the recursion stops short of its last step Gamma_1 = R, which the transmission
/// does not use (the first value returned is then not R).
template <bool kReflection, bool kTransmission>
std::pair<Complex, Complex> stack_one_polarisation(std::span<const Complex> w,
                                                   std::span<const Complex> e2,
                                                   std::span<const Complex> e1) {
  const std::size_t n = w.size() - 2;  // layers
  auto rho = [&](std::size_t i) { return (w[i - 1] - w[i]) / (w[i - 1] + w[i]); };
  // Backward recursion of the reflection coefficient seen just before interface i.
  Complex gamma = rho(n + 1);
  Complex t = 1.0 + gamma;
  for (std::size_t i = n; i >= 1; --i) {
    const Complex r = rho(i);
    const Complex gz = gamma * e2[i];
    const Complex den = 1.0 + r * gz;
    if (modulus_below(den, 1e-300)) return {gamma, 0.0};  // lossless resonance at grazing incidence
    // Forward amplitude into layer i over the one arriving at interface i, times the crossing.
    if constexpr (kTransmission) t *= (1.0 + r) * e1[i] / den;
    if (kReflection || i > 1) gamma = (r + gz) / den;
  }
  return {gamma, kTransmission ? t : Complex(0.0)};
}

/// The stack recursion of both polarisations; kReflection, kTransmission as
/// stack_one_polarisation.
template <bool kReflection, bool kTransmission>
StackCoefficients stack_recursion(std::span<const Layer> layers, double theta, double frequency_hz) {
  const double k0 = 2.0 * kPi * frequency_hz / 299792458.0;
  const double cos_t = std::cos(theta);
  const double sin_t = std::sin(theta);
  const std::size_t n = layers.size();
  // Media 0 .. n+1: air, the layers, air. Transverse indices: E_t continuity (TE) uses
  // w = sqrt(eta - sin^2 t); H_t continuity (TM) uses w = sqrt(eta - sin^2 t) / eta, which makes
  // the interface coefficient equal fresnel_tm's (the reflected TM basis s x k_reflected).
  // The tracer calls this per ray hit: no heap for the stacks it uses.
  constexpr std::size_t kInline = 8;
  std::array<Complex, 4 * (kInline + 2)> inline_buf;
  std::vector<Complex> heap_buf;
  Complex* buf = inline_buf.data();
  if (n > kInline) {
    heap_buf.resize(4 * (n + 2));
    buf = heap_buf.data();
  }
  const std::span<Complex> w_te(buf, n + 2), w_tm(buf + n + 2, n + 2), e2(buf + 2 * (n + 2), n + 1),
      e1(buf + 3 * (n + 2), n + 1);
  std::fill(w_te.begin(), w_te.end(), Complex(cos_t, 0.0));
  std::fill(w_tm.begin(), w_tm.end(), Complex(cos_t, 0.0));
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    total += layers[i].thickness_m;
    if (layers[i].eta == Complex(1.0, 0.0)) {
      // An air gap: the same bits as the general branch below without its complex library
      // calls (tested bit for bit): 1 - sin^2 t >= 0 has the real root sqrt(1 - sin^2 t) + 0j,
      // dividing by 1 + 0j returns it, and exp(+0 + jb) is cos b + j sin b (the arguments as the
      // complex products give them, 0 + (-2 delta), signed zeros included).
      const double root = std::sqrt(1.0 - sin_t * sin_t);
      w_te[i + 1] = w_tm[i + 1] = Complex(root, 0.0);
      const double delta = (k0 * layers[i].thickness_m) * root;
      const double b2 = 0.0 + (-2.0 * delta);
      e2[i + 1] = Complex(std::cos(b2), std::sin(b2));
      if constexpr (kTransmission) {
        const double b1 = 0.0 + (-1.0 * delta);
        e1[i + 1] = Complex(std::cos(b1), std::sin(b1));
      }
      continue;
    }
    const Complex xi = std::sqrt(layers[i].eta - sin_t * sin_t);  // root_term(eta, theta)
    w_te[i + 1] = xi;
    w_tm[i + 1] = xi / layers[i].eta;
    const Complex delta = (k0 * layers[i].thickness_m) * xi;
    e2[i + 1] = std::exp(Complex(0.0, -2.0) * delta);
    if constexpr (kTransmission) e1[i + 1] = std::exp(Complex(0.0, -1.0) * delta);
  }
  const auto [r_te, t_te] = stack_one_polarisation<kReflection, kTransmission>(w_te, e2, e1);
  const auto [r_tm, t_tm] = stack_one_polarisation<kReflection, kTransmission>(w_tm, e2, e1);
  if constexpr (!kTransmission) return StackCoefficients{TeTm{r_te, r_tm}, TeTm{}};
  // Refer the phase to the straight free-space crossing of the stack, as slab_transmission():
  // exp(+0 + jb) is cos b + j sin b bit for bit (as the air gaps above), without cexp's call.
  const double b_free = k0 * total * cos_t;
  const Complex free(std::cos(b_free), std::sin(b_free));
  const TeTm t{t_te * free, t_tm * free};
  if constexpr (!kReflection) return StackCoefficients{TeTm{}, t};
  return StackCoefficients{TeTm{r_te, r_tm}, t};
}
}  // namespace

StackCoefficients stack_coefficients(std::span<const Layer> layers, double theta, double frequency_hz) {
  return stack_recursion<true, true>(layers, theta, frequency_hz);
}

TeTm stack_reflection(std::span<const Layer> layers, double theta, double frequency_hz) {
  return stack_recursion<true, false>(layers, theta, frequency_hz).r;
}

TeTm stack_transmission(std::span<const Layer> layers, double theta, double frequency_hz) {
  return stack_recursion<false, true>(layers, theta, frequency_hz).t;
}

double Assembly::thickness_m() const {
  if (kind == AssemblyKind::kSolid) return 0.0;
  double d = 0.0;
  for (const Layer& l : layers) d += l.thickness_m;
  return d;
}

Assembly material_assembly(Material m, double frequency_hz) {
  const auto layer = [&](Material solid, double mm) {
    return Layer{relative_permittivity(solid, frequency_hz), mm * 1e-3};
  };
  const auto air = [](double mm) { return Layer{Complex(1.0, 0.0), mm * 1e-3}; };
  switch (m) {
    // Gypsum boards 12.5 mm on 75 mm studs: common drywall partition practice.
    case Material::kDrywallPartition:
      return {AssemblyKind::kPanel,
              {layer(Material::kPlasterboard, 12.5), air(75.0), layer(Material::kPlasterboard, 12.5)}};
    // Glazing: panes 4-12 mm, insulating-glass cavities 12-16 mm.
    case Material::kSingleGlazing: return {AssemblyKind::kPanel, {layer(Material::kGlass, 10.0)}};
    case Material::kDoubleGlazing:
      return {AssemblyKind::kPanel, {layer(Material::kGlass, 6.0), air(12.0), layer(Material::kGlass, 6.0)}};
    case Material::kWoodDoor: return {AssemblyKind::kPanel, {layer(Material::kWood, 40.0)}};
    case Material::kWoodShell: return {AssemblyKind::kShell, {layer(Material::kWood, 18.0)}};
    default: break;
  }
  assert(is_solid(m));
  return {AssemblyKind::kSolid, {Layer{relative_permittivity(m, frequency_hz), 0.0}}};
}

std::vector<Assembly> assembly_table(double frequency_hz) {
  std::vector<Assembly> out;
  for (int m = 0; m < kMaterialCount; ++m)
    out.push_back(material_assembly(static_cast<Material>(m), frequency_hz));
  return out;
}

Vec3 vertical_polarisation(const Vec3& k) {
  Vec3 e = Vec3::UnitZ() - k.z() * k;
  if (e.squaredNorm() < 1e-20) e = Vec3::UnitX() - k.x() * k;
  return e.normalized();
}

double incidence_angle(const Vec3& k, const Vec3& n) { return std::acos(std::min(1.0, std::abs(k.dot(n)))); }

namespace {
/// TE basis vector s = (k x n) / |k x n|; at normal incidence any unit vector normal to k (both
/// polarisations then see the same power).
Vec3 te_direction(const Vec3& k, const Vec3& n) {
  const Vec3 s = k.cross(n);
  return s.squaredNorm() < 1e-24 ? k.unitOrthogonal() : Vec3(s.normalized());
}
/// Plain projection of a complex field on a real unit vector (Eigen's dot conjugates its first
/// argument, so conj(dot) recovers it).
Complex project(const Vec3c& e, const Vec3& v) { return std::conj(e.dot(v.cast<Complex>())); }
}  // namespace

Vec3c reflect_field(const Vec3c& e_in, const Vec3& k_in, const Vec3& n, const TeTm& r) {
  const Vec3 s = te_direction(k_in, n);
  const Vec3 k_out = k_in - 2.0 * k_in.dot(n) * n;
  const Vec3 p_in = s.cross(k_in);
  const Vec3 p_out = s.cross(k_out);
  return (project(e_in, s) * r.te) * s.cast<Complex>() + (project(e_in, p_in) * r.tm) * p_out.cast<Complex>();
}

Vec3c reflect_field(const Vec3c& e_in, const Vec3& k_in, const Vec3& n, Complex eta) {
  return reflect_field(e_in, k_in, n, fresnel_coefficients(eta, incidence_angle(k_in, n)));
}

Vec3c transmit_field(const Vec3c& e_in, const Vec3& k, const Vec3& n, const TeTm& t) {
  const Vec3 s = te_direction(k, n);
  const Vec3 p = s.cross(k);  // the same on both sides: the direction is unchanged
  return (project(e_in, s) * t.te) * s.cast<Complex>() + (project(e_in, p) * t.tm) * p.cast<Complex>();
}

Vec3c transmit_field(const Vec3c& e_in, const Vec3& k, const Vec3& n, Complex eta,
                     double thickness_m, double frequency_hz) {
  return transmit_field(
      e_in, k, n, slab_transmission_coefficients(eta, incidence_angle(k, n), thickness_m, frequency_hz));
}

double vertical_reflection_loss_db(const Vec3& k_in, const Vec3& n, Complex eta) {
  const Vec3c e = vertical_polarisation(k_in).cast<Complex>();
  const Vec3c out = reflect_field(e, k_in, n, eta);
  return -10.0 * std::log10(out.squaredNorm() / e.squaredNorm());
}

}  // namespace wdt
