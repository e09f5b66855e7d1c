// Wireless field: determinism across thread counts, cache round trip and rejection, ascent and
// statistics on hand-made fields.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "rf/rf_scenes.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/rf/field_builder.hpp"

namespace wdt {
namespace {

namespace fs = std::filesystem;

struct Fixture {
  Scene scene;
  FloorGrid grid;
  Vec3 tx{1.0, 1.0, 1.5};
  double rx_z = 1.0;
};

const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.scene = Scene(test::make_rooms(test::RoomsSpec{}));
    x.grid = FloorGrid::build(x.scene, FloorGridOptions{});
    return x;
  }();
  return f;
}

/// The fixture's scene and grid as a floor plan (Tx 1.5 m, Rx 1.0 m above the floor).
FloorPlan fixture_plan() {
  FloorPlan plan;
  plan.scene = fixture().scene;
  plan.grid = fixture().grid;
  plan.spec.tx_height = 1.5;
  plan.spec.rx_height = 1.0;
  return plan;
}

TracerConfig small_config() {
  TracerConfig c;
  c.rays = 20000;
  return c;
}

// Bitwise comparison of everything a field stores (NaN ascent entries compare by bits).
bool same_bits(const WirelessField& a, const WirelessField& b) {
  if (!(a.spec() == b.spec()) || a.tx() != b.tx() || a.traced() != b.traced()) return false;
  if (a.ascent().size() != b.ascent().size() || a.channels().size() != b.channels().size()) return false;
  if (std::memcmp(a.ascent().data(), b.ascent().data(), a.ascent().size() * sizeof(float)) != 0) return false;
  for (std::size_t i = 0; i < a.channels().size(); ++i) {
    const Channel& x = a.channels()[i];
    const Channel& y = b.channels()[i];
    if (x.n_paths != y.n_paths || x.n_detected != y.n_detected || x.link_state != y.link_state || x.outage != y.outage ||
        std::memcmp(&x.total_snr_db, &y.total_snr_db, sizeof(float)) != 0)
      return false;
    for (int k = 0; k < x.n_paths; ++k) {
      const Path& p = x.paths[static_cast<std::size_t>(k)];
      const Path& q = y.paths[static_cast<std::size_t>(k)];
      if (std::memcmp(&p, &q, sizeof(Path)) != 0) return false;
    }
  }
  return true;
}

TEST(Field, SameBitsForOneAndTwoThreads) {
  const Fixture& f = fixture();
  ASSERT_GT(f.grid.free_count(), 100u);
  ThreadPool one(1), two(2);
  const WirelessField a = trace_field(f.scene, f.grid, f.tx, f.rx_z, small_config(), one);
  const WirelessField b = trace_field(f.scene, f.grid, f.tx, f.rx_z, small_config(), two);
  EXPECT_TRUE(same_bits(a, b));
  // Every free cell traced, nothing else.
  std::size_t traced = 0;
  for (std::size_t i = 0; i < a.traced().size(); ++i) {
    traced += a.traced()[i];
    EXPECT_EQ(a.traced()[i] != 0, f.grid.cells().data()[i] == CellState::kFree);
  }
  EXPECT_EQ(traced, f.grid.free_count());
  // Sanity of the physics on this two-room floor: the Tx room is LOS, the other room is not.
  const FieldStats st = field_stats(a);
  EXPECT_GT(st.los, 0u);
  EXPECT_GT(st.nlos1 + st.nlos2, 0u);
  const Channel& near = a.at(a.spec().cell_of(Vec2(2.0, 2.0)));
  EXPECT_EQ(near.link_state, LinkState::kLos);
  EXPECT_GT(near.total_snr_db, 40.0f);
  EXPECT_EQ(a.at(a.spec().cell_of(Vec2(7.0, 1.0))).link_state == LinkState::kLos, false);
}

TEST(Field, TraceFieldIsTheChannelsOfEveryTracedPath) {
  // trace_field() keeps no paths (trace_grid_visit()); its channels must be make_channel() of
  // trace_grid()'s paths, and the visitor must see those paths, in that order, bit for bit.
  const Fixture& f = fixture();
  ThreadPool pool(2);
  const Tracer tracer(f.scene, small_config());
  std::vector<std::uint8_t> mask(f.grid.spec().size());
  for (std::size_t i = 0; i < mask.size(); ++i) mask[i] = f.grid.cells().data()[i] == CellState::kFree ? 1 : 0;
  const auto paths = tracer.trace_grid(f.tx, f.grid.spec(), f.rx_z, mask, pool);
  std::vector<std::vector<TracedPath>> visited(mask.size());
  std::vector<int> visits(mask.size(), 0);
  TraceCounters all_queries, detected_queries;
  tracer.trace_grid_visit(f.tx, f.grid.spec(), f.rx_z, mask, pool, [&](std::size_t cell, std::span<TracedPath> p) {
    visited[cell].assign(p.begin(), p.end());
    ++visits[cell];
  }, nullptr, &all_queries);
  std::size_t n_paths = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    EXPECT_EQ(visits[i], mask[i] != 0 ? 1 : 0);
    ASSERT_EQ(visited[i].size(), paths[i].size());
    for (std::size_t k = 0; k < paths[i].size(); ++k) {
      const TracedPath& a = paths[i][k];
      const TracedPath& b = visited[i][k];
      EXPECT_EQ(a.n_interactions, b.n_interactions);
      EXPECT_EQ(a.ids, b.ids);
      EXPECT_EQ(std::memcmp(&a.snr_db, &b.snr_db, sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(&a.length_m, &b.length_m, sizeof(double)), 0);
    }
    n_paths += paths[i].size();
  }
  EXPECT_GT(n_paths, 1000u);
  // detected_only: exactly the detected paths, in the same order, bit for bit.
  std::size_t n_detected = 0, n_undetected = 0;
  tracer.trace_grid_visit(
      f.tx, f.grid.spec(), f.rx_z, mask, pool,
      [&](std::size_t cell, std::span<TracedPath> p) {
        std::vector<const TracedPath*> want;
        for (const TracedPath& q : paths[cell]) {
          if (q.snr_db >= tracer.config().radio.detection_snr_db) want.push_back(&q);
        }
        ASSERT_EQ(p.size(), want.size()) << cell;
        for (std::size_t k = 0; k < p.size(); ++k) {
          EXPECT_EQ(std::memcmp(&p[k].snr_db, &want[k]->snr_db, sizeof(double)), 0);
          EXPECT_EQ(p[k].ids, want[k]->ids);
        }
        // Cells run concurrently, each writes only its own entry.
        visits[cell] = static_cast<int>(paths[cell].size() - want.size());
      },
      nullptr, &detected_queries, true);
  // detected_only skips the Embree checks of candidates whose coefficient bounds already put them
  // below the threshold (the same paths come out: above); the SBR is the same.
  EXPECT_EQ(detected_queries.sbr_rays, all_queries.sbr_rays);
  EXPECT_LT(detected_queries.check_rays, all_queries.check_rays);
  for (std::size_t i = 0; i < mask.size(); ++i) {
    n_undetected += static_cast<std::size_t>(mask[i] != 0 ? visits[i] : 0);
    n_detected += paths[i].size();
  }
  n_detected -= n_undetected;
  EXPECT_GT(n_detected, 100u);
  EXPECT_GT(n_undetected, 100u);  // the scene has undetectable paths to drop
  const WirelessField field = trace_field(tracer, f.grid, f.tx, f.rx_z, pool);
  WirelessField expected = field;
  for (std::size_t i = 0; i < mask.size(); ++i)
    expected.channels()[i] = mask[i] != 0 ? make_channel(paths[i], tracer.config().radio) : Channel{};
  EXPECT_TRUE(same_bits(field, expected));
}

TEST(Field, CacheRoundTripAndRejection) {
  const Fixture& f = fixture();
  ThreadPool pool(2);
  const TracerConfig cfg = small_config();
  const WirelessField a = trace_field(f.scene, f.grid, f.tx, f.rx_z, cfg, pool);
  const std::uint64_t key = field_cache_key(f.scene, f.grid, f.tx, f.rx_z, cfg);
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "tests" / "rf_cache_test";
  fs::remove_all(dir);
  const fs::path file = field_cache_path(dir, key);
  save_field(file, a, key);
  std::string why;
  auto back = load_field(file, key, &why);
  ASSERT_TRUE(back.has_value()) << why;
  EXPECT_TRUE(same_bits(a, *back));
  // Stale: any setting, the Tx or the scene changes the key, and a file of another key is refused.
  TracerConfig other = cfg;
  other.max_depth = 2;
  EXPECT_NE(field_cache_key(f.scene, f.grid, f.tx, f.rx_z, other), key);
  EXPECT_NE(field_cache_key(f.scene, f.grid, f.tx + Vec3(0.01, 0, 0), f.rx_z, cfg), key);
  other = cfg;
  other.radio.array_gain_db = 19.0;
  EXPECT_NE(field_cache_key(f.scene, f.grid, f.tx, f.rx_z, other), key);
  other = cfg;
  other.tabulated_coefficients = true;  // the approximate mode's fields are other fields
  EXPECT_NE(field_cache_key(f.scene, f.grid, f.tx, f.rx_z, other), key);
  test::RoomsSpec rs;
  rs.furniture = false;
  const Scene other_scene(test::make_rooms(rs));
  EXPECT_NE(field_cache_key(other_scene, f.grid, f.tx, f.rx_z, cfg), key);
  EXPECT_FALSE(load_field(file, key ^ 1u, &why).has_value());
  EXPECT_NE(why.find("stale"), std::string::npos);
  // Corrupt: flip one byte in the middle -> checksum mismatch.
  std::string bytes = read_file(file);
  bytes[bytes.size() / 2] = static_cast<char>(bytes[bytes.size() / 2] ^ 0x40);
  write_file_atomic(file, bytes);
  EXPECT_FALSE(load_field(file, key, &why).has_value());
  EXPECT_NE(why.find("checksum"), std::string::npos);
  // Truncated.
  bytes = read_file(file);
  write_file_atomic(file, bytes.substr(0, bytes.size() / 3));
  EXPECT_FALSE(load_field(file, key, &why).has_value());
  EXPECT_FALSE(load_field(dir / "missing.wdtf", key).has_value());
}

TEST(Field, LoadOrTraceUsesTheCache) {
  const FloorPlan plan = fixture_plan();
  ThreadPool pool(2);
  const fs::path dir = fs::path(WDT_BINARY_DIR) / "tests" / "rf_cache_test2";
  fs::remove_all(dir);
  bool from_cache = true;
  const WirelessField a = load_or_trace_field(plan, Vec2(1, 1), small_config(), dir, pool, nullptr, &from_cache);
  EXPECT_FALSE(from_cache);
  const WirelessField b = load_or_trace_field(plan, Vec2(1, 1), small_config(), dir, pool, nullptr, &from_cache);
  EXPECT_TRUE(from_cache);
  EXPECT_TRUE(same_bits(a, b));
  // Corrupt the cached file: detected, retraced, rewritten.
  const fs::path file = field_cache_path(dir, field_cache_key(plan.scene, plan.grid, Vec3(1, 1, 1.5), 1.0, small_config()));
  ASSERT_TRUE(fs::exists(file));
  std::string bytes = read_file(file);
  bytes[100] = static_cast<char>(bytes[100] ^ 1);
  write_file_atomic(file, bytes);
  const WirelessField c = load_or_trace_field(plan, Vec2(1, 1), small_config(), dir, pool, nullptr, &from_cache);
  EXPECT_FALSE(from_cache);
  EXPECT_TRUE(same_bits(a, c));
  EXPECT_TRUE(load_field(file, field_cache_key(plan.scene, plan.grid, Vec3(1, 1, 1.5), 1.0, small_config())).has_value());
}

// A cache that cannot be written (a file given as the folder) warns and returns the traced field.
TEST(Field, UnwritableCacheStillGivesTheField) {
  const FloorPlan plan = fixture_plan();
  ThreadPool pool(2);
  const fs::path not_a_folder = fs::path(WDT_BINARY_DIR) / "tests" / "rf_cache_is_a_file";
  fs::create_directories(not_a_folder.parent_path());
  fs::remove_all(not_a_folder);
  write_file_atomic(not_a_folder, "a file\n");
  bool from_cache = true;
  const WirelessField a =
      load_or_trace_field(plan, Vec2(1, 1), small_config(), not_a_folder, pool, nullptr, &from_cache);
  EXPECT_FALSE(from_cache);
  const WirelessField b =
      load_or_trace_field(plan, Vec2(1, 1), small_config(), {}, pool, nullptr, &from_cache);
  EXPECT_TRUE(same_bits(a, b));
}

WirelessField hand_field(int w, int h) {
  WirelessField f;
  GridSpec s;
  s.width = w;
  s.height = h;
  s.cell = 0.25;
  f.set_spec(s);
  f.traced().assign(s.size(), 1);
  f.channels().assign(s.size(), Channel{});
  f.ascent().assign(s.size(), 0.0f);
  return f;
}

void set(WirelessField& f, int ix, int iy, float snr, LinkState ls) {
  Channel& c = f.channels()[f.spec().linear({ix, iy})];
  c.total_snr_db = snr;
  c.link_state = ls;
  c.outage = false;
  c.n_paths = 1;
  c.n_detected = static_cast<std::uint16_t>(1 + ix % 3);  // 1, 2, 3, 1, 2, 3
}

TEST(Field, SnrAscent) {
  WirelessField f = hand_field(3, 3);
  for (int iy = 0; iy < 3; ++iy)
    for (int ix = 0; ix < 3; ++ix) set(f, ix, iy, 10.0f, LinkState::kNlos2);
  set(f, 0, 2, 14.0f, LinkState::kNlos2);   // NW of the centre: +4
  set(f, 2, 1, 13.0f, LinkState::kNlos2);   // E: +3
  compute_snr_ascent(f);
  EXPECT_NEAR(f.snr_ascent({1, 1}), 3.0 * kPi / 4.0, 1e-6);
  EXPECT_NEAR(f.snr_ascent({1, 2}), kPi, 1e-6);         // from (1,2) the W neighbour (0,2)
  EXPECT_NEAR(f.snr_ascent({2, 2}), -kPi / 2.0, 1e-6);  // (2,1) is S of (2,2) and +3 > 0
  EXPECT_TRUE(std::isnan(f.snr_ascent({0, 2})));        // the maximum has no stronger neighbour
  // Untraced neighbours are ignored.
  f.traced()[f.spec().linear({0, 2})] = 0;
  compute_snr_ascent(f);
  EXPECT_NEAR(f.snr_ascent({1, 1}), 0.0, 1e-6);
}

TEST(Field, BlurredSnrAscentOfARampPointsUpItAndSkipsOutageAndEdges) {
  // A plane rising 2 dB per cell towards +y and 1 dB towards -x: any symmetric blur of a plane is
  // the plane, so away from the edges the gradient is exact: atan2(2, -1).
  WirelessField f = hand_field(24, 20);
  for (int iy = 0; iy < 20; ++iy)
    for (int ix = 0; ix < 24; ++ix) set(f, ix, iy, static_cast<float>(2.0 * iy - 1.0 * ix), LinkState::kNlos2);
  compute_blurred_snr_ascent(f, 0.375);  // 1.5 cells: kernel radius 5 cells
  for (int iy = 6; iy < 14; ++iy)
    for (int ix = 6; ix < 18; ++ix) EXPECT_NEAR(f.snr_ascent({ix, iy}), std::atan2(2.0, -1.0), 1e-6);
  EXPECT_TRUE(std::isnan(f.snr_ascent({0, 5})));   // no west neighbour for the difference
  EXPECT_TRUE(std::isnan(f.snr_ascent({7, 19})));  // no north one
  // An outage cell has no ascent, and its 4-neighbours have no central difference through it.
  f.channels()[f.spec().linear({10, 10})].outage = true;
  f.channels()[f.spec().linear({10, 10})].total_snr_db = -100.0f;  // must not leak into the blur
  compute_blurred_snr_ascent(f, 0.375);
  EXPECT_TRUE(std::isnan(f.snr_ascent({10, 10})));
  EXPECT_TRUE(std::isnan(f.snr_ascent({11, 10})));
  EXPECT_TRUE(std::isnan(f.snr_ascent({10, 9})));
  // Its SNR is left out of the blur, not taken as 0 dB: a cell two away still reads the plane
  // (to the kernel's truncation: the weights near the hole no longer mirror each other).
  EXPECT_NEAR(f.snr_ascent({12, 10}), std::atan2(2.0, -1.0), 0.05);
  EXPECT_THROW(compute_blurred_snr_ascent(f, 0.0), Error);
  EXPECT_THROW(compute_blurred_snr_ascent(f, std::nan("")), Error);
}

TEST(Field, Statistics) {
  // One row: LOS LOS N1 N1 N2 N2, then an outage cell.
  WirelessField f = hand_field(7, 1);
  set(f, 0, 0, 50.0f, LinkState::kLos);
  set(f, 1, 0, 48.0f, LinkState::kLos);
  set(f, 2, 0, 40.0f, LinkState::kNlos1);
  set(f, 3, 0, 36.0f, LinkState::kNlos1);
  set(f, 4, 0, 20.0f, LinkState::kNlos2);
  set(f, 5, 0, 10.0f, LinkState::kNlos2);
  const FieldStats st = field_stats(f);  // cell 6 stays a default (outage) channel
  EXPECT_EQ(st.cells, 7u);
  EXPECT_EQ(st.los, 2u);
  EXPECT_EQ(st.nlos1, 2u);
  EXPECT_EQ(st.nlos2, 2u);
  EXPECT_EQ(st.outage, 1u);
  // Nearest 2+-NLOS for both 1-NLOS cells is cell 4: ((40 - 20) + (36 - 20)) / 2 = 18.
  EXPECT_NEAR(st.mean_drop_nlos1_to_nlos2_db, 18.0, 1e-9);
  // LOS/1-NLOS pairs: (0,1) 2 dB, (1,2) 8 dB, (2,3) 4 dB -> 1 of 3 within 3 dB.
  EXPECT_EQ(st.adjacent_pairs, 3u);
  EXPECT_NEAR(st.adjacent_within_3db, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(st.mean_total_snr_db, (50 + 48 + 40 + 36 + 20 + 10) / 6.0, 1e-9);
  EXPECT_NEAR(st.max_total_snr_db, 50.0, 1e-9);
  // Detected paths 1+2+3+1+2+3 (+0 for the outage cell) over 7 traced cells.
  EXPECT_NEAR(st.mean_detected_paths, 12.0 / 7.0, 1e-12);
  // Pooling a field with itself and with a second hand field equals the hand-computed union.
  WirelessField g = hand_field(2, 1);
  set(g, 0, 0, 30.0f, LinkState::kNlos1);   // nearest 2+-NLOS: cell 1 -> drop 30 - 29 = 1
  set(g, 1, 0, 29.0f, LinkState::kNlos2);
  const FieldStats pooled = pool_field_stats({st, field_stats(g)});
  EXPECT_EQ(pooled.cells, 9u);
  EXPECT_EQ(pooled.nlos1, 3u);
  EXPECT_EQ(pooled.outage, 1u);
  EXPECT_NEAR(pooled.mean_drop_nlos1_to_nlos2_db, (20.0 + 16.0 + 1.0) / 3.0, 1e-9);
  EXPECT_EQ(pooled.adjacent_pairs, 3u);  // g has no LOS/1-NLOS pair
  EXPECT_NEAR(pooled.mean_detected_paths, (12.0 + 1.0 + 2.0) / 9.0, 1e-12);
  EXPECT_NEAR(pooled.max_total_snr_db, 50.0, 1e-9);
}

}  // namespace
}  // namespace wdt
