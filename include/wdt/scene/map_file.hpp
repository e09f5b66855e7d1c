#pragma once
/// Map files (YAML, docs/formats.md): a floor plan's mesh, materials, start pose and targets.
/// Loaded and validated once; every error names the file, the field and the problem.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "wdt/geometry/types.hpp"
#include "wdt/scene/floor_grid.hpp"
#include "wdt/scene/mesh.hpp"
#include "wdt/scene/scene.hpp"

namespace wdt {

/// Target category by the link state from the start: LOS (targets 1-3), 1-NLOS (4-6),
/// 2+-NLOS (7-10). kCandidate: placed, not yet classified by the tracer.
enum class TargetCategory { kLos = 0, kNlos1 = 1, kNlos2 = 2, kCandidate = 3 };
std::string_view category_name(TargetCategory c);  ///< "los", "nlos1", "nlos2", "candidate"

struct Target {
  int id = 0;                   ///< 1-based, as in the paper (A1 .. A10)
  Vec2 position{0, 0};          ///< m, world frame, on the floor
  TargetCategory category = TargetCategory::kCandidate;
};

struct MapSpec {
  std::filesystem::path file;   ///< the YAML file it came from (absolute)
  std::string name;             ///< "A" .. "U" or a user's name
  std::string split;            ///< "train", "test" or "" (user maps)
  std::filesystem::path mesh;   ///< absolute, resolved relative to the map file
  MeshImportOptions import;
  FloorGridOptions grid;
  double tx_height = 1.5;       ///< m above the floor (the target's antenna)
  double rx_height = 1.0;       ///< m above the floor (the robot's antenna)
  Pose2 start;                  ///< fixed start pose of every task
  std::vector<Target> targets;
  std::uint64_t generator_seed = 0;  ///< informational: the wdt_mapgen seed, 0 for user maps
  std::string topology;         ///< informational: the generator's topology name
};

/// Parses and checks the YAML alone (no mesh): throws Error("<file>: <field>: <problem>").
MapSpec load_map_spec(const std::filesystem::path& file);
/// Serialises a spec back to YAML (targets included); paths written relative to spec.file.
std::string map_spec_to_yaml(const MapSpec& spec);

/// A loaded floor plan: spec, scene and floor grid. Immutable; share freely between threads.
struct FloorPlan {
  MapSpec spec;
  Scene scene;
  FloorGrid grid;
  Grid2D<std::uint8_t> reachable;  ///< cells reachable from the start
};

struct LoadOptions {
  bool require_targets = true;     ///< validate that every target is free and reachable
};

/// Loads the mesh, builds the scene and floor grid, and checks start and targets: inside the
/// floor, not in an obstacle, reachable from the start. Throws Error naming file and field.
FloorPlan load_floor_plan(const std::filesystem::path& file, const LoadOptions& options = {});

/// Resolves a map name ("P") against a maps folder (maps/P.yaml), or a path to a .yaml file.
std::filesystem::path resolve_map(const std::string& name_or_path,
                                  const std::filesystem::path& maps_dir);

}  // namespace wdt
