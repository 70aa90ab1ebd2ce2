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
#include "io/document.hpp"

namespace auvplan::io::detail {

/// Where each key path was read from, so that validation issues found after
/// loading can still name the line they come from. A document merged from two
/// (overrides on top of a base) names the overrides for the paths they set.
struct SourceMap {
  SourceMap(std::string file_name, std::map<std::string, YAML::Mark> key_marks = {})
      : file(std::move(file_name)), marks(std::move(key_marks)) {}

  std::string file;
  std::map<std::string, YAML::Mark> marks;
  std::string overlay_file;       // where the paths in `overlay` come from
  std::set<std::string> overlay;  // paths set by the overrides (all below them too)

  /// The mark of `path` or of its nearest recorded ancestor.
  YAML::Mark find(const std::string& path) const;
  /// `message` about `path`, placed at `mark` in the file the path comes from.
  LocatedIssue issue(const std::string& path, const YAML::Mark& mark,
                     const std::string& message) const;
  /// `issue` placed at its path or the nearest recorded ancestor.
  LocatedIssue locate(const Issue& i) const { return issue(i.path, find(i.path), i.message); }
};

/// Throws ConfigError with every issue, each placed by `map`.
[[noreturn]] void throw_issues(const Issues& issues, const SourceMap& map);

/// Reads one YAML mapping. Each key must be consumed by req/opt/child; finish()
/// rejects the rest as unknown keys.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string path, SourceMap& map);

  bool has(const std::string& key) const;
  /// Whether the key holds a list.
  bool is_list(const std::string& key) const;
  /// Every key of this mapping, in file order.
  std::vector<std::string> keys() const;
  /// A mapping of any keys kept as YAML text ("{}" when absent), recording where
  /// each key below it is so that a later error can be placed here.
  std::string mapping_text(const std::string& key);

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
    if (!parse(s, out))
      fail_at(n, join(key), "unknown value '" + s + "'; expected one of " + expected);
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
  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& path,
                            const std::string& message) const;

  void read_value(const YAML::Node& n, const std::string& path, double& out) const;
  void read_value(const YAML::Node& n, const std::string& path, int& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::uint64_t& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::int64_t& out) const;
  void read_value(const YAML::Node& n, const std::string& path, bool& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::string& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::vector<double>& out) const;
  void read_value(const YAML::Node& n, const std::string& path, std::vector<int>& out) const;
  template <int N>
  void read_value(const YAML::Node& n, const std::string& path,
                  Eigen::Matrix<double, N, 1>& out) const {
    std::vector<double> v;
    read_value(n, path, v);
    if (static_cast<int>(v.size()) != N)
      fail_at(
          n, path,
          "has " + std::to_string(v.size()) + " numbers; expected a list of " + std::to_string(N));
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
/// Merges `over` into `base`: mappings key by key (recursively), anything else
/// replaced. Nodes are shared, not copied, so they keep their marks; each replaced
/// path (below `path`) is added to `replaced`.
void merge_into(YAML::Node base, const YAML::Node& over, const std::string& path,
                std::set<std::string>& replaced);

}  // namespace auvplan::io::detail
