#pragma once
/// The map the robot builds (docs/simulator.md): an OctoMap occupancy tree fed by depth fans, in the
/// robot's odometry frame, projected into the paper's 2-channel M x M grid at d = 0.25 m.
///
/// Projected layout (the `float* out` form): out[c * M * M + iy * M + ix], channel c = 0 obstacle
/// probability, c = 1 explored (0 or 1); cell (ix, iy) covers [origin.x + ix d, origin.x + (ix+1) d)
/// x [origin.y + iy d, ...) in the odometry frame (x, y as the odometry frame, iy grows with y).
/// Channel 0 of a cell is the occupancy probability of its most occupied known voxel inside the
/// height band; 0 when the cell is unexplored (channel 1 tells the two apart).
/// The height band is one map cell tall, centred on the sensor height of the episode's scans.
#include <cstdint>
#include <memory>
#include <vector>

#include "wdt/geometry/grid2d.hpp"
#include "wdt/geometry/types.hpp"
#include "wdt/mapping/depth_scan.hpp"

namespace wdt {

struct OccupancyMapOptions {
  /// OctoMap voxel size, m. The default 0.125 m puts exactly 2 x 2 voxels under each map cell, so
  /// a map cell is one octree node (fast projection), and costs ~4x less per scan than 0.0625 m;
  /// see docs/planning.md "Map" for the measured trade-off. Any value with map_cell / resolution
  /// an integer works; powers of two take the fast path.
  double resolution = 0.125;
  int map_size = 96;              ///< M, cells per side of the projected map
  double map_cell = 0.25;         ///< d, m
  double prob_hit = 0.7;          ///< OctoMap sensor model (its defaults)
  double prob_miss = 0.4;
  double clamp_min = 0.1192;
  double clamp_max = 0.971;
  /// true: every voxel of a scan is updated through the tree from its root (plain OctoMap), and the
  /// incremental projection searches the tree. The default fast path (dense leaf handles, OctoMap's
  /// own early abort for saturated voxels) builds the same tree; tests and bench/micro compare them.
  bool reference_path = false;
};

class OccupancyMap {
 public:
  /// Throws Error if the options are out of range (resolution <= 0, map_cell / resolution not an
  /// integer, map_size <= 0).
  explicit OccupancyMap(const OccupancyMapOptions& options = {});
  ~OccupancyMap();
  OccupancyMap(OccupancyMap&&) noexcept;
  OccupancyMap& operator=(OccupancyMap&&) noexcept;
  OccupancyMap(const OccupancyMap&) = delete;
  OccupancyMap& operator=(const OccupancyMap&) = delete;

  /// New episode: empties the tree and centres the map on the start pose (odometry frame), so the
  /// start lies at the centre of cell (M/2, M/2).
  void reset(const Pose2& start);
  /// New episode with an explicit map origin (odometry frame, lower-left corner of cell (0, 0), m).
  void reset_origin(const Vec2& origin);

  /// Inserts a depth fan taken at the estimated pose (odometry frame) from a sensor at
  /// sensor_height m above the floor: the end voxel of every hit beam is updated as occupied, the
  /// voxels along each beam before it as free; a no-hit beam clears its voxels up to max_range.
  /// Within one scan a voxel is updated once, occupied winning over free (as OctoMap's
  /// insertPointCloud). Remembers the map cells it touched for project_incremental().
  /// Throws Error if the sizes of the scan's arrays differ or the sensor height changes within an
  /// episode.
  void insert_scan(const Pose2& estimated_pose, const DepthScan& scan, double sensor_height);

  /// Writes the whole 2 x M x M map (layout above) into out (2 M M floats, caller-owned).
  void project(float* out) const;
  /// Same into two grids (resized to spec()).
  void project(Grid2D<float>& obstacle, Grid2D<float>& explored) const;
  /// Updates only the cells touched by the last insert_scan() in out, which must hold the result
  /// of an earlier project()/project_incremental() of this episode (or zeros right after reset).
  void project_incremental(float* out) const;
  /// Cells (linear index iy * M + ix) whose voxels the last insert_scan changed, each once (the
  /// reference path lists every cell it updated, changed or not).
  const std::vector<std::uint32_t>& touched_cells() const { return touched_; }

  /// Geometry of the projected map (odometry frame).
  const GridSpec& spec() const { return spec_; }
  const OccupancyMapOptions& options() const { return options_; }
  /// Occupancy probability of the voxel containing p (odometry frame, z in m above the floor),
  /// or -1 if it is unknown.
  double voxel_probability(const Vec3& p) const;
  /// Number of leaf voxels in the tree.
  std::size_t leaf_count() const;

 private:
  struct Impl;
  void project_cell(std::uint32_t linear, float* out) const;
  void insert_scan_reference(const Pose2& estimated_pose, const DepthScan& scan);

  OccupancyMapOptions options_;
  GridSpec spec_;
  std::unique_ptr<Impl> impl_;
  std::vector<std::uint32_t> touched_;
  std::vector<std::uint32_t> touched_stamp_;
  std::uint32_t stamp_ = 0;
};

}  // namespace wdt
