#pragma once
// java.util.Random, bit for bit: the 48-bit linear congruential generator of its javadoc (seed
// scrambling, next(bits), nextInt(bound), nextDouble). The server's fire simulator draws its burn
// rates from it and its ignition simulator its shuffled order and Poisson draws (rcrs-model.md
// 1.5, 1.12), so replaying their draws takes it; the state is one word, so checkpoints stay small.

#include <cstdint>
#include <stdexcept>

namespace fais::sim_fire {

class JavaRandom {
public:
  static constexpr std::uint64_t kMultiplier = 0x5DEECE66Dull;
  static constexpr std::uint64_t kMask = (1ull << 48) - 1;

  /// new Random(seed): the seed is scrambled with the multiplier.
  explicit JavaRandom(std::int64_t seed = 0) : state_((static_cast<std::uint64_t>(seed) ^ kMultiplier) & kMask) {}

  /// next(bits): the top `bits` of the stepped state (1..32), as Java's int.
  std::int32_t next(int bits) {
    state_ = (state_ * kMultiplier + 0xBull) & kMask;
    return static_cast<std::int32_t>(static_cast<std::uint32_t>(state_ >> (48 - bits)));
  }
  /// nextInt(bound): uniform in [0, bound), with Java's rejection of the last partial range.
  std::int32_t next_int(std::int32_t bound) {
    if (bound <= 0) throw std::invalid_argument("JavaRandom::next_int: bound must be positive");
    if ((bound & -bound) == bound) return static_cast<std::int32_t>((std::int64_t{bound} * next(31)) >> 31);
    std::int32_t bits = 0, value = 0;
    do {
      bits = next(31);
      value = bits % bound;
      // Java's int arithmetic: bits - value + (bound - 1) overflows to negative near the top.
    } while (std::int64_t{bits} - value + (bound - 1) > INT32_MAX);
    return value;
  }
  /// nextDouble(): 53 random bits in [0, 1).
  double next_double() {
    const std::int64_t high = next(26);
    const std::int64_t low = next(27);
    return static_cast<double>((high << 27) + low) * 0x1.0p-53;
  }

  /// The raw 48-bit state, for checkpoints.
  std::uint64_t state() const { return state_; }
  void set_state(std::uint64_t state) { state_ = state & kMask; }

private:
  std::uint64_t state_;
};

}  // namespace fais::sim_fire
