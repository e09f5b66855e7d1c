#include "wdt/floorgen/generated_floors.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/mapgen/map_writer.hpp"
#include "wdt/rf/field_builder.hpp"
#include "wdt/scene/map_file.hpp"

#include "support/error_of.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;

using test::error_of;

TEST(GeneratedFloors, ParsesGenEntries) {
  EXPECT_FALSE(parse_generated_floors("P").has_value());
  EXPECT_FALSE(parse_generated_floors("maps/gen:3.yaml").has_value());
  const auto a = parse_generated_floors("gen:20");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->count, 20);
  EXPECT_EQ(a->seed, 0u);
  const auto b = parse_generated_floors("gen:3:77");
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->count, 3);
  EXPECT_EQ(b->seed, 77u);
  for (const char* bad : {"gen:", "gen:0", "gen:1001", "gen:x", "gen:-3"})
    EXPECT_EQ(
        error_of([&] { parse_generated_floors(bad); }),
        std::string("--maps: bad generated floors '") + bad + "': N must be 1..1000 (gen:N or gen:N:SEED)")
        << bad;
  for (const char* bad : {"gen:2:", "gen:2:-1", "gen:2:x", "gen:2:1:3"})
    EXPECT_EQ(error_of([&] { parse_generated_floors(bad, "--tasks"); }),
              std::string("--tasks: bad generated floors '") + bad + "': SEED must be an integer 0..2^63-1")
        << bad;
}

TEST(GeneratedFloors, NamesTopologiesAndSeedsAreFixedAndDistinct) {
  EXPECT_EQ(generated_floor_name(0, 0), "g0-001");
  EXPECT_EQ(generated_floor_name(12, 41), "g12-042");
  EXPECT_EQ(generated_floor_topology(0), Topology::kLShape);
  EXPECT_EQ(generated_floor_topology(1), Topology::kUShape);
  EXPECT_EQ(generated_floor_topology(2), Topology::kApartment);
  EXPECT_EQ(generated_floor_topology(3), Topology::kLShape);
  std::set<std::uint64_t> seeds;
  std::set<std::uint64_t> catalog;
  for (const CatalogEntry& e : map_catalog()) catalog.insert(e.seed);
  for (std::uint64_t s = 0; s < 3; ++s)
    for (int i = 0; i < 20; ++i)
      for (int attempt = 0; attempt < 3; ++attempt) {
        const std::uint64_t g = generated_floor_seed(s, i, attempt);
        EXPECT_LE(g, 0x7FFFFFFFFFFFFFFFULL);
        EXPECT_EQ(catalog.count(g), 0u);
        seeds.insert(g);
      }
  EXPECT_EQ(seeds.size(), 3u * 20u * 3u);
  EXPECT_EQ(generated_floor_seed(4, 5, 0), generated_floor_seed(4, 5, 0));
  // The layout is a function of (seed, index, attempt): the same mesh twice, another for another index.
  const GeneratedMap a = generate_test_floor(3, 1, 0), b = generate_test_floor(3, 1, 0),
                     c = generate_test_floor(3, 2, 0);
  EXPECT_EQ(a.name, "g3-002");
  EXPECT_EQ(a.split, "test");
  EXPECT_EQ(a.topology, Topology::kUShape);
  EXPECT_EQ(map_to_obj(a, "x.mtl"), map_to_obj(b, "x.mtl"));
  EXPECT_NE(map_to_obj(a, "x.mtl"), map_to_obj(c, "x.mtl"));
}

// One floor prepared for real: 10 targets, 3 LOS / 3 1-NLOS / 4 2+-NLOS as a forward trace from
// the target to the start confirms; the second time from the cache; a stale cache is replaced.
TEST(GeneratedFloors, PreparesCategorisedFloorAndCachesIt) {
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "test_tmp" / "generated_floors";
  fs::remove_all(dir);
  ThreadPool pool(0);
  const TracerConfig cfg;
  const GeneratedFloor f = prepare_generated_floor(11, 0, dir, cfg, pool);
  EXPECT_FALSE(f.from_cache);
  EXPECT_EQ(f.name, "g11-001");
  const FloorPlan plan = load_floor_plan(f.yaml);
  EXPECT_EQ(plan.spec.name, "g11-001");
  ASSERT_EQ(plan.spec.targets.size(), 10u);
  const Tracer tracer(plan.scene, cfg);
  const Vec2 s = plan.spec.start.position();
  for (const Target& t : plan.spec.targets) {
    const int want = t.id <= 3 ? 0 : (t.id <= 6 ? 1 : 2);
    EXPECT_EQ(static_cast<int>(t.category), want) << t.id;
    const Channel ch = make_channel(
        tracer.trace(tx_position(plan, t.position), Vec3(s.x(), s.y(), rx_height_z(plan))), cfg.radio);
    EXPECT_FALSE(ch.outage) << t.id;
    EXPECT_EQ(static_cast<int>(ch.link_state), want) << t.id;
    EXPECT_GE((t.position - s).norm(), 3.0) << t.id;
  }
  const std::string yaml = read_file(f.yaml);
  const GeneratedFloor again = prepare_generated_floor(11, 0, dir, cfg, pool);
  EXPECT_TRUE(again.from_cache);
  EXPECT_EQ(again.attempt, f.attempt);
  // Other tracer settings: the cached targets do not count, the floor is prepared again.
  TracerConfig other = cfg;
  other.max_depth = cfg.max_depth - 1;
  const GeneratedFloor redone = prepare_generated_floor(11, 0, dir, other, pool);
  EXPECT_FALSE(redone.from_cache);
  const GeneratedFloor back = prepare_generated_floor(11, 0, dir, cfg, pool);
  EXPECT_FALSE(back.from_cache);
  EXPECT_EQ(read_file(back.yaml), yaml);  // deterministic: the same targets again

  // gen:N entries expand into the floors' map files; floor 1 of gen:1 is floor 1 of gen:2.
  std::vector<GeneratedFloor> floors;
  const auto maps = expand_generated_maps({"P", "gen:1:11", "P"}, dir, cfg, pool, false, &floors);
  ASSERT_EQ(maps.size(), 2u);
  EXPECT_EQ(maps[0], "P");
  EXPECT_EQ(maps[1], f.yaml.string());
  ASSERT_EQ(floors.size(), 1u);
  EXPECT_TRUE(floors[0].from_cache);
  // Written out, the floor loads on its own (relative mesh path).
  const fs::path out = dir / "written";
  write_generated_floor(floors[0], out);
  EXPECT_EQ(load_floor_plan(out / "g11-001.yaml").spec.targets.size(), 10u);
}

}  // namespace
}  // namespace wdt
