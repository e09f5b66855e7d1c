#pragma once
/// Building, caching and summarising wireless fields (docs/physics.md).
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "wdt/rf/field.hpp"
#include "wdt/rf/materials.hpp"
#include "wdt/rf/tracer.hpp"
#include "wdt/scene/floor_grid.hpp"
#include "wdt/scene/map_file.hpp"

namespace wdt {

class ThreadPool;
class Progress;

/// Transmitter position for a floor position: (x, y, floor_z + spec.tx_height), metres.
Vec3 tx_position(const FloorPlan& plan, const Vec2& xy);
/// Receiver antenna height of a plan: floor_z + spec.rx_height, metres.
double rx_height_z(const FloorPlan& plan);

/// Traces the channel at the centre of every free cell of the floor grid (receiver at height
/// rx_z), then the SNR ascent directions. Bit-identical for any pool size. progress (optional)
/// is ticked once per free cell.
WirelessField trace_field(const Scene& scene, const FloorGrid& grid, const Vec3& tx, double rx_z,
                          const TracerConfig& config, ThreadPool& pool,
                          Progress* progress = nullptr, TraceCounters* counters = nullptr);
/// Same, reusing a tracer built for the scene (its config is used).
WirelessField trace_field(const Tracer& tracer, const FloorGrid& grid, const Vec3& tx, double rx_z,
                          ThreadPool& pool, Progress* progress = nullptr,
                          TraceCounters* counters = nullptr);

/// Fills field.ascent(): per traced cell, the world azimuth (rad) of the direction to the
/// 8-neighbour (traced) with the largest total-SNR increase (raw dB difference, not divided by
/// the 1 or sqrt 2 cell distance, as the paper's finite differences over mesh points); NaN if
/// no neighbour is stronger. Ties keep the first in the order E, NE, N, NW, W, SW, S, SE.
void compute_snr_ascent(WirelessField& field);

/// Fills field.ascent() at a coarser scale than compute_snr_ascent: per traced cell, the world
/// azimuth (rad) of the central-difference gradient of the total SNR (dB) after a normalised
/// Gaussian blur of standard deviation sigma_m over the traced non-outage cells (kernel radius
/// ceil(3 sigma) cells, at least 1). NaN at outage cells, where a 4-neighbour of the difference
/// is not such a cell, or where the gradient is zero. Throws Error unless sigma_m > 0 and finite.
/// Why: at one cell the 8-neighbour ascent follows the field's small-scale structure
/// (docs/results.md "The paper's claims, tested").
void compute_blurred_snr_ascent(WirelessField& field, double sigma_m);

/// Summary statistics of a field.
struct FieldStats {
  std::size_t cells = 0;                ///< traced cells
  std::size_t los = 0, nlos1 = 0, nlos2 = 0;  ///< detected link states (outage not included)
  std::size_t outage = 0;               ///< no detected path
  /// Mean over 1-NLOS cells of total SNR minus the total SNR of the nearest (Euclidean, cell
  /// centres) non-outage 2+-NLOS cell, dB; NaN if either set is empty. Paper: 25.2 dB.
  double mean_drop_nlos1_to_nlos2_db = 0.0;
  std::size_t adjacent_pairs = 0;       ///< 4-adjacent cell pairs both LOS or 1-NLOS
  double adjacent_within_3db = 0.0;     ///< share of those pairs with |delta total SNR| <= 3 dB
  double mean_total_snr_db = 0.0;       ///< over non-outage cells
  double max_total_snr_db = 0.0;        ///< over non-outage cells
  double mean_detected_paths = 0.0;     ///< Channel::n_detected averaged over traced cells
  // Sums behind the means, so that the statistics of several fields can be pooled exactly.
  std::size_t drop_cells = 0;           ///< 1-NLOS cells in the drop mean
  double drop_sum_db = 0.0;
  std::size_t adjacent_within = 0;      ///< pairs within 3 dB
  std::size_t detected_paths = 0;       ///< sum of Channel::n_detected
  double snr_sum_db = 0.0;              ///< sum of total SNR over non-outage cells
};
FieldStats field_stats(const WirelessField& field);
/// Statistics of several fields (e.g. a map's ten targets) as if they were one: counts and sums
/// added, means recomputed from the sums, max of the maxima.
FieldStats pool_field_stats(const std::vector<FieldStats>& parts);

/// Version of the cache file layout (bump on any change of layout or of tracer physics).
/// 3: path kinds and counts, n_detected; 4: layered materials (panel and shell assemblies traced
/// with their stacks).
inline constexpr std::uint32_t kFieldCacheVersion = 4;

/// Cache key: scene content hash, Tx position, rx height, every tracer and radio setting, the
/// material and assembly table at the radio frequency (material_assembly()), the grid spec and
/// which cells are traced, and kFieldCacheVersion.
std::uint64_t field_cache_key(const Scene& scene, const FloorGrid& grid, const Vec3& tx,
                              double rx_z, const TracerConfig& config);
/// Hash of an assembly table (assembly_table()): every kind, layer permittivity and thickness.
std::uint64_t hash_assemblies(const std::vector<Assembly>& table, std::uint64_t seed);

/// Writes a field atomically in the versioned, checksummed binary format (docs/physics.md).
void save_field(const std::filesystem::path& file, const WirelessField& field, std::uint64_t key);
/// Reads a field written by save_field. Returns nullopt (with the reason in *why) when the file
/// is missing, truncated, corrupt (checksum), of another version, or of another key; never
/// returns a field it has not fully validated.
std::optional<WirelessField> load_field(const std::filesystem::path& file, std::uint64_t key,
                                        std::string* why = nullptr);

/// Where load_or_trace_field keeps a (plan, tx, config) field: <cache_dir>/field_<key hex>.wdtf.
std::filesystem::path field_cache_path(const std::filesystem::path& cache_dir, std::uint64_t key);

/// The field of a plan for a Tx at floor position tx_xy: from the cache when a valid entry
/// exists, else traced and written to the cache (cache_dir empty: no cache; a cache that cannot
/// be written gives one warning per process and the traced field). *from_cache (if
/// given) says which happened.
WirelessField load_or_trace_field(const FloorPlan& plan, const Vec2& tx_xy,
                                  const TracerConfig& config,
                                  const std::filesystem::path& cache_dir, ThreadPool& pool,
                                  Progress* progress = nullptr, bool* from_cache = nullptr);

}  // namespace wdt
