#include "wdt/sim/sensors.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "scene/embree_access.hpp"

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

namespace {
// Beam i's angle relative to the heading.
double beam_angle(const DepthConfig& config, int i) {
  const int n = config.beams;
  return n == 1 ? 0.0 : -0.5 * config.fov + config.fov * i / (n - 1);
}
}  // namespace

void cast_depth_scan(const Scene& scene, const Pose2& true_pose, double floor_z,
                     const DepthConfig& config, DepthScan& scan) {
  scan.angles.clear();
  scan.ranges.clear();
  scan.hit.clear();
  scan.max_range = config.max_range;
  const Vec3 origin(true_pose.x, true_pose.y, floor_z + config.height);
  // One rtcIntersect1 per beam, as Scene::intersect does, without its per-ray normal and material
  // look-ups. (Embree's 16-ray packets are not an option: on the test floors they miss the nearest
  // triangle for ~0.1 % of the beams, bench/README.md.)
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  const RTCScene rtc = detail::embree_scene(scene);
  const float tfar = config.max_range >= 1e30 ? std::numeric_limits<float>::infinity()
                                              : static_cast<float>(config.max_range);
  for (int i = 0; i < config.beams; ++i) {
    const double rel = beam_angle(config, i);
    const double a = true_pose.phi + rel;
    RTCRayHit rh = detail::make_ray_hit(origin, Vec3(std::cos(a), std::sin(a), 0.0), 0.0f, tfar);
    rtcIntersect1(rtc, &ctx, &rh);
    const bool hit = rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
    const double t = hit ? static_cast<double>(rh.ray.tfar) : 0.0;
    scan.add(rel, t, hit && t <= config.max_range);
  }
}

}  // namespace wdt
