#pragma once
/// The explain tool (wdt_bench --explain METHOD:MAP:TARGET:SEED): one benchmark episode, run by the
/// benchmark's own runner (same seeds, same noise, same record), written step by step as CSV and
/// drawn over the floor with its path coloured by the navigator's mode.
#include <filesystem>
#include <string>
#include <vector>

#include "wdt/eval/records.hpp"
#include "wdt/eval/runner.hpp"

namespace wdt {

/// Which episode to explain.
struct ExplainRequest {
  std::string method;  ///< a name or a .wdtm path, as --methods takes it
  std::string map;     ///< a map name or a .yaml path
  int target_id = 1;
  int seed = 0;
};

/// Parses "METHOD:MAP:TARGET:SEED" (split at the last three colons, so a method path may hold
/// colons). Throws Error naming --explain and the problem.
ExplainRequest parse_explain(const std::string& text);

struct ExplainResult {
  BenchResult run;                    ///< the run of the one episode (its record, task and plan)
  std::vector<PrimitiveState> steps;  ///< every primitive action, in order
  const EpisodeRecord& record() const { return run.records.front(); }
};

/// Runs the episode with config's maps dir, models dir, cache, simulator and tracer settings
/// (config's maps, targets, seeds and methods are replaced by the request). Throws Error for an
/// unknown method, map or target.
ExplainResult explain_episode(BenchConfig config, const ExplainRequest& request);

/// The CSV: one row per primitive action (columns in docs/metrics.md, "The explain tool").
std::string explain_csv(const ExplainResult& e);
/// Column label of a NavMode value (kNavModeNames).
const char* nav_mode_name(int mode);
/// The picture: the floor, link states, and the true path coloured by mode (PNG, atomically).
void write_explain_png(const std::filesystem::path& file, const ExplainResult& e);

}  // namespace wdt
