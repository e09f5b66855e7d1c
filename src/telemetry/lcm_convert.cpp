#include "telemetry/lcm_convert.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>

#include "wdt/telemetry/publisher.hpp"

namespace wdt::detail {
namespace {

wdt_lcm::pose2_t to_lcm_pose(const Pose2& p) {
  wdt_lcm::pose2_t out;
  out.x = p.x;
  out.y = p.y;
  out.phi = p.phi;
  return out;
}

wdt_lcm::episode_key_t to_lcm_key(const EpisodeKey& key) {
  wdt_lcm::episode_key_t out;
  out.method = key.method;
  out.map = key.map;
  out.target_id = key.target_id;
  out.seed = key.seed;
  return out;
}

// Small enums travel as int8; clamp so a corrupt value cannot wrap into a valid one.
std::int8_t to_int8(int v) {
  return static_cast<std::int8_t>(std::clamp(v, -128, 127));
}

template <class Msg>
bool decode_as(const void* data, int size, Msg& msg) {
  return msg.decode(data, 0, size) == size;
}

std::string key_text(const wdt_lcm::episode_key_t& k) {
  return k.method + " " + k.map + std::to_string(k.target_id) + " seed " + std::to_string(k.seed);
}

}  // namespace

std::int64_t lcm_utime_now() {
  return std::chrono::duration_cast<std::chrono::microseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

wdt_lcm::progress_t to_lcm(const RunProgress& progress, std::int64_t utime) {
  wdt_lcm::progress_t out;
  out.utime = utime;
  out.version = wdt_lcm::progress_t::VERSION;
  out.done = progress.done;
  out.total = progress.total;
  out.elapsed_s = progress.elapsed_s;
  out.rate_per_s = progress.rate_per_s;
  out.eta_s = progress.eta_s;
  return out;
}

wdt_lcm::episode_t to_lcm(const EpisodeRecord& record, std::int64_t utime) {
  wdt_lcm::episode_t out;
  out.utime = utime;
  out.version = wdt_lcm::episode_t::VERSION;
  out.key = to_lcm_key(record.key);
  out.category = to_int8(record.category);
  out.success = record.success;
  out.actions = record.actions;
  out.fewest_actions = record.fewest_actions;
  out.npl = episode_npl(record);
  out.spl = episode_spl(record);
  out.collisions = record.collisions;
  out.final_distance = record.final_distance;
  out.wall_seconds = record.wall_seconds;

  const auto& tp = record.true_path;
  const auto& ep = record.estimated_path;
  out.n_poses = static_cast<std::int32_t>(tp.size());
  out.start_pose = to_lcm_pose(tp.empty() ? Pose2{} : tp.front());
  out.final_true_pose = to_lcm_pose(tp.empty() ? Pose2{} : tp.back());
  out.final_estimated_pose = to_lcm_pose(ep.empty() ? Pose2{} : ep.back());
  double length = 0.0;
  for (std::size_t i = 1; i < tp.size(); ++i) length += std::hypot(tp[i].x - tp[i - 1].x, tp[i].y - tp[i - 1].y);
  out.true_path_length_m = length;
  out.final_drift_m = (tp.empty() || ep.empty())
                          ? 0.0
                          : std::hypot(ep.back().x - tp.back().x, ep.back().y - tp.back().y);
  return out;
}

wdt_lcm::step_t to_lcm(const StepState& state, std::int64_t utime) {
  wdt_lcm::step_t out;
  out.utime = utime;
  out.version = wdt_lcm::step_t::VERSION;
  out.key = to_lcm_key(state.key);
  out.step = state.step;
  out.true_pose = to_lcm_pose(state.true_pose);
  out.estimated_pose = to_lcm_pose(state.estimated_pose);
  out.action = to_int8(state.action);
  // StepState::wireless is the observation's wireless group (wdt/sim/observation.hpp).
  for (int i = 0; i < kMaxPaths; ++i) {
    out.aoa_rad[i] = state.wireless[static_cast<std::size_t>(obs::kAoa + i)];
    out.aod_rad[i] = state.wireless[static_cast<std::size_t>(obs::kAod + i)];
    out.snr_db[i] = state.wireless[static_cast<std::size_t>(obs::kSnr + i)];
  }
  out.n_paths = to_int8(state.n_paths);
  out.link_state = to_int8(state.link_state);
  out.outage = state.outage;
  for (std::size_t i = 0; i < 5; ++i) {
    out.reflections[i] = to_int8(state.reflections[i]);
    out.transmissions[i] = to_int8(state.transmissions[i]);
    out.diffractions[i] = to_int8(state.diffractions[i]);
  }
  return out;
}

std::string format_telemetry_line(const std::string& channel, const void* data, int size) {
  char buf[512];
  if (channel == kTelemetryProgressChannel) {
    wdt_lcm::progress_t m{};
    if (!decode_as(data, size, m)) return {};
    std::snprintf(buf, sizeof buf,
                  "%s done=%lld total=%lld elapsed_s=%.3f rate_per_s=%.3f eta_s=%.3f",
                  kTelemetryProgressChannel, static_cast<long long>(m.done),
                  static_cast<long long>(m.total), m.elapsed_s, m.rate_per_s, m.eta_s);
    return buf;
  }
  if (channel == kTelemetryEpisodeChannel) {
    wdt_lcm::episode_t m{};
    if (!decode_as(data, size, m)) return {};
    std::snprintf(buf, sizeof buf,
                  "%s %s category=%d success=%d actions=%d fewest=%d npl=%.3f spl=%.3f "
                  "collisions=%d final_distance=%.3f drift=%.3f wall_s=%.4f",
                  kTelemetryEpisodeChannel, key_text(m.key).c_str(), m.category,
                  static_cast<int>(m.success), m.actions, m.fewest_actions, m.npl, m.spl,
                  m.collisions, m.final_distance, m.final_drift_m, m.wall_seconds);
    return buf;
  }
  if (channel == kTelemetryStepChannel) {
    wdt_lcm::step_t m{};
    if (!decode_as(data, size, m)) return {};
    static constexpr char kActions[] = "FLR";
    const char action = (m.action >= 0 && m.action < 3) ? kActions[m.action] : '?';
    std::snprintf(buf, sizeof buf,
                  "%s %s step=%d action=%c true=(%.3f,%.3f,%.3f) est=(%.3f,%.3f,%.3f) "
                  "snr0=%.2f n_paths=%d link=%d outage=%d",
                  kTelemetryStepChannel, key_text(m.key).c_str(), m.step, action, m.true_pose.x,
                  m.true_pose.y, m.true_pose.phi, m.estimated_pose.x, m.estimated_pose.y,
                  m.estimated_pose.phi, static_cast<double>(m.snr_db[0]), m.n_paths,
                  m.link_state, static_cast<int>(m.outage));
    return buf;
  }
  return {};
}

}  // namespace wdt::detail
