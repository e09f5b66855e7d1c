// RGB camera by Embree primary rays (through Scene::intersect) and the OpenCV target detector.
#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

#include "wdt/sim/sensors.hpp"

namespace wdt {

std::array<std::uint8_t, 3> material_colour(Material m) {
  // No palette entry is magenta-like (high R and B with low G), so the marker stays unique.
  switch (m) {
    case Material::kConcrete: return {150, 150, 145};
    case Material::kBrick: return {170, 85, 60};
    case Material::kPlasterboard: return {225, 220, 205};
    case Material::kWood: return {150, 105, 60};
    case Material::kGlass: return {120, 175, 200};
    case Material::kCeilingBoard: return {240, 240, 235};
    case Material::kMetal: return {185, 190, 200};
    case Material::kDrywallPartition: return {225, 220, 205};
    case Material::kSingleGlazing:
    case Material::kDoubleGlazing: return {120, 175, 200};
    case Material::kWoodDoor: return {135, 90, 50};
    case Material::kWoodShell: return {150, 105, 60};
  }
  return {128, 128, 128};
}

namespace {
/// Nearest t > 0 where origin + t dir meets the marker's side surface within its height; inf if none.
double hit_marker(const Vec3& o, const Vec3& d, const TargetMarker& m, Vec3* normal) {
  const double ox = o.x() - m.position.x(), oy = o.y() - m.position.y();
  const double a = d.x() * d.x() + d.y() * d.y();
  if (a < 1e-12) return std::numeric_limits<double>::infinity();
  const double b = 2.0 * (ox * d.x() + oy * d.y());
  const double c = ox * ox + oy * oy - m.radius * m.radius;
  const double disc = b * b - 4.0 * a * c;
  if (disc < 0.0) return std::numeric_limits<double>::infinity();
  const double sq = std::sqrt(disc);
  for (const double t : {(-b - sq) / (2.0 * a), (-b + sq) / (2.0 * a)}) {
    if (t <= 1e-6) continue;
    const double z = o.z() + t * d.z();
    if (z < m.z_lo || z > m.z_hi) continue;
    *normal = Vec3(ox + t * d.x(), oy + t * d.y(), 0.0) / m.radius;
    return t;
  }
  return std::numeric_limits<double>::infinity();
}
}  // namespace

namespace {
/// The camera's rays and the per-pixel shading shared by the full and the detection renders.
struct CameraRig {
  CameraRig(const Pose2& pose, double floor_z, const CameraConfig& config, int w, int h)
      : width(w),
        height(h),
        f(0.5 * w / std::tan(0.5 * config.hfov)),
        origin(pose.x, pose.y, floor_z + config.mount_height),
        fwd(std::cos(pose.phi), std::sin(pose.phi), 0.0),
        left(-fwd.y(), fwd.x(), 0.0) {}
  /// Horizontal image coordinate of column u (right of the axis), in focal lengths.
  double column_x(int u) const { return (u + 0.5 - 0.5 * width) / f; }
  void shade(const Scene& scene, const TargetMarker& marker, const CameraConfig& config, int u, int v,
             CameraImage& image) const {
    const double x = column_x(u);                     // right of the axis
    const double y = (0.5 * height - (v + 0.5)) / f;  // above the axis
    const Vec3 dir = (fwd - x * left + y * Vec3(0, 0, 1)).normalized();
    const RayHit hit = scene.valid() ? scene.intersect(origin, dir, 0.0, config.max_range) : RayHit{};
    Vec3 mn = Vec3::Zero();
    const double tm = hit_marker(origin, dir, marker, &mn);
    const auto pix = static_cast<std::size_t>(v * width + u);
    std::uint8_t* px = &image.rgb[3 * pix];
    const double horiz = std::hypot(dir.x(), dir.y());
    if (tm < config.max_range && (!hit.hit || tm < hit.t)) {
      // Lambert lit from the camera; never darker than half so the hue stays saturated magenta.
      const double s = 0.5 + 0.5 * std::abs(mn.dot(dir));
      px[0] = static_cast<std::uint8_t>(255.0 * s);
      px[1] = 0;
      px[2] = static_cast<std::uint8_t>(255.0 * s);
      image.range[pix] = static_cast<float>(tm * horiz);
    } else if (hit.hit) {
      const auto c = material_colour(hit.material);
      const double s = 0.25 + 0.75 * std::abs(hit.normal.dot(dir));
      for (int k = 0; k < 3; ++k) px[k] = static_cast<std::uint8_t>(c[static_cast<std::size_t>(k)] * s);
      image.range[pix] = static_cast<float>(hit.t * horiz);
    } else {
      px[0] = px[1] = px[2] = 0;
      image.range[pix] = std::numeric_limits<float>::infinity();
    }
  }
  int width, height;
  double f;
  Vec3 origin, fwd, left;
};

void size_image(const CameraConfig& config, CameraImage& image) {
  image.width = config.width;
  image.height = config.height;
  image.rgb.resize(static_cast<std::size_t>(config.width * config.height * 3));
  image.range.resize(static_cast<std::size_t>(config.width * config.height));
}
}  // namespace

void render_camera(const Scene& scene, const Pose2& true_pose, double floor_z,
                   const TargetMarker& marker, const CameraConfig& config, CameraImage& image) {
  size_image(config, image);
  const CameraRig rig(true_pose, floor_z, config, config.width, config.height);
  for (int v = 0; v < config.height; ++v)
    for (int u = 0; u < config.width; ++u) rig.shade(scene, marker, config, u, v, image);
}

void render_camera_for_detection(const Scene& scene, const Pose2& true_pose, double floor_z,
                                 const TargetMarker& marker, const CameraConfig& config, CameraImage& image,
                                 int range_row) {
  size_image(config, image);
  std::fill(image.rgb.begin(), image.rgb.end(), std::uint8_t{0});
  std::fill(image.range.begin(), image.range.end(), std::numeric_limits<float>::infinity());
  const CameraRig rig(true_pose, floor_z, config, config.width, config.height);
  // A ray meets the vertical cylinder only if its horizontal direction passes within the radius of
  // the axis: column u's rays all share the bearing -atan(x_u), whatever the row. The band of
  // such columns is widened by one column's angle on each side, so rounding never drops one.
  const Vec2 to(marker.position.x() - rig.origin.x(), marker.position.y() - rig.origin.y());
  const double dist = to.norm();
  const bool inside = dist <= marker.radius * 1.001;
  const double half = inside ? kPi : std::asin(marker.radius / dist) + config.hfov / config.width;
  const double bearing =
      std::atan2(rig.fwd.x() * to.y() - rig.fwd.y() * to.x(), rig.fwd.x() * to.x() + rig.fwd.y() * to.y());
  const bool in_reach = inside || dist - marker.radius < config.max_range;
  for (int u = 0; u < config.width; ++u) {
    const bool band = in_reach && std::abs(angle_diff(-std::atan(rig.column_x(u)), bearing)) <= half;
    if (band) {
      for (int v = 0; v < config.height; ++v) rig.shade(scene, marker, config, u, v, image);
    } else if (range_row >= 0 && range_row < config.height) {
      rig.shade(scene, marker, config, u, range_row, image);
    }
  }
}

std::optional<TargetDetection> detect_target(const CameraImage& image, const CameraConfig& config) {
  if (image.width <= 0 || image.height <= 0) return std::nullopt;
  // cv::Mat over the caller's bytes (no copy); channel order R, G, B as stored.
  const cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat mask;
  cv::inRange(rgb, cv::Scalar(100, 0, 100), cv::Scalar(255, 60, 255), mask);
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  int best = -1;
  int best_pixels = 0;
  cv::Mat blob = cv::Mat::zeros(mask.size(), CV_8U);
  for (std::size_t i = 0; i < contours.size(); ++i) {
    blob.setTo(0);
    cv::drawContours(blob, contours, static_cast<int>(i), cv::Scalar(255), cv::FILLED);
    blob &= mask;
    const int px = cv::countNonZero(blob);
    if (px > best_pixels) {
      best_pixels = px;
      best = static_cast<int>(i);
    }
  }
  if (best < 0 || best_pixels < config.min_blob_pixels) return std::nullopt;
  blob.setTo(0);
  cv::drawContours(blob, contours, best, cv::Scalar(255), cv::FILLED);
  blob &= mask;
  double sum_u = 0.0;
  std::vector<float> ranges;
  for (int v = 0; v < image.height; ++v) {
    const std::uint8_t* row = blob.ptr<std::uint8_t>(v);
    for (int u = 0; u < image.width; ++u) {
      if (row[u] == 0) continue;
      sum_u += u + 0.5;
      ranges.push_back(image.range[static_cast<std::size_t>(v * image.width + u)]);
    }
  }
  const double cu = sum_u / best_pixels;
  const double f = 0.5 * image.width / std::tan(0.5 * config.hfov);
  std::nth_element(ranges.begin(), ranges.begin() + static_cast<long>(ranges.size() / 2), ranges.end());
  TargetDetection d;
  d.bearing = std::atan((0.5 * image.width - cu) / f);
  d.range = static_cast<double>(ranges[ranges.size() / 2]) + config.marker_radius;
  d.pixels = best_pixels;
  return d;
}

}  // namespace wdt
