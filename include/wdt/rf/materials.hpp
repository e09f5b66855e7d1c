#pragma once
/// Electromagnetic material model (docs/physics.md): ITU-R P.2040-3 complex
/// relative permittivity per Material, Fresnel reflection coefficients of a half-space, of a
/// slab and of a stack of layers (the built assemblies: drywall partitions, glazing, doors,
/// furniture shells), and the field after one reflection or transmission in the TE/TM basis.
/// All angles in radians, frequencies in Hz, lengths in metres, losses in dB (positive = loss).
#include <complex>
#include <span>
#include <vector>

#include "wdt/geometry/types.hpp"
#include "wdt/scene/material.hpp"

namespace wdt {

using Complex = std::complex<double>;

/// P.2040 parameters: eps' = a f^b, sigma = c f^d (f in GHz, sigma in S/m).
struct P2040Params {
  double a = 1, b = 0, c = 0, d = 0;
};

/// ITU-R P.2040-3 Table 3.
P2040Params p2040_params(Material m);

/// Complex relative permittivity eta = eps' - j 17.98 sigma / f_GHz at frequency_hz.
Complex relative_permittivity(Material m, double frequency_hz);

/// Fresnel reflection coefficient, TE (E perpendicular to the plane of incidence), of a
/// half-space of permittivity eta hit from air at incidence angle theta (from the normal):
/// r_TE = (cos t - sqrt(eta - sin^2 t)) / (cos t + sqrt(eta - sin^2 t)).
Complex fresnel_te(Complex eta, double theta);
/// Fresnel reflection coefficient, TM (E in the plane of incidence):
/// r_TM = (eta cos t - sqrt(eta - sin^2 t)) / (eta cos t + sqrt(eta - sin^2 t)).
/// Sign convention: the reflected TM basis vector is s x k_reflected (see reflect_field()).
Complex fresnel_tm(Complex eta, double theta);

/// Reflection coefficient of a slab of thickness_m (air on both sides), given the half-space
/// coefficient r (TE or TM) of the same polarisation: q = (2 pi d / lambda) sqrt(eta - sin^2 t),
/// R = r (1 - e^{-j2q}) / (1 - r^2 e^{-j2q}).
Complex slab_reflection(Complex r, Complex eta, double theta, double thickness_m,
                        double frequency_hz);

/// Transmission coefficient of a slab of thickness_m (air on both sides) at incidence angle theta,
/// given the half-space coefficient r (TE or TM) of the same polarisation (ITU-R P.2040-3 eq. 38
/// form, with the phase referred to the free-space path across the slab):
/// q = (2 pi d / lambda) sqrt(eta - sin^2 t),
/// T = (1 - r^2) e^{-j (q - k0 d cos t)} / (1 - r^2 e^{-j2q}).
/// |T| = 1 for a lossless half-wave slab; |T|^2 -> |1 - r^2|^2 e^{2 Im q} for a thick lossy one.
Complex slab_transmission(Complex r, Complex eta, double theta, double thickness_m,
                          double frequency_hz);

/// |c|^2 in dB (20 log10 |c|); -inf for 0.
double magnitude_db(Complex c);

// ---- layer stacks ------------------------------------------------------------------------------

/// One homogeneous layer of a stack: relative permittivity (1 for air) and thickness.
struct Layer {
  Complex eta{1.0, 0.0};
  double thickness_m = 0.0;
};

/// A pair of coefficients, one per polarisation, in the TE/TM basis of reflect_field().
struct TeTm {
  Complex te{0.0, 0.0};
  Complex tm{0.0, 0.0};
};

/// fresnel_te and fresnel_tm together (bit for bit the same values, their shared terms once).
TeTm fresnel_coefficients(Complex eta, double theta);
/// slab_transmission of both polarisations (bit for bit the same values, shared terms once).
TeTm slab_transmission_coefficients(Complex eta, double theta, double thickness_m, double frequency_hz);

/// Reflection and transmission of a stack.
struct StackCoefficients {
  TeTm r;  ///< reflection, same sign convention as fresnel_te / fresnel_tm
  TeTm t;  ///< transmission, phase referred to the free-space path across the stack
};

/// Exact plane-wave reflection and transmission of a stack of layers between two air
/// half-spaces, hit at incidence angle theta (from the normal) on layers[0] (ITU-R P.2040-3
/// section 2.2 multilayer; Orfanidis, "Electromagnetic Waves and Antennas", ch. 8). Recursive
/// form over the interfaces i = 1..N+1 (medium 0 and N+1 air), with the tangential field that is
/// continuous across them (E for TE, H for TM):
///   w = sqrt(eta - sin^2 t) (TE), sqrt(eta - sin^2 t) / eta (TM);  rho_i = (w_{i-1} - w_i) / (w_{i-1} + w_i)
///   z_i = exp(-j 2 k0 d_i w_i^TE),  Gamma_{N+1} = rho_{N+1},
///   Gamma_i = (rho_i + Gamma_{i+1} z_i) / (1 + rho_i Gamma_{i+1} z_i),  R = Gamma_1,
///   T = (1 + rho_{N+1}) prod_i (1 + rho_i) e^{-j k0 d_i w_i^TE} / (1 + rho_i Gamma_{i+1} z_i)
///       * e^{+j k0 cos t sum d_i}.
/// One layer gives slab_reflection / slab_transmission; an all-air stack R = 0, T = 1.
StackCoefficients stack_coefficients(std::span<const Layer> layers, double theta, double frequency_hz);
/// stack_coefficients(...).r alone, bit for bit, without the transmission's terms.
TeTm stack_reflection(std::span<const Layer> layers, double theta, double frequency_hz);
/// stack_coefficients(...).t alone, bit for bit, without the reflection's last step (the
/// tracer's transmissions need T only).
TeTm stack_transmission(std::span<const Layer> layers, double theta, double frequency_hz);

/// How a Material's boxes interact with a ray (include/wdt/scene/material.hpp):
enum class AssemblyKind : std::uint8_t {
  kSolid,  ///< homogeneous slab as thick as the box; half-space reflection at each face
  kPanel,  ///< one crossing of the stack between a box's two parallel faces; stack R on either face
  kShell,  ///< the stack on every face of a hollow box (each face crossed is one transmission)
};

/// The electromagnetic build of one Material at a frequency.
struct Assembly {
  AssemblyKind kind = AssemblyKind::kSolid;
  /// Solids: one layer of the material with thickness 0 (the box gives the thickness).
  /// Assemblies: the stack, listed from one face inwards; every stack is symmetric, so the side a
  /// wave comes from does not matter.
  std::vector<Layer> layers;
  /// Total stack thickness (0 for solids).
  double thickness_m() const;
};

/// The assembly table (docs/physics.md, "Layered materials"): drywall partition 12.5 mm
/// plasterboard | 75 mm air | 12.5 mm plasterboard; single glazing 10 mm glass; double glazing
/// 6 mm glass | 12 mm air | 6 mm glass; wood door 40 mm wood; wood shell 18 mm wood.
Assembly material_assembly(Material m, double frequency_hz);
/// material_assembly() of every Material, in enum order.
std::vector<Assembly> assembly_table(double frequency_hz);

/// Complex 3-vector: the transverse electric field of a ray (arbitrary overall scale).
using Vec3c = Eigen::Matrix<Complex, 3, 1>;

/// Unit field direction of a vertically polarised (z-dipole) antenna radiating along the unit
/// direction k: the projection of +z on the plane normal to k (theta-hat up to sign). For k
/// along +-z (no vertical component survives) it returns +x projected, so it never is zero.
Vec3 vertical_polarisation(const Vec3& k);

/// Specular reflection of a ray's field at a planar interface with unit normal n (either side),
/// incident unit direction k_in, permittivity eta. The field is decomposed into
/// TE = E.s s with s = (k_in x n)/|k_in x n| (perpendicular to the plane of incidence) and
/// TM = E.p_in p_in with p_in = s x k_in; the reflected field is
/// r_TE (E.s) s + r_TM (E.p_in) p_out with p_out = s x k_out, k_out = k_in - 2 (k_in.n) n.
/// At normal incidence (k_in x n = 0) s is any unit vector normal to k_in (both give the same
/// power because r_TM = -r_TE there and p_out = -p_in). Returns the reflected field.
Vec3c reflect_field(const Vec3c& e_in, const Vec3& k_in, const Vec3& n, Complex eta);
/// The same reflection with given coefficients r (e.g. a stack's R at incidence_angle(k_in, n)).
Vec3c reflect_field(const Vec3c& e_in, const Vec3& k_in, const Vec3& n, const TeTm& r);

/// Incidence angle (from the normal, in [0, pi/2]) of unit direction k on a plane of unit normal
/// n (either sign).
double incidence_angle(const Vec3& k, const Vec3& n);

/// Transmission of a ray's field through a slab (air on both sides) whose faces have unit normal
/// n (either sign), incident unit direction k (unchanged on exit; the lateral shift inside the
/// slab is ignored), permittivity eta, thickness_m. Same TE/TM basis as reflect_field(), with
/// p = s x k on both sides: E_out = T_TE (E.s) s + T_TM (E.p) p.
Vec3c transmit_field(const Vec3c& e_in, const Vec3& k, const Vec3& n, Complex eta,
                     double thickness_m, double frequency_hz);
/// The same transmission with given coefficients t (e.g. a stack's T at incidence_angle(k, n)).
Vec3c transmit_field(const Vec3c& e_in, const Vec3& k, const Vec3& n, const TeTm& t);

/// Power loss (dB, >= 0) of one reflection of a vertically polarised ray leaving a z-dipole:
/// -10 log10(|E_out|^2 / |E_in|^2) with E_in = vertical_polarisation(k_in). For a vertical wall
/// and horizontal incidence this is |r_TE|^2; for the floor it is |r_TM|^2.
double vertical_reflection_loss_db(const Vec3& k_in, const Vec3& n, Complex eta);

}  // namespace wdt
