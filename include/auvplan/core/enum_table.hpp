#pragma once
// One table per enum gives its names both ways and its stored byte (the index), so a
// name and a code are written once (STYLE.md 7b).

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace auvplan {

template <class E, std::size_t N>
class EnumTable {
 public:
  struct Entry {
    E value;
    std::string_view name;
  };
  static_assert(N <= 255, "a code must fit a byte, with 255 left for 'none'");

  constexpr explicit EnumTable(std::array<Entry, N> entries) : entries_(entries) {}

  /// The value's name; "unknown" for a value the table lacks.
  std::string name(E value) const {
    for (const Entry& e : entries_)
      if (e.value == value) return std::string(e.name);
    return "unknown";
  }
  /// The value named `text` exactly, none otherwise.
  std::optional<E> parse(std::string_view text) const noexcept {
    for (const Entry& e : entries_)
      if (e.name == text) return e.value;
    return std::nullopt;
  }
  /// The byte that stands for `value` in binary formats (its index); 255 if absent.
  std::uint8_t code(E value) const noexcept {
    for (std::size_t i = 0; i < N; ++i)
      if (entries_[i].value == value) return static_cast<std::uint8_t>(i);
    return 255;
  }
  /// The value a stored byte stands for, none for an unknown code.
  std::optional<E> from_code(std::uint8_t code) const noexcept {
    if (code >= N) return std::nullopt;
    return entries_[code].value;
  }

 private:
  std::array<Entry, N> entries_;
};

}  // namespace auvplan
