#pragma once
/// Uniform theory of diffraction (UTD) at a straight wedge edge (docs/physics.md, "Diffraction"):
/// the Kouyoumjian-Pathak coefficients (Proc. IEEE 62(11), 1974) with Luebbers' heuristic for
/// lossy faces (IEEE Trans. AP-32(1), 1984), the transition function F(x) through accurate Fresnel
/// integrals, the edge-fixed polarisation split and the spherical-wave spreading of a point source.
/// Angles in radians, lengths in metres, k = 2 pi / lambda in rad/m.
#include "wdt/rf/materials.hpp"

namespace wdt {

/// Fresnel integrals C(x) = int_0^x cos(pi t^2 / 2) dt, S(x) = int_0^x sin(pi t^2 / 2) dt,
/// returned as C + jS (power series for |x| <= 1.5, else the continued fraction of erfc; Press et
/// al., Numerical Recipes 3rd ed., sec. 6.8.1; relative accuracy ~ 1e-15).
Complex fresnel_integrals(double x);

/// Kouyoumjian-Pathak transition function F(x) = 2j sqrt(x) e^{jx} int_{sqrt x}^inf e^{-j t^2} dt
/// for x >= 0 (F(0) = 0, F -> 1 for large x). Computed from the Fresnel integrals with
/// int_v^inf e^{-j t^2} dt = sqrt(pi/2) [(1/2 - C(z)) - j (1/2 - S(z))], z = v sqrt(2/pi); for
/// z > 1.5 the tail comes straight from the continued fraction (the phases e^{+-jx} cancel
/// analytically, so F stays accurate for any x).
Complex utd_transition(double x);

/// Electrical description of one wedge face for Luebbers' reflection factors.
struct WedgeFace {
  Complex eta{1.0, 0.0};  ///< complex relative permittivity (ignored if perfect)
  bool perfect = false;   ///< perfect conductor: R = -1 (soft), +1 (hard)
};

/// A wedge of exterior angle n pi (n = 1 a flat face, 1.5 a right-angle corner, 2 a half-plane).
struct UtdWedge {
  double n = 1.5;
  WedgeFace face0, facen;  ///< the face at angle 0 and the face at angle n pi
};

/// Exterior angle factor n = (2 pi - interior) / pi of a wedge with the given interior angle.
double wedge_n(double interior_rad);

/// Soft (Dirichlet: E parallel to the edge) and hard (Neumann) diffraction coefficients, sqrt(m).
struct UtdCoefficients {
  Complex soft{0.0, 0.0}, hard{0.0, 0.0};
};

/// Kouyoumjian-Pathak UTD coefficients with Luebbers' lossy-face factors:
///   D = -e^{-j pi/4} / (2 n sqrt(2 pi k) sin b0) [ cot((pi + (phi - phi'))/2n) F(kL a+(phi - phi'))
///       + cot((pi - (phi - phi'))/2n) F(kL a-(phi - phi'))
///       + R0 cot((pi - (phi + phi'))/2n) F(kL a-(phi + phi'))
///       + Rn cot((pi + (phi + phi'))/2n) F(kL a+(phi + phi')) ],
///   a+-(b) = 2 cos^2((2 pi n N+- - b)/2), N+- the integers nearest to (b +- pi)/(2 pi n).
/// R0 / Rn are the Fresnel coefficients of face 0 / face n, TE (fresnel_te) for soft and TM
/// (fresnel_tm) for hard, at the grazing angles phi' (face 0, the incident ray) and n pi - phi
/// (face n, the diffracted ray) as Luebbers; perfect faces give R = -1 (soft), +1 (hard), i.e.
/// the classic -+ of the two reflection terms. phi (observer) and phi' (source) are measured
/// from face 0 through the air, in [0, n pi]; beta0 is the Keller-cone angle between the rays and
/// the edge; L the distance parameter (s s' sin^2 b0 / (s + s') for spherical incidence).
/// Where a cotangent is singular (on a shadow or reflection boundary, |eps| < 1e-9) the product
/// takes its finite limit n [sqrt(2 pi k L) sgn(eps) - 2 k L eps e^{j pi/4}] e^{j pi/4}.
UtdCoefficients utd_coefficients(const UtdWedge& wedge, double phi, double phi_p, double beta0,
                                 double distance_param, double k);

/// An upper bound of max(|D_s|, |D_h|) for any passive faces (|R0|, |Rn| <= 1), from
/// |F(x)| <= min(1, sqrt(pi x)): the four cotangents and a+- only, no Fresnel integral. For
/// rejecting undetectable rays before the full coefficient.
double utd_coefficient_bound(double n, double phi, double phi_p, double beta0, double distance_param,
                             double k);

/// At least utd_coefficient_bound(n, phi, phi_p, asin(sin_beta0), distance_param, k), cheaper:
/// polynomial bounds of the cotangents and of the transition function's sine, no trigonometric
/// call; a test it decides needs no exact bound.
double utd_coefficient_coarse_bound(double n, double phi, double phi_p, double sin_beta0,
                                    double distance_param, double k);

/// Orientation of a wedge: the unit edge direction, the unit direction along face 0 away from
/// the edge and face 0's outward normal (angles run from face0_dir towards normal0).
struct WedgeFrame {
  Vec3 edge{0, 0, 1};
  Vec3 face0_dir{1, 0, 0};
  Vec3 normal0{0, 1, 0};
  double n = 1.5;
  /// Angle of direction d (from the edge outwards) from face 0 through the air, in [0, 2 pi):
  /// values in (n pi, 2 pi) lie inside the wedge.
  double angle(const Vec3& d) const;
};

/// Frame of a convex wedge from its edge direction and the two faces' outward unit normals
/// (normal1 becomes face 0). Throws Error if the faces are parallel (no wedge).
WedgeFrame make_wedge_frame(const Vec3& edge, const Vec3& normal1, const Vec3& normal2);

/// Diffracted field direction and amplitude (before spreading) in Kouyoumjian-Pathak's
/// edge-fixed basis: phi'^ = -(e x s')/|e x s'|, b0'^ = s' x phi'^, phi^ = (e x s)/|e x s|,
/// b0^ = s x phi^ (s', s the incident and diffracted unit directions, e the edge):
/// E_d = -D_s (E_i . b0'^) b0^ - D_h (E_i . phi'^) phi^.
Vec3c diffract_field(const Vec3c& e_in, const Vec3& k_in, const Vec3& k_out, const Vec3& edge, Complex soft,
                     Complex hard);

/// The field of a point source's ray source -> q (on the edge) -> observer, relative to the free
/// field over the unfolded length s' + s (so that -10 log10 |E|^2 is the loss beyond free space
/// that path_snr_db takes as interaction loss): E = diffract_field(E_i) sqrt((s + s') / (s s')),
/// from E^d = E^i(Q) D sqrt(s' / (s (s + s'))) e^{-jks} with E^i(Q) = e^{-jks'} / s'. e_in is the
/// incident field at q (unit for a direct ray). Returns false (no diffracted ray) if either end
/// lies inside the wedge, or at a caustic / grazing incidence along the edge (sin b0 < 1e-3, or
/// s, s' < 1 mm), or if utd_coefficient_bound() proves |E|^2 < min_power (0: never).
bool utd_edge_field(const WedgeFrame& frame, const UtdWedge& wedge, const Vec3& source, const Vec3& q,
                    const Vec3& observer, const Vec3c& e_in, double k, Vec3c& out, double min_power = 0.0);

/// Whether utd_edge_field() with a field of power e_in_power (|e_in|^2) and this min_power would
/// return true, without the coefficient itself (geometry and utd_coefficient_bound() only): the
/// tracer checks occlusion between this cheap test and the full coefficient.
bool utd_edge_may_reach(const WedgeFrame& frame, const UtdWedge& wedge, const Vec3& source, const Vec3& q,
                        const Vec3& observer, double e_in_power, double k, double min_power);

}  // namespace wdt
