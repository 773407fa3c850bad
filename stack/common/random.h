// Seeded random streams. Every random draw in a run comes from a stream derived from the one
// scenario seed and a stream name, so adding draws to one component never shifts another's, and
// a seed gives the same numbers on every machine (the distributions are our own, not libstdc++'s).
#pragma once

#include <cstdint>
#include <string_view>

namespace sws {

class RandomStream {
 public:
  // A stream for `name` derived from `seed`; distinct names give independent streams.
  RandomStream(uint64_t seed, std::string_view name);

  // A child stream, named relative to this one's derivation.
  RandomStream Derive(std::string_view name) const;

  uint64_t NextU64();
  // Uniform in [0, 1) with 53 random bits.
  double Uniform();
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform(); }
  // Uniform integer in [lo, hi], inclusive.
  int64_t UniformInt(int64_t lo, int64_t hi);
  // Standard normal via the polar Box-Muller method.
  double Normal();
  double Normal(double mean, double sigma) { return mean + sigma * Normal(); }
  bool Bernoulli(double p) { return Uniform() < p; }

 private:
  explicit RandomStream(uint64_t key);
  uint64_t key_;
  uint64_t state_[4];
  bool has_spare_normal_ = false;
  double spare_normal_ = 0.0;
};

}  // namespace sws
