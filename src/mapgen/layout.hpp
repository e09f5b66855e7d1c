#pragma once
// Private to mapgen: the 2D layout every topology produces (a tiling of the building footprint
// by axis-aligned spaces, in integer millimetres) and the helpers the topologies share.
#include <cstdint>
#include <vector>

#include "wdt/core/rng.hpp"
#include "wdt/mapgen/generator.hpp"

namespace wdt::detail {

/// A space of the layout before walls exist.
struct Space {
  MapRect r;
  RoomUse use = RoomUse::kOffice;
  bool circulation = false;
  bool glass_front = false;  ///< its walls to circulation are glass
  int unit = -1;             ///< dwelling it belongs to (apartments; -1: none); party walls are masonry
  bool core = false;         ///< a masonry core (stairs, shafts, WC in an open plan)
};

/// Everything a topology decides; the common pipeline turns it into walls, doors and boxes.
struct Layout {
  std::vector<MapRect> blocks;   ///< footprint, non-overlapping
  std::vector<Space> spaces;     ///< tile the footprint exactly
  double p_extra_door = 0.15;    ///< extra room-room doors (loops)
  double p_window = 0.6;         ///< exterior room sides with a window band
  bool glazed_circulation = false;  ///< circulation facades fully glazed (courtyard corridors)
  int partitions_wanted = 0;     ///< free-standing partitions to try in open areas
  int desk_clusters_wanted = 0;  ///< desk clusters to try in open areas
};

/// Uniform multiple of step in [lo, hi] (lo, hi rounded inward to step).
int pick(Rng& rng, int lo, int hi, int step = 100);
/// True with probability p.
bool chance(Rng& rng, double p);

/// Cut points a = c0 < c1 < ... < cn = b with pieces in [min_w, max_w] where possible
/// (multiples of 100 mm when a, b are).
std::vector<int> split_span(Rng& rng, int a, int b, int min_w, int max_w);

/// Which side of a block faces its access corridor.
enum class Side { kSouth, kNorth, kWest, kEast };

/// Fills a block with rooms in rows along the access side: one row, or a front row and a back
/// row when the block is deeper than 7.5 m. Room widths in [min_w, max_w].
void fill_block(Layout& layout, Rng& rng, const MapRect& r, Side access, int min_w, int max_w);
/// Fills a block with irregular rooms by recursive splits (apartments).
void fill_bsp(Layout& layout, Rng& rng, const MapRect& r);

/// The topologies, in a canonical orientation (the pipeline then rotates / mirrors them).
Layout layout_corridor(Rng& rng);
Layout layout_offices(Rng& rng);
Layout layout_open_plan(Rng& rng);
Layout layout_hall(Rng& rng);
Layout layout_l_shape(Rng& rng);
Layout layout_u_shape(Rng& rng);
Layout layout_apartment(Rng& rng);

}  // namespace wdt::detail
