// The common pipeline: layout -> doors (spanning tree over the room adjacency) -> wall pieces
// with windows and lintels -> junction fixes -> boxes -> partitions and furniture (kept only if
// the floor stays one connected region) -> start and candidate targets.
#include "wdt/mapgen/generator.hpp"

#include <algorithm>
#include <cassert>
#include <deque>
#include <map>
#include <numeric>
#include <string>
#include <tuple>

#include "mapgen/layout.hpp"
#include "wdt/core/error.hpp"
#include "wdt/core/rng.hpp"

namespace wdt {

std::string_view topology_name(Topology t) {
  switch (t) {
    case Topology::kCorridor: return "corridor";
    case Topology::kOffices: return "offices";
    case Topology::kOpenPlan: return "open_plan";
    case Topology::kHall: return "hall";
    case Topology::kLShape: return "l_shape";
    case Topology::kUShape: return "u_shape";
    case Topology::kApartment: return "apartment";
  }
  return "?";
}

std::optional<Topology> topology_from_name(std::string_view name) {
  for (int i = 0; i < kTopologyCount; ++i) {
    const auto t = static_cast<Topology>(i);
    if (topology_name(t) == name) return t;
  }
  return std::nullopt;
}

std::string topology_names() {
  std::string s;
  for (int i = 0; i < kTopologyCount; ++i) {
    if (i) s += ", ";
    s += topology_name(static_cast<Topology>(i));
  }
  return s;
}

std::string_view room_use_name(RoomUse u) {
  switch (u) {
    case RoomUse::kCorridor: return "corridor";
    case RoomUse::kHall: return "hall";
    case RoomUse::kOpenOffice: return "open_office";
    case RoomUse::kOffice: return "office";
    case RoomUse::kMeeting: return "meeting";
    case RoomUse::kStorage: return "storage";
    case RoomUse::kKitchen: return "kitchen";
    case RoomUse::kLiving: return "living";
    case RoomUse::kBedroom: return "bedroom";
    case RoomUse::kBath: return "bath";
  }
  return "?";
}

TriangleMesh GeneratedMap::to_mesh() const {
  TriangleMesh mesh;
  for (const MapBox& b : boxes) {
    mesh.add_box(Vec3(b.lo[0], b.lo[1], b.lo[2]) / 1000.0, Vec3(b.hi[0], b.hi[1], b.hi[2]) / 1000.0, b.material);
  }
  return mesh;
}

namespace detail {
namespace {

constexpr int kCell = 250;            // mm, the floor grid's cell (FloorGridOptions default)
constexpr int kRobotRadius = 150;     // mm
constexpr int kRobotTop = 1200;       // mm, obstacles below this block the robot
constexpr int kFloorClear = 50;       // mm
constexpr int kDoorMargin = 450;      // mm from a wall end (or junction) to a door jamb
constexpr int kDoorSpan = 2 * kDoorMargin + MapgenLimits::kDoorMin;
constexpr int kSill = 900;            // mm, window sill / glass bottom
constexpr int kFurnitureGap = 800;    // mm, aisle kept between furniture blocks

bool overlaps(const MapRect& a, const MapRect& b) {
  return a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1;
}
MapRect inset(const MapRect& r, int d) { return {r.x0 + d, r.y0 + d, r.x1 - d, r.y1 - d}; }
MapRect grow(const MapRect& r, int d) { return inset(r, -d); }
int floor_div(int a, int b) { return a >= 0 ? a / b : -((-a + b - 1) / b); }

/// Rotates / mirrors the layout by one of the 8 symmetries of the square, then moves it back to
/// the positive quadrant: one canonical topology gives several differently oriented buildings.
void transform_layout(Layout& l, int sym) {
  int W = 0, H = 0;
  for (const MapRect& b : l.blocks) { W = std::max(W, b.x1); H = std::max(H, b.y1); }
  auto map_pt = [&](int x, int y) -> std::pair<int, int> {
    if (sym & 1) x = W - x;            // mirror
    if (sym & 2) y = H - y;            // mirror
    if (sym & 4) std::swap(x, y);      // transpose
    return {x, y};
  };
  auto map_rect = [&](MapRect& r) {
    auto [ax, ay] = map_pt(r.x0, r.y0);
    auto [bx, by] = map_pt(r.x1, r.y1);
    r = {std::min(ax, bx), std::min(ay, by), std::max(ax, bx), std::max(ay, by)};
  };
  for (MapRect& b : l.blocks) map_rect(b);
  for (Space& s : l.spaces) map_rect(s.r);
}

struct Edge {
  int i = 0, j = 0;
  bool vline = false;  // the shared boundary is the line x = coord (else y = coord)
  int coord = 0, s0 = 0, s1 = 0;
  bool open = false;
  Material material = Material::kDrywallPartition;
  int thickness = MapgenLimits::kPartition;
  std::vector<std::pair<int, int>> doors;  // [d0, d1] along the line
  int length() const { return s1 - s0; }
};

std::vector<Edge> adjacency(const std::vector<Space>& spaces) {
  std::vector<Edge> edges;
  for (std::size_t i = 0; i < spaces.size(); ++i) {
    for (std::size_t j = i + 1; j < spaces.size(); ++j) {
      const MapRect& a = spaces[i].r;
      const MapRect& b = spaces[j].r;
      Edge e;
      e.i = static_cast<int>(i);
      e.j = static_cast<int>(j);
      if (a.x1 == b.x0 || b.x1 == a.x0) {
        e.vline = true;
        e.coord = a.x1 == b.x0 ? a.x1 : a.x0;
        e.s0 = std::max(a.y0, b.y0);
        e.s1 = std::min(a.y1, b.y1);
      } else if (a.y1 == b.y0 || b.y1 == a.y0) {
        e.coord = a.y1 == b.y0 ? a.y1 : a.y0;
        e.s0 = std::max(a.x0, b.x0);
        e.s1 = std::min(a.x1, b.x1);
      } else {
        continue;
      }
      if (e.s1 > e.s0) edges.push_back(e);
    }
  }
  return edges;
}

struct UnionFind {
  std::vector<int> p;
  explicit UnionFind(std::size_t n) : p(n) { std::iota(p.begin(), p.end(), 0); }
  int find(int x) { return p[static_cast<std::size_t>(x)] == x ? x : p[static_cast<std::size_t>(x)] = find(p[static_cast<std::size_t>(x)]); }
  void unite(int a, int b) { p[static_cast<std::size_t>(find(a))] = find(b); }
};

/// A door in the edge's interval, kDoorMargin from both ends, jambs on a 50 mm raster.
bool place_door(Edge& e, Rng& rng) {
  if (e.length() < kDoorSpan) return false;
  int w = MapgenLimits::kDoorMin + 50 * static_cast<int>(rng.below(11));
  const int lo = (e.s0 + kDoorMargin + 49) / 50 * 50;
  while (w > MapgenLimits::kDoorMin && lo + w > e.s1 - kDoorMargin) w -= 50;
  const int hi = floor_div(e.s1 - kDoorMargin - w, 50) * 50;
  if (hi < lo) return false;
  const int d0 = lo + 50 * static_cast<int>(rng.below(static_cast<std::uint64_t>((hi - lo) / 50 + 1)));
  for (const auto& d : e.doors) {
    if (d0 < d.second + 1500 && d.first < d0 + w + 1500) return false;  // keep doors apart
  }
  e.doors.emplace_back(d0, d0 + w);
  std::sort(e.doors.begin(), e.doors.end());
  return true;
}

enum class PieceKind { kFull, kWindow, kLintel };

struct Piece {
  bool vline = false;
  int coord = 0, a = 0, b = 0;
  Material material = Material::kConcrete;
  int thickness = 100;
  PieceKind kind = PieceKind::kFull;
  int ext_a = 0, ext_b = 0;  // > 0 extends, < 0 trims the ends
};

/// Subtracts sorted, disjoint cuts from [a, b].
std::vector<std::pair<int, int>> subtract(int a, int b, std::vector<std::pair<int, int>> cuts) {
  std::sort(cuts.begin(), cuts.end());
  std::vector<std::pair<int, int>> out;
  int cur = a;
  for (const auto& [c0, c1] : cuts) {
    if (c1 <= cur) continue;
    if (c0 > cur) out.emplace_back(cur, std::min(c0, b));
    cur = std::max(cur, c1);
    if (cur >= b) break;
  }
  if (cur < b) out.emplace_back(cur, b);
  return out;
}

/// The generator's own occupancy raster, with the floor grid's semantics and alignment
/// (cells of 0.25 m on the world lattice; free = floor under the centre and no obstacle box
/// lower than robot height within the robot radius), so connectivity is checked before output.
struct Raster {
  int ox = 0, oy = 0, w = 0, h = 0;
  std::vector<std::uint8_t> floor;
  std::vector<std::uint16_t> blocked;

  int cx(int ix) const { return ox + ix * kCell + kCell / 2; }
  int cy(int iy) const { return oy + iy * kCell + kCell / 2; }
  std::size_t idx(int ix, int iy) const { return static_cast<std::size_t>(iy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(ix); }
  bool free(int ix, int iy) const {
    return ix >= 0 && iy >= 0 && ix < w && iy < h && floor[idx(ix, iy)] && blocked[idx(ix, iy)] == 0;
  }

  void init(const std::vector<MapBox>& boxes, const std::vector<MapRect>& blocks) {
    int x0 = 1 << 30, y0 = 1 << 30, x1 = -(1 << 30), y1 = -(1 << 30);
    for (const MapBox& b : boxes) {
      x0 = std::min(x0, b.lo[0]); y0 = std::min(y0, b.lo[1]);
      x1 = std::max(x1, b.hi[0]); y1 = std::max(y1, b.hi[1]);
    }
    ox = floor_div(x0, kCell) * kCell;
    oy = floor_div(y0, kCell) * kCell;
    w = (x1 - ox + kCell - 1) / kCell;
    h = (y1 - oy + kCell - 1) / kCell;
    floor.assign(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
    blocked.assign(floor.size(), 0);
    for (int iy = 0; iy < h; ++iy)
      for (int ix = 0; ix < w; ++ix)
        for (const MapRect& r : blocks)
          if (cx(ix) > r.x0 && cx(ix) < r.x1 && cy(iy) > r.y0 && cy(iy) < r.y1) floor[idx(ix, iy)] = 1;
  }

  void mark(const MapBox& b, int delta) {
    if (b.kind == BoxKind::kFloor || b.kind == BoxKind::kCeiling) return;
    if (b.lo[2] >= kRobotTop || b.hi[2] <= kFloorClear) return;
    const int ix0 = std::max(0, floor_div(b.lo[0] - kRobotRadius - ox, kCell));
    const int ix1 = std::min(w - 1, floor_div(b.hi[0] + kRobotRadius - ox, kCell));
    const int iy0 = std::max(0, floor_div(b.lo[1] - kRobotRadius - oy, kCell));
    const int iy1 = std::min(h - 1, floor_div(b.hi[1] + kRobotRadius - oy, kCell));
    for (int iy = iy0; iy <= iy1; ++iy) {
      for (int ix = ix0; ix <= ix1; ++ix) {
        const long long dx = std::max({b.lo[0] - cx(ix), 0, cx(ix) - b.hi[0]});
        const long long dy = std::max({b.lo[1] - cy(iy), 0, cy(iy) - b.hi[1]});
        if (dx * dx + dy * dy < static_cast<long long>(kRobotRadius) * kRobotRadius) {
          auto& c = blocked[idx(ix, iy)];
          c = static_cast<std::uint16_t>(c + delta);
        }
      }
    }
  }

  /// Cells reachable from (sx, sy): 8-connected, no corner cutting (as FloorGrid::reachable_from).
  std::vector<std::uint8_t> reach(int sx, int sy) const {
    std::vector<std::uint8_t> seen(floor.size(), 0);
    if (!free(sx, sy)) return seen;
    std::deque<std::pair<int, int>> q{{sx, sy}};
    seen[idx(sx, sy)] = 1;
    static constexpr int kNbr[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
    while (!q.empty()) {
      auto [x, y] = q.front();
      q.pop_front();
      for (const auto& d : kNbr) {
        const int nx = x + d[0], ny = y + d[1];
        if (!free(nx, ny) || seen[idx(nx, ny)]) continue;
        if (d[0] && d[1] && (!free(x + d[0], y) || !free(x, y + d[1]))) continue;
        seen[idx(nx, ny)] = 1;
        q.emplace_back(nx, ny);
      }
    }
    return seen;
  }

  std::size_t free_count() const {
    std::size_t n = 0;
    for (int iy = 0; iy < h; ++iy)
      for (int ix = 0; ix < w; ++ix) n += free(ix, iy) ? 1 : 0;
    return n;
  }

  /// True when all free cells form one region.
  bool connected() const {
    for (int iy = 0; iy < h; ++iy) {
      for (int ix = 0; ix < w; ++ix) {
        if (!free(ix, iy)) continue;
        const auto seen = reach(ix, iy);
        const std::size_t n = static_cast<std::size_t>(std::count(seen.begin(), seen.end(), 1));
        return n == free_count();
      }
    }
    return false;  // no free cell at all
  }
};

/// Everything one generation attempt builds.
class Builder {
 public:
  Builder(Layout layout, Rng& rng, GeneratedMap& out) : l_(std::move(layout)), rng_(rng), out_(out) {}

  bool run() {
    if (!doors()) return false;
    walls();
    raster_.init(out_.boxes, l_.blocks);
    for (const MapBox& b : out_.boxes) raster_.mark(b, 1);
    if (!raster_.connected()) return false;
    door_leaves();
    partitions();
    furniture();
    return start_and_targets();
  }

 private:
  // ---- doors ------------------------------------------------------------------------------
  bool doors() {
    edges_ = adjacency(l_.spaces);
    const auto& sp = l_.spaces;
    for (Edge& e : edges_) {
      const Space& a = sp[static_cast<std::size_t>(e.i)];
      const Space& b = sp[static_cast<std::size_t>(e.j)];
      e.open = a.circulation && b.circulation;
      if (e.open) continue;
      // As built: stud partitions between rooms, masonry where the building needs it (around a
      // core, between dwellings and from a dwelling to the common hallway), glazing on the
      // circulation side of glass-fronted rooms.
      const bool glass = (a.circulation && b.glass_front) || (b.circulation && a.glass_front);
      const bool masonry = a.core || b.core || a.unit != b.unit;
      if (glass) {
        e.material = Material::kSingleGlazing;
        e.thickness = MapgenLimits::kSingleGlazingPane;
      } else if (masonry) {
        e.material = Material::kBrick;
        e.thickness = MapgenLimits::kMasonry;
      }
    }
    UnionFind uf(sp.size());
    for (const Edge& e : edges_)
      if (e.open && e.length() >= 1200) uf.unite(e.i, e.j);
    int root = 0;
    for (std::size_t i = 0; i < sp.size(); ++i)
      if (sp[i].circulation) { root = static_cast<int>(i); break; }
    // Spanning tree: join rooms to the connected set, preferring a door from circulation.
    for (;;) {
      bool all = true;
      for (std::size_t i = 0; i < sp.size(); ++i) all = all && uf.find(static_cast<int>(i)) == uf.find(root);
      if (all) break;
      std::vector<std::size_t> cands[2];
      for (std::size_t k = 0; k < edges_.size(); ++k) {
        const Edge& e = edges_[k];
        if (e.open || e.length() < kDoorSpan) continue;
        const bool in_i = uf.find(e.i) == uf.find(root), in_j = uf.find(e.j) == uf.find(root);
        if (in_i == in_j) continue;
        const int inside = in_i ? e.i : e.j;
        cands[sp[static_cast<std::size_t>(inside)].circulation ? 0 : 1].push_back(k);
      }
      const auto& c = !cands[0].empty() ? cands[0] : cands[1];
      if (c.empty()) return false;
      Edge& e = edges_[c[rng_.below(c.size())]];
      if (!place_door(e, rng_)) return false;
      uf.unite(e.i, e.j);
    }
    // Extra doors make loops (several routes, as real floors have).
    for (Edge& e : edges_) {
      if (e.open || !e.doors.empty() || e.length() < kDoorSpan) continue;
      const Space& a = sp[static_cast<std::size_t>(e.i)];
      const Space& b = sp[static_cast<std::size_t>(e.j)];
      const double p = (a.circulation || b.circulation) ? 0.1 : l_.p_extra_door;
      if (chance(rng_, p)) place_door(e, rng_);
    }
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      const Edge& e = edges_[k];
      for (const auto& [d0, d1] : e.doors) {
        door_edges_.emplace_back(k, d0);
        MapDoor d;
        d.along_x = !e.vline;
        d.width = d1 - d0;
        d.x = e.vline ? e.coord : (d0 + d1) / 2;
        d.y = e.vline ? (d0 + d1) / 2 : e.coord;
        out_.doors.push_back(d);
        // Furniture and partitions keep out of a zone on both sides of each door.
        door_zones_.push_back(e.vline ? MapRect{e.coord - 1200, d0 - 300, e.coord + 1200, d1 + 300}
                                      : MapRect{d0 - 300, e.coord - 1200, d1 + 300, e.coord + 1200});
      }
    }
    return true;
  }

  // ---- walls ------------------------------------------------------------------------------
  void add_window_pieces(std::vector<Piece>& out, const Piece& p, bool glazed) {
    // Window band(s) in a facade interval; the rest stays solid concrete.
    std::vector<std::pair<int, int>> wins;
    const int lo = p.a + kDoorMargin, hi = p.b - kDoorMargin;
    if (glazed) {
      for (int x = lo; x + 900 <= hi;) {
        const int ww = std::min(hi - x, pick(rng_, 1800, 2400));
        if (ww < 900) break;
        wins.emplace_back(x, x + ww);
        x += ww + 900;
      }
    } else if (hi - lo >= 900 && chance(rng_, l_.p_window)) {
      const int ww = pick(rng_, 900, std::min(3000, hi - lo));
      const int x = pick(rng_, lo, hi - ww);
      wins.emplace_back(x, x + ww);
    }
    for (const auto& [s0, s1] : subtract(p.a, p.b, wins)) {
      Piece q = p;
      q.a = s0;
      q.b = s1;
      out.push_back(q);
    }
    for (const auto& [s0, s1] : wins) {
      Piece q = p;
      q.a = s0;
      q.b = s1;
      q.kind = PieceKind::kWindow;
      out.push_back(q);
    }
  }

  void walls() {
    std::vector<Piece> raw;
    for (const Edge& e : edges_) {
      if (e.open) continue;
      Piece base;
      base.vline = e.vline;
      base.coord = e.coord;
      base.material = e.material;
      base.thickness = e.thickness;
      for (const auto& [s0, s1] : subtract(e.s0, e.s1, e.doors)) {
        Piece q = base;
        q.a = s0;
        q.b = s1;
        raw.push_back(q);
      }
      for (const auto& [d0, d1] : e.doors) {
        Piece q = base;
        q.a = d0;
        q.b = d1;
        q.kind = PieceKind::kLintel;
        raw.push_back(q);
      }
    }
    // Facades: the parts of each space's sides that no other space covers.
    for (std::size_t si = 0; si < l_.spaces.size(); ++si) {
      const Space& s = l_.spaces[si];
      const MapRect& r = s.r;
      const std::array<std::tuple<bool, int, int, int>, 4> sides = {
          std::tuple{false, r.y0, r.x0, r.x1}, std::tuple{false, r.y1, r.x0, r.x1},
          std::tuple{true, r.x0, r.y0, r.y1}, std::tuple{true, r.x1, r.y0, r.y1}};
      for (const auto& [vline, coord, a, b] : sides) {
        std::vector<std::pair<int, int>> covered;
        for (const Edge& e : edges_) {
          if ((e.i == static_cast<int>(si) || e.j == static_cast<int>(si)) && e.vline == vline && e.coord == coord)
            covered.emplace_back(e.s0, e.s1);
        }
        for (const auto& [s0, s1] : subtract(a, b, covered)) {
          Piece p;
          p.vline = vline;
          p.coord = coord;
          p.a = s0;
          p.b = s1;
          p.material = Material::kConcrete;
          p.thickness = MapgenLimits::kOuterWall;
          add_window_pieces(raw, p, s.circulation && l_.glazed_circulation);
        }
      }
    }
    // Merge collinear touching pieces of the same kind: one box per wall segment.
    std::sort(raw.begin(), raw.end(), [](const Piece& p, const Piece& q) {
      return std::tie(p.vline, p.coord, p.a, p.b) < std::tie(q.vline, q.coord, q.a, q.b);
    });
    std::vector<Piece> pieces;
    for (const Piece& p : raw) {
      if (!pieces.empty()) {
        Piece& last = pieces.back();
        if (last.vline == p.vline && last.coord == p.coord && last.b == p.a && last.kind == PieceKind::kFull &&
            p.kind == PieceKind::kFull && last.material == p.material && last.thickness == p.thickness) {
          last.b = p.b;
          continue;
        }
      }
      pieces.push_back(p);
    }
    fix_junctions(pieces);
    for (const Piece& p : pieces) emit(p);
    for (const MapRect& b : l_.blocks) {
      out_.boxes.push_back({{b.x0, b.y0, -MapgenLimits::kSlabThickness}, {b.x1, b.y1, 0}, Material::kConcrete, BoxKind::kFloor});
      out_.boxes.push_back({{b.x0, b.y0, MapgenLimits::kWallHeight},
                            {b.x1, b.y1, MapgenLimits::kWallHeight + MapgenLimits::kSlabThickness},
                            Material::kCeilingBoard, BoxKind::kCeiling});
    }
  }

  /// Corners and T-junctions without gaps or coplanar overlaps: at an L corner the wall along x
  /// runs on over the corner square and the wall along y stops at its face; a wall ending on a
  /// wall that passes by stops at (vertical) or inside (horizontal) it.
  static void fix_junctions(std::vector<Piece>& pieces) {
    std::map<std::pair<bool, int>, std::vector<std::size_t>> lines;
    for (std::size_t k = 0; k < pieces.size(); ++k)
      if (pieces[k].kind != PieceKind::kLintel) lines[{pieces[k].vline, pieces[k].coord}].push_back(k);
    auto on_line = [&](bool vline, int coord) -> const std::vector<std::size_t>& {
      static const std::vector<std::size_t> kNone;
      auto it = lines.find({vline, coord});
      return it == lines.end() ? kNone : it->second;
    };
    auto continues = [&](const Piece& p, std::size_t self, int end, bool at_a) {
      for (std::size_t q : on_line(p.vline, p.coord))
        if (q != self && (at_a ? pieces[q].b == end : pieces[q].a == end)) return true;
      return false;
    };
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      Piece& p = pieces[k];
      if (p.vline || p.kind == PieceKind::kLintel) continue;
      for (bool at_a : {true, false}) {
        const int xe = at_a ? p.a : p.b;
        if (continues(p, k, xe, at_a)) continue;
        bool below = false, above = false, through = false;
        int t = 0;
        for (std::size_t q : on_line(true, xe)) {
          const Piece& v = pieces[q];
          if (v.a < p.coord && p.coord < v.b) through = true;
          if (v.b == p.coord) { below = true; t = std::max(t, v.thickness); }
          if (v.a == p.coord) { above = true; t = std::max(t, v.thickness); }
        }
        if (through || (below && above) || !(below || above)) continue;
        (at_a ? p.ext_a : p.ext_b) = t / 2;
      }
    }
    for (std::size_t k = 0; k < pieces.size(); ++k) {
      Piece& p = pieces[k];
      if (!p.vline || p.kind == PieceKind::kLintel) continue;
      for (bool at_a : {true, false}) {
        const int ye = at_a ? p.a : p.b;
        if (continues(p, k, ye, at_a)) continue;
        int trim = 1 << 30;
        for (std::size_t q : on_line(false, ye)) {
          const Piece& hz = pieces[q];
          if (hz.a - hz.ext_a < p.coord + p.thickness / 2 && p.coord - p.thickness / 2 < hz.b + hz.ext_b)
            trim = std::min(trim, hz.thickness / 2);
        }
        if (trim != 1 << 30) (at_a ? p.ext_a : p.ext_b) = -trim;
      }
    }
  }

  void box_of(const Piece& p, int t, int z0, int z1, Material m, BoxKind kind) {
    MapBox b;
    b.material = m;
    b.kind = kind;
    const int u0 = p.a - p.ext_a, u1 = p.b + p.ext_b;
    if (p.vline) {
      b.lo = {p.coord - t / 2, u0, z0};
      b.hi = {p.coord + t / 2, u1, z1};
    } else {
      b.lo = {u0, p.coord - t / 2, z0};
      b.hi = {u1, p.coord + t / 2, z1};
    }
    out_.boxes.push_back(b);
  }

  void emit(const Piece& p) {
    const int top = MapgenLimits::kWallHeight;
    switch (p.kind) {
      case PieceKind::kFull: box_of(p, p.thickness, 0, top, p.material, BoxKind::kWall); break;
      case PieceKind::kLintel: box_of(p, p.thickness, MapgenLimits::kDoorHeight, top, p.material, BoxKind::kLintel); break;
      case PieceKind::kWindow:
        box_of(p, p.thickness, 0, kSill, p.material, BoxKind::kWall);
        box_of(p, MapgenLimits::kDoubleGlazingPane, kSill, MapgenLimits::kDoorHeight,
               Material::kDoubleGlazing, BoxKind::kWindowGlass);
        box_of(p, p.thickness, MapgenLimits::kDoorHeight, top, p.material, BoxKind::kWall);
        break;
    }
  }

  // ---- door leaves ------------------------------------------------------------------------
  /// A leaf for every doorway into a room: open at 90 degrees inside the room, hinged at one
  /// jamb, as wide as the opening, beside it so the clear width stays. Tried in the room(s) and at
  /// both jambs in a seeded order; kept only where it is clear of the other doorways and leaves,
  /// leaves a passage to the far wall and keeps the floor connected. Otherwise a bare doorway.
  void door_leaves() {
    const std::size_t n_doors = out_.doors.size();
    for (std::size_t k = 0; k < n_doors; ++k) {
      const Edge& e = edges_[door_edges_[k].first];
      const int d0 = door_edges_[k].second, w = out_.doors[k].width;
      std::vector<int> rooms;
      for (int si : {e.i, e.j})
        if (!l_.spaces[static_cast<std::size_t>(si)].circulation) rooms.push_back(si);
      if (rooms.size() == 2 && chance(rng_, 0.5)) std::swap(rooms[0], rooms[1]);
      const bool d0_first = chance(rng_, 0.5);
      for (int si : rooms) {
        bool placed = false;
        for (bool at_d0 : {d0_first, !d0_first}) {
          if (try_leaf(k, e, l_.spaces[static_cast<std::size_t>(si)].r, d0, w, at_d0)) {
            placed = true;
            break;
          }
        }
        if (placed) break;
      }
    }
  }

  bool try_leaf(std::size_t door, const Edge& e, const MapRect& room, int d0, int w, bool at_d0) {
    constexpr int kPassage = 900;  // mm from the leaf's free edge to the room's far wall line
    constexpr int kClear = 300;    // mm kept between the leaf and other doorways, leaves, furniture
    const int leaf = MapgenLimits::kDoorLeaf;
    // Across the wall: from the room-side face (plus the hinge gap) w into the room.
    const int lo_edge = e.vline ? room.x0 : room.y0, hi_edge = e.vline ? room.x1 : room.y1;
    const int side = lo_edge == e.coord ? 1 : -1;  // the room lies on the +normal side
    const int near = e.coord + side * (e.thickness / 2 + MapgenLimits::kHingeGap);
    const int far = near + side * w;
    const int far_wall = side > 0 ? hi_edge : lo_edge;
    if (side * (far_wall - far) < kPassage) return false;
    // Along the wall: beside the jamb, outside the opening.
    const int u0 = at_d0 ? d0 - leaf : d0 + w, u1 = u0 + leaf;
    const int a0 = std::min(near, far), a1 = std::max(near, far);
    const MapRect r = e.vline ? MapRect{a0, u0, a1, u1} : MapRect{u0, a0, u1, a1};
    for (std::size_t z = 0; z < door_zones_.size(); ++z)
      if (z != door && overlaps(grow(r, kClear), door_zones_[z])) return false;
    MapBox b{
        {r.x0, r.y0, 0}, {r.x1, r.y1, MapgenLimits::kDoorLeafHeight}, Material::kWoodDoor, BoxKind::kDoor};
    raster_.mark(b, 1);
    if (!raster_.connected()) {
      raster_.mark(b, -1);
      return false;
    }
    out_.doors[door].leaf = static_cast<int>(out_.boxes.size());
    out_.boxes.push_back(b);
    door_zones_.push_back(grow(r, kClear));
    return true;
  }

  // ---- partitions and furniture -----------------------------------------------------------
  /// Adds a box if it keeps out of door zones and furniture aisles and the floor stays one
  /// connected region; otherwise leaves everything as it was.
  bool try_add(const MapRect& r, int height, Material m, int gap) {
    for (const MapRect& z : door_zones_)
      if (overlaps(r, z)) return false;
    for (const MapRect& f : placed_)
      if (overlaps(grow(r, gap), f)) return false;
    MapBox b{{r.x0, r.y0, 0}, {r.x1, r.y1, height}, m, BoxKind::kFurniture};
    if (height == MapgenLimits::kWallHeight) b.kind = BoxKind::kWall;
    raster_.mark(b, 1);
    if (!raster_.connected()) {
      raster_.mark(b, -1);
      return false;
    }
    out_.boxes.push_back(b);
    placed_.push_back(r);
    return true;
  }

  void partitions() {
    std::vector<std::size_t> open;
    for (std::size_t i = 0; i < l_.spaces.size(); ++i)
      if (l_.spaces[i].use == RoomUse::kOpenOffice) open.push_back(i);
    if (open.empty()) return;
    int added = 0;
    for (int tries = 0; tries < 80 && added < l_.partitions_wanted; ++tries) {
      const MapRect space = l_.spaces[open[rng_.below(open.size())]].r;
      const MapRect in = inset(space, 1500);
      const bool along_x = chance(rng_, 0.5);
      const int len = pick(rng_, 3000, 7000);
      const bool glass = chance(rng_, 0.6);
      const Material m = glass ? Material::kSingleGlazing : Material::kDrywallPartition;
      const int half_t = (glass ? MapgenLimits::kSingleGlazingPane : MapgenLimits::kPartition) / 2;
      // Half of them start at a facade (touching its inner face), dividing the floor into bays.
      const bool attach = chance(rng_, 0.5);
      const bool at_lo = chance(rng_, 0.5);
      const int half = MapgenLimits::kOuterWall / 2;
      MapRect r;
      if (along_x) {
        if (in.height() < 0) continue;
        const int y = pick(rng_, in.y0, in.y1);
        int x = 0;
        if (attach && at_lo && space.x0 == 0) x = half;
        else if (attach && !at_lo && space.x1 == out_.width) x = out_.width - half - len;
        else if (in.width() >= len) x = pick(rng_, in.x0, in.x1 - len);
        else continue;
        r = {x, y - half_t, x + len, y + half_t};
      } else {
        if (in.width() < 0) continue;
        const int x = pick(rng_, in.x0, in.x1);
        int y = 0;
        if (attach && at_lo && space.y0 == 0) y = half;
        else if (attach && !at_lo && space.y1 == out_.depth) y = out_.depth - half - len;
        else if (in.height() >= len) y = pick(rng_, in.y0, in.y1 - len);
        else continue;
        r = {x - half_t, y, x + half_t, y + len};
      }
      if (try_add(r, MapgenLimits::kWallHeight, m, 1500)) ++added;
    }
  }

  /// A block against one wall of the room (in a corner or at least an aisle from the corners).
  bool wall_item(const MapRect& room, int len, int dep, int height, Material m) {
    const MapRect in = inset(room, 200);
    const int first = static_cast<int>(rng_.below(4));
    for (int k = 0; k < 4; ++k) {
      const int side = (first + k) % 4;
      const bool along_x = side < 2;
      const int along = along_x ? in.width() : in.height();
      const int across = along_x ? in.height() : in.width();
      if (len > along || dep + 900 > across) continue;
      std::vector<int> opts{0, along - len};
      if (along - len - 900 >= 900) opts.push_back(pick(rng_, 900, along - len - 900));
      const int u = opts[rng_.below(opts.size())];
      MapRect r;
      if (along_x) {
        r.x0 = in.x0 + u;
        r.x1 = r.x0 + len;
        r.y0 = side == 0 ? in.y0 : in.y1 - dep;
        r.y1 = r.y0 + dep;
      } else {
        r.y0 = in.y0 + u;
        r.y1 = r.y0 + len;
        r.x0 = side == 2 ? in.x0 : in.x1 - dep;
        r.x1 = r.x0 + dep;
      }
      if (try_add(r, height, m, kFurnitureGap)) return true;
    }
    return false;
  }

  /// A free-standing block with an aisle all round; centred (with jitter) or anywhere.
  bool free_item(const MapRect& room, int len, int dep, int height, Material m, bool centred) {
    const MapRect in = inset(room, 200 + 900);
    const bool along_x = room.width() >= room.height();
    const int wx = along_x ? len : dep, wy = along_x ? dep : len;
    if (in.width() < wx || in.height() < wy) return false;
    for (int tries = 0; tries < (centred ? 3 : 12); ++tries) {
      int x = 0, y = 0;
      if (centred) {
        x = (in.x0 + in.x1 - wx) / 2 / 50 * 50 + 50 * (static_cast<int>(rng_.below(5)) - 2);
        y = (in.y0 + in.y1 - wy) / 2 / 50 * 50 + 50 * (static_cast<int>(rng_.below(5)) - 2);
        x = std::clamp(x, in.x0, in.x1 - wx);
        y = std::clamp(y, in.y0, in.y1 - wy);
      } else {
        x = pick(rng_, in.x0, in.x1 - wx);
        y = pick(rng_, in.y0, in.y1 - wy);
      }
      if (try_add({x, y, x + wx, y + wy}, height, m, kFurnitureGap)) return true;
    }
    return false;
  }

  void cabinet(const MapRect& r, double p_metal) {
    if (chance(rng_, p_metal)) wall_item(r, pick(rng_, 800, 1200), 500, 1200, Material::kMetal);
    else
      wall_item(r, pick(rng_, 800, 1400), pick(rng_, 400, 500), pick(rng_, 900, 1000), Material::kWoodShell);
  }

  void furniture() {
    int clusters = l_.desk_clusters_wanted;
    for (const Space& s : l_.spaces) {
      const MapRect& r = s.r;
      const long long area = static_cast<long long>(r.width()) * r.height() / 1'000'000;
      switch (s.use) {
        case RoomUse::kCorridor: break;
        case RoomUse::kHall:
          free_item(r, pick(rng_, 2000, 3000), 700, 1000, Material::kWoodShell, false);  // counter
          free_item(r, pick(rng_, 1600, 2000), 500, 500, Material::kWoodShell, false);   // bench
          if (chance(rng_, 0.4)) cabinet(r, 0.5);
          break;
        case RoomUse::kOpenOffice: {
          const int n = std::max(1, clusters / 2 + static_cast<int>(area / 60));
          for (int i = 0; i < n && clusters > 0; ++i)
            if (free_item(r, pick(rng_, 2400, 3200), pick(rng_, 1400, 1600), 750, Material::kWoodShell,
                          false))
              --clusters;
          if (chance(rng_, 0.5)) cabinet(r, 0.5);
          break;
        }
        case RoomUse::kOffice:
          wall_item(r, pick(rng_, 1200, 1600), pick(rng_, 600, 800), 750, Material::kWoodShell);
          if (area > 20)
            wall_item(r, pick(rng_, 1200, 1600), pick(rng_, 600, 800), 750, Material::kWoodShell);
          if (chance(rng_, 0.6)) cabinet(r, 0.25);
          break;
        case RoomUse::kMeeting: {
          const int along = std::max(r.width(), r.height()) - 2 * 1300;
          free_item(r, std::clamp(along / 100 * 100, 1800, 3600), pick(rng_, 1000, 1200), 750,
                    Material::kWoodShell, true);
          if (chance(rng_, 0.3)) cabinet(r, 0.3);
          break;
        }
        case RoomUse::kStorage:
          for (int i = 0; i < 1 + static_cast<int>(rng_.below(3)); ++i) cabinet(r, 0.5);
          break;
        case RoomUse::kKitchen:
          wall_item(r, pick(rng_, 1800, 3000), 600, 900, Material::kWoodShell);
          free_item(r, pick(rng_, 1600, 2400), pick(rng_, 900, 1000), 900, Material::kWoodShell, true);
          break;
        case RoomUse::kLiving:
          wall_item(r, pick(rng_, 1800, 2400), 900, 800, Material::kWoodShell);  // sofa
          free_item(r, pick(rng_, 1000, 1200), 600, 500, Material::kWoodShell, true);
          if (chance(rng_, 0.5)) cabinet(r, 0.1);
          break;
        case RoomUse::kBedroom:
          if (!wall_item(r, 1600, 2000, 500, Material::kWoodShell))
            wall_item(r, 2000, 1400, 500, Material::kWoodShell);
          wall_item(r, pick(rng_, 1000, 1800), 600, 1000, Material::kWoodShell);  // wardrobe
          break;
        case RoomUse::kBath:
          wall_item(r, 600, 500, 900, Material::kWoodShell);
          break;
      }
    }
  }

  // ---- start and targets ------------------------------------------------------------------
  /// Free cells 3 m or farther from cell (sx, sy) whose centre it sees: the segment between the
  /// two centres crosses no box reaching above the radio heights (1 m; low furniture does not
  /// block the line of sight).
  std::size_t visible_cells(int sx, int sy) const {
    constexpr int kRadioLow = 1000;  // mm, the lower of the Tx and Rx heights
    const Raster& g = raster_;
    std::vector<const MapBox*> tall;
    for (const MapBox& b : out_.boxes)
      if (b.kind != BoxKind::kFloor && b.kind != BoxKind::kCeiling && b.hi[2] > kRadioLow &&
          b.lo[2] < kRadioLow)
        tall.push_back(&b);
    const double ax = g.cx(sx), ay = g.cy(sy);
    const long long min_sq =
        static_cast<long long>(MapgenLimits::kTargetSpacing) * MapgenLimits::kTargetSpacing;
    std::size_t n = 0;
    for (int iy = 0; iy < g.h; ++iy) {
      for (int ix = 0; ix < g.w; ++ix) {
        if (!g.free(ix, iy)) continue;
        const long long dx = g.cx(ix) - g.cx(sx), dy = g.cy(iy) - g.cy(sy);
        if (dx * dx + dy * dy < min_sq) continue;
        const double bx = g.cx(ix), by = g.cy(iy);
        bool blocked = false;
        for (const MapBox* b : tall) {
          // Slab test of the segment a -> b against the box footprint.
          double t0 = 0.0, t1 = 1.0;
          const double o[2] = {ax, ay}, d[2] = {bx - ax, by - ay};
          bool miss = false;
          for (int k = 0; k < 2 && !miss; ++k) {
            if (d[k] == 0.0) {
              miss = o[k] < b->lo[k] || o[k] > b->hi[k];
              continue;
            }
            double u0 = (b->lo[k] - o[k]) / d[k], u1 = (b->hi[k] - o[k]) / d[k];
            if (u0 > u1) std::swap(u0, u1);
            t0 = std::max(t0, u0);
            t1 = std::min(t1, u1);
            miss = t0 > t1;
          }
          if (!miss) {
            blocked = true;
            break;
          }
        }
        n += blocked ? 0 : 1;
      }
    }
    return n;
  }

  bool start_and_targets() {
    const Raster& g = raster_;
    // Chebyshev distance (cells) of each free cell to the nearest blocked cell.
    std::vector<int> dist(g.floor.size(), 0);
    std::deque<std::pair<int, int>> q;
    for (int iy = 0; iy < g.h; ++iy)
      for (int ix = 0; ix < g.w; ++ix) {
        if (g.free(ix, iy)) dist[g.idx(ix, iy)] = 1 << 20;
        else q.emplace_back(ix, iy);
      }
    while (!q.empty()) {
      auto [x, y] = q.front();
      q.pop_front();
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (!g.free(nx, ny)) continue;
          int& d = dist[g.idx(nx, ny)];
          if (d > dist[g.idx(x, y)] + 1) {
            d = dist[g.idx(x, y)] + 1;
            q.emplace_back(nx, ny);
          }
        }
    }
    auto in_circulation = [&](int ix, int iy) {
      for (const Space& s : l_.spaces)
        if (s.circulation && g.cx(ix) > s.r.x0 && g.cx(ix) < s.r.x1 && g.cy(iy) > s.r.y0 && g.cy(iy) < s.r.y1) return true;
      return false;
    };
    std::vector<std::pair<int, int>> eligible, start_cells;
    for (int iy = 0; iy < g.h; ++iy)
      for (int ix = 0; ix < g.w; ++ix) {
        if (dist[g.idx(ix, iy)] < 3) continue;
        eligible.emplace_back(ix, iy);
        if (in_circulation(ix, iy)) start_cells.emplace_back(ix, iy);
      }
    if (start_cells.empty()) start_cells = eligible;
    if (start_cells.empty()) return false;
    // The start should see a good part of the floor (the benchmark needs line-of-sight targets
    // 3 m away): of a few seeded candidates take the first that sees enough, else the best.
    constexpr int kStartTries = 12;
    constexpr std::size_t kMinVisible = 300;  // free cells in line of sight, 3 m or farther
    std::pair<int, int> start = start_cells[rng_.below(start_cells.size())];
    std::size_t best_seen = visible_cells(start.first, start.second);
    for (int k = 1; k < kStartTries && best_seen < kMinVisible; ++k) {
      const auto cand = start_cells[rng_.below(start_cells.size())];
      const std::size_t seen = visible_cells(cand.first, cand.second);
      if (seen > best_seen) {
        best_seen = seen;
        start = cand;
      }
    }
    const auto [sx, sy] = start;
    // Heading: the axis direction with the longest free run ahead (down the corridor).
    static constexpr int kDirs[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    int best_dir = 0, best_run = -1;
    for (int d = 0; d < 4; ++d) {
      int run = 0;
      while (g.free(sx + kDirs[d][0] * (run + 1), sy + kDirs[d][1] * (run + 1))) ++run;
      if (run > best_run) { best_run = run; best_dir = d; }
    }
    out_.start.x = g.cx(sx) / 1000.0;
    out_.start.y = g.cy(sy) / 1000.0;
    out_.start.phi = wrap_angle(deg2rad(90.0 * best_dir));
    // Targets: randomised farthest-point sampling, so they spread over the whole floor.
    std::vector<std::pair<long long, long long>> chosen{{g.cx(sx), g.cy(sy)}};
    const long long min_sq = static_cast<long long>(MapgenLimits::kTargetSpacing) * MapgenLimits::kTargetSpacing;
    for (int k = 0; k < MapgenLimits::kTargetCount; ++k) {
      std::vector<long long> dmin(eligible.size());
      long long best = 0;
      for (std::size_t i = 0; i < eligible.size(); ++i) {
        long long m = 1LL << 62;
        for (const auto& [px, py] : chosen) {
          const long long dx = g.cx(eligible[i].first) - px, dy = g.cy(eligible[i].second) - py;
          m = std::min(m, dx * dx + dy * dy);
        }
        dmin[i] = m;
        best = std::max(best, m);
      }
      if (best < min_sq) return false;
      std::vector<std::size_t> cands;
      for (std::size_t i = 0; i < eligible.size(); ++i)
        if (dmin[i] * 100 >= best * 49) cands.push_back(i);  // within 70 % of the farthest distance
      const auto& c = eligible[cands[rng_.below(cands.size())]];
      chosen.emplace_back(g.cx(c.first), g.cy(c.second));
      out_.targets.emplace_back(g.cx(c.first) / 1000.0, g.cy(c.second) / 1000.0);
    }
    out_.free_cells = g.free_count();
    return true;
  }

  Layout l_;
  Rng& rng_;
  GeneratedMap& out_;
  std::vector<Edge> edges_;
  std::vector<MapRect> door_zones_;                      // parallel to out_.doors, then leaf zones
  std::vector<std::pair<std::size_t, int>> door_edges_;  // per door: its edge and its jamb d0
  std::vector<MapRect> placed_;
  Raster raster_;
};

Layout make_layout(Topology t, Rng& rng) {
  switch (t) {
    case Topology::kCorridor: return layout_corridor(rng);
    case Topology::kOffices: return layout_offices(rng);
    case Topology::kOpenPlan: return layout_open_plan(rng);
    case Topology::kHall: return layout_hall(rng);
    case Topology::kLShape: return layout_l_shape(rng);
    case Topology::kUShape: return layout_u_shape(rng);
    case Topology::kApartment: return layout_apartment(rng);
  }
  return layout_corridor(rng);
}

}  // namespace
}  // namespace detail

GeneratedMap generate_map(std::uint64_t seed, Topology topology, std::string name, std::string split) {
  constexpr int kAttempts = 64;
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    Rng rng(derive_seed({"wdt_mapgen", topology_name(topology), seed, attempt}));
    detail::Layout layout = detail::make_layout(topology, rng);
    detail::transform_layout(layout, static_cast<int>(rng.below(8)));
    GeneratedMap m;
    m.name = name;
    m.split = split;
    m.seed = seed;
    m.topology = topology;
    m.attempt = attempt;
    for (const MapRect& b : layout.blocks) {
      m.width = std::max(m.width, b.x1);
      m.depth = std::max(m.depth, b.y1);
    }
    m.footprint = layout.blocks;
    for (const detail::Space& s : layout.spaces) m.rooms.push_back({s.r, s.use, s.circulation});
    detail::Builder builder(std::move(layout), rng, m);
    if (builder.run()) return m;
  }
  throw Error("wdt_mapgen: no valid " + std::string(topology_name(topology)) + " layout for seed " +
              std::to_string(seed) + " after " + std::to_string(kAttempts) + " attempts");
}

}  // namespace wdt
