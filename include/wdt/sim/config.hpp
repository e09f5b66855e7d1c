#pragma once
/// Simulator settings (docs/simulator.md): plain structs with the documented defaults. Units:
/// metres, radians, dB. Every sigma may be zero (noise off).
#include "wdt/geometry/types.hpp"
#include "wdt/mapping/occupancy_map.hpp"
#include "wdt/planning/actions.hpp"

namespace wdt {

/// Gaussian errors of one primitive action, as standard deviations. A forward action moves
/// (steps.forward + e_f) along the heading and e_l to its left, then turns by e_h; a turn rotates
/// by (+-steps.turn + e_h) and does not translate.
struct MotionNoise {
  double forward = 0.025;          ///< m, on the forward distance
  double lateral = 0.015;          ///< m, sideways drift of a forward move (left positive)
  double heading = deg2rad(1.5);   ///< rad, on the heading change of every action
};

/// Noise of the wireless measurement (the field's channel at the robot's true cell).
struct WirelessNoise {
  double snr_db = 1.0;             ///< dB, on every path SNR and on the total SNR
  double angle_los = deg2rad(2.0); ///< rad, on AoA and AoD of a LOS path
  double angle_nlos = deg2rad(4.0);///< rad, on AoA and AoD of an NLOS path
};

/// Horizontal depth fan (docs/simulator.md): beams evenly spread over the field of view, both edges
/// included, leaving the robot at height `height` above the floor.
struct DepthConfig {
  int beams = 64;
  double fov = deg2rad(90.0);      ///< rad
  double max_range = 3.2;          ///< m
  double height = 0.25;            ///< m above the floor, below every furniture top (0.5 m lowest)
};

/// Pinhole RGB camera rendered by Embree primary rays, looking along the robot's true heading,
/// optical axis horizontal.
struct CameraConfig {
  int width = 96;                  ///< pixels
  int height = 72;                 ///< pixels
  double hfov = deg2rad(79.0);     ///< rad, horizontal field of view
  double mount_height = 0.8;       ///< m above the floor
  double max_range = 30.0;         ///< m; nothing beyond is drawn
  double marker_radius = 0.15;     ///< m, radius of the target's magenta cylinder (floor to Tx)
  int min_blob_pixels = 3;         ///< smallest detection, pixels
};

/// Everything one world needs besides its task.
struct SimConfig {
  ActionSteps steps;               ///< forward step (m) and turn step (rad, kLeft = +turn)
  MotionNoise actuation;           ///< what the robot really does
  MotionNoise odometry;            ///< noise of the robot's own motion estimate (independent)
  WirelessNoise wireless;
  DepthConfig depth;
  CameraConfig camera;
  /// Build the OctoMap map from the depth fan every step. On by default (training and benchmark
  /// alike): the decision step plans on it and never drives into what it holds as occupied.
  bool mapping = true;
  OccupancyMapOptions map;         ///< map options (M, d, voxel size)
  /// The pose estimate comes from a SLAM module, as the paper's navigators get theirs (mapping
  /// on): each depth fan is scan-matched against the fans before it (ScanMatcher, default options)
  /// before it enters the map. Off: dead reckoning, whose heading error grows by ~2 deg per
  /// action and smears the map. A navigator's own localizer (World::set_localizer) replaces it.
  bool localize = true;
  double success_radius = 0.5;     ///< m, true position to target
  int horizon = 1000;              ///< primitive actions per episode
  double subgoal_distance = 1.0;   ///< m, decision step: subgoal distance along the heading
  int decision_max_primitives = 12;///< decision step: primitive actions at most
  /// Decision step, a heading whose line meets an obstacle before subgoal_distance: the subgoal
  /// stays at the farthest free point along the heading beyond the obstacle when the local
  /// planner's path there is at most this many times subgoal_distance (the walk goes round the
  /// obstacle); otherwise, or with 0, it is shortened to the obstacle (docs/simulator.md).
  double subgoal_detour_ratio = 2.0;
  /// Decision step, a heading the planner's usual inflation blocks: the subgoal is chosen again on
  /// the map without the inflated cells (the planner's inflation 0.1 m, less than half a cell) and,
  /// if that line passes (its full length, or round an obstacle) rather than ending at an
  /// obstacle, walked so, never onto an obstacle cell. A line along a wall in the next row of
  /// cells, or through a door the map shows two cells wide, is then walked instead of blocked;
  /// a heading into a wall stays blocked (docs/simulator.md).
  bool subgoal_lax_retry = true;
  /// Throws Error naming the field if a value is out of range (negative sigma, no beams, ...).
  void validate() const;
};

}  // namespace wdt
