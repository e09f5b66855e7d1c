// Layer stacks (stack_coefficients) against closed forms and measurements, the assembly table,
// and the field helpers that apply given TE/TM coefficients (docs/physics.md, "Layered materials").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "wdt/rf/field_builder.hpp"
#include "wdt/rf/materials.hpp"

namespace wdt {
namespace {

constexpr double kF = 28e9;
const double kLambda = kSpeedOfLight / kF;

Layer layer(Material m, double d) { return Layer{relative_permittivity(m, kF), d}; }
Layer air(double d) { return Layer{Complex(1.0, 0.0), d}; }
double loss_db(Complex t) { return -20.0 * std::log10(std::abs(t)); }

TEST(Stack, OneLayerEqualsSlabFormulas) {
  // The single-layer case of the recursion must be the P.2040 slab formulas (eqs. 37-38),
  // lossy and lossless, both polarisations, normal to near-grazing incidence.
  const std::vector<Complex> etas = {relative_permittivity(Material::kPlasterboard, kF),
                                     relative_permittivity(Material::kGlass, kF),
                                     relative_permittivity(Material::kConcrete, kF), Complex(4.0, 0.0)};
  for (const Complex eta : etas) {
    for (const double t : {0.0, 0.3, 0.8, 1.2, 1.5}) {
      for (const double d : {0.006, 0.0125, 0.1, 0.2}) {
        const Layer one[] = {Layer{eta, d}};
        const StackCoefficients c = stack_coefficients(one, t, kF);
        const Complex rte = fresnel_te(eta, t), rtm = fresnel_tm(eta, t);
        EXPECT_NEAR(std::abs(c.r.te - slab_reflection(rte, eta, t, d, kF)), 0.0, 1e-12) << eta << t << d;
        EXPECT_NEAR(std::abs(c.r.tm - slab_reflection(rtm, eta, t, d, kF)), 0.0, 1e-12) << eta << t << d;
        EXPECT_NEAR(std::abs(c.t.te - slab_transmission(rte, eta, t, d, kF)), 0.0, 1e-12) << eta << t << d;
        EXPECT_NEAR(std::abs(c.t.tm - slab_transmission(rtm, eta, t, d, kF)), 0.0, 1e-12) << eta << t << d;
      }
    }
  }
}

TEST(Stack, AirIsInvisible) {
  // An all-air stack: no interface, R = 0; the free-space phase reference makes T = 1 exactly.
  const Layer only_air[] = {air(0.05), air(0.3), air(0.0125)};
  for (const double t : {0.0, 0.7, 1.4}) {
    const StackCoefficients c = stack_coefficients(only_air, t, kF);
    EXPECT_NEAR(std::abs(c.r.te), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(c.r.tm), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(c.t.te - 1.0), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(c.t.tm - 1.0), 0.0, 1e-12);
  }
  EXPECT_NEAR(std::abs(stack_coefficients({}, 0.4, kF).t.te - 1.0), 0.0, 1e-15);
  // Zero-thickness air between two halves of a pane changes nothing: the halves are one pane.
  const Complex glass = relative_permittivity(Material::kGlass, kF);
  const Layer split[] = {Layer{glass, 0.004}, air(0.0), Layer{glass, 0.002}};
  const Layer whole[] = {Layer{glass, 0.006}};
  for (const double t : {0.0, 0.9}) {
    const StackCoefficients a = stack_coefficients(split, t, kF), b = stack_coefficients(whole, t, kF);
    EXPECT_NEAR(std::abs(a.r.te - b.r.te) + std::abs(a.r.tm - b.r.tm), 0.0, 1e-12);
    EXPECT_NEAR(std::abs(a.t.te - b.t.te) + std::abs(a.t.tm - b.t.tm), 0.0, 1e-12);
  }
}

// The recursion of materials.hpp with every layer, air gaps included, through the complex
// library: the reference stack_coefficients() (which skips those calls for air and the free
// phase's cexp) must match bit for bit, and so must stack_reflection() and stack_transmission().
StackCoefficients reference_stack(const std::vector<Layer>& layers, double theta) {
  const double k0 = 2.0 * kPi * kF / 299792458.0;
  const double cos_t = std::cos(theta), sin_t = std::sin(theta);
  const std::size_t n = layers.size();
  std::vector<Complex> w_te(n + 2, Complex(cos_t, 0.0)), w_tm(n + 2, Complex(cos_t, 0.0)), e2(n + 1), e1(n + 1);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Complex xi = std::sqrt(layers[i].eta - sin_t * sin_t);
    w_te[i + 1] = xi;
    w_tm[i + 1] = xi / layers[i].eta;
    const Complex delta = (k0 * layers[i].thickness_m) * xi;
    e2[i + 1] = std::exp(Complex(0.0, -2.0) * delta);
    e1[i + 1] = std::exp(Complex(0.0, -1.0) * delta);
    total += layers[i].thickness_m;
  }
  auto one = [&](const std::vector<Complex>& w) {
    auto rho = [&](std::size_t i) { return (w[i - 1] - w[i]) / (w[i - 1] + w[i]); };
    Complex gamma = rho(n + 1), t = 1.0 + gamma;
    for (std::size_t i = n; i >= 1; --i) {
      const Complex r = rho(i), gz = gamma * e2[i], den = 1.0 + r * gz;
      if (std::abs(den) < 1e-300) return std::pair<Complex, Complex>(gamma, 0.0);  // lossless grazing resonance
      t *= (1.0 + r) * e1[i] / den;
      gamma = (r + gz) / den;
    }
    return std::pair<Complex, Complex>(gamma, t);
  };
  const auto [r_te, t_te] = one(w_te);
  const auto [r_tm, t_tm] = one(w_tm);
  const Complex free = std::exp(Complex(0.0, k0 * total * cos_t));
  return StackCoefficients{TeTm{r_te, r_tm}, TeTm{t_te * free, t_tm * free}};
}

bool same_bits(Complex a, Complex b) { return std::memcmp(&a, &b, sizeof(Complex)) == 0; }

TEST(Stack, AirGapsBitForBitTheGeneralRecursion) {
  std::vector<std::vector<Layer>> stacks = {material_assembly(Material::kDrywallPartition, kF).layers,
                                            material_assembly(Material::kDoubleGlazing, kF).layers,
                                            {layer(Material::kGlass, 0.004), air(0.0), layer(Material::kGlass, 0.002)},
                                            {air(0.02), layer(Material::kWood, 0.018), air(0.5)}};
  std::vector<double> thetas = {0.0, 0.5 * kPi, std::nextafter(0.5 * kPi, 0.0), 1e-300, 1.0};
  for (int i = 1; i < 4000; ++i) thetas.push_back(0.5 * kPi * i / 4000.0);
  int n = 0;
  for (const auto& st : stacks) {
    for (const double t : thetas) {
      const StackCoefficients a = stack_coefficients(st, t, kF), b = reference_stack(st, t);
      const TeTm r = stack_reflection(st, t, kF), tr = stack_transmission(st, t, kF);
      ASSERT_TRUE(same_bits(a.r.te, b.r.te) && same_bits(a.r.tm, b.r.tm) && same_bits(a.t.te, b.t.te) &&
                  same_bits(a.t.tm, b.t.tm) && same_bits(r.te, b.r.te) && same_bits(r.tm, b.r.tm) &&
                  same_bits(tr.te, b.t.te) && same_bits(tr.tm, b.t.tm))
          << "stack " << &st - stacks.data() << " theta " << t;
      ++n;
    }
  }
  EXPECT_EQ(n, 4 * 4004);
}

TEST(Stack, LosslessHalfWaveLayersAreTransparent) {
  // A lossless layer whose normal phase thickness k0 d sqrt(eta - sin^2 t) is pi has the transfer
  // matrix -1: any stack of such layers, with air gaps of any width, transmits fully (|T| = 1).
  for (const double t : {0.0, 0.5, 1.1}) {
    const double s2 = std::sin(t) * std::sin(t);
    auto half = [&](double eps) { return Layer{Complex(eps, 0.0), kLambda / (2.0 * std::sqrt(eps - s2))}; };
    const Layer stack[] = {half(4.0), air(0.0371), half(2.25), half(6.31)};
    const StackCoefficients c = stack_coefficients(stack, t, kF);
    EXPECT_NEAR(std::abs(c.t.te), 1.0, 1e-12) << t;
    EXPECT_NEAR(std::abs(c.t.tm), 1.0, 1e-12) << t;
    EXPECT_NEAR(std::abs(c.r.te), 0.0, 1e-12) << t;
    EXPECT_NEAR(std::abs(c.r.tm), 0.0, 1e-12) << t;
  }
}

TEST(Stack, QuarterWaveClosedForms) {
  // Normal incidence, quarter-wave layers (n d = lambda / 4) in air: each layer transforms the
  // admittance it looks into, Y -> n^2 / Y (transmission-line quarter-wave transformer).
  // One layer of index n: Y = n^2, r_TE = (1 - n^2) / (1 + n^2), |R|^2 = ((eta - 1) / (eta + 1))^2.
  // High-low pair (nH then nL): Y = nH^2 / nL^2, r_TE = (nL^2 - nH^2) / (nL^2 + nH^2).
  auto quarter = [](double eps) { return Layer{Complex(eps, 0.0), kLambda / (4.0 * std::sqrt(eps))}; };
  const Layer one[] = {quarter(4.0)};
  const StackCoefficients c1 = stack_coefficients(one, 0.0, kF);
  EXPECT_NEAR(std::abs(c1.r.te - Complex((1.0 - 4.0) / (1.0 + 4.0), 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(std::norm(c1.r.te), std::pow(3.0 / 5.0, 2.0), 1e-12);
  EXPECT_NEAR(std::norm(c1.t.te), 1.0 - 0.36, 1e-12);
  // r_TM = -r_TE at normal incidence in this convention (reflected TM basis s x k_reflected).
  EXPECT_NEAR(std::abs(c1.r.tm + c1.r.te), 0.0, 1e-12);
  const Layer pair[] = {quarter(4.0), quarter(2.25)};
  const StackCoefficients c2 = stack_coefficients(pair, 0.0, kF);
  EXPECT_NEAR(std::abs(c2.r.te - Complex((2.25 - 4.0) / (2.25 + 4.0), 0.0)), 0.0, 1e-12);
  EXPECT_NEAR(std::norm(c2.r.te) + std::norm(c2.t.te), 1.0, 1e-12);
}

TEST(Stack, LosslessMultilayerConservesPower) {
  // Lossless versions of the assemblies' materials, uneven thicknesses, every angle, both
  // polarisations: |R|^2 + |T|^2 = 1.
  const Layer stack[] = {Layer{Complex(2.73, 0.0), 0.0125}, air(0.075),
                         Layer{Complex(6.31, 0.0), 0.006},  air(0.0121),
                         Layer{Complex(1.99, 0.0), 0.018},  Layer{Complex(5.24, 0.0), 0.031}};
  for (double t = 0.0; t < 1.56; t += 0.13) {
    const StackCoefficients c = stack_coefficients(stack, t, kF);
    EXPECT_NEAR(std::norm(c.r.te) + std::norm(c.t.te), 1.0, 1e-12) << t;
    EXPECT_NEAR(std::norm(c.r.tm) + std::norm(c.t.tm), 1.0, 1e-12) << t;
  }
  // Lossy layers absorb: strictly less than 1.
  const Layer lossy[] = {layer(Material::kPlasterboard, 0.0125), air(0.075),
                         layer(Material::kPlasterboard, 0.0125)};
  const StackCoefficients c = stack_coefficients(lossy, 0.3, kF);
  EXPECT_LT(std::norm(c.r.te) + std::norm(c.t.te), 0.99);
}

TEST(Stack, ThickLossyFirstLayerLimit) {
  // A thick lossy first layer hides whatever lies behind it: R -> the half-space coefficient of
  // that layer, and T decays as the wave inside it, |T(d2) / T(d1)|^2 = exp(2 k0 Im(xi) (d2 - d1))
  // with xi = sqrt(eta - sin^2 t) (Im xi < 0).
  const Complex concrete = relative_permittivity(Material::kConcrete, kF);
  const double k0 = 2.0 * kPi * kF / kSpeedOfLight;
  for (const double t : {0.0, 0.6}) {
    const Layer thick1[] = {Layer{concrete, 0.30}, air(0.02), layer(Material::kGlass, 0.006)};
    const Layer thick2[] = {Layer{concrete, 0.35}, air(0.02), layer(Material::kGlass, 0.006)};
    const StackCoefficients a = stack_coefficients(thick1, t, kF), b = stack_coefficients(thick2, t, kF);
    EXPECT_NEAR(std::abs(a.r.te - fresnel_te(concrete, t)), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(a.r.tm - fresnel_tm(concrete, t)), 0.0, 1e-9);
    EXPECT_GT(loss_db(a.t.te), 100.0);
    const double im_xi = std::sqrt(concrete - std::sin(t) * std::sin(t)).imag();
    EXPECT_LT(im_xi, 0.0);
    const double expected = std::exp(2.0 * k0 * im_xi * 0.05);
    EXPECT_NEAR(std::norm(b.t.te) / std::norm(a.t.te) / expected, 1.0, 1e-9) << t;
    EXPECT_NEAR(std::norm(b.t.tm) / std::norm(a.t.tm) / expected, 1.0, 1e-9) << t;
  }
}

// Measured penetration losses at 28 GHz, normal incidence: Zhao et al., "28 GHz millimeter wave
// cellular communication measurements for reflection and penetration loss in and around
// buildings in New York City", IEEE ICC 2013 (indoor drywall wall 6.8 dB, clear glass 3.6 dB);
// NIST 4-40 GHz building-material measurements (a few dB for interior materials).
TEST(Stack, AgreesWithMeasuredPenetrationAt28GHz) {
  const Assembly drywall = material_assembly(Material::kDrywallPartition, kF);
  const StackCoefficients dw = stack_coefficients(drywall.layers, 0.0, kF);
  EXPECT_GT(loss_db(dw.t.te), 3.0);
  EXPECT_LT(loss_db(dw.t.te), 8.0);
  const Layer pane[] = {layer(Material::kGlass, 0.006)};
  const double glass = loss_db(stack_coefficients(pane, 0.0, kF).t.te);
  EXPECT_GT(glass, 1.0);
  EXPECT_LT(glass, 4.0);
  const Layer wall[] = {layer(Material::kConcrete, 0.2)};
  EXPECT_GT(loss_db(stack_coefficients(wall, 0.0, kF).t.te), 25.0);
  // The report of docs/physics.md's table.
  std::printf("glass 6 mm pane    T %6.2f dB\nconcrete 0.2 m     T %6.2f dB\n", glass,
              loss_db(stack_coefficients(wall, 0.0, kF).t.te));
  for (const Material m : {Material::kDrywallPartition, Material::kSingleGlazing, Material::kDoubleGlazing,
                           Material::kWoodDoor, Material::kWoodShell}) {
    const StackCoefficients c = stack_coefficients(material_assembly(m, kF).layers, 0.0, kF);
    std::printf("%-18s T %6.2f dB  R %6.2f dB\n", std::string(material_name(m)).c_str(), loss_db(c.t.te),
                loss_db(c.r.te));
  }
}

TEST(Assemblies, TableKindsThicknessesAndSymmetry) {
  for (int i = 0; i < kMaterialCount; ++i) {
    const auto m = static_cast<Material>(i);
    const Assembly a = material_assembly(m, kF);
    if (is_solid(m)) {
      EXPECT_EQ(a.kind, AssemblyKind::kSolid) << i;
      ASSERT_EQ(a.layers.size(), 1u);
      EXPECT_EQ(a.layers[0].eta, relative_permittivity(m, kF));
      EXPECT_EQ(a.thickness_m(), 0.0);
      continue;
    }
    // Stacks are symmetric, so the tracer need not know from which side a wave comes.
    for (std::size_t j = 0; j < a.layers.size(); ++j) {
      EXPECT_EQ(a.layers[j].eta, a.layers[a.layers.size() - 1 - j].eta) << i;
      EXPECT_EQ(a.layers[j].thickness_m, a.layers[a.layers.size() - 1 - j].thickness_m) << i;
    }
  }
  const auto kind = [](Material m) { return material_assembly(m, kF).kind; };
  const auto thick = [](Material m) { return material_assembly(m, kF).thickness_m(); };
  EXPECT_EQ(kind(Material::kDrywallPartition), AssemblyKind::kPanel);
  EXPECT_EQ(kind(Material::kSingleGlazing), AssemblyKind::kPanel);
  EXPECT_EQ(kind(Material::kDoubleGlazing), AssemblyKind::kPanel);
  EXPECT_EQ(kind(Material::kWoodDoor), AssemblyKind::kPanel);
  EXPECT_EQ(kind(Material::kWoodShell), AssemblyKind::kShell);
  EXPECT_NEAR(thick(Material::kDrywallPartition), 0.100, 1e-12);
  EXPECT_NEAR(thick(Material::kSingleGlazing), 0.010, 1e-12);
  EXPECT_NEAR(thick(Material::kDoubleGlazing), 0.024, 1e-12);
  EXPECT_NEAR(thick(Material::kWoodDoor), 0.040, 1e-12);
  EXPECT_NEAR(thick(Material::kWoodShell), 0.018, 1e-12);
  const Assembly dw = material_assembly(Material::kDrywallPartition, kF);
  ASSERT_EQ(dw.layers.size(), 3u);
  EXPECT_EQ(dw.layers[0].eta, relative_permittivity(Material::kPlasterboard, kF));
  EXPECT_EQ(dw.layers[1].eta, Complex(1.0, 0.0));
  EXPECT_NEAR(dw.layers[1].thickness_m, 0.075, 1e-15);
}

TEST(Assemblies, TableHashSeesEveryDefinition) {
  // The field cache key hashes the table: any edit of a kind, a layer or a thickness changes it.
  const std::vector<Assembly> table = assembly_table(kF);
  const std::uint64_t h = hash_assemblies(table, 7);
  EXPECT_EQ(hash_assemblies(assembly_table(kF), 7), h);
  auto edited = table;
  edited[static_cast<std::size_t>(Material::kDrywallPartition)].layers[1].thickness_m += 1e-3;
  EXPECT_NE(hash_assemblies(edited, 7), h);
  edited = table;
  edited[static_cast<std::size_t>(Material::kWoodDoor)].kind = AssemblyKind::kShell;
  EXPECT_NE(hash_assemblies(edited, 7), h);
  edited = table;
  edited[static_cast<std::size_t>(Material::kDoubleGlazing)].layers.pop_back();
  EXPECT_NE(hash_assemblies(edited, 7), h);
  edited = table;
  edited[static_cast<std::size_t>(Material::kGlass)].layers[0].eta += Complex(0.0, -1e-6);
  EXPECT_NE(hash_assemblies(edited, 7), h);
  EXPECT_NE(hash_assemblies(assembly_table(29e9), 7), h);
}

TEST(Stack, FieldHelpersApplyGivenCoefficients) {
  // reflect_field / transmit_field with given (te, tm) use the same basis as the permittivity
  // forms: with Fresnel / slab coefficients they agree exactly, and a stack's T on a tilted ray
  // splits the power by (E.s)^2 into TE and the rest into TM.
  const Complex glass = relative_permittivity(Material::kGlass, kF);
  const Vec3 n(-1, 0, 0);
  const Vec3 k = Vec3(1, 0.4, -0.3).normalized();
  const double t = incidence_angle(k, n);
  EXPECT_NEAR(t, std::acos(k.x()), 1e-15);
  const Vec3c e = vertical_polarisation(k).cast<Complex>();
  const Vec3c r1 = reflect_field(e, k, n, glass);
  const Vec3c r2 = reflect_field(e, k, n, TeTm{fresnel_te(glass, t), fresnel_tm(glass, t)});
  EXPECT_NEAR((r1 - r2).norm(), 0.0, 1e-15);
  const Layer pane[] = {Layer{glass, 0.01}};
  const StackCoefficients c = stack_coefficients(pane, t, kF);
  EXPECT_NEAR((transmit_field(e, k, n, c.t) - transmit_field(e, k, n, glass, 0.01, kF)).norm(), 0.0, 1e-12);
  const Assembly dw = material_assembly(Material::kDrywallPartition, kF);
  const StackCoefficients s = stack_coefficients(dw.layers, t, kF);
  const double fs = std::pow(vertical_polarisation(k).dot(k.cross(n).normalized()), 2.0);
  EXPECT_GT(fs, 0.5);
  EXPECT_LT(fs, 0.999);
  EXPECT_NEAR(transmit_field(e, k, n, s.t).squaredNorm(),
              fs * std::norm(s.t.te) + (1 - fs) * std::norm(s.t.tm), 1e-12);
  EXPECT_NEAR(reflect_field(e, k, n, s.r).squaredNorm(),
              fs * std::norm(s.r.te) + (1 - fs) * std::norm(s.r.tm), 1e-12);
  // Both stay transverse: the transmitted field to k, the reflected one to the mirrored k.
  const Vec3 k_out = k - 2.0 * k.dot(n) * n;
  EXPECT_NEAR(std::abs(transmit_field(e, k, n, s.t).dot(k.cast<Complex>())), 0.0, 1e-12);
  EXPECT_NEAR(std::abs(reflect_field(e, k, n, s.r).dot(k_out.cast<Complex>())), 0.0, 1e-12);
}

}  // namespace
}  // namespace wdt
