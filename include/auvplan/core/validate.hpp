#pragma once
// Small helpers that modules use to write their validate() functions.

#include <cmath>
#include <sstream>
#include <string>

#include <Eigen/Core>

#include "auvplan/core/error.hpp"

namespace auvplan {

/// Collects validation issues under a key-path prefix.
class IssueSink {
 public:
  explicit IssueSink(Issues& out, std::string prefix = {})
      : out_(out), prefix_(std::move(prefix)) {}

  /// A sink whose paths are prefixed with `key` (joined with '.').
  IssueSink sub(const std::string& key) const { return IssueSink(out_, join(key)); }

  void add(const std::string& key, const std::string& message) const {
    out_.push_back({join(key), message});
  }
  /// Adds the issues of a nested part's validate() under `key`.
  void include(const std::string& key, const Issues& part) const {
    const IssueSink nested = sub(key);
    for (const Issue& i : part) nested.add(i.path, i.message);
  }
  void finite(const std::string& key, double v) const {
    if (!std::isfinite(v)) add(key, "must be a finite number, got " + num(v));
  }
  void positive(const std::string& key, double v) const {
    if (!(std::isfinite(v) && v > 0)) add(key, "must be > 0, got " + num(v));
  }
  void non_negative(const std::string& key, double v) const {
    if (!(std::isfinite(v) && v >= 0)) add(key, "must be >= 0, got " + num(v));
  }
  void in_range(const std::string& key, double v, double lo, double hi) const {
    if (!(std::isfinite(v) && v >= lo && v <= hi))
      add(key, "must be in [" + num(lo) + ", " + num(hi) + "], got " + num(v));
  }
  template <class Derived>
  void finite_all(const std::string& key, const Derived& m) const {
    for (Eigen::Index i = 0; i < m.size(); ++i)
      if (!std::isfinite(m(i)))
        add(key + "[" + std::to_string(i) + "]", "must be a finite number, got " + num(m(i)));
  }

  static std::string num(double v) {
    std::ostringstream os;
    os << v;
    return os.str();
  }

 private:
  std::string join(const std::string& key) const {
    if (prefix_.empty()) return key;
    if (key.empty()) return prefix_;
    if (key.front() == '[') return prefix_ + key;
    return prefix_ + "." + key;
  }
  Issues& out_;
  std::string prefix_;
};

}  // namespace auvplan
