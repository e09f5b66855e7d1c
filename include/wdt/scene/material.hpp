#pragma once
/// Surface materials of the ITU-R P.2040 table. The scene stores one per
/// triangle; the rf module turns them into complex permittivities at the carrier.
#include <cstdint>
#include <optional>
#include <string_view>

namespace wdt {

enum class Material : std::uint8_t {
  kConcrete = 0,
  kBrick,
  kPlasterboard,
  kWood,
  kGlass,
  kCeilingBoard,
  kMetal,
};
inline constexpr int kMaterialCount = 7;

/// Lower-case name used in map files: concrete, brick, plasterboard, wood, glass, ceiling_board, metal.
std::string_view material_name(Material m);
/// Inverse of material_name; nullopt for an unknown name.
std::optional<Material> material_from_name(std::string_view name);

}  // namespace wdt
