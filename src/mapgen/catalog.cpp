// The fixed table of shipped maps A..U (maps/README.md explains the split).
#include <algorithm>

#include "wdt/core/error.hpp"
#include "wdt/mapgen/generator.hpp"

namespace wdt {

const std::vector<CatalogEntry>& map_catalog() {
  using T = Topology;
  // Training maps use the four rectangular, regular layouts; test maps use three layouts never
  // seen in training (non-rectangular footprints, courtyard glazing, irregular rooms).
  static const std::vector<CatalogEntry> kCatalog = {
      {"A", "train", 101, T::kCorridor},  {"B", "train", 102, T::kOffices},  {"C", "train", 103, T::kOpenPlan},
      {"D", "train", 104, T::kHall},      {"E", "train", 105, T::kCorridor}, {"F", "train", 106, T::kOffices},
      {"G", "train", 107, T::kOpenPlan},  {"H", "train", 108, T::kHall},     {"I", "train", 109, T::kCorridor},
      {"J", "train", 110, T::kOffices},   {"K", "train", 111, T::kOpenPlan}, {"L", "train", 112, T::kHall},
      {"M", "train", 113, T::kCorridor},  {"N", "train", 114, T::kOffices},  {"O", "train", 115, T::kOpenPlan},
      {"P", "test", 201, T::kLShape},     {"Q", "test", 202, T::kUShape},    {"R", "test", 203, T::kApartment},
      {"S", "test", 204, T::kLShape},     {"T", "test", 205, T::kUShape},    {"U", "test", 206, T::kApartment},
  };
  return kCatalog;
}

const CatalogEntry& catalog_entry(std::string_view name) {
  for (const CatalogEntry& e : map_catalog())
    if (e.name == name) return e;
  throw Error("--maps", "", "unknown map '" + std::string(name) + "' (the catalog has A..U)");
}

namespace {
std::string trim(std::string_view s) {
  while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
  while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
  return std::string(s);
}
std::size_t catalog_index(const std::string& name) {
  const auto& c = map_catalog();
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].name == name) return i;
  throw Error("--maps", "", "unknown map '" + name + "' (the catalog has A..U)");
}
}  // namespace

std::vector<std::string> parse_map_list(std::string_view list) {
  std::vector<std::string> out;
  auto add = [&](const std::string& n) {
    if (std::find(out.begin(), out.end(), n) == out.end()) out.push_back(n);
  };
  std::size_t pos = 0;
  while (pos <= list.size()) {
    const std::size_t comma = std::min(list.find(',', pos), list.size());
    const std::string item = trim(list.substr(pos, comma - pos));
    pos = comma + 1;
    if (item.empty()) throw Error("--maps", "", "empty name in map list '" + std::string(list) + "'");
    const std::size_t dots = item.find("..");
    if (dots == std::string::npos) {
      add(map_catalog()[catalog_index(item)].name);
      continue;
    }
    const std::size_t a = catalog_index(trim(std::string_view(item).substr(0, dots)));
    const std::size_t b = catalog_index(trim(std::string_view(item).substr(dots + 2)));
    if (a > b) throw Error("--maps", "", "reversed range '" + item + "'");
    for (std::size_t i = a; i <= b; ++i) add(map_catalog()[i].name);
  }
  return out;
}

GeneratedMap generate_catalog_map(std::string_view name) {
  const CatalogEntry& e = catalog_entry(name);
  return generate_map(e.seed, e.topology, e.name, e.split);
}

}  // namespace wdt
