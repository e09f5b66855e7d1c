#include "wdt/floorgen/target_choice.hpp"

#include <algorithm>
#include <cstdio>

#include "wdt/core/error.hpp"
#include "wdt/core/rng.hpp"
#include "wdt/core/thread_pool.hpp"
#include "wdt/rf/field_builder.hpp"

namespace wdt {

namespace {

constexpr double kMinSeparation = 3.0;  // m: from the start and between targets
constexpr double kSnrMarginDb = 3.0;    // dB above detection at the start (reciprocal trace)
constexpr const char* kCategoryText[3] = {"LOS", "1-NLOS", "2+-NLOS"};

struct Cell {
  Vec2 p;
  double snr = 0.0;
};

}  // namespace

std::vector<Target> choose_categorised_targets(const FloorPlan& plan, const Tracer& tracer, ThreadPool& pool,
                                               const std::function<void(const std::string&)>& log) {
  const GridSpec& g = plan.grid.spec();
  const double floor_z = plan.grid.options().floor_z;
  const Vec2 start = plan.spec.start.position();
  const Vec3 tx_start(start.x(), start.y(), floor_z + plan.spec.rx_height);
  auto free_at = [&](int ix, int iy) {
    const GridIndex c{ix, iy};
    return g.contains(c) && plan.grid.cells().data()[g.linear(c)] == CellState::kFree;
  };
  std::vector<std::uint8_t> mask(g.size(), 0);
  for (std::size_t i = 0; i < g.size(); ++i) {
    const GridIndex c = g.unlinear(i);
    if (plan.reachable.data()[i] == 0) continue;
    bool ok = true;
    for (int dy = -1; dy <= 1 && ok; ++dy)
      for (int dx = -1; dx <= 1 && ok; ++dx) ok = free_at(c.ix + dx, c.iy + dy);
    if (ok && (g.center(c) - start).norm() >= kMinSeparation) mask[i] = 1;
  }
  // Reciprocal trace: Tx at the start, receivers at the targets' antenna height.
  auto paths = tracer.trace_grid(tx_start, g, floor_z + plan.spec.tx_height, mask, pool);
  std::vector<Cell> by_cat[3];
  for (std::size_t i = 0; i < g.size(); ++i) {
    if (mask[i] == 0) continue;
    const Channel ch = make_channel(std::move(paths[i]), tracer.config().radio);
    // Not in outage, with a 3 dB margin so that a small tracer change does not flip it.
    if (ch.outage || ch.total_snr_db < tracer.config().radio.detection_snr_db + kSnrMarginDb) continue;
    by_cat[static_cast<int>(ch.link_state)].push_back(Cell{g.center(g.unlinear(i)), ch.total_snr_db});
  }
  char line[256];
  if (log) {
    std::snprintf(line, sizeof line, "map %s: candidate cells LOS %zu, 1-NLOS %zu, 2+-NLOS %zu",
                  plan.spec.name.c_str(), by_cat[0].size(), by_cat[1].size(), by_cat[2].size());
    log(line);
  }
  Rng rng(derive_seed({"wdt_targets", plan.spec.name}));
  std::vector<Vec2> chosen{start};  // the start counts for the spreading, not as a target
  std::vector<Target> out;
  int forward = 0, rejected = 0;
  for (int cat = 0; cat < 3; ++cat) {
    std::vector<Cell>& cells = by_cat[cat];
    std::vector<std::uint8_t> dead(cells.size(), 0);
    for (int k = 0; k < kTargetsPerCategory[cat]; ++k) {
      bool done = false;
      while (!done) {
        // Distance of every live cell to the chosen set; draw among the cells at least half as
        // far as the farthest one (farthest-point sampling, randomised by the map's seed).
        std::vector<double> dist(cells.size(), 0.0);
        double best = 0.0;
        for (std::size_t i = 0; i < cells.size(); ++i) {
          if (dead[i] != 0) continue;
          double d = 1e300;
          for (const Vec2& c : chosen) d = std::min(d, (cells[i].p - c).norm());
          dist[i] = d;
          if (d < kMinSeparation)
            dead[i] = 1;
          else
            best = std::max(best, d);
        }
        std::vector<std::size_t> pool_idx;
        for (std::size_t i = 0; i < cells.size(); ++i)
          if (dead[i] == 0 && dist[i] >= 0.5 * best) pool_idx.push_back(i);
        if (pool_idx.empty())
          throw Error(plan.spec.file.string(), "targets",
                      "map " + plan.spec.name + ": cannot place " + std::to_string(kTargetsPerCategory[cat]) +
                          " " + kCategoryText[cat] + " targets (" + std::to_string(k) + " placed, " +
                          std::to_string(cells.size()) + " candidate cells)");
        const std::size_t pick = pool_idx[rng.below(pool_idx.size())];
        dead[pick] = 1;
        // Forward check: the target transmits, the robot receives at the start.
        const Vec3 tx = tx_position(plan, cells[pick].p);
        ++forward;
        const Channel ch = make_channel(tracer.trace(tx, Vec3(start.x(), start.y(), rx_height_z(plan))),
                                        tracer.config().radio);
        if (ch.outage || static_cast<int>(ch.link_state) != cat) {
          ++rejected;
          continue;
        }
        chosen.push_back(cells[pick].p);
        Target t;
        t.id = static_cast<int>(out.size()) + 1;
        t.position = cells[pick].p;
        t.category = static_cast<TargetCategory>(cat);
        out.push_back(t);
        if (log) {
          std::snprintf(line, sizeof line, "  %s%d (%.3f, %.3f) %s, %.1f dB at the start",
                        plan.spec.name.c_str(), t.id, t.position.x(), t.position.y(), kCategoryText[cat],
                        ch.total_snr_db);
          log(line);
        }
        done = true;
      }
    }
  }
  if (log) {
    std::snprintf(line, sizeof line, "  %d forward traces, %d rejected", forward, rejected);
    log(line);
  }
  return out;
}

}  // namespace wdt
