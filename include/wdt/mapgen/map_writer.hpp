#pragma once
/// Writes a generated floor plan as files: <N>.obj + <N>.mtl (mesh, `usemtl` with the P.2040
/// material names, fixed number formatting), <N>.yaml (the map file, docs/formats.md) and
/// <N>.png (a top-down picture). All outputs are byte-for-byte reproducible.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "wdt/mapgen/generator.hpp"
#include "wdt/scene/map_file.hpp"

namespace wdt {

/// The OBJ text: `mtllib <mtl_name>`, vertices in metres with 3 decimals, triangles grouped by
/// `usemtl <material>` in Material order. Every box becomes 8 vertices and 12 triangles.
std::string map_to_obj(const GeneratedMap& map, const std::string& mtl_name);
/// The materials the map's boxes use, in Material order (what the MTL, the YAML's `materials:`
/// and the picture's legend list).
std::vector<Material> materials_used(const GeneratedMap& map);
/// The MTL text: one `newmtl` per material the map uses, with a display colour.
std::string map_mtl(const GeneratedMap& map);
/// The map spec for a map written into out_dir as <name>.yaml / <name>.obj: identity material
/// mapping of the materials it uses, start, targets (category "candidate"), seed and topology. Paths are
/// absolute.
MapSpec map_to_spec(const GeneratedMap& map, const std::filesystem::path& out_dir);
/// PNG bytes of a top-down picture: walls coloured by material, doorways as gaps with their open
/// door leaves and swing arcs, furniture, a legend of the materials used,
/// the start as an arrow, candidate targets numbered. About 40 px per metre.
std::vector<std::uint8_t> map_to_png(const GeneratedMap& map);
/// Same picture with the targets coloured by category (categories[i] for map.targets[i]; LOS
/// green, 1-NLOS amber, 2+-NLOS red, candidate as above) and a legend saying so.
std::vector<std::uint8_t> map_to_png(const GeneratedMap& map,
                                     const std::vector<TargetCategory>& categories);

/// Paths of the files written for one map.
struct MapFiles {
  std::filesystem::path obj, mtl, yaml, png;
};
/// Writes <name>.obj, .mtl, .yaml and .png into out_dir (created if missing), atomically.
MapFiles write_map_files(const GeneratedMap& map, const std::filesystem::path& out_dir);

}  // namespace wdt
