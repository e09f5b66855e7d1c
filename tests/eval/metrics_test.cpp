#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "wdt/core/file_io.hpp"
#include "wdt/eval/metrics.hpp"
#include "eval/records_fixture.hpp"
#include "wdt/eval/report.hpp"

namespace wdt {
namespace {

using test::episode;

// Hand-computed episodes (docs/metrics.md):
//  seed 0: LOS   success 12/10 -> NPL 1.2,  SPL 10/12
//          1-NLOS fail 1000/40 -> NPL 25,   SPL 0
//  seed 1: LOS   success 10/10 -> NPL 1.0,  SPL 1
//          1-NLOS success 50/40 -> NPL 1.25, SPL 0.8
std::vector<EpisodeRecord> hand_made() {
  return {episode("a", 1, 0, 0, true, 12, 10), episode("a", 4, 0, 1, false, 1000, 40), episode("a", 1, 1, 0, true, 10, 10),
          episode("a", 4, 1, 1, true, 50, 40)};
}

// Two models (training seeds) of one method on the same two (task, seed) episodes: model 0
// succeeds twice with NPL 1.0 and 2.0, model 1 once (NPL 1.0) and fails once (1000/10 = 100).
// Per model: success 1.0 / 0.5 -> std 0.25; mean NPL 1.5 / 50.5 -> std 24.5.
TEST(Metrics, SeveralModelsGiveTheStdAcrossTrainingSeeds) {
  std::vector<EpisodeRecord> rs = {episode("a", 1, 0, 0, true, 10, 10), episode("a", 1, 1, 0, true, 20, 10),
                                   episode("a", 1, 0, 0, true, 10, 10), episode("a", 1, 1, 0, false, 1000, 10)};
  rs[2].key.model = rs[3].key.model = 1;
  const GroupMetrics g = compute_metrics(rs).front().overall;
  EXPECT_EQ(g.models, 2);
  EXPECT_DOUBLE_EQ(g.success_rate, 0.75);
  EXPECT_DOUBLE_EQ(g.success_std_models, 0.25);
  EXPECT_DOUBLE_EQ(g.npl_std_models, 24.5);
  // Over evaluation seeds, pooled across the models: seed 0 mean 1.0, seed 1 mean 51.0 -> std 25.
  EXPECT_DOUBLE_EQ(g.npl_mean, 26.0);
  EXPECT_DOUBLE_EQ(g.npl_std, 25.0);
  // One model: no spread across training seeds.
  const GroupMetrics one = compute_metrics({rs[0], rs[1]}).front().overall;
  EXPECT_EQ(one.models, 1);
  EXPECT_EQ(one.success_std_models, 0.0);
}

TEST(Metrics, EpisodeTerms) {
  EXPECT_DOUBLE_EQ(episode_npl(episode("a", 1, 0, 0, true, 12, 10)), 1.2);
  EXPECT_DOUBLE_EQ(episode_spl(episode("a", 1, 0, 0, true, 12, 10)), 10.0 / 12.0);
  EXPECT_DOUBLE_EQ(episode_spl(episode("a", 1, 0, 0, false, 12, 10)), 0.0);
  // Noise can make a path shorter than the noise-free optimum: SPL caps at 1, NPL may dip below 1.
  EXPECT_DOUBLE_EQ(episode_spl(episode("a", 1, 0, 0, true, 9, 10)), 1.0);
  EXPECT_DOUBLE_EQ(episode_npl(episode("a", 1, 0, 0, true, 9, 10)), 0.9);
}

TEST(Metrics, PerCategoryAndOverallByHand) {
  const auto m = compute_metrics(hand_made());
  ASSERT_EQ(m.size(), 1u);
  const GroupMetrics& los = m[0].by_category[0];
  EXPECT_EQ(los.episodes, 2);
  EXPECT_DOUBLE_EQ(los.success_rate, 1.0);
  EXPECT_NEAR(los.npl_mean, 1.1, 1e-12);
  EXPECT_NEAR(los.npl_std, 0.1, 1e-12);
  EXPECT_NEAR(los.spl, (10.0 / 12.0 + 1.0) / 2.0, 1e-12);
  const GroupMetrics& n1 = m[0].by_category[1];
  EXPECT_DOUBLE_EQ(n1.success_rate, 0.5);
  EXPECT_NEAR(n1.npl_mean, 13.125, 1e-12);
  EXPECT_NEAR(n1.npl_std, 11.875, 1e-12);
  EXPECT_NEAR(n1.npl_success, 1.25, 1e-12);
  EXPECT_NEAR(n1.spl, 0.4, 1e-12);
  EXPECT_EQ(m[0].by_category[2].episodes, 0);
  const GroupMetrics& all = m[0].overall;
  EXPECT_DOUBLE_EQ(all.success_rate, 0.75);
  EXPECT_NEAR(all.npl_mean, (13.1 + 1.125) / 2, 1e-12);
  EXPECT_NEAR(all.npl_std, (13.1 - 1.125) / 2, 1e-12);
  EXPECT_NEAR(all.spl, (10.0 / 12.0 + 0.0 + 1.0 + 0.8) / 4.0, 1e-12);
  EXPECT_EQ(m[0].by_map.at("P").episodes, 4);
}

TEST(Reports, TablesCsvJsonAndPicture) {
  ReportInput in;
  in.records = hand_made();
  in.methods = {"a", "pirl"};
  in.missing = {{"pirl", "models/pirl.wdtm not found"}};
  in.maps = {"P"};
  in.seeds = 2;
  const auto dir = std::filesystem::path(WDT_BINARY_DIR) / "report_test";
  std::filesystem::remove_all(dir);
  const auto m = write_reports(dir, in);
  const std::string t1 = read_file(dir / "table1.md");
  EXPECT_NE(t1.find("| P | LOS | 1.00 | missing |"), std::string::npos) << t1;
  EXPECT_NE(t1.find("| P | 1-NLOS | 0.50 | missing |"), std::string::npos) << t1;
  const std::string t2 = read_file(dir / "table2.md");
  EXPECT_NE(t2.find("| a | 1.10 +- 0.10 | 13.12 +- 11.88 | - |"), std::string::npos) << t2;
  EXPECT_NE(t2.find("pirl"), std::string::npos);
  const std::string t4 = read_file(dir / "table4.md");
  EXPECT_NE(t4.find("1.10 +- 0.10 / 0.92"), std::string::npos) << t4;
  const std::string csv = read_file(dir / "episodes.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);
  EXPECT_NE(csv.find("a,P,4,0,1,0,1000,40,25.000000,0.000000"), std::string::npos) << csv;
  const std::string json = read_file(dir / "results.json");
  EXPECT_NE(json.find("\"success_rate\": 0.75"), std::string::npos) << json;
  EXPECT_GT(std::filesystem::file_size(dir / "fig5.png"), 1000u);
}

}  // namespace
}  // namespace wdt
