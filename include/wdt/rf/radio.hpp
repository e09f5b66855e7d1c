#pragma once
/// Radio link budget and the ITU-R P.526 knife-edge diffraction loss.
/// Powers in dBm, gains and losses in dB (losses positive), distances in metres, Hz.

namespace wdt {

inline constexpr double kSpeedOfLight = 299792458.0;  ///< m/s

/// Radio settings: defaults of the paper's predecessor work.
struct RadioConfig {
  double frequency_hz = 28e9;      ///< carrier
  double bandwidth_hz = 400e6;     ///< receiver bandwidth
  double noise_figure_db = 7.0;    ///< receiver noise figure
  double tx_power_dbm = 23.0;      ///< transmit power
  double array_gain_db = 20.0;     ///< total Tx + Rx beamforming gain (antennas isotropic otherwise)
  double detection_snr_db = 0.0;   ///< a path counts as detected if its SNR >= this
  int max_paths = 5;               ///< paths kept per receiver point (<= kMaxPaths)

  double wavelength_m() const { return kSpeedOfLight / frequency_hz; }
  /// Thermal noise: -174 dBm/Hz + 10 log10(B) + NF (-81.0 dBm by default).
  double noise_dbm() const;
  /// Throws Error naming the field if a value is out of range.
  void validate() const;
};

/// Free-space path loss (Friis, isotropic antennas): 20 log10(4 pi d f / c), dB. d > 0.
double free_space_loss_db(double distance_m, double frequency_hz);

/// SNR of a path of unfolded length distance_m with extra interaction losses (dB):
/// Ptx + G - FSPL(d) - losses - noise.
double path_snr_db(const RadioConfig& radio, double distance_m, double interaction_loss_db);

/// ITU-R P.526 single knife-edge loss J(nu) = 6.9 + 20 log10(sqrt((nu - 0.1)^2 + 1) + nu - 0.1)
/// for nu > -0.78, else 0 (dB, positive = loss; J(0) = 6.03 dB at grazing).
double knife_edge_loss_db(double nu);

/// Fresnel-Kirchhoff parameter nu = h sqrt(2 (d1 + d2) / (lambda d1 d2)), h the signed clearance
/// of the edge over the direct line (positive: the edge blocks it), d1/d2 the distances from the
/// Tx and the Rx to the edge (metres).
double fresnel_kirchhoff_nu(double h, double d1, double d2, double wavelength_m);

}  // namespace wdt
