#pragma once
/// The robot's sensors (docs/simulator.md): wireless measurement, horizontal depth fan, RGB camera
/// and the camera's target detector. Pure functions of immutable inputs plus an Rng where noisy.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "wdt/core/rng.hpp"
#include "wdt/geometry/types.hpp"
#include "wdt/mapping/depth_scan.hpp"
#include "wdt/rf/field.hpp"
#include "wdt/scene/scene.hpp"
#include "wdt/sim/config.hpp"
#include "wdt/sim/observation.hpp"

namespace wdt {

/// What the robot's receiver reports. Feature layout: the observation's wireless group
/// (wdt/sim/observation.hpp): AoA of paths 1..5 from obs::kAoa (rad, relative to the robot's true
/// heading, CCW positive, wrapped to (-pi, pi]), AoD from obs::kAod (rad, world azimuth leaving
/// the Tx, reported by the Tx), SNR from obs::kSnr (dB). Invalid paths (mask 0) have all three
/// features 0. total_snr_db is -100 in outage.
struct WirelessObservation {
  std::array<float, kWirelessFeatures> features{};
  std::array<float, kMaxPaths> mask{};  ///< 1 for a valid (detected) path
  float total_snr_db = -100.0f;
  bool outage = true;                   ///< no detected path, or the cell was not traced
};

/// The field's channel at the true position's cell with Gaussian noise (SNR: noise.snr_db; AoA and
/// AoD: angle_los for a 0-interaction path, angle_nlos otherwise). Outside a traced cell: outage.
/// Draws from rng only for valid paths (3 per path) and the total SNR (1), in that order.
WirelessObservation observe_wireless(const WirelessField& field, const Pose2& true_pose,
                                     const WirelessNoise& noise, Rng& rng);

/// Casts the depth fan from the true pose at floor_z + config.height into scan (cleared first).
/// Beam i has angle -fov/2 + i fov/(beams-1) relative to the heading (a single beam: 0).
void cast_depth_scan(const Scene& scene, const Pose2& true_pose, double floor_z,
                     const DepthConfig& config, DepthScan& scan);

/// An RGB image with per-pixel horizontal range. Row-major, row 0 at the top, column 0 at the left.
struct CameraImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;   ///< width * height * 3, R G B
  std::vector<float> range;        ///< width * height, horizontal distance to the surface, m (inf: none)
};

/// The target marker the camera sees: a vertical cylinder (world frame, m).
struct TargetMarker {
  Vec2 position{0, 0};
  double z_lo = 0.0, z_hi = 1.5;   ///< floor to the Tx height
  double radius = 0.15;
};

/// Renders the scene from the true pose (camera at floor_z + mount_height): per-material Lambert
/// colours lit from the camera, the marker in saturated magenta (intersected analytically).
/// image is resized as needed (no allocation when reused).
void render_camera(const Scene& scene, const Pose2& true_pose, double floor_z,
                   const TargetMarker& marker, const CameraConfig& config, CameraImage& image);

/// The detector's share of render_camera: only the columns whose rays can meet the marker's
/// cylinder (all their rows) and, if range_row is in the image, that row in full; every other
/// pixel black with infinite range. detect_target finds in it exactly what it finds in the full
/// image (no other pixel can be magenta), at a tenth of the rays or less.
void render_camera_for_detection(const Scene& scene, const Pose2& true_pose, double floor_z,
                                 const TargetMarker& marker, const CameraConfig& config, CameraImage& image,
                                 int range_row);

/// A detection of the target in a camera image.
struct TargetDetection {
  double bearing = 0.0;  ///< rad, relative to the camera heading, CCW (left) positive
  double range = 0.0;    ///< m, horizontal, to the marker's axis (median blob range + radius)
  int pixels = 0;        ///< blob size
};

/// OpenCV colour threshold (the marker's magenta) + connected blobs; the largest blob of at least
/// config.min_blob_pixels gives the detection; nullopt when none (occluded or out of view).
std::optional<TargetDetection> detect_target(const CameraImage& image, const CameraConfig& config);

/// Colour used for a material in the camera image (R, G, B).
std::array<std::uint8_t, 3> material_colour(Material m);

}  // namespace wdt
