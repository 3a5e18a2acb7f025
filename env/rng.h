// The project's one random number generator, for the environment and the
// learner alike: the same seed gives the same numbers on every machine and
// standard library, which std::*_distribution does not promise. splitmix64
// mixes seeds; xoshiro256** (Blackman & Vigna) generates; the integer, real
// and normal mappings below are our own. Its 4-word state is what
// checkpoints store (the learner's former copy of this generator had the same
// stream, so older checkpoints load unchanged).
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>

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

// An independent seed from a base seed and up to two indices (the learner's
// parameter init and shuffles: (seed, purpose), (seed, actor id, env id)).
constexpr std::uint64_t derive_seed(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0) {
  return mix64(mix64(mix64(seed) ^ (a * 0xD1B54A32D192ED03ULL)) ^ (b * 0x8CB92BA72F3D8DD7ULL));
}

// xoshiro256** seeded by four splitmix64 outputs of the seed.
class Rng {
 public:
  using State = std::array<std::uint64_t, 4>;

  explicit Rng(std::uint64_t seed = 0) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    for (auto& word : s_) {  // splitmix64 outputs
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

  // Uniform float in [0, 1) with 24 random bits.
  float uniform01_float() { return static_cast<float>(next() >> 40) * 0x1.0p-24f; }

  // Standard normal (Box-Muller, one value per call).
  double normal() {
    double u1 = uniform01();
    while (u1 <= 0.0) u1 = uniform01();
    const double u2 = uniform01();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * 3.14159265358979323846 * u2);
  }

  // Fisher-Yates shuffle of [first, first + n).
  template <typename T>
  void shuffle(T* first, std::size_t n) {
    for (std::size_t i = n; i > 1; --i) {
      const std::size_t j = uniform_int(i);
      std::swap(first[i - 1], first[j]);
    }
  }

  const State& state() const { return s_; }
  void set_state(const State& state) { s_ = state; }

 private:
  static constexpr std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  State s_{};
};

}  // namespace swarmrl::env
