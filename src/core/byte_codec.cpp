#include "auvplan/core/byte_codec.hpp"

#include <algorithm>

namespace auvplan {

namespace {

std::array<char, 8> padded_tag(std::string_view tag) {
  std::array<char, 8> out{};
  std::copy_n(tag.begin(), std::min<std::size_t>(tag.size(), 8), out.begin());
  return out;
}

}  // namespace

// ---- writer --------------------------------------------------------------------------

void ByteWriter::str(std::string_view s) {
  AUVPLAN_CHECK(s.size() <= UINT32_MAX,
                "ByteWriter::str: " << s.size() << " bytes do not fit a u32 count");
  pod<std::uint32_t>(static_cast<std::uint32_t>(s.size()));
  raw(s.data(), s.size());
}

void ByteWriter::blob(std::string_view s) {
  pod<std::uint64_t>(s.size());
  raw(s.data(), s.size());
}

void ByteWriter::tag(std::string_view tag) {
  const std::array<char, 8> t = padded_tag(tag);
  raw(t.data(), t.size());
}

void ByteWriter::rng(const Rng& rng) {
  const Rng::Snapshot snap = rng.snapshot();
  for (std::uint64_t w : snap.words) pod<std::uint64_t>(w);
  pod<double>(snap.spare);
  boolean(snap.has_spare);
}

void ByteWriter::patch_u64(std::size_t offset, std::uint64_t v) {
  AUVPLAN_CHECK(offset + 8 <= bytes_.size(),
                "ByteWriter::patch_u64: offset " << offset << " past the end");
  std::memcpy(bytes_.data() + offset, &v, sizeof v);
}

// ---- reader --------------------------------------------------------------------------

void ByteReader::fail(const std::string& what) const { throw IoError(owner_ + ": " + what); }

const char* ByteReader::take(std::size_t n, std::string_view field) {
  if (n > remaining())
    fail("truncated while reading " + std::string(field) + " (" + std::to_string(n) +
         " bytes wanted, " + std::to_string(remaining()) +
         " left); the data is truncated or corrupt");
  const char* p = bytes_.data() + pos_;
  pos_ += n;
  return p;
}

bool ByteReader::boolean(std::string_view field) {
  const auto v = pod<std::uint8_t>(field);
  if (v > 1)
    fail(std::string(field) + " is " + std::to_string(v) + ", expected 0 or 1; corrupt data");
  return v == 1;
}

std::size_t ByteReader::checked_count(std::uint64_t n, std::string_view field, std::size_t max,
                                      std::size_t item_bytes) {
  if (n > max)
    fail(std::string(field) + " is " + std::to_string(n) + ", more than the bound " +
         std::to_string(max) + "; corrupt data");
  if (item_bytes > 0 && n > remaining() / item_bytes)
    fail(std::string(field) + " is " + std::to_string(n) + " items of " +
         std::to_string(item_bytes) + " bytes, but only " + std::to_string(remaining()) +
         " bytes are left; truncated or corrupt");
  return static_cast<std::size_t>(n);
}

std::string ByteReader::str(std::string_view field, std::size_t max_bytes) {
  const std::size_t n = count<std::uint32_t>(field, max_bytes, 1);
  return std::string(take(n, field), n);
}

std::string_view ByteReader::blob(std::string_view field) {
  const std::size_t n = count<std::uint64_t>(field, remaining(), 1);
  return {take(n, field), n};
}

void ByteReader::expect_tag(std::string_view tag) {
  const std::array<char, 8> want = padded_tag(tag);
  if (std::memcmp(take(8, "record tag"), want.data(), 8) != 0)
    fail("expected the record tag '" + std::string(tag) +
         "', found something else; wrong or corrupt data");
}

std::size_t ByteReader::one_of_tags(std::initializer_list<std::string_view> tags) {
  const char* got = take(8, "record tag");
  std::size_t index = 0;
  for (std::string_view tag : tags) {
    if (std::memcmp(got, padded_tag(tag).data(), 8) == 0) return index;
    ++index;
  }
  fail("the record tag is none this version reads; wrong or corrupt data");
}

Rng::Snapshot ByteReader::rng(std::string_view field) {
  Rng::Snapshot snap{};
  for (std::uint64_t& w : snap.words) w = pod<std::uint64_t>(field);
  snap.spare = pod<double>(field);
  // Older streams stored the flag as any non-zero byte.
  snap.has_spare = pod<std::uint8_t>(field) != 0;
  return snap;
}

void ByteReader::expect_end() {
  if (remaining() != 0)
    fail(std::to_string(remaining()) + " bytes left over after the last field; corrupt data");
}

std::uint64_t fnv1a64(std::string_view bytes) noexcept {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace auvplan
