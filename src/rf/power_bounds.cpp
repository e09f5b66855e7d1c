#include "wdt/rf/power_bounds.hpp"

#include <algorithm>
#include <cmath>

#include "wdt/core/error.hpp"

namespace wdt {

PowerBoundTable::PowerBoundTable(const std::function<TeTm(double theta)>& coefficients, int cells)
    : cells_(cells) {
  if (cells < 4) throw Error("PowerBoundTable: at least 4 cells");
  const auto n = static_cast<std::size_t>(cells);
  std::vector<double> te(n + 1), tm(n + 1);
  for (std::size_t j = 0; j <= n; ++j) {
    const double c = static_cast<double>(j) / static_cast<double>(n);
    const TeTm k = coefficients(std::acos(std::min(1.0, c)));
    te[j] = std::norm(k.te);
    tm[j] = std::norm(k.tm);
  }
  // |second difference| at each inner sample (the ends repeat their neighbour's).
  auto curvature = [n](const std::vector<double>& p) {
    std::vector<double> d2(n + 1, 0.0);
    for (std::size_t j = 1; j < n; ++j) d2[j] = std::abs(p[j - 1] - 2.0 * p[j] + p[j + 1]);
    d2[0] = d2[1];
    d2[n] = d2[n - 1];
    return d2;
  };
  const std::vector<double> d2_te = curvature(te), d2_tm = curvature(tm);
  lo_.resize(n);
  hi_.resize(n);
  te_hi_.resize(n);
  tm_hi_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    // The two ends of cell j and two samples either side: a cell's curvature seen from around it.
    double m_te = 0.0, m_tm = 0.0;
    for (std::size_t k = j >= 2 ? j - 2 : 0; k <= std::min(n, j + 3); ++k) {
      m_te = std::max(m_te, d2_te[k]);
      m_tm = std::max(m_tm, d2_tm[k]);
    }
    m_te = kCurvatureSafety * m_te + kAbsoluteMargin;
    m_tm = kCurvatureSafety * m_tm + kAbsoluteMargin;
    const double te_lo = std::min(te[j], te[j + 1]) - m_te, te_hi = std::max(te[j], te[j + 1]) + m_te;
    const double tm_lo = std::min(tm[j], tm[j + 1]) - m_tm, tm_hi = std::max(tm[j], tm[j + 1]) + m_tm;
    // max(te, tm) lies between the larger of the lower and the larger of the upper bounds.
    lo_[j] = std::max({te_lo, tm_lo, 0.0});
    hi_[j] = std::max(te_hi, tm_hi);
    te_hi_[j] = te_hi;
    tm_hi_[j] = tm_hi;
  }
  loss_lo_.resize(n);
  loss_hi_.resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    loss_lo_[j] = pruning_loss_db(hi_[j]) - kLossSlackDb;
    loss_hi_[j] = pruning_loss_db(lo_[j]) + kLossSlackDb;
  }
}

}  // namespace wdt
