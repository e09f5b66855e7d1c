#pragma once
/// The paper's metrics (docs/metrics.md defines each exactly): success rate, NPL, SPL, per
/// category, per map and overall, for every navigator.
#include <array>
#include <map>
#include <string>
#include <vector>

#include "wdt/eval/records.hpp"

namespace wdt {

inline constexpr int kCategoryCount = 3;  ///< LOS, 1-NLOS, 2+-NLOS
/// "LOS", "1-NLOS", "2+-NLOS".
const char* category_label(int category);

/// Metrics of one group of episodes (one method, and one category and/or map, or all).
struct GroupMetrics {
  int episodes = 0;
  int successes = 0;
  double success_rate = 0;   ///< successes / episodes
  double npl_mean = 0;       ///< mean over seeds of the per-seed mean NPL (all episodes)
  double npl_std = 0;        ///< population std over seeds of the per-seed mean NPL
  double npl_success = 0;    ///< mean NPL over successful episodes only (NaN if none)
  double spl = 0;            ///< mean of S * l / max(p, l)
  /// Training seeds: a method with several models (EpisodeKey::model) also gets the population
  /// std over its models of each model's success rate and mean NPL (0 with one model).
  int models = 1;
  double success_std_models = 0;
  double npl_std_models = 0;
};

/// Metrics of one method.
struct MethodMetrics {
  std::string method;
  GroupMetrics overall;
  std::array<GroupMetrics, kCategoryCount> by_category;
  /// map name -> per category
  std::map<std::string, std::array<GroupMetrics, kCategoryCount>> by_map_category;
  std::map<std::string, GroupMetrics> by_map;
};

// episode_npl and episode_spl (per episode) are in records.hpp.

/// Group metrics of a set of episodes (any mix of tasks; NPL std is over the seeds present).
GroupMetrics group_metrics(const std::vector<const EpisodeRecord*>& episodes);

/// Metrics for every method in the records, methods in first-seen order.
std::vector<MethodMetrics> compute_metrics(const std::vector<EpisodeRecord>& records);

}  // namespace wdt
