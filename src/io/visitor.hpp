#pragma once
// One description of each parameter struct serves both reading (YAML -> struct,
// with validation messages that name file, line and key) and writing (struct ->
// YAML, for check-config and the resolved config a run saves). Each struct gets
// a `describe(Visitor&, T&)` in src/io/; nothing lists the keys twice.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "auvplan/core/types.hpp"

namespace auvplan::io::detail {

enum class Need { optional, required };

class Visitor {
 public:
  virtual ~Visitor() = default;
  virtual bool reading() const = 0;

  virtual void num(const std::string& key, double& v, Need need = Need::optional) = 0;
  virtual void integer(const std::string& key, int& v, Need need = Need::optional) = 0;
  virtual void u64(const std::string& key, std::uint64_t& v, Need need = Need::optional) = 0;
  virtual void i64(const std::string& key, std::int64_t& v, Need need = Need::optional) = 0;
  /// A list of whole numbers of any length (e.g. hidden-layer widths).
  virtual void integers(const std::string& key, std::vector<int>& v,
                        Need need = Need::optional) = 0;
  virtual void boolean(const std::string& key, bool& v, Need need = Need::optional) = 0;
  virtual void text(const std::string& key, std::string& v, Need need = Need::optional) = 0;
  /// A fixed-length list of numbers.
  virtual void vec(const std::string& key, double* data, int n, Need need = Need::optional) = 0;
  virtual void numbers(const std::string& key, std::vector<double>& v,
                       Need need = Need::optional) = 0;
  /// A string from a closed set (an enum's to_string names).
  virtual void choice(const std::string& key, std::string& token,
                      const std::vector<std::string>& choices, Need need = Need::optional) = 0;
  /// A nested mapping.
  virtual void section(const std::string& key, const std::function<void(Visitor&)>& fn,
                       Need need = Need::optional) = 0;
  /// A list of mappings. Writing visits `count` items; reading sets `count` to
  /// the list's length before visiting item i = 0 .. count-1.
  virtual void items(const std::string& key, std::size_t& count,
                     const std::function<void(Visitor&, std::size_t)>& fn,
                     Need need = Need::optional) = 0;
  /// A mapping of any keys kept as YAML text, to be merged into another document
  /// later (e.g. a method's overrides). Reading checks only that it is a mapping
  /// and gives "{}" when absent; it records where each key below it is.
  virtual void mapping_text(const std::string& key, std::string& yaml,
                            Need need = Need::optional) = 0;
  /// Whether the key is present (reading) or should be written (writing: true).
  virtual bool has(const std::string& key) const = 0;
  /// Whether the key holds a list (reading), for a value written either as a
  /// count or as a list; writing: true, the list is what is written.
  virtual bool is_list(const std::string& key) const = 0;
  /// The keys of this mapping in file order (reading), for a table whose keys are
  /// data (e.g. metric names); writing: none, the describe writes what it holds.
  virtual std::vector<std::string> keys() const = 0;
  /// Rejects a value found invalid while reading (e.g. an obstacle type), at its key.
  [[noreturn]] virtual void fail(const std::string& key, const std::string& message) = 0;

  template <int N>
  void vec(const std::string& key, Eigen::Matrix<double, N, 1>& v, Need need = Need::optional) {
    vec(key, v.data(), N, need);
  }

  /// An enum through its to_string / parse pair.
  template <class E>
  void enumeration(const std::string& key, E& e, const std::vector<E>& values,
                   std::string (*to_str)(E), Need need = Need::optional) {
    std::vector<std::string> names;
    for (E x : values) names.push_back(to_str(x));
    std::string token = to_str(e);
    choice(key, token, names, need);
    for (E x : values)
      if (to_str(x) == token) e = x;
  }
};

}  // namespace auvplan::io::detail
