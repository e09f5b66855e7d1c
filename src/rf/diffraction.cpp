#include "wdt/rf/diffraction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wdt/core/error.hpp"

namespace wdt {

namespace {

constexpr Complex kJ{0.0, 1.0};
const Complex kE4{std::sqrt(0.5), std::sqrt(0.5)};  // e^{j pi/4}

/// Continued fraction of Numerical Recipes' frenel() for |x| > 1.5: returns h such that
/// C + jS = (1 + j)/2 (1 - e^{j pi x^2 / 2} h).
Complex fresnel_cf(double ax) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  constexpr double kBig = std::numeric_limits<double>::max() * kEps;
  const double pix2 = kPi * ax * ax;
  Complex b(1.0, -pix2);
  Complex cc = kBig;
  Complex d = 1.0 / b;
  Complex h = d;
  int n = -1;
  for (int k = 2; k <= 200; ++k) {
    n += 2;
    const double a = -static_cast<double>(n * (n + 1));
    b += 4.0;
    d = 1.0 / (a * d + b);
    cc = b + a / cc;
    const Complex del = cc * d;
    h *= del;
    if (std::abs(del.real() - 1.0) + std::abs(del.imag()) <= kEps) break;
  }
  return h * Complex(ax, -ax);
}

/// Power series of C and S for |x| <= 1.5 (alternating terms of (pi x^2 / 2)^k / k!).
Complex fresnel_series(double ax) {
  constexpr double kEps = std::numeric_limits<double>::epsilon();
  double sum = 0.0, sums = 0.0, sumc = ax, sign = 1.0, term = ax;
  const double fact = 0.5 * kPi * ax * ax;
  bool odd = true;
  int n = 3;
  for (int k = 1; k <= 200; ++k) {
    term *= fact / k;
    sum += sign * term / n;
    const double test = std::abs(sum) * kEps;
    if (odd) {
      sign = -sign;
      sums = sum;
      sum = sumc;
    } else {
      sumc = sum;
      sum = sums;
    }
    if (term < test) break;
    odd = !odd;
    n += 2;
  }
  return {sumc, sums};
}

/// cot((pi + sign b)/2n) F(kL a_sign(b)), with the finite limit on the boundary.
Complex cot_term(double n, int sign, double b, double kl) {
  const double s = sign;
  const double big_n = std::round((b + s * kPi) / (2.0 * kPi * n));
  const double eps = kPi + s * (b - 2.0 * kPi * n * big_n);  // 0 on the boundary
  if (std::abs(eps) < 1e-9) {
    const double sg = eps > 0 ? 1.0 : eps < 0 ? -1.0 : 0.0;
    return n * (std::sqrt(2.0 * kPi * kl) * sg - 2.0 * kl * eps * kE4) * kE4;
  }
  const double c = std::cos(0.5 * (2.0 * kPi * n * big_n - b));
  const double arg = (kPi + s * b) / (2.0 * n);
  return std::cos(arg) / std::sin(arg) * utd_transition(kl * 2.0 * c * c);
}

/// |cot_term| bounded with |F(x)| <= min(1, sqrt(pi x)) (tested): no Fresnel integral.
double cot_term_bound(double n, int sign, double b, double kl) {
  const double s = sign;
  const double big_n = std::round((b + s * kPi) / (2.0 * kPi * n));
  const double eps = kPi + s * (b - 2.0 * kPi * n * big_n);
  if (std::abs(eps) < 1e-9) return n * (std::sqrt(2.0 * kPi * kl) + 2.0 * kl * std::abs(eps));
  const double c = std::cos(0.5 * (2.0 * kPi * n * big_n - b));
  const double arg = (kPi + s * b) / (2.0 * n);
  return std::abs(std::cos(arg) / std::sin(arg)) * std::min(1.0, std::sqrt(kPi * kl * 2.0 * c * c));
}

/// cot_term_bound() without trigonometry, at least as large: with eps as there (|eps| <= n pi),
/// cot((pi + sign b)/2n) = cot(x), x = eps/2n in [-pi/2, pi/2], and the transition function's
/// argument is 2 kL sin^2(eps/2). On (0, pi/2] cot x <= 1/x - x/3 - x^3/45 (every later term of
/// its Laurent series is negative) and sin y <= y - y^3/6 + y^5/120 (alternating, decreasing).
double cot_term_coarse_bound(double n, int sign, double b, double kl, double sqrt_2pi_kl) {
  const double s = sign;
  const double big_n = std::round((b + s * kPi) / (2.0 * kPi * n));
  const double eps = kPi + s * (b - 2.0 * kPi * n * big_n);
  if (std::abs(eps) < 1e-9) return n * (std::sqrt(2.0 * kPi * kl) + 2.0 * kl * std::abs(eps));
  const double x = std::abs(eps) / (2.0 * n), y = 0.5 * std::abs(eps);
  const double x2 = x * x, y2 = y * y;
  const double cot_hi = 1.0 / x - x * (1.0 / 3.0 + x2 / 45.0);
  const double sin_hi = y * (1.0 - y2 * (1.0 / 6.0 - y2 / 120.0));
  return cot_hi * std::min(1.0, sqrt_2pi_kl * sin_hi);
}

/// Luebbers' reflection factors of a face at grazing angle psi: fresnel_te (soft) and fresnel_tm
/// (hard) at the incidence angle theta = |pi/2 - psi| from the normal (folded into [0, pi/2] for
/// rays that do not illuminate the face's front). The same formulas as materials.hpp, sharing
/// the square root: cos t = |sin psi|, sin^2 t = cos^2 psi.
struct FacePair {
  Complex soft, hard;
};
FacePair reflection_factors(const WedgeFace& f, double psi) {
  if (f.perfect) return {-1.0, 1.0};
  const double theta = std::min(std::abs(0.5 * kPi - psi), 0.5 * kPi);
  const double c = std::cos(theta), s2 = 1.0 - c * c;
  const Complex root = std::sqrt(f.eta - s2);
  return {(c - root) / (c + root), (f.eta * c - root) / (f.eta * c + root)};
}

}  // namespace

Complex fresnel_integrals(double x) {
  const double ax = std::abs(x);
  Complex cs;
  if (ax < std::sqrt(std::numeric_limits<double>::min())) {
    cs = ax;
  } else if (ax <= 1.5) {
    cs = fresnel_series(ax);
  } else {
    const double half = 0.5 * kPi * ax * ax;
    cs = Complex(0.5, 0.5) * (1.0 - Complex(std::cos(half), std::sin(half)) * fresnel_cf(ax));
  }
  return x < 0.0 ? -cs : cs;
}

Complex utd_transition(double x) {
  if (!(x > 0.0)) return 0.0;
  const double z = std::sqrt(2.0 * x / kPi);
  if (z > 1.5) {
    // (1/2 - C) - j (1/2 - S) = conj((1 + j)/2 e^{jx} h) = (1 - j)/2 e^{-jx} conj(h): the e^{jx}
    // of F cancels, F = (1 + j) sqrt(pi x / 2) conj(h).
    return Complex(1.0, 1.0) * std::sqrt(0.5 * kPi * x) * std::conj(fresnel_cf(z));
  }
  const Complex cs = fresnel_integrals(z);
  const Complex tail = Complex(0.5 - cs.real(), -(0.5 - cs.imag()));
  return 2.0 * kJ * std::sqrt(x) * std::exp(Complex(0.0, x)) * std::sqrt(0.5 * kPi) * tail;
}

double wedge_n(double interior_rad) { return (2.0 * kPi - interior_rad) / kPi; }

UtdCoefficients utd_coefficients(const UtdWedge& w, double phi, double phi_p, double beta0,
                                 double distance_param, double k) {
  const double n = w.n;
  const double kl = k * distance_param;
  const Complex pre = -std::conj(kE4) / (2.0 * n * std::sqrt(2.0 * kPi * k) * std::sin(beta0));
  const double bm = phi - phi_p, bp = phi + phi_p;
  const Complex incident = cot_term(n, +1, bm, kl) + cot_term(n, -1, bm, kl);
  const Complex refl0 = cot_term(n, -1, bp, kl), refln = cot_term(n, +1, bp, kl);
  const double psi0 = phi_p, psin = n * kPi - phi;  // Luebbers' grazing angles
  const FacePair r0 = reflection_factors(w.face0, psi0), rn = reflection_factors(w.facen, psin);
  UtdCoefficients d;
  d.soft = pre * (incident + r0.soft * refl0 + rn.soft * refln);
  d.hard = pre * (incident + r0.hard * refl0 + rn.hard * refln);
  return d;
}

double utd_coefficient_bound(double n, double phi, double phi_p, double beta0, double distance_param,
                             double k) {
  const double kl = k * distance_param;
  const double bm = phi - phi_p, bp = phi + phi_p;
  const double sum = cot_term_bound(n, +1, bm, kl) + cot_term_bound(n, -1, bm, kl) +
                     cot_term_bound(n, -1, bp, kl) + cot_term_bound(n, +1, bp, kl);
  return sum / (2.0 * n * std::sqrt(2.0 * kPi * k) * std::sin(beta0));
}

double utd_coefficient_coarse_bound(double n, double phi, double phi_p, double sin_beta0,
                                    double distance_param, double k) {
  const double kl = k * distance_param;
  const double root = std::sqrt(2.0 * kPi * kl);
  const double bm = phi - phi_p, bp = phi + phi_p;
  const double sum = cot_term_coarse_bound(n, +1, bm, kl, root) + cot_term_coarse_bound(n, -1, bm, kl, root) +
                     cot_term_coarse_bound(n, -1, bp, kl, root) + cot_term_coarse_bound(n, +1, bp, kl, root);
  // 1e-9: the rounding of both bounds (sin(asin(s)) included) is ~1e-15 of them.
  return (1.0 + 1e-9) * sum / (2.0 * n * std::sqrt(2.0 * kPi * k) * sin_beta0);
}

double WedgeFrame::angle(const Vec3& d) const {
  double a = std::atan2(d.dot(normal0), d.dot(face0_dir));
  if (a < 0.0) a += 2.0 * kPi;
  return a;
}

WedgeFrame make_wedge_frame(const Vec3& edge, const Vec3& normal1, const Vec3& normal2) {
  WedgeFrame f;
  f.edge = edge.normalized();
  // Both normals are perpendicular to the edge; remove any residue from mesh round-off.
  const Vec3 n1 = (normal1 - normal1.dot(f.edge) * f.edge).normalized();
  const Vec3 n2 = (normal2 - normal2.dot(f.edge) * f.edge).normalized();
  Vec3 t1 = f.edge.cross(n1);
  if (t1.dot(n2) > 0.0) t1 = -t1;  // face 1 runs away from the edge behind face 2's plane
  Vec3 t2 = f.edge.cross(n2);
  if (t2.dot(n1) > 0.0) t2 = -t2;
  const double c = t1.dot(t2);
  if (std::abs(n1.dot(n2)) > 1.0 - 1e-9) throw Error("make_wedge_frame: the two faces are parallel");
  f.face0_dir = t1;
  f.normal0 = n1;
  f.n = wedge_n(std::acos(std::clamp(c, -1.0, 1.0)));
  return f;
}

Vec3c diffract_field(const Vec3c& e_in, const Vec3& k_in, const Vec3& k_out, const Vec3& edge, Complex soft,
                     Complex hard) {
  const Vec3 phi_in = -edge.cross(k_in).normalized();
  const Vec3 beta_in = k_in.cross(phi_in);
  const Vec3 phi_out = edge.cross(k_out).normalized();
  const Vec3 beta_out = k_out.cross(phi_out);
  const Complex eb = e_in.dot(beta_in.cast<Complex>());
  const Complex ep = e_in.dot(phi_in.cast<Complex>());
  return -soft * eb * beta_out.cast<Complex>() - hard * ep * phi_out.cast<Complex>();
}

namespace {
/// What utd_edge_field() needs of the geometry source -> q -> observer; false where it finds no
/// diffracted ray (an end inside the wedge, a caustic, grazing incidence along the edge).
struct EdgeGeometry {
  Vec3 k_in, k_out;
  double sin_b0, beta0, l, ph, php, spread2;
};
bool edge_geometry(const WedgeFrame& frame, const Vec3& source, const Vec3& q, const Vec3& observer,
                   EdgeGeometry& g) {
  const Vec3 din = q - source, dout = observer - q;
  const double sp = din.norm(), s = dout.norm();
  if (sp < 1e-3 || s < 1e-3) return false;
  g.k_in = din / sp;
  g.k_out = dout / s;
  const double sin_b0 = frame.edge.cross(g.k_in).norm();
  if (sin_b0 < 1e-3 || frame.edge.cross(g.k_out).norm() < 1e-3) return false;
  const double limit = frame.n * kPi + 1e-9;
  const double phi_p = frame.angle(-g.k_in), phi = frame.angle(g.k_out);
  if (phi_p > limit || phi > limit) return false;
  g.sin_b0 = std::min(1.0, sin_b0);
  g.beta0 = std::asin(g.sin_b0);
  g.l = s * sp * sin_b0 * sin_b0 / (s + sp);
  g.ph = std::min(phi, frame.n * kPi);
  g.php = std::min(phi_p, frame.n * kPi);
  g.spread2 = (s + sp) / (s * sp);
  return true;
}
bool below_power(const UtdWedge& wedge, const EdgeGeometry& g, double e_in_power, double k, double min_power) {
  if (!(min_power > 0.0)) return false;
  // The coarse bound first (no trigonometry): where it is below, so is the exact bound.
  const double c = utd_coefficient_coarse_bound(wedge.n, g.ph, g.php, g.sin_b0, g.l, k);
  if (c * c * g.spread2 * e_in_power < min_power) return true;
  const double b = utd_coefficient_bound(wedge.n, g.ph, g.php, g.beta0, g.l, k);
  return b * b * g.spread2 * e_in_power < min_power;
}
}  // namespace

bool utd_edge_field(const WedgeFrame& frame, const UtdWedge& wedge, const Vec3& source, const Vec3& q,
                    const Vec3& observer, const Vec3c& e_in, double k, Vec3c& out, double min_power) {
  EdgeGeometry g;
  if (!edge_geometry(frame, source, q, observer, g)) return false;
  if (below_power(wedge, g, e_in.squaredNorm(), k, min_power)) return false;
  const UtdCoefficients d = utd_coefficients(wedge, g.ph, g.php, g.beta0, g.l, k);
  out = diffract_field(e_in, g.k_in, g.k_out, frame.edge, d.soft, d.hard) * std::sqrt(g.spread2);
  return true;
}

bool utd_edge_may_reach(const WedgeFrame& frame, const UtdWedge& wedge, const Vec3& source, const Vec3& q,
                        const Vec3& observer, double e_in_power, double k, double min_power) {
  EdgeGeometry g;
  return edge_geometry(frame, source, q, observer, g) && !below_power(wedge, g, e_in_power, k, min_power);
}

}  // namespace wdt
