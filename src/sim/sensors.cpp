#include "wdt/sim/sensors.hpp"

#include <cmath>

namespace wdt {

WirelessObservation observe_wireless(const WirelessField& field, const Pose2& true_pose,
                                     const WirelessNoise& noise, Rng& rng) {
  WirelessObservation obs;
  const GridIndex g = field.spec().cell_of(true_pose.position());
  if (!field.has(g)) return obs;
  const Channel& ch = field.at(g);
  if (ch.outage || ch.n_paths == 0) return obs;
  obs.outage = false;
  const int n = std::min<int>(ch.n_paths, kMaxPaths);
  for (int i = 0; i < n; ++i) {
    const Path& p = ch.paths[static_cast<std::size_t>(i)];
    const double sa = p.interactions == 0 ? noise.angle_los : noise.angle_nlos;
    // The antenna turns with the robot: AoA is reported in the body frame of the true heading.
    const double aoa = wrap_angle(static_cast<double>(p.aoa) - true_pose.phi + sa * rng.normal());
    const double aod = wrap_angle(static_cast<double>(p.aod) + sa * rng.normal());
    const double snr = static_cast<double>(p.snr_db) + noise.snr_db * rng.normal();
    // The observation's wireless layout (wdt/sim/observation.hpp).
    obs.features[static_cast<std::size_t>(obs::kAoa + i)] = static_cast<float>(aoa);
    obs.features[static_cast<std::size_t>(obs::kAod + i)] = static_cast<float>(aod);
    obs.features[static_cast<std::size_t>(obs::kSnr + i)] = static_cast<float>(snr);
    obs.mask[static_cast<std::size_t>(i)] = 1.0f;
  }
  obs.total_snr_db =
      static_cast<float>(static_cast<double>(ch.total_snr_db) + noise.snr_db * rng.normal());
  return obs;
}

void cast_depth_scan(const Scene& scene, const Pose2& true_pose, double floor_z,
                     const DepthConfig& config, DepthScan& scan) {
  scan.angles.clear();
  scan.ranges.clear();
  scan.hit.clear();
  scan.max_range = config.max_range;
  const Vec3 origin(true_pose.x, true_pose.y, floor_z + config.height);
  const int n = config.beams;
  for (int i = 0; i < n; ++i) {
    const double rel = n == 1 ? 0.0 : -0.5 * config.fov + config.fov * i / (n - 1);
    const double a = true_pose.phi + rel;
    const RayHit h = scene.intersect(origin, Vec3(std::cos(a), std::sin(a), 0.0), 0.0,
                                     config.max_range);
    scan.add(rel, h.t, h.hit && h.t <= config.max_range);
  }
}

}  // namespace wdt
