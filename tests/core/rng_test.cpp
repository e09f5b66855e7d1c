#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "wdt/core/rng.hpp"
#include "wdt/geometry/types.hpp"

namespace wdt {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  for (int i = 0; i < 100; ++i) {
    const auto x = a.next_u64();
    EXPECT_EQ(x, b.next_u64());
    EXPECT_NE(x, c.next_u64());
  }
}

TEST(Rng, DeriveSeedDependsOnEveryPartAndOrder) {
  const auto s = derive_seed({"wan", "P", 3, 7, "actuation"});
  EXPECT_EQ(s, derive_seed({"wan", "P", 3, 7, "actuation"}));
  EXPECT_NE(s, derive_seed({"pirl", "P", 3, 7, "actuation"}));
  EXPECT_NE(s, derive_seed({"wan", "Q", 3, 7, "actuation"}));
  EXPECT_NE(s, derive_seed({"wan", "P", 4, 7, "actuation"}));
  EXPECT_NE(s, derive_seed({"wan", "P", 3, 8, "actuation"}));
  EXPECT_NE(s, derive_seed({"wan", "P", 3, 7, "sensor"}));
  EXPECT_NE(derive_seed({3, 7}), derive_seed({7, 3}));
  EXPECT_NE(derive_seed({"3"}), derive_seed({3}));  // strings and integers are distinct
}

TEST(Rng, UniformAndNormalMoments) {
  Rng r(7);
  const int n = 200000;
  double su = 0, sn = 0, sn2 = 0;
  for (int i = 0; i < n; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    su += u;
    const double z = r.normal();
    sn += z;
    sn2 += z * z;
  }
  EXPECT_NEAR(su / n, 0.5, 0.005);
  EXPECT_NEAR(sn / n, 0.0, 0.01);
  EXPECT_NEAR(sn2 / n, 1.0, 0.015);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) seen.insert(r.below(10));
  EXPECT_EQ(seen.size(), 10u);
}

TEST(Angles, WrapAndDiff) {
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-3 * kPi / 2), kPi / 2, 1e-12);
  EXPECT_NEAR(angle_diff(deg2rad(170), deg2rad(-170)), deg2rad(-20), 1e-12);
  EXPECT_NEAR(rad2deg(azimuth(Vec2(0, 1))), 90.0, 1e-12);
}

}  // namespace
}  // namespace wdt
