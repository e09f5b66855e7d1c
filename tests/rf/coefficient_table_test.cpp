// The tracer's approximate mode (TracerConfig::tabulated_coefficients): the tables meet their
// error bound densely for every material, fall back to the exact value where they cannot, and on
// a hand-made scene of solids and assemblies the tabulated tracer finds the exact mode's paths
// with the same geometry and powers within 1e-4 dB.
#include "wdt/rf/coefficient_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "support/material_tables.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/rf/tracer.hpp"

namespace wdt {
namespace {

constexpr double kF = 28e9;

using Case = test::CoefficientCase;

std::vector<Case> every_table() { return test::every_coefficient_table(kF); }

TEST(CoefficientTable, WithinTheBoundEverywhereForEveryMaterial) {
  constexpr int kPerCell = 33;
  for (const Case& c : every_table()) {
    const CoefficientTable table(c.coefficients);
    // The fallback is the exception: the interpolation covers over 98 % of the cells.
    EXPECT_LT(table.exact_cells(), table.cells() / 50) << c.name;
    double worst = 0.0;
    for (int j = 0; j < table.cells(); ++j) {
      for (int k = 0; k <= kPerCell; ++k) {
        const double cos_i = std::min(1.0, (j + static_cast<double>(k) / kPerCell) / table.cells());
        const TeTm want = c.coefficients(std::acos(cos_i));
        const TeTm got = table.at(cos_i);
        for (const auto& [g, w] : {std::pair{got.te, want.te}, std::pair{got.tm, want.tm}}) {
          const double err = std::abs(g - w);
          ASSERT_LE(err, CoefficientTable::kRelativeError * std::abs(w) + CoefficientTable::kAbsoluteError)
              << c.name << " cos " << cos_i;
          worst = std::max(worst, err / (std::abs(w) + 1e-300));
        }
      }
    }
    EXPECT_GT(worst, 0.0) << c.name << ": the table is interpolated, not a copy of the formula";
  }
}

TEST(CoefficientTable, CellsThatCannotMeetTheBoundAreExact) {
  // A resonance 0.004 wide in cos: unresolved by 64 cells, which fall back to the exact value
  // there (and only there), so every value still meets the bound.
  auto bump = [](double theta) {
    const double x = (std::cos(theta) - 0.5) / 0.004;
    return TeTm{Complex(std::exp(-x * x), 0.1), Complex(0.5, -0.2 * std::cos(theta))};
  };
  const CoefficientTable coarse(bump, 64);
  EXPECT_GT(coarse.exact_cells(), 0);
  EXPECT_LT(coarse.exact_cells(), 16);
  for (double c = 0.0; c <= 1.0; c += 1e-4) {
    const TeTm want = bump(std::acos(c)), got = coarse.at(c);
    ASSERT_LE(std::abs(got.te - want.te), 1e-7 * std::abs(want.te) + 1e-12) << c;
    ASSERT_LE(std::abs(got.tm - want.tm), 1e-7 * std::abs(want.tm) + 1e-12) << c;
  }
  try {
    CoefficientTable(bump, 3);
    ADD_FAILURE() << "3 cells accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at least 4 cells"), std::string::npos) << e.what();
  }
}

bool same_sequence(const TracedPath& a, const TracedPath& b) {
  if (a.n_interactions != b.n_interactions) return false;
  for (int i = 0; i < a.n_interactions; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (a.kinds[k] != b.kinds[k] || a.ids[k] != b.ids[k]) return false;
  }
  return true;
}

TEST(CoefficientTable, TabulatedTracerMatchesTheExactOneWithinTolerance) {
  // A concrete room with a drywall partition, a double-glazed window, a wood door and a wood
  // cabinet: reflections and transmissions of solids, panels and shells.
  TriangleMesh mesh;
  mesh.add_box(Vec3(-0.2, -0.2, -0.2), Vec3(8.2, 6.2, 0.0), Material::kConcrete);
  mesh.add_box(Vec3(-0.2, -0.2, 3.0), Vec3(8.2, 6.2, 3.2), Material::kCeilingBoard);
  mesh.add_box(Vec3(-0.2, -0.2, 0), Vec3(8.2, 0, 3), Material::kConcrete);
  mesh.add_box(Vec3(-0.2, 6, 0), Vec3(8.2, 6.2, 3), Material::kConcrete);
  mesh.add_box(Vec3(-0.2, 0, 0), Vec3(0, 6, 3), Material::kBrick);
  mesh.add_box(Vec3(8, 0, 0), Vec3(8.2, 6, 3), Material::kDoubleGlazing);
  mesh.add_box(Vec3(4.0, 0, 0), Vec3(4.1, 3.5, 3), Material::kDrywallPartition);
  mesh.add_box(Vec3(4.0, 3.5, 0), Vec3(4.1, 4.5, 2.1), Material::kWoodDoor);
  mesh.add_box(Vec3(4.0, 4.5, 0), Vec3(4.1, 6, 3), Material::kDrywallPartition);
  mesh.add_box(Vec3(1.5, 4.5, 0), Vec3(2.5, 5.5, 1.8), Material::kWoodShell);
  const Scene scene(std::move(mesh));
  TracerConfig exact_cfg;
  exact_cfg.rays = 20000;
  TracerConfig approx_cfg = exact_cfg;
  approx_cfg.tabulated_coefficients = true;
  const Tracer exact(scene, exact_cfg), approx(scene, approx_cfg);
  GridSpec grid;
  grid.origin = Vec2(0.1, 0.1);
  grid.cell = 0.4;
  grid.width = 19;
  grid.height = 14;
  const std::vector<std::uint8_t> mask(grid.size(), 1);
  ThreadPool pool(2);
  const Vec3 tx(1.0, 1.2, 1.5);
  const auto a = exact.trace_grid(tx, grid, 1.2, mask, pool);
  const auto b = approx.trace_grid(tx, grid, 1.2, mask, pool);
  std::size_t n = 0, differ = 0, transmitted = 0;
  double worst_db = 0.0;
  for (std::size_t c = 0; c < a.size(); ++c) {
    // Every path (not only the detected ones): the same candidates, refined to the same points.
    ASSERT_EQ(a[c].size(), b[c].size()) << c;
    for (std::size_t k = 0; k < a[c].size(); ++k) {
      const TracedPath &p = a[c][k], &q = b[c][k];
      ASSERT_TRUE(same_sequence(p, q)) << c;
      for (int i = 0; i < p.n_interactions + 2; ++i)
        EXPECT_EQ(p.points[static_cast<std::size_t>(i)], q.points[static_cast<std::size_t>(i)]) << c;
      EXPECT_EQ(p.delay_s, q.delay_s);
      EXPECT_EQ(p.aoa, q.aoa);
      EXPECT_EQ(p.aod, q.aod);
      worst_db = std::max(worst_db, std::abs(p.snr_db - q.snr_db));
      differ += p.snr_db != q.snr_db;
      for (int i = 0; i < p.n_interactions; ++i)
        transmitted += p.kinds[static_cast<std::size_t>(i)] == Interaction::kTransmission;
      ++n;
    }
  }
  EXPECT_GT(n, 2000u);
  EXPECT_GT(transmitted, 500u);
  EXPECT_LE(worst_db, 1e-4);
  EXPECT_GT(differ, n / 2) << "the approximate mode must actually use its tables";
}

}  // namespace
}  // namespace wdt
