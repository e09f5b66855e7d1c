#pragma once
/// What a receiver sees: the N strongest detected propagation paths and the link state.
/// Angles are world-frame azimuths in radians (CCW from +x); the robot's sensor
/// model rotates AoA into its own frame.
#include <array>
#include <cstdint>

namespace wdt {

inline constexpr int kMaxPaths = 5;

/// Kind of one interaction along a path.
enum class Interaction : std::uint8_t { kReflection = 0, kDiffraction = 1, kTransmission = 2 };

struct Path {
  float snr_db = 0.0f;          ///< per-path SNR from the link budget, dB
  float aoa = 0.0f;             ///< azimuth of arrival: from the Rx back along the last segment, rad
  float aod = 0.0f;             ///< azimuth of departure: the first segment leaving the Tx, rad
  float delay_s = 0.0f;         ///< propagation delay, s
  float length_m = 0.0f;        ///< unfolded path length, m
  std::uint8_t interactions = 0;///< number of interactions (0 = LOS) = the three counts below
  std::uint8_t reflections = 0;   ///< specular reflections
  std::uint8_t transmissions = 0; ///< wall / panel / shell crossings
  std::uint8_t diffractions = 0;  ///< wedge diffractions
  /// The sequence from the Tx: interaction i's Interaction value in bits 2i..2i+1 (i < 8).
  std::uint16_t kinds = 0;
  std::uint8_t pad[2] = {0, 0};

  Interaction kind(int i) const { return static_cast<Interaction>((kinds >> (2 * i)) & 3u); }
};

/// Sets Path::interactions, the three counts and Path::kinds from the sequence seq[0..n).
inline void set_path_kinds(Path& p, const Interaction* seq, int n) {
  p.interactions = static_cast<std::uint8_t>(n);
  p.reflections = p.transmissions = p.diffractions = 0;
  p.kinds = 0;
  for (int i = 0; i < n; ++i) {
    switch (seq[i]) {
      case Interaction::kReflection: ++p.reflections; break;
      case Interaction::kDiffraction: ++p.diffractions; break;
      case Interaction::kTransmission: ++p.transmissions; break;
    }
    if (i < 8) p.kinds = static_cast<std::uint16_t>(p.kinds | (static_cast<unsigned>(seq[i]) << (2 * i)));
  }
}

/// Link state l(p): 0 LOS, 1 one-interaction NLOS, 2 two-plus NLOS (outage also reads 2).
enum class LinkState : std::uint8_t { kLos = 0, kNlos1 = 1, kNlos2 = 2 };

struct Channel {
  std::array<Path, kMaxPaths> paths{};  ///< strongest first; only the first n_paths are valid
  std::uint8_t n_paths = 0;             ///< detected paths kept (SNR >= detection threshold)
  LinkState link_state = LinkState::kNlos2;
  bool outage = true;                   ///< no detected path
  float total_snr_db = -100.0f;         ///< power sum over all detected paths (not just the top N), dB
  std::uint16_t n_detected = 0;         ///< all detected paths (n_paths keeps the strongest of them)
};

}  // namespace wdt
