// rf_lattice_cover [N] [SAMPLES]: the covering radius of the tracer's N-ray Fibonacci lattice
// (TracerConfig::rays, default 50 000; the SBR's z_i = 1 - (2i+1)/N, phi_i = i pi (3 - sqrt 5)),
// in units of the mean ray spacing alpha = sqrt(4 pi / N): the largest angle from any direction
// to its nearest ray. A reflection whose nearest ray follows its face sequence is caught by a
// reception sphere of reception_factor >= this (docs/physics.md, "The reception sphere").
// Prints the nearest-ray angle over SAMPLES random directions (seeded: the same numbers every
// run) and the exact worst case: every local maximum of the nearest-ray angle is a Voronoi
// vertex, the circumcentre of three rays with no ray closer, searched among each ray's 10
// nearest neighbours.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <random>
#include <utility>
#include <vector>

#include "wdt/rf/tracer.hpp"

namespace {

struct Dir {
  double x, y, z;
  double dot(const Dir& o) const { return x * o.x + y * o.y + z * o.z; }
};

class Lattice {
 public:
  explicit Lattice(int n) : n_(n), alpha_(std::sqrt(4.0 * std::numbers::pi / n)) {
    for (int i = 0; i < n; ++i) {
      const wdt::Vec3 d = wdt::sbr_ray_direction(i, n);  // the tracer's own rays
      rays_.push_back({d.x(), d.y(), d.z()});
    }
  }
  double alpha() const { return alpha_; }
  const Dir& ray(int i) const { return rays_[static_cast<std::size_t>(i)]; }
  /// Index range of the rays whose z lies within `window` of z (z_i is linear in i).
  std::pair<int, int> z_range(double z, double window) const {
    const int lo = static_cast<int>(std::floor((1.0 - (z + window)) * n_ / 2.0 - 1.0));
    const int hi = static_cast<int>(std::ceil((1.0 - (z - window)) * n_ / 2.0 + 1.0));
    return {std::max(0, lo), std::min(n_ - 1, hi)};
  }
  /// Angle from d to its nearest ray, rad (a ray within 4 alpha always exists for N >= 16).
  double nearest_angle(const Dir& d) const {
    double best = -2.0;
    const auto [lo, hi] = z_range(d.z, 4.0 * alpha_);
    for (int i = lo; i <= hi; ++i) best = std::max(best, ray(i).dot(d));
    return std::acos(std::min(1.0, best));
  }

 private:
  int n_;
  double alpha_;
  std::vector<Dir> rays_;
};

Dir normalized(const Dir& d) {
  const double l = std::sqrt(d.dot(d));
  return {d.x / l, d.y / l, d.z / l};
}

}  // namespace

int main(int argc, char** argv) {
  const long n = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 50000;
  const long samples = argc > 2 ? std::strtol(argv[2], nullptr, 10) : 4000000;
  if (argc > 3 || n < 16 || n > 100000000 || samples < 1) {
    std::fprintf(stderr, "usage: rf_lattice_cover [N in 16..1e8] [SAMPLES >= 1]\n");
    return 2;
  }
  const Lattice lattice(static_cast<int>(n));
  const double alpha = lattice.alpha();
  std::mt19937_64 rng(20261216);
  std::normal_distribution<double> normal;
  std::vector<double> angles(static_cast<std::size_t>(samples));
  for (double& a : angles) a = lattice.nearest_angle(normalized({normal(rng), normal(rng), normal(rng)}));
  std::sort(angles.begin(), angles.end());
  double mean = 0.0;
  for (const double a : angles) mean += a / static_cast<double>(samples);
  auto quantile = [&](double q) {
    return angles[static_cast<std::size_t>(q * static_cast<double>(samples - 1))];
  };
  std::printf(
      "N = %ld, alpha = %.6g rad; nearest ray over %ld random directions: mean %.4f alpha, "
      "99th percentile %.4f, 99.99th %.4f, largest %.4f\n",
      n, alpha, samples, mean / alpha, quantile(0.99) / alpha, quantile(0.9999) / alpha,
      angles.back() / alpha);
  double worst = 0.0, worst_z = 0.0, worst_off_pole = 0.0;
  std::vector<std::pair<double, int>> near;
  for (int i = 0; i < static_cast<int>(n); ++i) {
    const Dir& a = lattice.ray(i);
    near.clear();
    const auto [lo, hi] = lattice.z_range(a.z, 4.0 * alpha);
    for (int j = lo; j <= hi; ++j)
      if (j != i) near.emplace_back(-a.dot(lattice.ray(j)), j);
    const std::size_t k = std::min<std::size_t>(10, near.size());
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(k), near.end());
    for (std::size_t p = 0; p < k; ++p)
      for (std::size_t q = p + 1; q < k; ++q) {
        const Dir& b = lattice.ray(near[p].second);
        const Dir& c = lattice.ray(near[q].second);
        const Dir u{b.x - a.x, b.y - a.y, b.z - a.z}, w{c.x - a.x, c.y - a.y, c.z - a.z};
        Dir m{u.y * w.z - u.z * w.y, u.z * w.x - u.x * w.z, u.x * w.y - u.y * w.x};
        if (m.dot(m) < 1e-28) continue;  // collinear
        m = normalized(m);
        if (m.dot(a) < 0.0) m = {-m.x, -m.y, -m.z};  // the circumcentre on a's side
        const double r = std::acos(std::min(1.0, m.dot(a)));
        if (r > 3.0 * alpha) continue;
        const double nearest = lattice.nearest_angle(m);
        if (nearest < r - 1e-12) continue;  // a closer ray: not a Voronoi vertex
        if (nearest > worst) worst = nearest, worst_z = m.z;
        if (std::abs(m.z) < 0.999) worst_off_pole = std::max(worst_off_pole, nearest);
      }
  }
  std::printf(
      "covering radius (largest Voronoi vertex): %.5f alpha at z = %.5f; %.5f alpha for |z| < 0.999\n",
      worst / alpha, worst_z, worst_off_pole / alpha);
  return 0;
}
