#pragma once
/// Choosing a floor's 10 categorised targets with the tracer (what wdt_targets writes into the
/// shipped maps, and what generated test floors get): targets 1-3 LOS, 4-6 1-NLOS, 7-10 2+-NLOS
/// as seen from the fixed start.
///
/// Reciprocity makes it cheap: one grid trace with the transmitter at the start (robot antenna
/// height) and receivers at every free cell at the target antenna height gives the link state
/// from the start for every candidate cell at once. Within each category the targets are drawn by
/// randomised farthest-point sampling (seeded from the map name) among cells that are reachable,
/// not in outage (3 dB margin), have all 8 neighbours free, and lie >= 3 m from the start and from
/// every chosen target; each choice is then verified with a forward trace (Tx at the target, Rx
/// at the start) and rejected if the link state differs.
#include <functional>
#include <string>
#include <vector>

#include "wdt/rf/tracer.hpp"
#include "wdt/scene/map_file.hpp"

namespace wdt {

class ThreadPool;

/// Targets per category (LOS, 1-NLOS, 2+-NLOS): 3, 3, 4.
inline constexpr int kTargetsPerCategory[3] = {3, 3, 4};

/// The 10 targets of a plan (ids 1..10 in category order). Deterministic in the plan (its name
/// seeds the draws) for any pool size. log (optional) receives one line per chosen target and a
/// summary. Throws Error naming the map file when a category cannot be filled.
std::vector<Target> choose_categorised_targets(const FloorPlan& plan, const Tracer& tracer, ThreadPool& pool,
                                               const std::function<void(const std::string&)>& log = {});

}  // namespace wdt
