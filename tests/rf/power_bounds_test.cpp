// The SBR's tables of pruning-power bounds (power_bounds.hpp): the exact coefficients lie inside
// every cell's bounds for every material, densely sampled, and the bounds are tight enough to
// decide almost every pruning test without the exact coefficient.
#include "wdt/rf/power_bounds.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/material_tables.hpp"
#include "wdt/core/error.hpp"

namespace wdt {
namespace {

constexpr double kF = 28e9;

double pruning_power(const TeTm& c) { return std::max(std::norm(c.te), std::norm(c.tm)); }

using Case = test::CoefficientCase;

std::vector<Case> every_table() { return test::every_coefficient_table(kF); }

TEST(PowerBounds, ExactValuesInsideEveryCell) {
  constexpr int kCells = 2048, kPerCell = 37;
  for (const Case& c : every_table()) {
    const PowerBoundTable table(c.coefficients, kCells);
    for (int j = 0; j < kCells; ++j) {
      for (int k = 0; k <= kPerCell; ++k) {
        const double cos_i = (j + static_cast<double>(k) / kPerCell) / kCells;
        const double p = pruning_power(c.coefficients(std::acos(std::min(1.0, cos_i))));
        double lo, hi, loss_lo, loss_hi;
        table.bounds(cos_i, lo, hi);
        table.loss_bounds(cos_i, loss_lo, loss_hi);
        ASSERT_LE(lo, p) << c.name << " cos " << cos_i;
        ASSERT_GE(hi, p) << c.name << " cos " << cos_i;
        // Each polarisation's own bound (the refinement's polarisation-aware bound).
        const TeTm k_exact = c.coefficients(std::acos(std::min(1.0, cos_i)));
        double te_hi, tm_hi;
        table.polarisation_hi(cos_i, te_hi, tm_hi);
        ASSERT_GE(te_hi, std::norm(k_exact.te)) << c.name << " cos " << cos_i;
        ASSERT_GE(tm_hi, std::norm(k_exact.tm)) << c.name << " cos " << cos_i;
        ASSERT_LE(std::max(te_hi, tm_hi), hi) << c.name << " cos " << cos_i;
        const double loss = pruning_loss_db(p);
        ASSERT_LE(loss_lo, loss) << c.name << " cos " << cos_i;
        ASSERT_GE(loss_hi, loss) << c.name << " cos " << cos_i;
      }
    }
  }
}

TEST(PowerBounds, TightAwayFromGrazing) {
  // Useful bounds: within 1 dB in every cell with cos_i >= 0.01 (all materials), within 0.01 dB
  // for the half-spaces (no fringes) except the metal's grazing cells.
  for (const Case& c : every_table()) {
    const PowerBoundTable table(c.coefficients);
    double worst = 0.0;
    for (double cos_i = 0.01; cos_i <= 1.0; cos_i += 1e-4) {
      double lo, hi;
      table.loss_bounds(cos_i, lo, hi);
      worst = std::max(worst, hi - lo);
    }
    EXPECT_LT(worst, 1.0) << c.name;
  }
  const Complex concrete = relative_permittivity(Material::kConcrete, kF);
  const PowerBoundTable t([&](double th) { return fresnel_coefficients(concrete, th); });
  for (double cos_i = 0.0; cos_i <= 1.0; cos_i += 1e-3) {
    double lo, hi;
    t.loss_bounds(cos_i, lo, hi);
    EXPECT_LT(hi - lo, 0.01) << cos_i;
  }
}

TEST(PowerBounds, BoundsHoldOnlyForResolvedFeatures) {
  // A resonance of width 0.01 in cos_i between two samples of an 8-cell table escapes its
  // bounds; 2048 cells (~20 per width, as the tracer's tables put ~145 in the fastest fringe)
  // hold it. Why the exactness argument needs cells that resolve every feature.
  auto bump = [](double theta) {
    const double x = (std::cos(theta) - 0.5625) / 0.01;
    return TeTm{Complex(std::sqrt(0.5 * std::exp(-x * x)), 0.0), Complex(0.1, 0.0)};
  };
  double lo, hi;
  PowerBoundTable(bump, 8).bounds(0.5625, lo, hi);
  EXPECT_LT(hi, 0.5);
  PowerBoundTable(bump, 2048).bounds(0.5625, lo, hi);
  EXPECT_LE(lo, 0.5);
  EXPECT_GE(hi, 0.5);
  EXPECT_LT(hi - lo, 0.05);  // 10 % of the peak: still a useful bound
  try {
    PowerBoundTable(bump, 2);
    ADD_FAILURE() << "2 cells accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at least 4 cells"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace wdt
