#include "wdt/eval/paired.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "wdt/core/error.hpp"

namespace wdt {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Continued fraction of the regularised incomplete beta function (modified Lentz; Numerical
// Recipes, betacf), converging for x < (a + 1) / (a + b + 2).
double beta_continued_fraction(double a, double b, double x) {
  constexpr double kTiny = 1e-300;
  double c = 1.0, d = 1.0 - (a + b) * x / (a + 1.0);
  d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
  double h = d;
  for (int m = 1; m <= 300; ++m) {
    const double m2 = 2.0 * m;
    for (int half = 0; half < 2; ++half) {
      const double aa = half == 0 ? m * (b - m) * x / ((a + m2 - 1.0) * (a + m2))
                                  : -(a + m) * (a + b + m) * x / ((a + m2) * (a + m2 + 1.0));
      d = 1.0 + aa * d;
      d = 1.0 / (std::abs(d) < kTiny ? kTiny : d);
      c = 1.0 + aa / c;
      if (std::abs(c) < kTiny) c = kTiny;
      const double delta = c * d;
      h *= delta;
      if (half == 1 && std::abs(delta - 1.0) < 1e-15) return h;
    }
  }
  return h;
}

double regularized_incomplete_beta(double a, double b, double x) {
  if (x <= 0.0) return 0.0;
  if (x >= 1.0) return 1.0;
  const double front =
      std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
  if (x < (a + 1.0) / (a + b + 2.0)) return front * beta_continued_fraction(a, b, x) / a;
  return 1.0 - front * beta_continued_fraction(b, a, 1.0 - x) / b;
}

// P(T <= t) for Student's t with df degrees of freedom.
double student_t_cdf(double t, int df) {
  const double v = df;
  const double tail = 0.5 * regularized_incomplete_beta(0.5 * v, 0.5, v / (v + t * t));
  return t >= 0 ? 1.0 - tail : tail;
}

}  // namespace

double student_t_quantile(double p, int df) {
  require(p > 0.0 && p < 1.0 && df >= 1, "", "student_t_quantile", "needs 0 < p < 1 and df >= 1");
  if (p < 0.5) return -student_t_quantile(1.0 - p, df);
  // Bisection on the monotone CDF: 200 halvings of [0, 1e7] reach double precision.
  double lo = 0.0, hi = 1e7;
  for (int i = 0; i < 200 && hi - lo > 1e-13 * std::max(1.0, lo); ++i) {
    const double mid = 0.5 * (lo + hi);
    (student_t_cdf(mid, df) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

std::vector<std::pair<std::string, std::string>> default_pairs(const std::vector<std::string>& methods) {
  const auto has = [&](const std::string& m) {
    return std::find(methods.begin(), methods.end(), m) != methods.end();
  };
  std::vector<std::pair<std::string, std::string>> out;
  if (has("pirl") && has("wan")) out.emplace_back("pirl", "wan");
  if (has("oracle"))
    for (const std::string& m : methods)
      if (m != "oracle") out.emplace_back(m, "oracle");
  return out;
}

std::vector<PairedDifference> paired_differences(
    const std::vector<EpisodeRecord>& records,
    const std::vector<std::pair<std::string, std::string>>& pairs) {
  // Pairs share (map, target, seed), hence the world's noise. A method with several models (training
  // seeds) contributes one difference per model, against the reference's mean over its models.
  using Task = std::tuple<std::string, int, int>;  // map, target, seed
  std::map<std::string, std::map<Task, std::vector<const EpisodeRecord*>>> by_method;
  for (const EpisodeRecord& r : records)
    by_method[r.key.method][{r.key.map, r.key.target_id, r.key.seed}].push_back(&r);
  const auto mean_of = [](const std::vector<const EpisodeRecord*>& rs, auto metric) {
    double s = 0.0;
    for (const EpisodeRecord* r : rs) s += metric(*r);
    return s / static_cast<double>(rs.size());
  };
  const auto success = [](const EpisodeRecord& r) { return r.success ? 1.0 : 0.0; };
  std::vector<PairedDifference> out;
  for (const auto& [method, reference] : pairs) {
    // Differences per category (index 0..2) and over all (index 3), in (map, target, seed) order.
    std::array<std::array<std::vector<double>, kPairedMetricCount>, 4> diffs;
    const auto mi = by_method.find(method), ri = by_method.find(reference);
    if (mi != by_method.end() && ri != by_method.end()) {
      for (const auto& [task, as] : mi->second) {
        const auto it = ri->second.find(task);
        if (it == ri->second.end()) continue;
        const auto& bs = it->second;
        const double bs_success = mean_of(bs, success), bs_npl = mean_of(bs, episode_npl),
                     bs_spl = mean_of(bs, episode_spl);
        for (const EpisodeRecord* a : as) {
          const std::array<double, kPairedMetricCount> d = {success(*a) - bs_success, episode_npl(*a) - bs_npl,
                                                            episode_spl(*a) - bs_spl};
          for (const int g : {std::clamp(a->category, 0, 2), 3})
            for (int k = 0; k < kPairedMetricCount; ++k)
              diffs[static_cast<std::size_t>(g)][static_cast<std::size_t>(k)].push_back(
                  d[static_cast<std::size_t>(k)]);
        }
      }
    }
    for (int g = 0; g < 4; ++g) {
      PairedDifference p;
      p.method = method;
      p.reference = reference;
      p.category = g < 3 ? g : -1;
      p.pairs = static_cast<int>(diffs[static_cast<std::size_t>(g)][0].size());
      for (int k = 0; k < kPairedMetricCount; ++k) {
        const auto& v = diffs[static_cast<std::size_t>(g)][static_cast<std::size_t>(k)];
        const auto ks = static_cast<std::size_t>(k);
        const double n = static_cast<double>(v.size());
        if (v.empty()) {
          p.mean[ks] = p.lo[ks] = p.hi[ks] = kNaN;
          continue;
        }
        double sum = 0.0;
        for (double x : v) sum += x;
        const double mean = sum / n;
        p.mean[ks] = mean;
        if (v.size() < 2) {
          p.lo[ks] = p.hi[ks] = kNaN;
          continue;
        }
        double ss = 0.0;
        for (double x : v) ss += (x - mean) * (x - mean);
        const double half =
            student_t_quantile(0.975, static_cast<int>(v.size()) - 1) * std::sqrt(ss / (n - 1.0) / n);
        p.lo[ks] = mean - half;
        p.hi[ks] = mean + half;
      }
      out.push_back(std::move(p));
    }
  }
  return out;
}

}  // namespace wdt
