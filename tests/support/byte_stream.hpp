#pragma once
// A byte buffer that round-trip tests write into and read back from, as they would a
// stringstream: it converts to the codec's ByteWriter for save() and to a ByteReader
// over what was written (or the bytes it was built from) for load().

#include <optional>
#include <string>
#include <utility>

#include "auvplan/core/byte_codec.hpp"

namespace auvplan::test {

class ByteStream {
 public:
  ByteStream() = default;
  explicit ByteStream(std::string bytes) : given_(std::move(bytes)), from_given_(true) {}

  operator ByteWriter&() { return writer_; }
  operator ByteReader&() {
    if (!reader_) {
      held_ = from_given_ ? given_ : writer_.bytes();
      reader_.emplace(held_, "test stream");
    }
    return *reader_;
  }
  /// Bytes the reader has not consumed yet.
  std::size_t unread() { return static_cast<ByteReader&>(*this).remaining(); }
  /// What was written (or given).
  std::string str() const { return from_given_ ? given_ : writer_.bytes(); }

 private:
  ByteWriter writer_;
  std::string given_, held_;
  bool from_given_ = false;
  std::optional<ByteReader> reader_;
};

}  // namespace auvplan::test
