#pragma once
/// Grid rasterisation helpers shared by mapping and planning.
#include <vector>

#include "wdt/geometry/grid2d.hpp"

namespace wdt {

/// Cells crossed by the segment from the centre of a to the centre of b (Bresenham, both ends
/// included, in order from a to b).
std::vector<GridIndex> line_cells(GridIndex a, GridIndex b);

}  // namespace wdt
