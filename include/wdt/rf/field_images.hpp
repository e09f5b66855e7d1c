#pragma once
/// PNG views of a wireless field, like the paper's Fig. 2: an SNR heat map with a colour bar,
/// a link-state map, and arrows of the strongest path's AoA; obstacles of the floor grid drawn in
/// dark grey, the Tx marked by a magenta cross. Image +y is world +y (north up).
#include <filesystem>
#include <string>

#include "wdt/rf/field.hpp"
#include "wdt/scene/floor_grid.hpp"

namespace wdt {

struct FieldImageOptions {
  int pixels_per_cell = 8;        ///< image scale
  double snr_min_db = 0.0;        ///< colour scale low end (outage drawn black)
  double snr_max_db = 60.0;       ///< colour scale high end
  int arrow_every = 4;            ///< one AoA arrow every N cells in x and y
};

/// Writes <prefix>_snr.png, <prefix>_link.png and <prefix>_aoa.png (atomically). Throws Error
/// naming the file if one cannot be encoded or written.
void write_field_images(const WirelessField& field, const FloorGrid& grid,
                        const std::filesystem::path& prefix, const FieldImageOptions& options = {});

}  // namespace wdt
