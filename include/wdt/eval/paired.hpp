#pragma once
/// Paired differences between two methods (docs/metrics.md, "Paired differences"): every method
/// meets the same noise on one (map, target, seed), so the per-episode difference method -
/// reference of success, NPL and SPL is paired, and its mean over the episodes both ran gets a
/// 95 % Student t-interval over those pairs.
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "wdt/eval/records.hpp"

namespace wdt {

/// The metrics a difference is taken of, in the order of PairedDifference's arrays.
enum PairedMetric : int { kPairedSuccess = 0, kPairedNpl, kPairedSpl };
inline constexpr int kPairedMetricCount = 3;
inline constexpr std::array<const char*, kPairedMetricCount> kPairedMetricNames = {"success", "npl", "spl"};

/// Mean paired difference of one (method, reference) pair in one category.
struct PairedDifference {
  std::string method, reference;
  int category = -1;  ///< 0 LOS, 1 1-NLOS, 2 2+-NLOS, -1 all categories
  int pairs = 0;      ///< (map, target, seed) episodes both methods finished
  /// Per metric: mean of (method - reference) and its 95 % t-interval (NaN bounds below 2 pairs).
  std::array<double, kPairedMetricCount> mean{}, lo{}, hi{};
};

/// Quantile of Student's t distribution with df degrees of freedom (p in (0, 1), df >= 1).
double student_t_quantile(double p, int df);

/// The pairs a reader needs among the methods present: pirl vs wan, then every other method vs
/// the oracle (only pairs whose two methods both appear in methods).
std::vector<std::pair<std::string, std::string>> default_pairs(const std::vector<std::string>& methods);

/// Per pair, one difference per category (LOS, 1-NLOS, 2+-NLOS) and one over all (category -1),
/// pairing records by (map, target, seed). A pair with no common episode gives pairs = 0 and NaNs.
std::vector<PairedDifference> paired_differences(
    const std::vector<EpisodeRecord>& records, const std::vector<std::pair<std::string, std::string>>& pairs);

}  // namespace wdt
