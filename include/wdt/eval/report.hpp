#pragma once
/// The benchmark's reports: the paper's Table I (success), Table II (NPL mean +- std), appendix
/// Table IV (per map: NPL and SPL), Table V (paired differences), results.json, episodes.csv and
/// fig5.png.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "wdt/eval/metrics.hpp"
#include "wdt/eval/paired.hpp"
#include "wdt/eval/records.hpp"

namespace wdt {

struct ReportInput {
  std::vector<EpisodeRecord> records;
  std::vector<std::string> methods;              ///< column order, including missing methods
  std::map<std::string, std::string> missing;    ///< method -> why it did not run (no model file, ...)
  std::vector<std::string> maps;                 ///< map order
  int seeds = 0;
  std::string command;                           ///< the command line that made the run
  bool interrupted = false;                      ///< stopped early (Ctrl-C): tables hold what finished
};

/// Markdown tables. Missing methods appear as a column of "missing".
std::string table1_markdown(const ReportInput& in, const std::vector<MethodMetrics>& m);
std::string table2_markdown(const ReportInput& in, const std::vector<MethodMetrics>& m);
std::string table4_markdown(const ReportInput& in, const std::vector<MethodMetrics>& m);
/// Table V: mean paired differences (method - reference) of success, NPL and SPL with 95 %
/// t-intervals, per category and over all.
std::string table5_markdown(const ReportInput& in, const std::vector<PairedDifference>& d);
/// The episode anatomy's columns (after the outcome columns of episodes.csv) and one episode's
/// values in that order: counts, then the shares of actions in each true link state.
std::vector<std::string> anatomy_columns();
std::vector<double> anatomy_values(const EpisodeRecord& r);
/// One row per episode: outcome, then the anatomy.
std::string episodes_csv(const std::vector<EpisodeRecord>& records);
/// Everything above as JSON (metrics, anatomy means, paired differences, and every episode's row
/// of episodes.csv as {"columns": [...], "rows": [[...], ...]}).
std::string results_json(const ReportInput& in, const std::vector<MethodMetrics>& m);
/// Bar charts of NPL (with std error bars) and SPL per category and method, as the paper's Fig. 5.
void write_fig5_png(const std::filesystem::path& file, const ReportInput& in, const std::vector<MethodMetrics>& m);

/// Writes table1.md, table2.md, table4.md, table5.md, results.json, episodes.csv and fig5.png into dir, each
/// atomically (temporary file + rename). Returns the metrics it computed.
std::vector<MethodMetrics> write_reports(const std::filesystem::path& dir, const ReportInput& in);

}  // namespace wdt
