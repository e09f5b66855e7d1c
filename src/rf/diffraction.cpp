#include "wdt/rf/diffraction.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "wdt/core/error.hpp"

namespace wdt {

namespace {

constexpr Complex kJ{0.0, 1.0};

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
  const Complex e4 = std::exp(Complex(0.0, kPi / 4.0));
  if (std::abs(eps) < 1e-9) {
    const double sg = eps > 0 ? 1.0 : eps < 0 ? -1.0 : 0.0;
    return n * (std::sqrt(2.0 * kPi * kl) * sg - 2.0 * kl * eps * e4) * e4;
  }
  const double c = std::cos(0.5 * (2.0 * kPi * n * big_n - b));
  const double arg = (kPi + s * b) / (2.0 * n);
  return std::cos(arg) / std::sin(arg) * utd_transition(kl * 2.0 * c * c);
}

/// Incidence angle from the normal of a ray at grazing angle psi to a face (Luebbers' R0 / Rn
/// arguments), folded into [0, pi/2] for rays that do not illuminate the face's front.
double incidence_from_grazing(double psi) { return std::min(std::abs(0.5 * kPi - psi), 0.5 * kPi); }

Complex reflection_factor(const WedgeFace& f, double psi, bool soft) {
  if (f.perfect) return soft ? -1.0 : 1.0;
  const double theta = incidence_from_grazing(psi);
  return soft ? fresnel_te(f.eta, theta) : fresnel_tm(f.eta, theta);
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
  const Complex pre = -std::exp(Complex(0.0, -kPi / 4.0)) /
                      (2.0 * n * std::sqrt(2.0 * kPi * k) * std::sin(beta0));
  const double bm = phi - phi_p, bp = phi + phi_p;
  const Complex incident = cot_term(n, +1, bm, kl) + cot_term(n, -1, bm, kl);
  const Complex refl0 = cot_term(n, -1, bp, kl), refln = cot_term(n, +1, bp, kl);
  const double psi0 = phi_p, psin = n * kPi - phi;  // Luebbers' grazing angles
  UtdCoefficients d;
  d.soft = pre * (incident + reflection_factor(w.face0, psi0, true) * refl0 +
                  reflection_factor(w.facen, psin, true) * refln);
  d.hard = pre * (incident + reflection_factor(w.face0, psi0, false) * refl0 +
                  reflection_factor(w.facen, psin, false) * refln);
  return d;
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

Vec3c diffract_field(const Vec3c& e_in, const Vec3& k_in, const Vec3& k_out, const Vec3& edge,
                     Complex soft, Complex hard) {
  const Vec3 phi_in = -edge.cross(k_in).normalized();
  const Vec3 beta_in = k_in.cross(phi_in);
  const Vec3 phi_out = edge.cross(k_out).normalized();
  const Vec3 beta_out = k_out.cross(phi_out);
  const Complex eb = e_in.dot(beta_in.cast<Complex>());
  const Complex ep = e_in.dot(phi_in.cast<Complex>());
  return -soft * eb * beta_out.cast<Complex>() - hard * ep * phi_out.cast<Complex>();
}

bool utd_edge_field(const WedgeFrame& frame, const UtdWedge& wedge, const Vec3& source,
                    const Vec3& q, const Vec3& observer, const Vec3c& e_in, double k, Vec3c& out) {
  const Vec3 din = q - source, dout = observer - q;
  const double sp = din.norm(), s = dout.norm();
  if (sp < 1e-3 || s < 1e-3) return false;
  const Vec3 k_in = din / sp, k_out = dout / s;
  const double sin_b0 = frame.edge.cross(k_in).norm();
  if (sin_b0 < 1e-3 || frame.edge.cross(k_out).norm() < 1e-3) return false;
  const double limit = frame.n * kPi + 1e-9;
  const double phi_p = frame.angle(-k_in), phi = frame.angle(k_out);
  if (phi_p > limit || phi > limit) return false;
  const double beta0 = std::asin(std::min(1.0, sin_b0));
  const double l = s * sp * sin_b0 * sin_b0 / (s + sp);
  const UtdCoefficients d = utd_coefficients(wedge, std::min(phi, frame.n * kPi),
                                             std::min(phi_p, frame.n * kPi), beta0, l, k);
  out = diffract_field(e_in, k_in, k_out, frame.edge, d.soft, d.hard) * std::sqrt((s + sp) / (s * sp));
  return true;
}

}  // namespace wdt
