#pragma once
// Hand-made records shared by the telemetry tests and the udpm publisher helper. Every value is
// a closed-form function of the indices, so a receiver can check what it decoded.
#include <cmath>
#include <string>

#include "wdt/eval/records.hpp"

namespace wdt::test {

/// Episode i: method "m<i%3>", map "P", target 1 + i%10, seed i. True path
/// (0,0) -> (3,0) -> (3,4) (length 7 m) shifted by (i, 0); estimated path ends (0.3, 0.4) off the
/// true end (drift 0.5 m). actions = 10 + i, fewest = 8, success for even i.
inline EpisodeRecord make_record(int i) {
  EpisodeRecord r;
  r.key = {"m" + std::to_string(i % 3), "P", 1 + i % 10, i};
  r.category = i % 3;
  r.success = i % 2 == 0;
  r.actions = 10 + i;
  r.fewest_actions = 8;
  r.collisions = i % 4;
  r.final_distance = 0.25 * i;
  r.wall_seconds = 0.001 * i;
  const double dx = i;
  r.true_path = {{dx + 0, 0, 0}, {dx + 3, 0, 0.5}, {dx + 3, 4, 1.5}};
  r.estimated_path = {{dx + 0, 0, 0}, {dx + 3.1, 0, 0.5}, {dx + 3.3, 4.4, 1.4}};
  return r;
}

/// Step s of episode i: poses and the 15 wireless features are affine in (i, s).
inline StepState make_step(int i, int s) {
  StepState st;
  st.key = make_record(i).key;
  st.step = s;
  st.true_pose = {1.0 * i, 0.5 * s, 0.01 * s};
  st.estimated_pose = {1.0 * i + 0.1, 0.5 * s - 0.1, 0.01 * s + 0.02};
  st.action = s % 3;
  for (int k = 0; k < 15; ++k) st.wireless[static_cast<std::size_t>(k)] = static_cast<float>(100 * k + s);
  st.n_paths = s % 6;
  st.link_state = (i + s) % 3;
  st.outage = s % 7 == 0;
  for (std::size_t k = 0; k < 5; ++k) {
    st.reflections[k] = static_cast<std::uint8_t>((k + s) % 4);
    st.transmissions[k] = static_cast<std::uint8_t>((k + 2 * s) % 3);
    st.diffractions[k] = static_cast<std::uint8_t>((k + i) % 2);
  }
  return st;
}

/// Progress after episode i of n.
inline RunProgress make_progress(int i, int n) {
  RunProgress p;
  p.done = i + 1;
  p.total = n;
  p.elapsed_s = 0.5 * (i + 1);
  p.rate_per_s = 2.0;
  p.eta_s = 0.5 * (n - i - 1);
  return p;
}

/// Steps of one episode of `steps` steps that a limiter with every = k (> 0) admits.
inline int admitted_steps(int steps, int k) { return (steps + k - 1) / k; }

}  // namespace wdt::test
