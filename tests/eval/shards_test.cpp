#include "wdt/eval/shards.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

#include "support/error_of.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;

using test::error_of;

EpisodeRecord record(int index) {
  EpisodeRecord r;
  r.key = {index % 2 ? "wan" : "oracle", "P", 1 + index % 10, index};
  r.category = index % 3;
  r.success = index % 2 == 0;
  r.actions = 100 + index;
  r.fewest_actions = 50 + index;
  r.collisions = index % 4;
  r.final_distance = 0.1 * index + 1e-17;  // not a short decimal: must come back bit for bit
  r.wall_seconds = 1.0 / 3.0;
  r.anatomy.forwards = 7;
  r.anatomy.mode_actions[6] = 11;
  r.anatomy.link_actions[2] = 13;
  r.true_path = {{1.0 / 7.0, 2.0, -3.0}, {std::nextafter(1.0, 2.0), 0.0, 1e-300}};
  r.estimated_path = {{4.0, 5.0, std::numeric_limits<double>::denorm_min()}};
  return r;
}

ShardRecords part(int k, int n, int planned) {
  ShardRecords s;
  s.arguments = {"--maps", "P", "--seeds", "2"};
  s.shard = {k, n};
  s.planned = static_cast<std::uint64_t>(planned);
  for (int e = k - 1; e < planned; e += n) {
    s.indices.push_back(static_cast<std::uint64_t>(e));
    s.records.push_back(record(e));
  }
  return s;
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Shards, ParseShard) {
  EXPECT_EQ(parse_shard("2/5").index, 2);
  EXPECT_EQ(parse_shard("2/5").count, 5);
  for (const char* bad : {"0/3", "4/3", "1/0", "x", "1/", "/3", "1/3/4", "-1/3", "1 /3"})
    EXPECT_EQ(error_of([&] { parse_shard(bad); }),
              std::string("--shard: bad shard '") + bad + "': give K/N with 1 <= K <= N <= 100000")
        << bad;
  // Parts are disjoint and cover the list.
  const ShardSpec a{1, 3}, b{2, 3}, c{3, 3};
  for (std::size_t e = 0; e < 30; ++e) EXPECT_EQ(a.owns(e) + b.owns(e) + c.owns(e), 1) << e;
  EXPECT_TRUE(b.owns(4));
}

TEST(Shards, RecordsComeBackBitForBit) {
  const fs::path file = fs::path(WDT_BINARY_DIR) / "test_tmp" / "shards_roundtrip" / "records.wdts";
  const ShardRecords in = part(2, 3, 10);
  write_shard_records(file, in);
  const ShardRecords out = read_shard_records(file);
  EXPECT_EQ(out.arguments, in.arguments);
  EXPECT_EQ(out.shard.index, 2);
  EXPECT_EQ(out.shard.count, 3);
  EXPECT_EQ(out.planned, 10u);
  EXPECT_EQ(out.indices, in.indices);
  ASSERT_EQ(out.records.size(), in.records.size());
  for (std::size_t i = 0; i < in.records.size(); ++i) {
    const EpisodeRecord &a = in.records[i], &b = out.records[i];
    EXPECT_EQ(a.key, b.key);
    EXPECT_EQ(a.category, b.category);
    EXPECT_EQ(a.success, b.success);
    EXPECT_EQ(a.actions, b.actions);
    EXPECT_EQ(a.fewest_actions, b.fewest_actions);
    EXPECT_EQ(a.collisions, b.collisions);
    EXPECT_TRUE(same_bits(a.final_distance, b.final_distance));
    EXPECT_TRUE(same_bits(a.wall_seconds, b.wall_seconds));
    EXPECT_EQ(a.anatomy.forwards, b.anatomy.forwards);
    EXPECT_EQ(a.anatomy.mode_actions, b.anatomy.mode_actions);
    EXPECT_EQ(a.anatomy.link_actions, b.anatomy.link_actions);
    ASSERT_EQ(a.true_path.size(), b.true_path.size());
    for (std::size_t k = 0; k < a.true_path.size(); ++k) {
      EXPECT_TRUE(same_bits(a.true_path[k].x, b.true_path[k].x));
      EXPECT_TRUE(same_bits(a.true_path[k].phi, b.true_path[k].phi));
    }
    EXPECT_TRUE(same_bits(a.estimated_path[0].phi, b.estimated_path[0].phi));
  }
  // Damage is found, not read.
  std::string bytes = read_file(file);
  bytes[bytes.size() / 2] ^= 0x20;
  write_file_atomic(file, bytes);
  EXPECT_EQ(error_of([&] { read_shard_records(file); }),
            file.string() + ": checksum mismatch (the file is damaged)");
  write_file_atomic(file, bytes.substr(0, 5));
  EXPECT_EQ(error_of([&] { read_shard_records(file); }),
            file.string() + ": not a wdt_bench --shard records file");
}

TEST(Shards, MergeRestoresTheRunOrderAndChecksTheParts) {
  const std::vector<fs::path> files = {"p3", "p1", "p2"};
  bool interrupted = true;
  const std::vector<EpisodeRecord> merged =
      merge_shard_records({part(3, 3, 11), part(1, 3, 11), part(2, 3, 11)}, files, &interrupted);
  ASSERT_EQ(merged.size(), 11u);
  for (int e = 0; e < 11; ++e) EXPECT_EQ(merged[static_cast<std::size_t>(e)].key.seed, e);
  EXPECT_FALSE(interrupted);

  EXPECT_EQ(error_of([&] {
              merge_shard_records({part(1, 3, 11), part(3, 3, 11)}, {"p1", "p3"});
            }),
            "merge: shard 2/3 is missing");
  EXPECT_EQ(error_of([&] {
              merge_shard_records({part(1, 2, 11), part(1, 2, 11)}, {"p1", "q1"});
            }),
            "q1: shard 1/2 is also p1");
  EXPECT_EQ(error_of([&] {
              merge_shard_records({part(1, 2, 11), part(2, 3, 11)}, {"p1", "q2"});
            }),
            "q2: is shard 2/3, p1 is one of 2");
  ShardRecords other = part(2, 2, 11);
  other.arguments.back() = "3";
  EXPECT_EQ(error_of([&] {
              merge_shard_records({part(1, 2, 11), other}, {"p1", "o2"});
            }),
            "o2: is a shard of another run than p1 (the commands differ)");
  ShardRecords stray = part(2, 2, 11);
  stray.indices[0] = 0;  // shard 2/2 owns the odd indices
  EXPECT_EQ(error_of([&] {
              merge_shard_records({part(1, 2, 11), stray}, {"p1", "s2"});
            }),
            "s2: episode index 0 does not belong to shard 2/2");
  ShardRecords stopped = part(2, 2, 11);
  stopped.interrupted = true;
  merge_shard_records({part(1, 2, 11), stopped}, {"p1", "p2"}, &interrupted);
  EXPECT_TRUE(interrupted);
}

}  // namespace
}  // namespace wdt
