#pragma once
// Counter-seeded random numbers for Monte Carlo episodes: episode k of stream s under seed S always draws
// the same numbers, whatever thread runs it and whatever batch it falls in (MODEL.md, Monte Carlo validation).
#include <cmath>
#include <cstdint>

namespace waymark::montecarlo {

// splitmix64 (Steele, Lea, Flood 2014): a bijective mixer, good for turning counters into seeds.
inline std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

// xoshiro256** (Blackman, Vigna 2018): small state, fast, passes BigCrush; seeded through splitmix64.
class Rng {
 public:
  // The generator of episode `episode` of stream `stream` (one stream per trajectory) under `seed`.
  Rng(std::uint64_t seed, std::uint64_t stream, std::uint64_t episode) {
    std::uint64_t m = seed;
    std::uint64_t key = splitmix64(m);
    m = key ^ (stream * 0xD1B54A32D192ED03ull);
    key = splitmix64(m);
    m = key ^ (episode * 0xABC98388FB8FAC03ull);
    for (auto& w : s_) w = splitmix64(m);
  }

  std::uint64_t next() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform in (-1, 1), 53 bits.
  double symmetric() { return static_cast<double>(static_cast<std::int64_t>(next()) >> 10) * 0x1.0p-53; }

  // Standard normal by Marsaglia's polar method; the second value of each pair is kept for the next call.
  // Own implementation rather than std::normal_distribution so the numbers are the same with every library.
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u, v, q;
    do {
      u = symmetric();
      v = symmetric();
      q = u * u + v * v;
    } while (q >= 1.0 || q == 0.0);
    const double f = std::sqrt(-2.0 * std::log(q) / q);
    spare_ = v * f;
    has_spare_ = true;
    return u * f;
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace waymark::montecarlo
