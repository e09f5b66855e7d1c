#pragma once
/// Basic geometric types. World frame: x east, y north, z up, metres. Angles in radians,
/// counter-clockwise from +x (azimuth), wrapped to (-pi, pi].
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace wdt {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec3f = Eigen::Vector3f;

inline constexpr double kPi = std::numbers::pi;

/// Wraps an angle to (-pi, pi].
inline double wrap_angle(double a) {
  a = std::fmod(a + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}
/// Smallest signed difference a - b, in (-pi, pi].
inline double angle_diff(double a, double b) { return wrap_angle(a - b); }
inline constexpr double deg2rad(double d) { return d * kPi / 180.0; }
inline constexpr double rad2deg(double r) { return r * 180.0 / kPi; }

/// Azimuth of a direction in the horizontal plane.
inline double azimuth(const Vec3& d) { return std::atan2(d.y(), d.x()); }
inline double azimuth(const Vec2& d) { return std::atan2(d.y(), d.x()); }

/// Planar robot pose: position (m) and heading phi (rad, CCW from +x).
struct Pose2 {
  double x = 0.0, y = 0.0, phi = 0.0;
  Vec2 position() const { return {x, y}; }
};

/// Axis-aligned box.
struct Aabb3 {
  Vec3 lo{Vec3::Constant(1e300)}, hi{Vec3::Constant(-1e300)};
  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  bool empty() const { return (hi.array() < lo.array()).any(); }
};

}  // namespace wdt
