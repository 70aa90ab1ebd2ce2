#pragma once
// Raw binary I/O for the rl module's checkpoints (replay buffer, noise, env
// state). Values are written in the host's byte order with no padding; the
// format is little-endian because every supported host is.

#include <algorithm>
#include <initializer_list>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <istream>
#include <ostream>
#include <string>
#include <string_view>
#include <type_traits>

#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"

namespace auvplan::rl::detail {

static_assert(std::endian::native == std::endian::little,
              "rl checkpoints are little-endian; add byte swapping for this host");

inline void write_bytes(std::ostream& out, const void* data, std::size_t n) {
  out.write(static_cast<const char*>(data), static_cast<std::streamsize>(n));
}

/// Reads exactly n bytes or throws IoError naming the owner and the field.
inline void read_bytes(std::istream& in, void* data, std::size_t n, std::string_view owner,
                       std::string_view field) {
  in.read(static_cast<char*>(data), static_cast<std::streamsize>(n));
  if (!in || static_cast<std::size_t>(in.gcount()) != n)
    throw IoError(std::string(owner) + ": stream ended early while reading " + std::string(field) +
                  "; the checkpoint is truncated or corrupt");
}

template <class T>
void write_pod(std::ostream& out, const T& v) {
  static_assert(std::is_trivially_copyable_v<T>);
  write_bytes(out, &v, sizeof(T));
}

template <class T>
T read_pod(std::istream& in, std::string_view owner, std::string_view field) {
  static_assert(std::is_trivially_copyable_v<T>);
  T v{};
  read_bytes(in, &v, sizeof(T), owner, field);
  return v;
}

/// An 8-byte tag opening (and closing) each record, so a stream of the wrong
/// kind or a misaligned read is caught before any value is trusted.
inline void write_tag(std::ostream& out, std::string_view tag) {
  char buf[8] = {};
  for (std::size_t i = 0; i < tag.size() && i < 8; ++i) buf[i] = tag[i];
  write_bytes(out, buf, 8);
}

inline void expect_tag(std::istream& in, std::string_view tag, std::string_view owner) {
  char want[8] = {}, got[8] = {};
  for (std::size_t i = 0; i < tag.size() && i < 8; ++i) want[i] = tag[i];
  read_bytes(in, got, 8, owner, "record tag");
  for (int i = 0; i < 8; ++i)
    if (want[i] != got[i])
      throw IoError(std::string(owner) + ": expected record tag '" + std::string(tag) +
                    "' in the stream, found something else; wrong or corrupt checkpoint");
}

/// Which of several known tags opens the next record (its index in `tags`), for
/// records whose layout grew: an older stream is still read.
inline std::size_t expect_one_of_tags(std::istream& in, std::initializer_list<std::string_view> tags,
                                      std::string_view owner) {
  char got[8] = {};
  read_bytes(in, got, 8, owner, "record tag");
  std::size_t index = 0;
  for (std::string_view tag : tags) {
    char want[8] = {};
    for (std::size_t i = 0; i < tag.size() && i < 8; ++i) want[i] = tag[i];
    if (std::equal(want, want + 8, got)) return index;
    ++index;
  }
  throw IoError(std::string(owner) + ": the record tag is none this version reads; wrong or corrupt checkpoint");
}

inline void check_written(const std::ostream& out, std::string_view owner) {
  if (!out) throw IoError(std::string(owner) + ": writing the checkpoint stream failed");
}

/// A random stream's complete state (words and the cached normal deviate).
inline void write_rng(std::ostream& out, const Rng& rng) {
  const Rng::Snapshot snap = rng.snapshot();
  for (std::uint64_t w : snap.words) write_pod<std::uint64_t>(out, w);
  write_pod<double>(out, snap.spare);
  write_pod<std::uint8_t>(out, snap.has_spare ? 1 : 0);
}

inline Rng::Snapshot read_rng(std::istream& in, std::string_view owner, std::string_view which) {
  Rng::Snapshot snap{};
  for (std::uint64_t& w : snap.words) w = read_pod<std::uint64_t>(in, owner, which);
  snap.spare = read_pod<double>(in, owner, which);
  snap.has_spare = read_pod<std::uint8_t>(in, owner, which) != 0;
  return snap;
}

}  // namespace auvplan::rl::detail
