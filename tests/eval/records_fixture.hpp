// Hand-made episode records for the metrics, report and paired-difference tests.
#pragma once

#include <string>

#include "wdt/eval/records.hpp"

namespace wdt::test {

/// One episode of map P: the fields the metrics read, the rest default.
inline EpisodeRecord episode(const std::string& method, int target, int seed, int category, bool success,
                             int actions, int fewest) {
  EpisodeRecord r;
  r.key = {method, "P", target, seed};
  r.category = category;
  r.success = success;
  r.actions = actions;
  r.fewest_actions = fewest;
  return r;
}

}  // namespace wdt::test
