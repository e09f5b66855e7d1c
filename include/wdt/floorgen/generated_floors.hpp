#pragma once
/// Fresh test floors on demand: a --maps (or --tasks) entry "gen:N[:SEED]" stands for N floors
/// generated with the test topologies (l_shape, u_shape, apartment in turn; wdt/mapgen), each
/// with 10 targets chosen by category with the tracer (wdt/floorgen/target_choice.hpp). Floor i
/// of SEED is the same whatever N is (gen:5 is the start of gen:20), and its name
/// "g<SEED>-<i, 3 digits>" (g0-001) never collides with the shipped maps A..U.
///
/// Generated floors are kept under <cache>/floors/<name>/ (mesh, map file, picture, key): a later
/// run reuses them when the generator gives the same mesh and the tracer settings are the same
/// (checked, not assumed); their fields are cached like any map's.
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "wdt/mapgen/generator.hpp"
#include "wdt/rf/tracer.hpp"

namespace wdt {

class ThreadPool;

/// What a "gen:N[:SEED]" entry asks for.
struct GeneratedFloorsRequest {
  int count = 0;           ///< N, 1..kMaxGeneratedFloors
  std::uint64_t seed = 0;  ///< SEED, 0..2^63-1 (default 0)
};
inline constexpr int kMaxGeneratedFloors = 1000;
/// Generator attempts per floor before giving up (an attempt whose layout cannot hold the 10
/// categorised targets is replaced by the next one, deterministically).
inline constexpr int kMaxFloorAttempts = 20;

/// nullopt when the entry does not start with "gen:"; a malformed one ("gen:", "gen:0",
/// "gen:3:x") throws Error naming `option` and the problem.
std::optional<GeneratedFloorsRequest> parse_generated_floors(std::string_view entry,
                                                             const std::string& option = "--maps");

/// "g<SEED>-<index + 1, 3 digits>", index 0-based.
std::string generated_floor_name(std::uint64_t seed, int index);
/// The test topologies in turn: l_shape, u_shape, apartment.
Topology generated_floor_topology(int index);
/// The generator seed of one attempt at floor `index` of `seed` (never a catalog seed).
std::uint64_t generated_floor_seed(std::uint64_t seed, int index, int attempt);
/// The layout of one attempt (candidate targets, not yet categorised), named and split "test".
GeneratedMap generate_test_floor(std::uint64_t seed, int index, int attempt);

/// A generated floor ready to load.
struct GeneratedFloor {
  std::string name;
  std::filesystem::path dir;   ///< its folder under the cache
  std::filesystem::path yaml;  ///< the map file (10 categorised targets)
  int attempt = 0;             ///< which generator attempt it is
  bool from_cache = false;
};

/// Floor `index` of `seed`: from floors_dir/<name>/ when valid, else generated, its targets
/// chosen with a tracer of `tracer` settings, and written there atomically (several processes
/// may prepare the same floor at once). log (optional) gets the target choice's lines.
GeneratedFloor prepare_generated_floor(std::uint64_t seed, int index, const std::filesystem::path& floors_dir,
                                       const TracerConfig& tracer, ThreadPool& pool,
                                       const std::function<void(const std::string&)>& log = {});

/// Map entries with every "gen:N[:SEED]" replaced by the map files of its floors (prepared under
/// floors_dir); other entries unchanged, duplicates dropped, order kept. Appends the prepared
/// floors to *floors when given. progress: a progress line while floors are generated.
std::vector<std::string> expand_generated_maps(const std::vector<std::string>& entries,
                                               const std::filesystem::path& floors_dir,
                                               const TracerConfig& tracer, ThreadPool& pool, bool progress,
                                               std::vector<GeneratedFloor>* floors = nullptr,
                                               const std::string& option = "--maps");

/// Copies a generated floor's files (<name>.obj, .mtl, .yaml, .png) into dir (created), each
/// atomically. The map file names its mesh relatively, so the copy loads on its own.
void write_generated_floor(const GeneratedFloor& floor, const std::filesystem::path& dir);

}  // namespace wdt
