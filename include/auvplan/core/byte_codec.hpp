#pragma once
// The one byte codec every binary format of auvplan writes and reads through:
// policy and checkpoint files, network blobs, replay pools, random streams and env
// snapshots. Little-endian, no padding. The reader is bounds-checked: every size it
// hands out has been compared with the bytes that remain, so a corrupt or hostile
// file is refused before anything is allocated for it.

#include <Eigen/Core>
#include <array>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <string>
#include <string_view>
#include <type_traits>

#include "auvplan/core/error.hpp"
#include "auvplan/core/rng.hpp"

namespace auvplan {

// Arrays are copied as they lie in memory, so the host must store them the way the
// formats do.
static_assert(std::endian::native == std::endian::little,
              "auvplan's binary formats are little-endian; add byte swapping for this host");

/// Appends values to a byte string.
class ByteWriter {
 public:
  template <class T>
  void pod(T v) {
    static_assert(std::is_arithmetic_v<T>, "write numbers one by one, not structs");
    bytes_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  void boolean(bool v) { pod<std::uint8_t>(v ? 1 : 0); }
  void raw(const void* data, std::size_t n) {
    if (n > 0) bytes_.append(static_cast<const char*>(data), n);
  }
  /// u32 byte count, then the bytes (no terminator).
  void str(std::string_view s);
  /// u64 byte count, then the bytes: a nested record.
  void blob(std::string_view s);
  /// An 8-byte record tag (shorter tags are zero-padded).
  void tag(std::string_view tag);
  /// The values of a contiguous vector or matrix, without their count.
  template <class Derived>
  void values(const Eigen::PlainObjectBase<Derived>& v) {
    using S = typename Derived::Scalar;
    raw(v.data(), static_cast<std::size_t>(v.size()) * sizeof(S));
  }
  /// A random stream's complete state (four words, the cached normal deviate, its flag).
  void rng(const Rng& rng);

  std::size_t size() const noexcept { return bytes_.size(); }
  /// Overwrites 8 bytes at `offset` (e.g. a size known only at the end).
  void patch_u64(std::size_t offset, std::uint64_t v);
  const std::string& bytes() const noexcept { return bytes_; }
  std::string take() && { return std::move(bytes_); }

 private:
  std::string bytes_;
};

/// Reads values from a byte string it does not own. Every failure throws
/// auvplan::IoError "<owner>: <what>", naming the field.
class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::string owner) : bytes_(bytes), owner_(std::move(owner)) {}

  template <class T>
  T pod(std::string_view field) {
    static_assert(std::is_arithmetic_v<T>);
    T v{};
    std::memcpy(&v, take(sizeof(T), field), sizeof(T));
    return v;
  }
  bool boolean(std::string_view field);
  /// Copies the next `n` bytes to `data` (which may be null when n is 0, e.g. an
  /// empty Eigen vector's storage: memcpy must then not be called at all).
  void raw(void* data, std::size_t n, std::string_view field) {
    const char* from = take(n, field);
    if (n > 0) std::memcpy(data, from, n);
  }
  /// What ByteWriter::str wrote; at most `max_bytes` long.
  std::string str(std::string_view field, std::size_t max_bytes);
  /// What ByteWriter::blob wrote, as a view into the reader's bytes.
  std::string_view blob(std::string_view field);
  void expect_tag(std::string_view tag);
  /// The index in `tags` of the tag that opens the next record (for records whose
  /// layout grew and whose older form is still read).
  std::size_t one_of_tags(std::initializer_list<std::string_view> tags);
  /// A count of items of `item_bytes` bytes each that are to follow: at most `max`,
  /// and no more than the bytes left can hold. Read as CountT.
  template <class CountT>
  std::size_t count(std::string_view field, std::size_t max, std::size_t item_bytes) {
    const auto n = pod<CountT>(field);
    if constexpr (std::is_signed_v<CountT>)
      if (n < 0)
        fail(std::string(field) + " is negative (" + std::to_string(n) + "); corrupt data");
    return checked_count(static_cast<std::uint64_t>(n), field, max, item_bytes);
  }
  /// Checks that `n` items of `item_bytes` each fit both `max` and the bytes left.
  std::size_t checked_count(std::uint64_t n, std::string_view field, std::size_t max,
                            std::size_t item_bytes);
  /// Fills `v` (already sized, contiguous) with as many values as it holds.
  template <class Derived>
  void values(Eigen::PlainObjectBase<Derived>& v, std::string_view field) {
    using S = typename Derived::Scalar;
    raw(v.data(), static_cast<std::size_t>(v.size()) * sizeof(S), field);
  }
  Rng::Snapshot rng(std::string_view field);

  std::size_t remaining() const noexcept { return bytes_.size() - pos_; }
  std::size_t position() const noexcept { return pos_; }
  /// Refuses bytes left over after the last field.
  void expect_end();
  const std::string& owner() const noexcept { return owner_; }
  [[noreturn]] void fail(const std::string& what) const;

 private:
  const char* take(std::size_t n, std::string_view field);

  std::string_view bytes_;
  std::string owner_;
  std::size_t pos_ = 0;
};

/// 64-bit FNV-1a of `bytes` (offset basis 0xcbf29ce484222325, prime 0x100000001b3):
/// the checksum of policy files and the config hash of runs.
std::uint64_t fnv1a64(std::string_view bytes) noexcept;

}  // namespace auvplan
