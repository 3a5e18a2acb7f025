// Deterministic random numbers for the environment: the same seed gives the
// same numbers on every machine and standard library, which std::*_distribution
// does not promise. splitmix64 mixes seeds; xoshiro256** (Blackman & Vigna)
// generates; the integer and real mappings below are our own.
#pragma once

#include <cstdint>

namespace swarmrl::env {

// One splitmix64 output for input x (a bijective 64-bit mixer).
constexpr std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Seed of episode `episode` of env `env` in stream `stream` (e.g. an actor id)
// of a run seeded with `seed`:
//   mix64(mix64(mix64(mix64(seed) ^ stream) ^ env) ^ episode).
// `swarmrl rollout`/`eval` use stream 0, env 0, so their episode k has the same
// seed as episode k of env 0 of an EnvBatch(seed, stream 0).
constexpr std::uint64_t episode_seed(std::uint64_t seed, std::uint64_t stream, std::uint64_t env,
                                     std::uint64_t episode) {
  return mix64(mix64(mix64(mix64(seed) ^ stream) ^ env) ^ episode);
}

// xoshiro256** seeded by four splitmix64 outputs of the seed.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    for (auto& word : s_) {
      seed += 0x9e3779b97f4a7c15ULL;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      word = z ^ (z >> 31);
    }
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

  // Uniform integer in [0, n), n >= 1, without modulo bias (rejection of the
  // lowest 2^64 mod n outputs).
  std::uint64_t uniform_int(std::uint64_t n) {
    const std::uint64_t threshold = (0 - n) % n;
    while (true) {
      const std::uint64_t r = next();
      if (r >= threshold) return r % n;
    }
  }

  // Uniform real in [0, 1) with 53 random bits.
  double uniform01() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  // Uniform real in [lo, hi].
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t s_[4];
};

}  // namespace swarmrl::env
