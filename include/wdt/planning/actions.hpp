#pragma once
/// The robot's primitive actions and their noise-free kinematics (docs/simulator.md).
///
/// Sign convention (stated once, used everywhere): headings are counter-clockwise from +x;
/// kLeft turns by +turn (counter-clockwise), kRight by -turn (clockwise), kForward moves forward
/// along the current heading. The step sizes live in one place, ActionSteps (SimConfig::steps),
/// and every planner takes them as a parameter: the NPL denominator counts the robot's own actions.
#include <cmath>
#include <cstdint>
#include <string>

#include "wdt/core/error.hpp"
#include "wdt/geometry/types.hpp"

namespace wdt {

/// Primitive action. The values are stable (used in files and bindings).
enum class Action : std::uint8_t { kForward = 0, kLeft = 1, kRight = 2 };

/// Sizes of the primitive actions (docs/simulator.md: 0.25 m, 10 deg).
struct ActionSteps {
  double forward = 0.25;         ///< m per kForward
  double turn = deg2rad(10.0);   ///< rad per kLeft / kRight

  /// Headings reachable from one start by turns: 2 pi / turn (36 for 10 deg).
  int heading_count() const { return static_cast<int>(std::lround(2.0 * kPi / turn)); }

  /// Throws Error naming `<prefix>.forward_step` / `<prefix>.turn_step` unless forward > 0 and the
  /// turn divides 360 deg into a whole number (3..255) of headings: the fewest-actions search (the
  /// NPL denominator) works on that heading lattice.
  void validate(const std::string& prefix = "steps") const {
    require(std::isfinite(forward) && forward > 0.0, "", prefix + ".forward_step", "must be a finite value > 0 (m)");
    require(std::isfinite(turn) && turn > 0.0 && turn < kPi, "", prefix + ".turn_step", "must be in (0, pi) rad");
    const int n = heading_count();
    require(n >= 3 && n <= 255 && std::abs(n * turn - 2.0 * kPi) <= 1e-9, "", prefix + ".turn_step",
            "must divide 360 deg into a whole number of headings (e.g. 10 deg: 36), got " +
                std::to_string(rad2deg(turn)) + " deg");
  }
};

/// 'F', 'L' or 'R'.
inline char action_char(Action a) {
  return a == Action::kForward ? 'F' : (a == Action::kLeft ? 'L' : 'R');
}

/// The pose after an action under exact, noise-free kinematics (odometry or world frame, the
/// same one in and out); phi of the result is wrapped to (-pi, pi]. No collision check.
inline Pose2 apply_action(const Pose2& p, Action a, const ActionSteps& steps) {
  switch (a) {
    case Action::kForward:
      return {p.x + steps.forward * std::cos(p.phi), p.y + steps.forward * std::sin(p.phi), p.phi};
    case Action::kLeft:
      return {p.x, p.y, wrap_angle(p.phi + steps.turn)};
    case Action::kRight:
      return {p.x, p.y, wrap_angle(p.phi - steps.turn)};
  }
  return p;
}

}  // namespace wdt
