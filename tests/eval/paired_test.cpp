// Paired differences on a hand-computed set of records, and the t quantile against tables.
#include "wdt/eval/paired.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "wdt/core/error.hpp"
#include "eval/records_fixture.hpp"
#include "wdt/eval/report.hpp"

namespace wdt {
namespace {

using test::episode;

TEST(StudentT, QuantilesMatchTheTables) {
  // Two-sided 95 % (p = 0.975) and one-sided 95 % values from statistical tables.
  EXPECT_NEAR(student_t_quantile(0.975, 1), 12.706204736, 1e-6);
  EXPECT_NEAR(student_t_quantile(0.975, 2), 4.302652730, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 3), 3.182446305, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 10), 2.228138852, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 30), 2.042272456, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.95, 5), 2.015048373, 1e-8);
  EXPECT_NEAR(student_t_quantile(0.975, 100000), 1.959986, 1e-5);  // the normal's 1.959964 plus O(1/df)
  EXPECT_NEAR(student_t_quantile(0.025, 2), -4.302652730, 1e-8);
  EXPECT_THROW(student_t_quantile(1.0, 3), Error);
  EXPECT_THROW(student_t_quantile(0.5, 0), Error);
}

TEST(PairedDifferences, DefaultPairs) {
  using P = std::pair<std::string, std::string>;
  EXPECT_EQ(default_pairs({"oracle", "wan", "vslam", "pirl"}),
            (std::vector<P>{{"pirl", "wan"}, {"wan", "oracle"}, {"vslam", "oracle"}, {"pirl", "oracle"}}));
  EXPECT_EQ(default_pairs({"wan", "vslam"}), std::vector<P>{});
  EXPECT_EQ(default_pairs({"pirl", "wan"}), (std::vector<P>{{"pirl", "wan"}}));
}

// Method a against reference b:
//  LOS target 1, seed 0: a 12/10 success (NPL 1.2, SPL 10/12), b 10/10 success (1, 1)
//                seed 1: a 10/10 success (1, 1),               b 100/10 failure (10, 0)
//                seed 2: a 50/10 failure (5, 0),               b 20/10 success (2, 0.5)
//  1-NLOS target 4, seed 0: a 50/40 success (1.25, 0.8),     b 200/40 failure (5, 0)
//                   seed 1: a only (not paired)
TEST(PairedDifferences, ByHand) {
  const std::vector<EpisodeRecord> records = {
      episode("a", 1, 0, 0, true, 12, 10),   episode("a", 1, 1, 0, true, 10, 10), episode("a", 1, 2, 0, false, 50, 10),
      episode("a", 4, 0, 1, true, 50, 40),   episode("a", 4, 1, 1, true, 40, 40), episode("b", 1, 0, 0, true, 10, 10),
      episode("b", 1, 1, 0, false, 100, 10), episode("b", 1, 2, 0, true, 20, 10), episode("b", 4, 0, 1, false, 200, 40)};
  const auto d = paired_differences(records, {{"a", "b"}});
  ASSERT_EQ(d.size(), 4u);  // LOS, 1-NLOS, 2+-NLOS, all
  const auto interval = [](std::vector<double> x, double t) {
    double mean = 0, ss = 0;
    for (double v : x) mean += v / static_cast<double>(x.size());
    for (double v : x) ss += (v - mean) * (v - mean);
    const double half = t * std::sqrt(ss / static_cast<double>(x.size() - 1) / static_cast<double>(x.size()));
    return std::array<double, 3>{mean, mean - half, mean + half};
  };
  const double t2 = 4.302652729749464, t3 = 3.182446305284263;  // t(0.975, 2), t(0.975, 3)
  const PairedDifference& los = d[0];
  EXPECT_EQ(los.category, 0);
  EXPECT_EQ(los.pairs, 3);
  // Success: 0, 1, -1: mean 0, s = 1, half width t2 / sqrt(3).
  EXPECT_NEAR(los.mean[kPairedSuccess], 0.0, 1e-12);
  EXPECT_NEAR(los.hi[kPairedSuccess], t2 / std::sqrt(3.0), 1e-9);
  EXPECT_NEAR(los.lo[kPairedSuccess], -t2 / std::sqrt(3.0), 1e-9);
  const auto npl = interval({0.2, -9.0, 3.0}, t2);
  EXPECT_NEAR(los.mean[kPairedNpl], -5.8 / 3.0, 1e-12);
  EXPECT_NEAR(los.lo[kPairedNpl], npl[1], 1e-9);
  EXPECT_NEAR(los.hi[kPairedNpl], npl[2], 1e-9);
  const auto spl = interval({10.0 / 12.0 - 1.0, 1.0, -0.5}, t2);
  EXPECT_NEAR(los.mean[kPairedSpl], (10.0 / 12.0 - 1.0 + 1.0 - 0.5) / 3.0, 1e-12);
  EXPECT_NEAR(los.lo[kPairedSpl], spl[1], 1e-9);
  const PairedDifference& nlos = d[1];
  EXPECT_EQ(nlos.pairs, 1);  // seed 1 has no reference episode
  EXPECT_NEAR(nlos.mean[kPairedSuccess], 1.0, 1e-12);
  EXPECT_NEAR(nlos.mean[kPairedNpl], 1.25 - 5.0, 1e-12);
  EXPECT_NEAR(nlos.mean[kPairedSpl], 0.8, 1e-12);
  EXPECT_TRUE(std::isnan(nlos.lo[kPairedNpl]));  // one pair: no interval
  EXPECT_EQ(d[2].pairs, 0);
  EXPECT_TRUE(std::isnan(d[2].mean[kPairedSuccess]));
  const PairedDifference& all = d[3];
  EXPECT_EQ(all.category, -1);
  EXPECT_EQ(all.pairs, 4);
  const auto s_all = interval({0.0, 1.0, -1.0, 1.0}, t3);
  EXPECT_NEAR(all.mean[kPairedSuccess], 0.25, 1e-12);
  EXPECT_NEAR(all.lo[kPairedSuccess], s_all[1], 1e-9);
  EXPECT_NEAR(all.hi[kPairedSuccess], s_all[2], 1e-9);
  // Swapping method and reference negates every difference.
  const auto swapped = paired_differences(records, {{"b", "a"}});
  EXPECT_NEAR(swapped[3].mean[kPairedNpl], -all.mean[kPairedNpl], 1e-12);
  EXPECT_NEAR(swapped[3].lo[kPairedNpl], -all.hi[kPairedNpl], 1e-9);
}

TEST(PairedDifferences, Table5ShowsEveryCategoryWithItsInterval) {
  const std::vector<EpisodeRecord> records = {
      episode("pirl", 1, 0, 0, true, 12, 10), episode("pirl", 1, 1, 0, true, 10, 10), episode("wan", 1, 0, 0, true, 10, 10),
      episode("wan", 1, 1, 0, false, 100, 10)};
  ReportInput in;
  in.records = records;
  in.methods = {"wan", "pirl"};
  in.maps = {"P"};
  in.seeds = 2;
  const std::string t = table5_markdown(in, paired_differences(records, default_pairs(in.methods)));
  EXPECT_NE(t.find("# Table V"), std::string::npos);
  // Success 0 and 1: mean 0.50, half width 12.706 * 0.5 = 6.35.
  EXPECT_NE(t.find("| pirl | wan | LOS | 2 | 0.50 [-5.85, 6.85] |"), std::string::npos) << t;
  EXPECT_NE(t.find("| pirl | wan | 1-NLOS | 0 | - | - | - |"), std::string::npos) << t;
  const std::string json = results_json(in, compute_metrics(records));
  EXPECT_NE(json.find("\"paired_differences\""), std::string::npos);
  EXPECT_NE(json.find("\"lo95\""), std::string::npos);
}

}  // namespace
}  // namespace wdt
