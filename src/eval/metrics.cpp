#include "wdt/eval/metrics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace wdt {

const char* category_label(int category) {
  switch (category) {
    case 0: return "LOS";
    case 1: return "1-NLOS";
    case 2: return "2+-NLOS";
    default: return "?";
  }
}

GroupMetrics group_metrics(const std::vector<const EpisodeRecord*>& episodes) {
  GroupMetrics g;
  g.episodes = static_cast<int>(episodes.size());
  if (episodes.empty()) {
    g.npl_mean = g.npl_std = g.npl_success = std::numeric_limits<double>::quiet_NaN();
    return g;
  }
  std::map<int, std::pair<double, int>> per_seed;  // seed -> (sum NPL, count)
  std::map<int, std::array<double, 3>> per_model;  // model -> (successes, sum NPL, count)
  double npl_succ = 0, spl = 0;
  for (const EpisodeRecord* r : episodes) {
    const double npl = episode_npl(*r);
    auto& s = per_seed[r->key.seed];
    s.first += npl;
    s.second += 1;
    auto& pm = per_model[r->key.model];
    pm[0] += r->success ? 1.0 : 0.0;
    pm[1] += npl;
    pm[2] += 1.0;
    if (r->success) {
      ++g.successes;
      npl_succ += npl;
    }
    spl += episode_spl(*r);
  }
  g.success_rate = static_cast<double>(g.successes) / g.episodes;
  g.spl = spl / g.episodes;
  g.npl_success = g.successes > 0 ? npl_succ / g.successes : std::numeric_limits<double>::quiet_NaN();
  // Mean +- std over seeds, as the paper's Table II: each seed's mean over the group's tasks.
  double sum = 0, sum2 = 0;
  for (const auto& [seed, s] : per_seed) {
    const double m = s.first / s.second;
    sum += m;
    sum2 += m * m;
  }
  const double n = static_cast<double>(per_seed.size());
  g.npl_mean = sum / n;
  g.npl_std = std::sqrt(std::max(0.0, sum2 / n - g.npl_mean * g.npl_mean));
  // Across training seeds: each model's success rate and mean NPL over the group's episodes.
  g.models = static_cast<int>(per_model.size());
  const auto std_over_models = [&](auto value) {
    double s1 = 0, s2 = 0;
    for (const auto& [model, v] : per_model) {
      const double x = value(v);
      s1 += x;
      s2 += x * x;
    }
    const double k = static_cast<double>(per_model.size()), mean = s1 / k;
    return std::sqrt(std::max(0.0, s2 / k - mean * mean));
  };
  g.success_std_models = std_over_models([](const std::array<double, 3>& v) { return v[0] / v[2]; });
  g.npl_std_models = std_over_models([](const std::array<double, 3>& v) { return v[1] / v[2]; });
  return g;
}

std::vector<MethodMetrics> compute_metrics(const std::vector<EpisodeRecord>& records) {
  std::vector<std::string> order;
  std::map<std::string, std::vector<const EpisodeRecord*>> by_method;
  for (const auto& r : records) {
    if (!by_method.count(r.key.method)) order.push_back(r.key.method);
    by_method[r.key.method].push_back(&r);
  }
  std::vector<MethodMetrics> out;
  for (const std::string& m : order) {
    const auto& eps = by_method[m];
    MethodMetrics mm;
    mm.method = m;
    mm.overall = group_metrics(eps);
    std::array<std::vector<const EpisodeRecord*>, kCategoryCount> cat;
    std::map<std::string, std::array<std::vector<const EpisodeRecord*>, kCategoryCount>> map_cat;
    std::map<std::string, std::vector<const EpisodeRecord*>> by_map;
    for (const EpisodeRecord* r : eps) {
      const int c = std::clamp(r->category, 0, kCategoryCount - 1);
      cat[static_cast<std::size_t>(c)].push_back(r);
      map_cat[r->key.map][static_cast<std::size_t>(c)].push_back(r);
      by_map[r->key.map].push_back(r);
    }
    for (int c = 0; c < kCategoryCount; ++c) mm.by_category[static_cast<std::size_t>(c)] = group_metrics(cat[static_cast<std::size_t>(c)]);
    for (auto& [map, arr] : map_cat)
      for (int c = 0; c < kCategoryCount; ++c)
        mm.by_map_category[map][static_cast<std::size_t>(c)] = group_metrics(arr[static_cast<std::size_t>(c)]);
    for (auto& [map, v] : by_map) mm.by_map[map] = group_metrics(v);
    out.push_back(std::move(mm));
  }
  return out;
}

}  // namespace wdt
