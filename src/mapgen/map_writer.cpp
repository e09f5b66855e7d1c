#include "wdt/mapgen/map_writer.hpp"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <string>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {
namespace {

/// Integer millimetres as metres with exactly 3 decimals ("-0.150"), no floating point involved.
void put_mm(std::string& out, int mm) {
  if (mm < 0) out += '-';
  const int a = std::abs(mm);
  out += std::to_string(a / 1000);
  out += '.';
  const int f = a % 1000;
  out += static_cast<char>('0' + f / 100);
  out += static_cast<char>('0' + f / 10 % 10);
  out += static_cast<char>('0' + f % 10);
}

struct MtlColour {
  Material m;
  const char* kd;
};
constexpr std::array<MtlColour, kMaterialCount> kColours = {{
    {Material::kConcrete, "0.62 0.62 0.60"},
    {Material::kBrick, "0.66 0.33 0.24"},
    {Material::kPlasterboard, "0.90 0.88 0.82"},
    {Material::kWood, "0.60 0.44 0.26"},
    {Material::kGlass, "0.55 0.78 0.90"},
    {Material::kCeilingBoard, "0.95 0.95 0.93"},
    {Material::kMetal, "0.45 0.48 0.52"},
    {Material::kDrywallPartition, "0.90 0.88 0.82"},
    {Material::kSingleGlazing, "0.55 0.78 0.90"},
    {Material::kDoubleGlazing, "0.45 0.68 0.85"},
    {Material::kWoodDoor, "0.50 0.30 0.16"},
    {Material::kWoodShell, "0.60 0.44 0.26"},
}};

}  // namespace

std::vector<Material> materials_used(const GeneratedMap& map) {
  std::array<bool, kMaterialCount> used{};
  for (const MapBox& b : map.boxes) used[static_cast<std::size_t>(b.material)] = true;
  std::vector<Material> out;
  for (int i = 0; i < kMaterialCount; ++i)
    if (used[static_cast<std::size_t>(i)]) out.push_back(static_cast<Material>(i));
  return out;
}

std::string map_to_obj(const GeneratedMap& map, const std::string& mtl_name) {
  std::string o;
  o.reserve(map.boxes.size() * 400);
  o += "# WDT floor plan " + map.name + " (wdt_mapgen, topology " + std::string(topology_name(map.topology)) +
       ", seed " + std::to_string(map.seed) + "): metres, z up, one box per wall segment\n";
  o += "mtllib " + mtl_name + "\n";
  o += "o " + map.name + "\n";
  // Vertices box by box (8 corners, bit i of the index picks hi on axis i), then faces grouped
  // by material so each `usemtl` appears once.
  for (const MapBox& b : map.boxes) {
    for (int i = 0; i < 8; ++i) {
      o += "v ";
      put_mm(o, (i & 1) ? b.hi[0] : b.lo[0]);
      o += ' ';
      put_mm(o, (i & 2) ? b.hi[1] : b.lo[1]);
      o += ' ';
      put_mm(o, (i & 4) ? b.hi[2] : b.lo[2]);
      o += '\n';
    }
  }
  // Counter-clockwise seen from outside, the same corner order as TriangleMesh::add_box.
  static constexpr int kQuads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                                       {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (int mi = 0; mi < kMaterialCount; ++mi) {
    const auto m = static_cast<Material>(mi);
    bool any = false;
    for (std::size_t k = 0; k < map.boxes.size(); ++k) {
      if (map.boxes[k].material != m) continue;
      if (!any) {
        o += "usemtl " + std::string(material_name(m)) + "\n";
        any = true;
      }
      const std::size_t base = 8 * k + 1;  // OBJ indices are 1-based
      for (const auto& q : kQuads) {
        for (const auto& tri : {std::array<int, 3>{q[0], q[1], q[2]}, std::array<int, 3>{q[0], q[2], q[3]}}) {
          o += "f " + std::to_string(base + static_cast<std::size_t>(tri[0])) + ' ' +
               std::to_string(base + static_cast<std::size_t>(tri[1])) + ' ' +
               std::to_string(base + static_cast<std::size_t>(tri[2])) + '\n';
        }
      }
    }
  }
  return o;
}

std::string map_mtl(const GeneratedMap& map) {
  std::string o =
      "# WDT materials: P.2040 solids and built assemblies (docs/formats.md); colours are for viewers only\n";
  const std::vector<Material> used = materials_used(map);
  for (const MtlColour& c : kColours) {
    if (std::find(used.begin(), used.end(), c.m) == used.end()) continue;
    o += "newmtl " + std::string(material_name(c.m)) + "\n";
    o += std::string("Kd ") + c.kd + "\n";
    o += "Ka 0.00 0.00 0.00\nKs 0.00 0.00 0.00\nd 1.0\nillum 1\n\n";
  }
  return o;
}

MapSpec map_to_spec(const GeneratedMap& map, const std::filesystem::path& out_dir) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::absolute(out_dir).lexically_normal();
  MapSpec spec;
  spec.file = dir / (map.name + ".yaml");
  spec.name = map.name;
  spec.split = map.split;
  spec.mesh = dir / (map.name + ".obj");
  for (Material m : materials_used(map)) spec.import.material_map[std::string(material_name(m))] = m;
  spec.start = map.start;
  for (std::size_t i = 0; i < map.targets.size(); ++i) {
    Target t;
    t.id = static_cast<int>(i) + 1;
    t.position = map.targets[i];
    t.category = TargetCategory::kCandidate;
    spec.targets.push_back(t);
  }
  spec.generator_seed = map.seed;
  spec.topology = std::string(topology_name(map.topology));
  return spec;
}

MapFiles write_map_files(const GeneratedMap& map, const std::filesystem::path& out_dir) {
  if (map.name.empty() || map.name.find_first_of("/\\ .") != std::string::npos)
    throw Error("--name", "", "map name '" + map.name + "' must be non-empty without '/', '\\', ' ' or '.'");
  MapFiles f;
  f.obj = out_dir / (map.name + ".obj");
  f.mtl = out_dir / (map.name + ".mtl");
  f.yaml = out_dir / (map.name + ".yaml");
  f.png = out_dir / (map.name + ".png");
  write_file_atomic(f.obj, map_to_obj(map, map.name + ".mtl"));
  write_file_atomic(f.mtl, map_mtl(map));
  write_file_atomic(f.yaml, map_spec_to_yaml(map_to_spec(map, out_dir)));
  const std::vector<std::uint8_t> png = map_to_png(map);
  write_file_atomic(f.png, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
  return f;
}

}  // namespace wdt
