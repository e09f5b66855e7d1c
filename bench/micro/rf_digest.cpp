// rf_digest: per target of the given maps, a digest of every exact path the tracer finds (all
// TracedPath fields, bit for bit, in cell order) and one of the wireless field (trace_field: every
// channel member and the SNR ascent). A speed change of the tracer must leave every line
// unchanged: build this tool before and after and diff the outputs
//   build/release/bench/micro/rf_digest maps/P.yaml maps/A.yaml > after.txt
// Thread count (WDT_RF_DIGEST_THREADS, default 2) must not matter either. --reception-factor F
// traces with TracerConfig::reception_factor = F instead of the default (to see which paths a
// narrower or wider reception sphere loses or adds; docs/physics.md, "Speed").
//
// rf_digest --tolerance MAP.yaml...: the approximate mode (TracerConfig::tabulated_coefficients)
// against the exact one (the default, whose digests above are main's bit for bit), per target,
// on the detected paths a field keeps: the same set of paths except ones within 1e-4 dB of the
// detection threshold, every matched path's SNR within 1e-4 dB, delay, AoA and AoD within 1e-9
// relative. Prints the worst differences per target; exit 1 on any violation.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "wdt/core/error.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/rf/field_builder.hpp"

namespace {

/// FNV-1a over raw bytes: any bit of any path changes it.
struct Digest {
  std::uint64_t h = 0xcbf29ce484222325ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 0x100000001b3ull;
  }
  template <class T>
  void add(const T& v) { add(&v, sizeof v); }
};

void digest_path(Digest& d, const wdt::TracedPath& p) {
  d.add(p.n_interactions);
  for (int i = 0; i < p.n_interactions + 2; ++i) {
    const wdt::Vec3& v = p.points[static_cast<std::size_t>(i)];
    d.add(v.x()), d.add(v.y()), d.add(v.z());
  }
  for (int i = 0; i < p.n_interactions; ++i) {
    const auto k = static_cast<std::size_t>(i);
    d.add(static_cast<int>(p.kinds[k]));
    d.add(p.ids[k]);
    d.add(p.thickness[k]);
  }
  d.add(p.length_m), d.add(p.delay_s), d.add(p.interaction_loss_db), d.add(p.snr_db);
  d.add(p.aoa), d.add(p.aod);
}

void digest_field(Digest& d, const wdt::WirelessField& f) {
  for (const wdt::Channel& c : f.channels()) {
    d.add(c.n_paths), d.add(c.link_state), d.add(c.outage), d.add(c.total_snr_db), d.add(c.n_detected);
    for (const wdt::Path& p : c.paths) {
      d.add(p.snr_db), d.add(p.aoa), d.add(p.aod), d.add(p.delay_s), d.add(p.length_m);
      d.add(p.interactions), d.add(p.reflections), d.add(p.transmissions), d.add(p.diffractions);
      d.add(p.kinds);
    }
  }
  for (const auto a : f.ascent()) d.add(a);
}

/// The detected paths of every cell (trace_field's view), each cell's sorted by interaction
/// sequence so that two modes' lists can be merged.
std::vector<std::vector<wdt::TracedPath>> detected_paths(const wdt::Tracer& tracer, const wdt::Vec3& tx,
                                                         const wdt::GridSpec& spec, double rx_z,
                                                         const std::vector<std::uint8_t>& mask,
                                                         wdt::ThreadPool& pool) {
  std::vector<std::vector<wdt::TracedPath>> out(spec.size());
  tracer.trace_grid_visit(
      tx, spec, rx_z, mask, pool,
      [&](std::size_t cell, std::span<wdt::TracedPath> p) { out[cell].assign(p.begin(), p.end()); }, nullptr,
      nullptr, true);
  for (auto& cell : out) std::sort(cell.begin(), cell.end(), wdt::interaction_sequence_less);
  return out;
}

double relative(double a, double b) {
  return a == b ? 0.0 : std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

constexpr double kSnrTolDb = 1e-4, kGeometryTol = 1e-9;

/// Tolerance mode; returns the number of violations.
int tolerance(const wdt::FloorPlan& plan, const std::vector<std::uint8_t>& mask, wdt::ThreadPool& pool,
              const wdt::TracerConfig& config) {
  wdt::TracerConfig approx_cfg = config;
  approx_cfg.tabulated_coefficients = true;
  const wdt::Tracer exact(plan.scene, config), approx(plan.scene, approx_cfg);
  const double threshold = exact.config().radio.detection_snr_db;
  const wdt::GridSpec& spec = plan.grid.spec();
  int violations = 0;
  for (std::size_t t = 0; t < plan.spec.targets.size(); ++t) {
    const wdt::Vec3 tx = wdt::tx_position(plan, plan.spec.targets[t].position);
    const auto a = detected_paths(exact, tx, spec, wdt::rx_height_z(plan), mask, pool);
    const auto b = detected_paths(approx, tx, spec, wdt::rx_height_z(plan), mask, pool);
    std::size_t matched = 0, near_threshold = 0, bad = 0;
    double worst_db = 0.0, worst_geometry = 0.0;
    auto unmatched = [&](const wdt::TracedPath& p) {
      if (std::abs(p.snr_db - threshold) <= kSnrTolDb) ++near_threshold;
      else ++bad;
    };
    for (std::size_t c = 0; c < a.size(); ++c) {
      std::size_t i = 0, j = 0;
      while (i < a[c].size() || j < b[c].size()) {
        if (j == b[c].size() || (i < a[c].size() && wdt::interaction_sequence_less(a[c][i], b[c][j]))) {
          unmatched(a[c][i++]);
        } else if (i == a[c].size() || wdt::interaction_sequence_less(b[c][j], a[c][i])) {
          unmatched(b[c][j++]);
        } else {
          const wdt::TracedPath &p = a[c][i++], &q = b[c][j++];
          ++matched;
          const double db = std::abs(p.snr_db - q.snr_db);
          const double geo =
              std::max({relative(p.delay_s, q.delay_s), relative(p.aoa, q.aoa), relative(p.aod, q.aod)});
          worst_db = std::max(worst_db, db);
          worst_geometry = std::max(worst_geometry, geo);
          if (!(db <= kSnrTolDb) || !(geo <= kGeometryTol)) ++bad;
        }
      }
    }
    std::printf("%s target %zu: %zu paths matched, worst |dSNR| %.3g dB, worst relative delay/angle %.3g, "
                "%zu unmatched within %.0e dB of the threshold, %zu violations\n",
                plan.spec.name.c_str(), t, matched, worst_db, worst_geometry, near_threshold, kSnrTolDb, bad);
    std::fflush(stdout);
    violations += static_cast<int>(bad);
  }
  return violations;
}

}  // namespace

int main(int argc, char** argv) {
  // Options first, then the maps.
  bool tolerance_mode = false;
  wdt::TracerConfig config;
  int first_map = 1;
  for (; first_map < argc && std::strncmp(argv[first_map], "--", 2) == 0; ++first_map) {
    if (std::strcmp(argv[first_map], "--tolerance") == 0) {
      tolerance_mode = true;
    } else if (std::strcmp(argv[first_map], "--reception-factor") == 0) {
      if (first_map + 1 == argc) {
        std::fprintf(stderr, "rf_digest: --reception-factor needs a value\n");
        return 2;
      }
      char* end = nullptr;
      config.reception_factor = std::strtod(argv[++first_map], &end);
      try {
        if (end == argv[first_map] || *end != '\0') throw wdt::Error("not a number");
        config.validate();
      } catch (const std::exception& e) {
        std::fprintf(stderr, "rf_digest: --reception-factor %s: %s\n", argv[first_map], e.what());
        return 2;
      }
    } else {
      std::fprintf(stderr, "rf_digest: unknown option %s\n", argv[first_map]);
      return 2;
    }
  }
  if (first_map >= argc) {
    std::fprintf(stderr, "usage: rf_digest [--tolerance] [--reception-factor F] MAP.yaml...\n");
    return 2;
  }
  const char* env = std::getenv("WDT_RF_DIGEST_THREADS");
  wdt::ThreadPool pool(env != nullptr ? static_cast<std::size_t>(std::atoi(env)) : 2);
  if (tolerance_mode) {
    int violations = 0;
    for (int a = first_map; a < argc; ++a) {
      const wdt::FloorPlan plan = wdt::load_floor_plan(argv[a], wdt::LoadOptions{false});
      const wdt::GridSpec& spec = plan.grid.spec();
      std::vector<std::uint8_t> mask(spec.size(), 0);
      for (std::size_t i = 0; i < mask.size(); ++i)
        mask[i] = plan.grid.cells().data()[i] == wdt::CellState::kFree ? 1 : 0;
      violations += tolerance(plan, mask, pool, config);
    }
    std::printf("%s: %d violations\n", violations == 0 ? "within tolerance" : "OUT OF TOLERANCE", violations);
    return violations == 0 ? 0 : 1;
  }
  for (int a = first_map; a < argc; ++a) {
    const wdt::FloorPlan plan = wdt::load_floor_plan(argv[a], wdt::LoadOptions{false});
    const wdt::Tracer tracer(plan.scene, config);
    const wdt::GridSpec& spec = plan.grid.spec();
    std::vector<std::uint8_t> mask(spec.size(), 0);
    for (std::size_t i = 0; i < mask.size(); ++i)
      mask[i] = plan.grid.cells().data()[i] == wdt::CellState::kFree ? 1 : 0;
    for (std::size_t t = 0; t < plan.spec.targets.size(); ++t) {
      const wdt::Vec3 tx = wdt::tx_position(plan, plan.spec.targets[t].position);
      const auto paths = tracer.trace_grid(tx, spec, wdt::rx_height_z(plan), mask, pool);
      Digest d;
      std::size_t n = 0;
      for (std::size_t c = 0; c < paths.size(); ++c) {
        d.add(c);
        d.add(paths[c].size());
        for (const wdt::TracedPath& p : paths[c]) digest_path(d, p);
        n += paths[c].size();
      }
      Digest fd;
      digest_field(fd, wdt::trace_field(tracer, plan.grid, tx, wdt::rx_height_z(plan), pool));
      std::printf("%s target %zu: %zu paths, digest %016llx, field digest %016llx\n",
                  plan.spec.name.c_str(), t, n, static_cast<unsigned long long>(d.h),
                  static_cast<unsigned long long>(fd.h));
      std::fflush(stdout);
    }
  }
  return 0;
}
