#include "wdt/scene/material.hpp"

#include <array>

namespace wdt {
namespace {
constexpr std::array<std::string_view, kMaterialCount> kNames = {
    "concrete",          "brick",          "plasterboard",   "wood",
    "glass",             "ceiling_board",  "metal",          "drywall_partition",
    "single_glazing",    "double_glazing", "wood_door",      "wood_shell"};
}

std::string_view material_name(Material m) { return kNames.at(static_cast<std::size_t>(m)); }

std::optional<Material> material_from_name(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (kNames[i] == name) return static_cast<Material>(i);
  return std::nullopt;
}

}  // namespace wdt
