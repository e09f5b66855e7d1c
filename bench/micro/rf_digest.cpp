// rf_digest: per target of the given maps, a digest of every exact path the tracer finds (all
// TracedPath fields, bit for bit, in cell order) and one of the wireless field (trace_field: every
// channel member and the SNR ascent). A speed change of the tracer must leave every line
// unchanged: build this tool before and after and diff the outputs
//   build/release/bench/micro/rf_digest maps/P.yaml maps/A.yaml > after.txt
// Thread count (WDT_RF_DIGEST_THREADS, default 2) must not matter either.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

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

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: rf_digest MAP.yaml...\n");
    return 2;
  }
  const char* env = std::getenv("WDT_RF_DIGEST_THREADS");
  wdt::ThreadPool pool(env != nullptr ? static_cast<std::size_t>(std::atoi(env)) : 2);
  for (int a = 1; a < argc; ++a) {
    const wdt::FloorPlan plan = wdt::load_floor_plan(argv[a], wdt::LoadOptions{false});
    const wdt::Tracer tracer(plan.scene, wdt::TracerConfig{});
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
