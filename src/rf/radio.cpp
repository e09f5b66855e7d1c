#include "wdt/rf/radio.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "wdt/core/error.hpp"
#include "wdt/rf/channel.hpp"

namespace wdt {

double RadioConfig::noise_dbm() const {
  return -174.0 + 10.0 * std::log10(bandwidth_hz) + noise_figure_db;
}

void RadioConfig::validate() const {
  require(frequency_hz > 0 && std::isfinite(frequency_hz), "", "radio.frequency_hz", "must be > 0");
  require(bandwidth_hz > 0 && std::isfinite(bandwidth_hz), "", "radio.bandwidth_hz", "must be > 0");
  require(std::isfinite(noise_figure_db), "", "radio.noise_figure_db", "must be finite");
  require(std::isfinite(tx_power_dbm), "", "radio.tx_power_dbm", "must be finite");
  require(std::isfinite(array_gain_db), "", "radio.array_gain_db", "must be finite");
  require(std::isfinite(detection_snr_db), "", "radio.detection_snr_db", "must be finite");
  require(max_paths >= 1 && max_paths <= kMaxPaths, "", "radio.max_paths",
          "must be in 1.." + std::to_string(kMaxPaths));
}

double free_space_loss_db(double distance_m, double frequency_hz) {
  return 20.0 * std::log10(4.0 * std::numbers::pi * distance_m * frequency_hz / kSpeedOfLight);
}

double path_snr_db(const RadioConfig& radio, double distance_m, double interaction_loss_db) {
  return radio.tx_power_dbm + radio.array_gain_db -
         free_space_loss_db(distance_m, radio.frequency_hz) - interaction_loss_db -
         radio.noise_dbm();
}

double knife_edge_loss_db(double nu) {
  if (nu <= -0.78) return 0.0;
  const double a = nu - 0.1;
  return 6.9 + 20.0 * std::log10(std::sqrt(a * a + 1.0) + a);
}

double fresnel_kirchhoff_nu(double h, double d1, double d2, double wavelength_m) {
  return h * std::sqrt(2.0 * (d1 + d2) / (wavelength_m * d1 * d2));
}

}  // namespace wdt
