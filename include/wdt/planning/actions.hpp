#pragma once
/// The robot's primitive actions and their noise-free kinematics (docs/simulator.md).
///
/// Sign convention (stated once, used everywhere): headings are counter-clockwise from +x;
/// kLeft turns by +10 deg (counter-clockwise), kRight by -10 deg (clockwise), kForward moves
/// 0.25 m along the current heading.
#include <cstdint>

#include "wdt/geometry/types.hpp"

namespace wdt {

/// Primitive action. The values are stable (used in files and bindings).
enum class Action : std::uint8_t { kForward = 0, kLeft = 1, kRight = 2 };

inline constexpr double kForwardStep = 0.25;        ///< m per kForward
inline constexpr double kTurnStep = deg2rad(10.0);  ///< rad per kLeft / kRight
inline constexpr int kHeadingCount = 36;            ///< headings reachable from one start by turns

/// 'F', 'L' or 'R'.
inline char action_char(Action a) {
  return a == Action::kForward ? 'F' : (a == Action::kLeft ? 'L' : 'R');
}

/// The pose after an action under exact, noise-free kinematics (odometry or world frame, the
/// same one in and out); phi of the result is wrapped to (-pi, pi]. No collision check.
inline Pose2 apply_action(const Pose2& p, Action a, double forward = kForwardStep,
                          double turn = kTurnStep) {
  switch (a) {
    case Action::kForward:
      return {p.x + forward * std::cos(p.phi), p.y + forward * std::sin(p.phi), p.phi};
    case Action::kLeft:
      return {p.x, p.y, wrap_angle(p.phi + turn)};
    case Action::kRight:
      return {p.x, p.y, wrap_angle(p.phi - turn)};
  }
  return p;
}

}  // namespace wdt
