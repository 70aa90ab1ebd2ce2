#pragma once
// Schema-checked reading of a YAML tree into plain structs. Private to src/io:
// yaml-cpp types never reach the public headers.
//
// Every error is one line, "file:line:col: key.path: what is wrong; expected ...",
// and unknown keys get the nearest valid key as a suggestion.

#include <yaml-cpp/yaml.h>

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/types.hpp"

namespace auvplan::io::detail {

/// Where each key path was read from, so that validation issues found after
/// loading can still name the line they come from.
struct SourceMap {
  std::string file;
  std::map<std::string, YAML::Mark> marks;

  /// The mark of `path` or of its nearest recorded ancestor.
  YAML::Mark find(const std::string& path) const;
  /// "file:line:col" for a mark (1-based, as editors count).
  std::string where(const YAML::Mark& mark) const;
};

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The valid key closest to `key`, or "" when none is close enough to be a typo.
std::string nearest_key(const std::string& key, const std::vector<std::string>& valid);

/// Throws ConfigError for the first issue (and counts the rest), placed by `map`.
[[noreturn]] void throw_issues(const Issues& issues, const SourceMap& map);

/// Reads one YAML mapping. Each key must be consumed by req/opt/child; finish()
/// rejects the rest as unknown keys.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, SourceMap& map);

  bool has(const std::string& key) const;

  template <class T>
  void req(const std::string& key, T& out) {
    const YAML::Node n = take(key, true);
    read_value(n, join(key), out);
  }
  /// Leaves `out` (its documented default) untouched when the key is absent.
  template <class T>
  void opt(const std::string& key, T& out) {
    const YAML::Node n = take(key, false);
    if (n) read_value(n, join(key), out);
  }
  /// A string key mapped through `parse` (an enum); `expected` lists the choices.
  template <class E>
  void opt_enum(const std::string& key, E& out, bool (*parse)(const std::string&, E&),
                const std::string& expected) {
    const YAML::Node n = take(key, false);
    if (!n) return;
    std::string s;
    read_value(n, join(key), s);
    if (!parse(s, out)) fail_at(n, join(key), "unknown value '" + s + "'; expected one of " + expected);
  }

  /// A nested mapping; when absent and not required, returns an empty reader.
  MapReader child(const std::string& key, bool required = false);
  /// A sequence of mappings, each read by `fn(reader, index)`.
  void each(const std::string& key, bool required,
            const std::function<void(MapReader&, std::size_t)>& fn);

  /// Rejects keys that no req/opt/child call asked for.
  void finish();

  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  /// Like fail(), but placed at the key's value when it was read.
  [[noreturn]] void fail_value(const std::string& key, const std::string& message) const;
  const std::string& path() const { return path_; }
  SourceMap& source() { return map_; }
  std::string join(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }

 private:
  YAML::Node take(const std::string& key, bool required);
  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& path, const std::string& message) const;

  void read_value(const YAML::Node& n, const std::string& path, double& out) const;
  void read_value(const YAML::Node& n, const std::string& path, int& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::uint64_t& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::int64_t& out) const;
  void read_value(const YAML::Node& n, const std::string& path, bool& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::string& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::vector<double>& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::vector<int>& out) const;
  template <int N>
  void read_value(const YAML::Node& n, const std::string& path, Eigen::Matrix<double, N, 1>& out) const {
    std::vector<double> v;
    read_value(n, path, v);
    if (static_cast<int>(v.size()) != N)
      fail_at(n, path, "has " + std::to_string(v.size()) + " numbers; expected a list of " + std::to_string(N));
    for (int i = 0; i < N; ++i) out(i) = v[static_cast<std::size_t>(i)];
  }

  YAML::Node node_;
  std::string path_;
  SourceMap& map_;
  std::set<std::string> used_;
  bool present_;
};

/// Parses YAML text; syntax errors become ConfigError with file:line:col.
YAML::Node parse_yaml(const std::string& text, const std::string& file);
/// Reads a whole file; an unreadable or empty file is a ConfigError.
std::string read_text_file(const std::string& path);

}  // namespace auvplan::io::detail
