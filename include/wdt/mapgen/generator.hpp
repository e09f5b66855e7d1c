#pragma once
/// The floor-plan generator (maps/README.md): a deterministic function of (seed, topology)
/// that lays out an indoor floor of about 18-26 m per side (rooms, corridors, doorways,
/// furniture blocks, walls with materials, floor and ceiling slabs) and picks a start pose and
/// candidate targets. All layout coordinates are integer millimetres in the world frame
/// (x east, y north, z up; the building's bounding footprint starts at (0, 0)), so the output is
/// bit-for-bit reproducible on every platform.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "wdt/geometry/types.hpp"
#include "wdt/scene/material.hpp"
#include "wdt/scene/mesh.hpp"

namespace wdt {

/// Building layouts. The first four are used for training maps (A..O), the last three only for
/// test maps (P..U), so the test floors differ in structure from the training floors.
enum class Topology : std::uint8_t {
  kCorridor = 0,  ///< double-loaded corridor, front and back rooms, optional lobby at one end
  kOffices,       ///< grid of offices between two parallel corridors joined by cross corridors
  kOpenPlan,      ///< open office with free-standing partitions, service rooms along the sides
  kHall,          ///< central hall with four corridors (wings) to the facades, rooms around
  kLShape,        ///< L-shaped building, one corridor per wing meeting at a corner hall
  kUShape,        ///< U-shaped building around a courtyard, glazed single-loaded corridors
  kApartment,     ///< irregular rooms (recursive splits) off a bent narrow hallway, notched footprint
};
inline constexpr int kTopologyCount = 7;

/// Lower-case name used on the command line and in map files: corridor, offices, open_plan,
/// hall, l_shape, u_shape, apartment.
std::string_view topology_name(Topology t);
/// Inverse of topology_name; nullopt for an unknown name.
std::optional<Topology> topology_from_name(std::string_view name);
/// Comma-separated list of all topology names (for help and error messages).
std::string topology_names();

/// What a box of the generated mesh is (for drawing and tests; the mesh only keeps materials).
/// kDoor: a door leaf standing open beside its doorway.
enum class BoxKind : std::uint8_t { kFloor, kCeiling, kWall, kWindowGlass, kLintel, kFurniture, kDoor };

/// An axis-aligned box [lo, hi], integer millimetres, world frame.
struct MapBox {
  std::array<int, 3> lo{0, 0, 0};  ///< mm
  std::array<int, 3> hi{0, 0, 0};  ///< mm
  Material material = Material::kConcrete;
  BoxKind kind = BoxKind::kWall;
};

/// An axis-aligned rectangle [x0, x1] x [y0, y1], integer millimetres, world frame.
struct MapRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }   ///< mm
  int height() const { return y1 - y0; }  ///< mm
  bool operator==(const MapRect&) const = default;
};

/// What a space is used for; decides its furniture.
enum class RoomUse : std::uint8_t {
  kCorridor, kHall, kOpenOffice, kOffice, kMeeting, kStorage, kKitchen, kLiving, kBedroom, kBath,
};
/// Lower-case name of a room use ("corridor", "office", ...).
std::string_view room_use_name(RoomUse u);

/// One space of the layout: the rectangle between wall centre lines.
struct MapRoom {
  MapRect rect;              ///< mm, wall centre lines
  RoomUse use = RoomUse::kOffice;
  bool circulation = false;  ///< corridors, halls, open areas: joined to each other without walls
};

/// A doorway: a full-width gap in a wall (with a lintel above 2.1 m). A doorway into a room has
/// a door leaf, open at 90 degrees inside the room (hinged at one jamb, along the wall's normal);
/// doorways whose leaf would not fit stay bare openings.
struct MapDoor {
  int x = 0, y = 0;          ///< mm, centre of the gap on the wall's centre line
  bool along_x = true;       ///< the wall runs along x (the door is crossed along y)
  int width = 0;             ///< mm, clear width of the gap
  int leaf = -1;             ///< index into GeneratedMap::boxes of its leaf (BoxKind::kDoor), -1: none
};

/// A generated floor plan. Plain data; the mesh is derived from `boxes`.
struct GeneratedMap {
  std::string name;                    ///< "A".."U" or a user's name
  std::string split;                   ///< "train", "test" or "" (custom)
  std::uint64_t seed = 0;              ///< generator seed
  Topology topology = Topology::kCorridor;
  int attempt = 0;                     ///< internal retries needed (layouts that failed checks)
  int width = 0, depth = 0;            ///< mm, bounding footprint [0, width] x [0, depth]
  std::vector<MapRect> footprint;      ///< non-overlapping blocks whose union is the building
  std::vector<MapRoom> rooms;
  std::vector<MapDoor> doors;
  std::vector<MapBox> boxes;           ///< every box of the mesh, in output order
  Pose2 start;                         ///< m / rad, world frame, in a free cell
  std::vector<Vec2> targets;           ///< m, world frame: 10 candidate targets
  std::size_t free_cells = 0;          ///< free cells of the generator's own 0.25 m raster

  /// The mesh: one add_box per box (metres).
  TriangleMesh to_mesh() const;
};

/// Generator constants shared with tests and docs.
struct MapgenLimits {
  static constexpr int kWallHeight = 3000;       ///< mm
  static constexpr int kSlabThickness = 200;     ///< mm, floor and ceiling slabs
  static constexpr int kOuterWall = 300;         ///< mm, concrete facade
  static constexpr int kPartition = 100;         ///< mm, stud partition (drywall_partition)
  static constexpr int kMasonry = 200;           ///< mm, brick party / core wall (175 mm + plaster)
  static constexpr int kSingleGlazingPane = 10;  ///< mm, glass partition pane (single_glazing)
  static constexpr int kDoubleGlazingPane = 24;  ///< mm, window pane unit (double_glazing)
  static constexpr int kDoorLeaf = 40;           ///< mm, door leaf (wood_door)
  static constexpr int kDoorLeafHeight = 2000;   ///< mm
  static constexpr int kHingeGap = 10;           ///< mm between the wall face and the open leaf
  static constexpr int kDoorMin = 900;           ///< mm, narrowest doorway
  static constexpr int kDoorMax = 1400;          ///< mm, widest doorway
  static constexpr int kDoorHeight = 2100;       ///< mm, lintel bottom
  static constexpr int kTargetCount = 10;
  static constexpr int kTargetSpacing = 3000;    ///< mm, minimum distance between targets / start
};

/// Generates a floor plan. Deterministic: the same (seed, topology) gives the same map on every
/// platform. Throws Error only if no valid layout is found after many retries (a generator bug).
GeneratedMap generate_map(std::uint64_t seed, Topology topology, std::string name = "custom",
                          std::string split = "");

/// One entry of the fixed table of shipped maps.
struct CatalogEntry {
  std::string name;          ///< "A".."U"
  std::string split;         ///< "train" (A..O) or "test" (P..U)
  std::uint64_t seed = 0;
  Topology topology = Topology::kCorridor;
};
/// The 21 shipped maps A..U, in order.
const std::vector<CatalogEntry>& map_catalog();
/// Catalog entry by name; throws Error for an unknown name.
const CatalogEntry& catalog_entry(std::string_view name);
/// Parses "A..U", "A,C,F", "A..C,P" into catalog names in order (duplicates dropped);
/// throws Error for an unknown name, a reversed range or an empty list.
std::vector<std::string> parse_map_list(std::string_view list);
/// Generates a catalog map.
GeneratedMap generate_catalog_map(std::string_view name);

}  // namespace wdt
