#pragma once
/// The wireless field: the channel at every free floor-grid cell for one (map, transmitter) pair,
/// the digital twin's product. Immutable once built; share between threads.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <vector>

#include "wdt/geometry/grid2d.hpp"
#include "wdt/rf/channel.hpp"

namespace wdt {

class WirelessField {
 public:
  WirelessField() = default;

  const GridSpec& spec() const { return spec_; }
  /// True for cells that were traced (the floor grid's free cells).
  bool has(GridIndex g) const { return spec_.contains(g) && traced_[spec_.linear(g)] != 0; }
  /// Channel of a traced cell (asserts has(g)).
  const Channel& at(GridIndex g) const { return channels_[spec_.linear(g)]; }
  /// Steepest-ascent direction of total SNR over the 8 neighbours (the paper's nu_t), world
  /// azimuth in rad; NaN where no neighbour is stronger.
  float snr_ascent(GridIndex g) const { return ascent_[spec_.linear(g)]; }
  const Vec3& tx() const { return tx_; }

  // Raw storage, one entry per grid cell (row-major as GridSpec::linear).
  std::vector<Channel>& channels() { return channels_; }
  std::vector<std::uint8_t>& traced() { return traced_; }
  std::vector<float>& ascent() { return ascent_; }
  const std::vector<Channel>& channels() const { return channels_; }
  const std::vector<std::uint8_t>& traced() const { return traced_; }
  const std::vector<float>& ascent() const { return ascent_; }
  void set_spec(const GridSpec& s) { spec_ = s; }
  void set_tx(const Vec3& tx) { tx_ = tx; }

 private:
  GridSpec spec_;
  Vec3 tx_{0, 0, 0};
  std::vector<Channel> channels_;
  std::vector<std::uint8_t> traced_;
  std::vector<float> ascent_;
};

}  // namespace wdt
