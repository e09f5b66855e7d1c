#pragma once
/// Tabulated interaction coefficients (docs/physics.md, "Speed"): a material's complex TE/TM
/// reflection or transmission coefficient over the cosine of incidence, interpolated, for the
/// tracer's optional approximate mode (TracerConfig::tabulated_coefficients). Every cell is
/// checked against the exact coefficient when the table is built; a cell whose interpolation
/// misses the error bound is evaluated exactly instead (grazing features, Brewster minima).
#include <cstdint>
#include <functional>
#include <vector>

#include "wdt/rf/materials.hpp"

namespace wdt {

/// c(cos t) ~ coefficients(acos(cos t)), each polarisation within
/// kRelativeError * |exact| + kAbsoluteError of the exact value.
class CoefficientTable {
 public:
  /// Samples coefficients(theta) at cos(theta) = j / cells, j = 0..cells, and interpolates each
  /// component by the cubic through the four nearest samples (Lagrange; error
  /// <= 0.5625 h^4 max|f''''| / 24 on a cell, largest at its middle). Checks every cell at its
  /// middle against the exact value with a quarter of the bound (the unit test checks 33 points
  /// per cell against the full bound); failing cells fall back to exact evaluation. 8192 cells:
  /// the drywall partition's 75 mm air gap rings at grazing incidence (its internal bounces
  /// approach |R| = 1 there), which 4096 cells leave to the fallback in ~20 % of the range and
  /// 8192 in ~1 %.
  explicit CoefficientTable(std::function<TeTm(double theta)> coefficients, int cells = 8192);
  CoefficientTable() = default;

  /// The coefficients at cosine of incidence c (clamped to [0, 1]).
  TeTm at(double c) const;
  /// Cells evaluated exactly (their interpolation missed the bound).
  int exact_cells() const { return exact_cells_; }
  int cells() const { return cells_; }
  bool empty() const { return cells_ == 0; }

  /// Per-polarisation relative error bound of the interpolation, and its absolute floor (a
  /// component below ~1e-12 carries no power the detection threshold can see).
  static constexpr double kRelativeError = 1e-7;
  static constexpr double kAbsoluteError = 1e-12;

 private:
  struct Node {
    double te_re, te_im, tm_re, tm_im;
  };
  TeTm interpolate(double c, int j) const;
  std::function<TeTm(double theta)> exact_fn_;
  int cells_ = 0;
  int exact_cells_ = 0;
  std::vector<Node> nodes_;          // cells + 1 samples
  std::vector<std::uint8_t> exact_cell_;  // per cell: 1 = evaluate exactly
};

}  // namespace wdt
