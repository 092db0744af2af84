#pragma once
// Private to fire_model.cpp: the byte format of FireModel checkpoints (save/restore) and of its
// configuration fingerprint. Kept apart so the model's file holds the model.

#include <bit>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "fais/core/error.hpp"
#include "fais/sim_fire/fire_model.hpp"

namespace fais::sim_fire::checkpoint_io {

// Checkpoint bytes: little-endian 64-bit words. One description of the state (transfer, below)
// drives both directions, so save and restore cannot drift apart.
struct Writer {
  std::string out;
  void word(std::uint64_t v) {
    char bytes[8];  // little-endian on every host, so a checkpoint reads back anywhere
    for (int i = 0; i < 8; ++i) bytes[i] = static_cast<char>((v >> (8 * i)) & 0xFF);
    out.append(bytes, 8);
  }
  void io(double v) { word(std::bit_cast<std::uint64_t>(v)); }
  void io(std::uint64_t v) { word(v); }
  void io(std::int32_t v) { word(static_cast<std::uint64_t>(std::int64_t{v})); }
  void io(bool v) { word(v); }
  void io(Fieryness v) { word(static_cast<std::uint64_t>(v)); }
  void count(std::size_t n, const char*) { word(n); }
  template <typename T>
  void resize(const std::vector<T>& v) { word(v.size()); }
};
struct Reader {
  std::string_view in;
  std::size_t at = 0;
  std::uint64_t word() {
    if (in.size() - at < 8) throw InputError("checkpoint: truncated");
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(static_cast<unsigned char>(in[at + i])) << (8 * i);
    at += 8;
    return v;
  }
  void io(double& v) { v = std::bit_cast<double>(word()); }
  void io(std::uint64_t& v) { v = word(); }
  void io(std::int32_t& v) {
    const auto w = static_cast<std::int64_t>(word());
    if (w < std::numeric_limits<std::int32_t>::min() || w > std::numeric_limits<std::int32_t>::max())
      throw InputError("checkpoint: value out of range");
    v = static_cast<std::int32_t>(w);
  }
  void io(bool& v) { v = word() != 0; }
  void io(Fieryness& v) {
    const std::uint64_t w = word();
    if (w > 8) throw InputError("checkpoint: fieryness out of range");
    v = static_cast<Fieryness>(w);
  }
  void count(std::size_t n, const char* what) {
    if (word() != n) throw InputError(std::string("checkpoint: wrong number of ") + what);
  }
  template <typename T>
  void resize(std::vector<T>& v) {
    const std::uint64_t n = word();
    if (n > (in.size() - at) / 8) throw InputError("checkpoint: truncated");
    v.resize(n);
  }
};
inline std::uint64_t fnv1a(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  for (const char ch : bytes) h = (h ^ static_cast<unsigned char>(ch)) * 0x100000001b3ull;
  return h;
}
/// The checkpoint's checksum: FNV-1a's step over 64-bit little-endian words (the checkpoint is
/// made of words) instead of bytes, 8 times fewer multiplications: a sakae checkpoint is 552 kB
/// and is written every cycle (issue 5).
inline std::uint64_t word_checksum(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ull;
  std::size_t i = 0;
  for (; i + 8 <= bytes.size(); i += 8) {
    std::uint64_t w = 0;
    for (int b = 0; b < 8; ++b) w |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes[i + b])) << (8 * b);
    h = (h ^ w) * 0x100000001b3ull;
  }
  for (; i < bytes.size(); ++i) h = (h ^ static_cast<unsigned char>(bytes[i])) * 0x100000001b3ull;
  return h;
}

}  // namespace fais::sim_fire::checkpoint_io
