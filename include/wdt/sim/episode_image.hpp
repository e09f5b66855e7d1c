#pragma once
/// Top-down picture of an episode (or of several navigators' episodes on one task): floor grid,
/// the field's link states in light colours, trajectories, start and target. PNG via OpenCV.
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "wdt/geometry/types.hpp"
#include "wdt/rf/field.hpp"
#include "wdt/scene/floor_grid.hpp"

namespace wdt {

/// One trajectory to draw (world frame, m), with its colour (R, G, B) and legend label.
struct TrajectoryLayer {
  std::vector<Pose2> poses;
  std::array<std::uint8_t, 3> colour{0, 0, 255};
  std::string label;
  bool dashed = false;   ///< e.g. for estimated (odometry) trajectories
};

struct EpisodeImageOptions {
  int pixels_per_cell = 8;     ///< image scale
  bool legend = true;
};

/// Renders the picture as RGB bytes (height x width x 3, north up). field may be null (no
/// link-state colours). Sizes returned through width/height.
std::vector<std::uint8_t> render_episode_image(const FloorGrid& grid, const WirelessField* field,
                                               const Pose2& start, const Vec2& target,
                                               const std::vector<TrajectoryLayer>& layers,
                                               const EpisodeImageOptions& options, int* width,
                                               int* height);

/// Renders and writes a PNG atomically. Throws Error naming the file if it cannot be written.
void write_episode_image(const std::filesystem::path& file, const FloorGrid& grid,
                         const WirelessField* field, const Pose2& start, const Vec2& target,
                         const std::vector<TrajectoryLayer>& layers,
                         const EpisodeImageOptions& options = {});

}  // namespace wdt
