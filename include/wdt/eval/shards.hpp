#pragma once
/// Evaluation shards: `wdt_bench --shard K/N` runs the K-th of N disjoint parts of a run's
/// episode list (episodes e with e % N == K - 1: every part gets a share of every method, so
/// the parts take about as long) and writes its records to records.wdts; `wdt_bench merge`
/// reads the parts back and builds the reports of the whole run from them. A record keeps its
/// index in the whole run's list, so merged records are in the fixed order of a single run.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "wdt/eval/records.hpp"

namespace wdt {

/// K/N, K 1-based.
struct ShardSpec {
  int index = 1;  ///< K, 1..count
  int count = 1;  ///< N
  /// Whether episode e of the whole run's list belongs to this part.
  bool owns(std::size_t e) const {
    return e % static_cast<std::size_t>(count) == static_cast<std::size_t>(index - 1);
  }
};
inline constexpr int kMaxShards = 100000;
/// Parses "K/N" (1 <= K <= N <= kMaxShards); throws Error naming --shard otherwise.
ShardSpec parse_shard(const std::string& text);

/// What one part wrote.
struct ShardRecords {
  /// The whole run's command line (the tool's arguments, without --shard and --out): every part
  /// of one run has the same, and merge rebuilds the run's configuration from it.
  std::vector<std::string> arguments;
  ShardSpec shard;
  std::uint64_t planned = 0;           ///< episodes in the whole run's list
  std::vector<std::uint64_t> indices;  ///< each record's index in that list, increasing
  std::vector<EpisodeRecord> records;  ///< the part's finished episodes (paths included)
  bool interrupted = false;            ///< the part stopped early (Ctrl-C)
};

/// File name of a part's records inside its --out folder.
inline constexpr const char* kShardRecordsFile = "records.wdts";

/// Writes a part's records (versioned, checksummed binary; doubles bit for bit) atomically.
void write_shard_records(const std::filesystem::path& file, const ShardRecords& shard);
/// Reads a file written by write_shard_records; throws Error naming the file when it is missing,
/// truncated, corrupt or of another version.
ShardRecords read_shard_records(const std::filesystem::path& file);

/// The parts of one run, merged: checks that they have the same arguments and N, that every K
/// from 1 to N is there exactly once (files[i] names part i in errors), and returns the records
/// in the whole run's order. *interrupted: whether any part stopped early.
std::vector<EpisodeRecord> merge_shard_records(std::vector<ShardRecords> parts,
                                               const std::vector<std::filesystem::path>& files,
                                               bool* interrupted = nullptr);

}  // namespace wdt
