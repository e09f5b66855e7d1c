#include "wdt/rf/coefficient_table.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "wdt/core/error.hpp"

namespace wdt {

namespace {
bool within(Complex approx, Complex exact, double rel, double abs) {
  return std::abs(approx - exact) <= rel * std::abs(exact) + abs;
}
}  // namespace

CoefficientTable::CoefficientTable(std::function<TeTm(double theta)> coefficients, int cells)
    : exact_fn_(std::move(coefficients)), cells_(cells) {
  if (cells < 4) throw Error("CoefficientTable: at least 4 cells");
  const auto n = static_cast<std::size_t>(cells);
  nodes_.resize(n + 1);
  for (std::size_t j = 0; j <= n; ++j) {
    const double c = static_cast<double>(j) / static_cast<double>(n);
    const TeTm k = exact_fn_(std::acos(std::min(1.0, c)));
    nodes_[j] = Node{k.te.real(), k.te.imag(), k.tm.real(), k.tm.imag()};
  }
  exact_cell_.assign(n, 0);
  for (int j = 0; j < cells; ++j) {
    const double c = (j + 0.5) / cells;
    const TeTm want = exact_fn_(std::acos(c));
    const TeTm got = interpolate(c, j);
    // A quarter of the bound at the cell's middle, where the cubic's error kernel peaks.
    const double rel = 0.25 * kRelativeError, abs = 0.25 * kAbsoluteError;
    if (!within(got.te, want.te, rel, abs) || !within(got.tm, want.tm, rel, abs)) {
      exact_cell_[static_cast<std::size_t>(j)] = 1;
      ++exact_cells_;
    }
  }
}

TeTm CoefficientTable::interpolate(double c, int j) const {
  // The four samples j0 .. j0 + 3 around cell j (shifted inwards at the ends), in units of cells.
  const int j0 = std::clamp(j - 1, 0, cells_ - 3);
  const double x = c * cells_ - j0;  // in [0, 3]
  const double x0 = x, x1 = x - 1.0, x2 = x - 2.0, x3 = x - 3.0;
  const double w0 = -x1 * x2 * x3 / 6.0, w1 = x0 * x2 * x3 / 2.0, w2 = -x0 * x1 * x3 / 2.0,
               w3 = x0 * x1 * x2 / 6.0;
  const Node* p = nodes_.data() + j0;
  auto mix = [&](double Node::*f) { return w0 * p[0].*f + w1 * p[1].*f + w2 * p[2].*f + w3 * p[3].*f; };
  return TeTm{Complex(mix(&Node::te_re), mix(&Node::te_im)), Complex(mix(&Node::tm_re), mix(&Node::tm_im))};
}

TeTm CoefficientTable::at(double c) const {
  c = std::clamp(c, 0.0, 1.0);
  const int j = std::min(static_cast<int>(c * cells_), cells_ - 1);
  if (exact_cell_[static_cast<std::size_t>(j)] != 0) return exact_fn_(std::acos(c));
  return interpolate(c, j);
}

}  // namespace wdt
