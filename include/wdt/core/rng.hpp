#pragma once
/// Seeded random streams. Every random draw in WDT comes from a stream whose seed is derived
/// from names, e.g. derive_seed("wan", "P", 7, 3, "actuation"), so results never depend on thread
/// count, scheduling or on what else ran. The generator (xoshiro256**) and the normal sampler
/// (Marsaglia polar) are written here rather than taken from <random>, because the standard
/// distributions are not specified bit for bit across library implementations.
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

namespace wdt {

/// 64-bit mix of one value (splitmix64 finaliser).
std::uint64_t mix64(std::uint64_t x);

/// One part of a seed derivation: a string or an integer.
struct SeedPart {
  SeedPart(std::string_view s);           // NOLINT(google-explicit-constructor)
  SeedPart(const char* s);                // NOLINT(google-explicit-constructor)
  SeedPart(const std::string& s) : SeedPart(std::string_view(s)) {}  // NOLINT
  SeedPart(std::int64_t v);               // NOLINT(google-explicit-constructor)
  SeedPart(int v) : SeedPart(static_cast<std::int64_t>(v)) {}  // NOLINT
  SeedPart(std::uint64_t v) : SeedPart(static_cast<std::int64_t>(v)) {}  // NOLINT
  std::uint64_t hash;
};

/// Seed from an ordered list of parts; different orders give different seeds.
std::uint64_t derive_seed(std::initializer_list<SeedPart> parts);

/// xoshiro256** generator with uniform and normal draws. Cheap to copy; one per purpose.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0);
  std::uint64_t next_u64();
  /// Uniform in [0, 1).
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// Uniform integer in [0, n), n > 0.
  std::uint64_t below(std::uint64_t n);
  /// Standard normal.
  double normal();
  double normal(double mean, double stddev) { return mean + stddev * normal(); }

 private:
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace wdt
