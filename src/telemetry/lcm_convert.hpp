#pragma once
/// Conversions between the wdt record types and the generated wdt_lcm messages (internal).
#include <cstdint>
#include <string>

#include "wdt/eval/records.hpp"
#include "wdt_lcm/episode_t.hpp"
#include "wdt_lcm/progress_t.hpp"
#include "wdt_lcm/step_t.hpp"

namespace wdt::detail {

/// Microseconds since the Unix epoch (the utime of every message).
std::int64_t lcm_utime_now();

/// progress_t of `progress`, stamped `utime` (us since the epoch).
wdt_lcm::progress_t to_lcm(const RunProgress& progress, std::int64_t utime);
/// episode_t summary of `record`, stamped `utime`.
wdt_lcm::episode_t to_lcm(const EpisodeRecord& record, std::int64_t utime);
/// step_t of `state`, stamped `utime`.
wdt_lcm::step_t to_lcm(const StepState& state, std::int64_t utime);

/// One human-readable line for a message received on a WDT channel, or an empty string when the
/// channel is not a WDT one or the data does not decode as its type.
std::string format_telemetry_line(const std::string& channel, const void* data, int size);

}  // namespace wdt::detail
