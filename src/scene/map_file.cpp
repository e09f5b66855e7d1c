#include "wdt/scene/map_file.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>

#include "wdt/core/error.hpp"
#include "wdt/core/file_io.hpp"

namespace wdt {

std::string_view category_name(TargetCategory c) {
  switch (c) {
    case TargetCategory::kLos: return "los";
    case TargetCategory::kNlos1: return "nlos1";
    case TargetCategory::kNlos2: return "nlos2";
    case TargetCategory::kCandidate: return "candidate";
  }
  return "?";
}

namespace {

constexpr int kFormatVersion = 1;

/// Field reader that names the file and the field path in every error.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}
  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw Error(file_, field, problem);
  }
  YAML::Node need(const YAML::Node& parent, const std::string& key, const std::string& path) const {
    const YAML::Node n = parent[key];
    if (!n) fail(path + key, "missing");
    return n;
  }
  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(field, "expected a number");
    double v = 0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "expected a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(field, "must be finite, got '" + n.Scalar() + "'");
    return v;
  }
  double number_or(const YAML::Node& parent, const std::string& key, const std::string& path,
                   double fallback) const {
    const YAML::Node n = parent[key];
    return n ? number(n, path + key) : fallback;
  }
  std::string text(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(field, "expected a string");
    return n.Scalar();
  }
  Material material(const YAML::Node& n, const std::string& field) const {
    const std::string name = text(n, field);
    auto m = material_from_name(name);
    if (!m) {
      fail(field, "unknown material '" + name +
                      "' (known: concrete, brick, plasterboard, wood, glass, ceiling_board, metal)");
    }
    return *m;
  }
  void only_keys(const YAML::Node& map, const std::set<std::string>& allowed, const std::string& path) const {
    if (!map.IsMap()) fail(path.empty() ? "(top level)" : path.substr(0, path.size() - 1), "expected a mapping");
    for (const auto& kv : map) {
      const std::string k = kv.first.as<std::string>();
      if (!allowed.count(k)) fail(path + k, "unknown field");
    }
  }

 private:
  std::string file_;
};

TargetCategory category_from(const Reader& r, const std::string& s, const std::string& field) {
  if (s == "los") return TargetCategory::kLos;
  if (s == "nlos1") return TargetCategory::kNlos1;
  if (s == "nlos2") return TargetCategory::kNlos2;
  if (s == "candidate") return TargetCategory::kCandidate;
  r.fail(field, "unknown category '" + s + "' (los, nlos1, nlos2, candidate)");
}

}  // namespace

MapSpec load_map_spec(const std::filesystem::path& file_in) {
  namespace fs = std::filesystem;
  const fs::path file = fs::absolute(file_in);
  const std::string fname = file_in.string();
  if (!fs::exists(file)) throw Error(fname, "", "map file not found");
  if (fs::is_directory(file)) throw Error(fname, "", "is a folder, not a map file (give a .yaml file)");
  Reader r(fname);
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::ParserException& e) {
    throw Error(fname, "", "malformed YAML at line " + std::to_string(e.mark.line + 1) + ": " + e.msg);
  } catch (const YAML::Exception& e) {
    throw Error(fname, "", std::string("cannot read YAML: ") + e.what());
  }
  if (!root.IsMap()) r.fail("(top level)", "expected a mapping of fields");
  r.only_keys(root, {"wdt_map", "name", "split", "topology", "generator_seed", "mesh", "units", "up_axis",
                     "materials", "material_rules", "floor_z", "grid", "radio", "start", "targets"},
              "");
  const double version = r.number(r.need(root, "wdt_map", ""), "wdt_map");
  if (version != kFormatVersion)
    r.fail("wdt_map", "unsupported format version " + std::to_string(static_cast<int>(version)) + " (this build reads 1)");

  MapSpec spec;
  spec.file = file;
  spec.name = r.text(r.need(root, "name", ""), "name");
  if (spec.name.empty()) r.fail("name", "must not be empty");
  if (root["split"]) {
    spec.split = r.text(root["split"], "split");
    if (spec.split != "train" && spec.split != "test" && !spec.split.empty())
      r.fail("split", "must be train or test, got '" + spec.split + "'");
  }
  if (root["topology"]) spec.topology = r.text(root["topology"], "topology");
  if (root["generator_seed"]) spec.generator_seed = static_cast<std::uint64_t>(r.number(root["generator_seed"], "generator_seed"));

  const std::string mesh_rel = r.text(r.need(root, "mesh", ""), "mesh");
  spec.mesh = (file.parent_path() / mesh_rel).lexically_normal();
  if (!fs::exists(spec.mesh)) r.fail("mesh", "mesh file '" + spec.mesh.string() + "' not found");

  const std::string units = root["units"] ? r.text(root["units"], "units") : "m";
  if (units == "m") spec.import.scale = 1.0;
  else if (units == "cm") spec.import.scale = 0.01;
  else if (units == "mm") spec.import.scale = 0.001;
  else r.fail("units", "must be m, cm or mm, got '" + units + "'");
  const std::string up = root["up_axis"] ? r.text(root["up_axis"], "up_axis") : "z";
  if (up != "z" && up != "y") r.fail("up_axis", "must be z or y, got '" + up + "'");
  spec.import.y_up = up == "y";

  if (const YAML::Node mats = root["materials"]) {
    if (!mats.IsMap()) r.fail("materials", "expected a mapping of mesh material name -> P.2040 material");
    for (const auto& kv : mats) {
      const std::string key = kv.first.as<std::string>();
      spec.import.material_map[key] = r.material(kv.second, "materials." + key);
    }
  }
  if (const YAML::Node rules = root["material_rules"]) {
    r.only_keys(rules, {"floor", "ceiling", "wall"}, "material_rules.");
    if (rules["floor"]) spec.import.rules.floor = r.material(rules["floor"], "material_rules.floor");
    if (rules["ceiling"]) spec.import.rules.ceiling = r.material(rules["ceiling"], "material_rules.ceiling");
    if (rules["wall"]) spec.import.rules.wall = r.material(rules["wall"], "material_rules.wall");
  }
  spec.grid.floor_z = r.number_or(root, "floor_z", "", 0.0);
  if (const YAML::Node g = root["grid"]) {
    r.only_keys(g, {"cell", "robot_radius", "robot_height", "floor_clearance"}, "grid.");
    spec.grid.cell = r.number_or(g, "cell", "grid.", spec.grid.cell);
    spec.grid.robot_radius = r.number_or(g, "robot_radius", "grid.", spec.grid.robot_radius);
    spec.grid.robot_height = r.number_or(g, "robot_height", "grid.", spec.grid.robot_height);
    spec.grid.floor_clearance = r.number_or(g, "floor_clearance", "grid.", spec.grid.floor_clearance);
    if (spec.grid.cell <= 0.0) r.fail("grid.cell", "must be positive");
    if (spec.grid.robot_radius < 0.0) r.fail("grid.robot_radius", "must not be negative");
    if (spec.grid.robot_height <= 0.0) r.fail("grid.robot_height", "must be positive");
  }
  if (const YAML::Node rd = root["radio"]) {
    r.only_keys(rd, {"tx_height", "rx_height"}, "radio.");
    spec.tx_height = r.number_or(rd, "tx_height", "radio.", spec.tx_height);
    spec.rx_height = r.number_or(rd, "rx_height", "radio.", spec.rx_height);
    if (spec.tx_height <= 0.0) r.fail("radio.tx_height", "must be positive");
    if (spec.rx_height <= 0.0) r.fail("radio.rx_height", "must be positive");
  }
  const YAML::Node st = r.need(root, "start", "");
  r.only_keys(st, {"x", "y", "heading_deg"}, "start.");
  spec.start.x = r.number(r.need(st, "x", "start."), "start.x");
  spec.start.y = r.number(r.need(st, "y", "start."), "start.y");
  spec.start.phi = wrap_angle(deg2rad(r.number_or(st, "heading_deg", "start.", 0.0)));

  const YAML::Node ts = r.need(root, "targets", "");
  if (!ts.IsSequence() || ts.size() == 0) r.fail("targets", "expected a non-empty list of targets");
  std::set<int> ids;
  for (std::size_t i = 0; i < ts.size(); ++i) {
    const std::string path = "targets[" + std::to_string(i) + "].";
    const YAML::Node t = ts[i];
    r.only_keys(t, {"id", "x", "y", "category"}, path);
    Target target;
    const double id = r.number(r.need(t, "id", path), path + "id");
    if (id < 1 || id != std::floor(id)) r.fail(path + "id", "must be a positive integer");
    target.id = static_cast<int>(id);
    if (!ids.insert(target.id).second) r.fail(path + "id", "duplicate target id " + std::to_string(target.id));
    target.position = Vec2(r.number(r.need(t, "x", path), path + "x"), r.number(r.need(t, "y", path), path + "y"));
    target.category = t["category"] ? category_from(r, r.text(t["category"], path + "category"), path + "category")
                                    : TargetCategory::kCandidate;
    spec.targets.push_back(target);
  }
  return spec;
}

namespace {
std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  std::string s = buf;
  if (s == "-0.000") s = "0.000";
  return s;
}
}  // namespace

std::string map_spec_to_yaml(const MapSpec& spec) {
  namespace fs = std::filesystem;
  std::ostringstream o;
  o << "# WDT map file (docs/formats.md).\n";
  o << "wdt_map: " << kFormatVersion << "\n";
  o << "name: " << spec.name << "\n";
  if (!spec.split.empty()) o << "split: " << spec.split << "\n";
  if (!spec.topology.empty()) o << "topology: " << spec.topology << "\n";
  if (spec.generator_seed != 0) o << "generator_seed: " << spec.generator_seed << "\n";
  const fs::path base = spec.file.empty() ? fs::path() : spec.file.parent_path();
  o << "mesh: " << (base.empty() ? spec.mesh.string() : spec.mesh.lexically_relative(base).string()) << "\n";
  o << "units: m\n";
  o << "up_axis: " << (spec.import.y_up ? "y" : "z") << "\n";
  if (!spec.import.material_map.empty()) {
    o << "materials:\n";
    for (const auto& [k, v] : spec.import.material_map) o << "  " << k << ": " << material_name(v) << "\n";
  }
  o << "material_rules: {floor: " << material_name(spec.import.rules.floor)
    << ", ceiling: " << material_name(spec.import.rules.ceiling) << ", wall: " << material_name(spec.import.rules.wall)
    << "}\n";
  o << "floor_z: " << fmt(spec.grid.floor_z) << "\n";
  o << "grid: {cell: " << fmt(spec.grid.cell) << ", robot_radius: " << fmt(spec.grid.robot_radius)
    << ", robot_height: " << fmt(spec.grid.robot_height) << ", floor_clearance: " << fmt(spec.grid.floor_clearance)
    << "}\n";
  o << "radio: {tx_height: " << fmt(spec.tx_height) << ", rx_height: " << fmt(spec.rx_height) << "}\n";
  o << "start: {x: " << fmt(spec.start.x) << ", y: " << fmt(spec.start.y)
    << ", heading_deg: " << fmt(rad2deg(spec.start.phi)) << "}\n";
  o << "targets:\n";
  for (const Target& t : spec.targets) {
    o << "  - {id: " << t.id << ", x: " << fmt(t.position.x()) << ", y: " << fmt(t.position.y())
      << ", category: " << category_name(t.category) << "}\n";
  }
  return o.str();
}

FloorPlan load_floor_plan(const std::filesystem::path& file, const LoadOptions& options) {
  FloorPlan plan;
  plan.spec = load_map_spec(file);
  const std::string fname = file.string();
  try {
    plan.scene = Scene(load_mesh(plan.spec.mesh, plan.spec.import));
  } catch (const Error& e) {
    throw Error(fname, "mesh", e.what());  // name the map file as well as the mesh
  }
  try {
    plan.grid = FloorGrid::build(plan.scene, plan.spec.grid);
  } catch (const Error& e) {
    throw Error(fname, "", e.what());  // the grid's problem, with the map file that caused it
  }
  const GridSpec& g = plan.grid.spec();
  auto where = [&](const Vec2& p) -> std::string {
    const GridIndex c = g.cell_of(p);
    if (!g.contains(c) || plan.grid.cells()(c) == CellState::kOutside) return "outside the floor";
    if (plan.grid.cells()(c) == CellState::kObstacle) return "inside an obstacle (or within the robot radius of one)";
    return "";
  };
  const Vec2 start = plan.spec.start.position();
  if (auto w = where(start); !w.empty())
    throw Error(fname, "start", "(" + std::to_string(start.x()) + ", " + std::to_string(start.y()) + ") is " + w);
  plan.reachable = plan.grid.reachable_from(g.cell_of(start));
  if (options.require_targets) {
    for (std::size_t i = 0; i < plan.spec.targets.size(); ++i) {
      const Target& t = plan.spec.targets[i];
      const std::string field = "targets[" + std::to_string(i) + "] (id " + std::to_string(t.id) + ")";
      if (auto w = where(t.position); !w.empty()) throw Error(fname, field, "target is " + w);
      if (!plan.reachable(g.cell_of(t.position))) throw Error(fname, field, "target is not reachable from the start");
    }
  }
  return plan;
}

std::filesystem::path resolve_map(const std::string& name_or_path, const std::filesystem::path& maps_dir) {
  namespace fs = std::filesystem;
  if (name_or_path.size() > 5 && name_or_path.ends_with(".yaml")) return name_or_path;
  const fs::path p = maps_dir / (name_or_path + ".yaml");
  std::error_code ec;
  if (!fs::exists(p) && fs::is_directory(name_or_path, ec))
    throw Error(name_or_path, "", "is a folder, not a map (give a map name or a .yaml file)");
  if (!fs::exists(p)) throw Error(maps_dir.string(), "", "unknown map '" + name_or_path + "' (no " + p.filename().string() + ")");
  return p;
}

}  // namespace wdt
