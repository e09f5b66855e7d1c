#pragma once
/// Surface materials. The scene stores one per triangle; the rf module turns each into its
/// electromagnetic model (include/wdt/rf/materials.hpp, docs/physics.md):
///  - homogeneous ITU-R P.2040 solids (concrete .. metal): a closed box of one is a slab as thick
///    as the box;
///  - built assemblies, as walls and furniture are really built: a stack of layers (P.2040
///    materials and air, each with a thickness) defined by the material itself, not by the box.
///    A *panel* assembly (drywall partition, glazing, door leaf) is one crossing of its stack
///    between a box's two parallel faces; a *shell* assembly (furniture carcass) puts its stack
///    on every face of a hollow box.
#include <cstdint>
#include <optional>
#include <string_view>

namespace wdt {

enum class Material : std::uint8_t {
  // Homogeneous P.2040 solids.
  kConcrete = 0,
  kBrick,
  kPlasterboard,
  kWood,
  kGlass,
  kCeilingBoard,
  kMetal,
  // Built assemblies (layer stacks).
  kDrywallPartition,  ///< panel: 12.5 mm gypsum | 75 mm air | 12.5 mm gypsum (stud partition)
  kSingleGlazing,     ///< panel: one 10 mm clear glass pane (interior glass partitions)
  kDoubleGlazing,     ///< panel: 6 mm glass | 12 mm air | 6 mm glass (windows)
  kWoodDoor,          ///< panel: 40 mm wood door leaf
  kWoodShell,         ///< shell: 18 mm wood panel on every face (cabinets, counters, desks)
};
inline constexpr int kMaterialCount = 12;
/// Materials 0 .. kSolidMaterialCount-1 are homogeneous solids.
inline constexpr int kSolidMaterialCount = 7;
inline constexpr bool is_solid(Material m) { return static_cast<int>(m) < kSolidMaterialCount; }

/// Lower-case name used in map files: concrete, brick, plasterboard, wood, glass, ceiling_board,
/// metal, drywall_partition, single_glazing, double_glazing, wood_door, wood_shell.
std::string_view material_name(Material m);
/// Inverse of material_name; nullopt for an unknown name.
std::optional<Material> material_from_name(std::string_view name);

}  // namespace wdt
