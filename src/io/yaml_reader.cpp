#include "io/yaml_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>

#include "auvplan/io/files.hpp"

namespace auvplan::io::detail {

namespace {
std::string node_kind(const YAML::Node& n) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Sequence:
      return "a list";
    case YAML::NodeType::Null:
      return "nothing (null)";
    case YAML::NodeType::Scalar:
      return "'" + n.Scalar() + "'";
    default:
      return "an undefined node";
  }
}

// Integers are written in decimal digits: yaml-cpp would read "010" as octal 8 and
// "0x10" as 16, which a reader of the file would not expect.
template <class T>
bool parse_decimal(const std::string& text, T& out) {
  std::string_view t(text);
  if (!t.empty() && t.front() == '+') t.remove_prefix(1);
  const std::string_view digits = !t.empty() && t.front() == '-' ? t.substr(1) : t;
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string_view::npos)
    return false;
  if (digits.size() > 1 && digits.front() == '0') return false;
  const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), out);
  return ec == std::errc() && end == t.data() + t.size();
}

constexpr int kMaxNesting = 64;

// Every mapping key is a plain scalar and appears once; nesting is bounded. yaml-cpp keeps
// the first of two equal keys, so a repeated key would be silently ignored.
void check_keys(const YAML::Node& node, const std::string& file, int depth) {
  if (depth > kMaxNesting)
    throw ConfigError({LocatedIssue{file, node.Mark().line + 1, node.Mark().column + 1, "",
                                    "nested more than " + std::to_string(kMaxNesting) +
                                        " levels deep; expected a config of a few levels"}});
  if (node.IsSequence()) {
    for (const YAML::Node& item : node) check_keys(item, file, depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  std::map<std::string, int> first_line;
  for (const auto& kv : node) {
    const YAML::Mark m = kv.first.Mark();
    if (!kv.first.IsScalar())
      throw ConfigError(
          {LocatedIssue{file, m.line + 1, m.column + 1, "",
                        "a mapping key is " + node_kind(kv.first) + "; expected a plain name"}});
    const std::string key = kv.first.Scalar();
    const auto [it, fresh] = first_line.emplace(key, m.line + 1);
    if (!fresh)
      throw ConfigError(
          {LocatedIssue{file, m.line + 1, m.column + 1, key,
                        "duplicate key (first given at line " + std::to_string(it->second) +
                            "); expected each key once"}});
    check_keys(kv.second, file, depth + 1);
  }
}

}  // namespace

YAML::Mark SourceMap::find(const std::string& path) const {
  std::string p = path;
  while (true) {
    auto it = marks.find(p);
    if (it != marks.end()) return it->second;
    const auto cut = p.find_last_of(".[");
    if (cut == std::string::npos || cut == 0) break;
    p = p.substr(0, cut);
  }
  auto root = marks.find("");
  return root != marks.end() ? root->second : YAML::Mark::null_mark();
}

LocatedIssue SourceMap::issue(const std::string& path, const YAML::Mark& mark,
                              const std::string& message) const {
  // A path comes from the overrides when it or one of its ancestors was replaced by them.
  std::string origin = file;
  for (std::string p = path; !overlay.empty() && !p.empty();) {
    if (overlay.count(p)) {
      origin = overlay_file;
      break;
    }
    const auto cut = p.find_last_of(".[");
    p = cut == std::string::npos ? std::string() : p.substr(0, cut);
  }
  if (mark.line < 0) return {origin, 0, 0, path, message};
  return {origin, mark.line + 1, mark.column + 1, path, message};
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t sub = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, sub});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string nearest_key(const std::string& key, const std::vector<std::string>& valid) {
  std::string best;
  std::size_t best_d = std::string::npos;
  for (const auto& v : valid) {
    const std::size_t d = edit_distance(key, v);
    if (d < best_d) best_d = d, best = v;
  }
  // A typo changes a few characters; beyond a third of the word it is another word.
  const std::size_t limit = std::max<std::size_t>(2, key.size() / 3);
  return best_d <= limit ? best : std::string();
}

void throw_issues(const Issues& issues, const SourceMap& map) {
  AUVPLAN_CHECK(!issues.empty(), "throw_issues needs at least one issue");
  std::vector<LocatedIssue> located;
  located.reserve(issues.size());
  for (const Issue& i : issues) located.push_back(map.locate(i));
  throw ConfigError(std::move(located));
}

MapReader::MapReader(const YAML::Node& node, std::string path, SourceMap& map)
    : node_(node),
      path_(std::move(path)),
      map_(map),
      present_(static_cast<bool>(node) && !node.IsNull()) {
  if (present_ && !node_.IsMap())
    fail_at(node_, path_.empty() ? "(top level)" : path_,
            "is " + node_kind(node_) + "; expected a mapping of keys");
  if (present_) map_.marks.emplace(path_, node_.Mark());
}

bool MapReader::has(const std::string& key) const { return present_ && node_[key]; }

bool MapReader::is_list(const std::string& key) const {
  return has(key) && node_[key].IsSequence();
}

std::vector<std::string> MapReader::keys() const {
  std::vector<std::string> out;
  if (present_)
    for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

namespace {
void record_marks(const YAML::Node& node, const std::string& path, SourceMap& map) {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    const std::string p = path + "." + kv.first.as<std::string>();
    map.marks[p] = kv.first.Mark();
    record_marks(kv.second, p, map);
  }
}
}  // namespace

std::string MapReader::mapping_text(const std::string& key) {
  const MapReader checked = child(key);  // rejects anything but a mapping
  if (!checked.present_) return "{}";
  record_marks(checked.node_, checked.path_, map_);
  YAML::Emitter em;
  em << checked.node_;
  return em.c_str();
}

YAML::Node MapReader::take(const std::string& key, bool required) {
  used_.insert(key);
  if (present_) {
    YAML::Node n = node_[key];
    if (n) {
      map_.marks[join(key)] = n.Mark();
      return n;
    }
  }
  if (required) fail(key, "is missing; it is required here");
  return YAML::Node(YAML::NodeType::Undefined);
}

MapReader MapReader::child(const std::string& key, bool required) {
  const YAML::Node n = take(key, required);
  return MapReader(n, join(key), map_);
}

void MapReader::each(const std::string& key, bool required,
                     const std::function<void(MapReader&, std::size_t)>& fn) {
  const YAML::Node n = take(key, required);
  if (!n || n.IsNull()) return;
  if (!n.IsSequence()) fail_at(n, join(key), "is " + node_kind(n) + "; expected a list");
  for (std::size_t i = 0; i < n.size(); ++i) {
    const std::string p = join(key) + "[" + std::to_string(i) + "]";
    MapReader r(n[i], p, map_);
    if (!r.present_) fail_at(n[i], p, "is empty; expected a mapping of keys");
    fn(r, i);
    r.finish();
  }
}

void MapReader::finish() {
  if (!present_) return;
  std::vector<std::string> valid(used_.begin(), used_.end());
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (used_.count(key)) continue;
    std::string msg = "unknown key";
    const std::string near = nearest_key(key, valid);
    if (!near.empty())
      msg += "; did you mean '" + near + "'?";
    else {
      msg += "; valid keys here are:";
      for (const auto& v : valid) msg += " " + v;
    }
    fail_at(kv.first, join(key), msg);
  }
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  const YAML::Mark mark = present_ ? node_.Mark() : map_.find(path_);
  throw ConfigError({map_.issue(join(key), mark, message)});
}

void MapReader::fail_value(const std::string& key, const std::string& message) const {
  const auto it = map_.marks.find(join(key));
  if (it == map_.marks.end()) fail(key, message);
  throw ConfigError({map_.issue(join(key), it->second, message)});
}

void MapReader::fail_at(const YAML::Node& n, const std::string& path,
                        const std::string& message) const {
  const YAML::Mark mark = n ? n.Mark() : map_.find(path);
  throw ConfigError({map_.issue(path, mark, message)});
}

void MapReader::read_value(const YAML::Node& n, const std::string& path, double& out) const {
  if (!n.IsScalar()) fail_at(n, path, "is " + node_kind(n) + "; expected a number");
  double v;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    fail_at(n, path, "is " + node_kind(n) + "; expected a number");
  }
  if (!std::isfinite(v)) fail_at(n, path, "is " + node_kind(n) + "; expected a finite number");
  out = v;
}

void MapReader::read_value(const YAML::Node& n, const std::string& path, int& out) const {
  if (!n.IsScalar() || !parse_decimal(n.Scalar(), out))
    fail_at(n, path,
            "is " + node_kind(n) +
                "; expected a whole number in decimal digits (no leading zero, no 0x)");
}

void MapReader::read_value(const YAML::Node& n, const std::string& path, std::uint64_t& out) const {
  if (!n.IsScalar() || (!n.Scalar().empty() && n.Scalar()[0] == '-') ||
      !parse_decimal(n.Scalar(), out))
    fail_at(n, path,
            "is " + node_kind(n) +
                "; expected a non-negative whole number in decimal digits (no leading zero, "
                "no 0x)");
}

void MapReader::read_value(const YAML::Node& n, const std::string& path, std::int64_t& out) const {
  if (!n.IsScalar() || !parse_decimal(n.Scalar(), out))
    fail_at(n, path,
            "is " + node_kind(n) +
                "; expected a whole number in decimal digits (no leading zero, no 0x)");
}

void MapReader::read_value(const YAML::Node& n, const std::string& path, bool& out) const {
  if (!n.IsScalar()) fail_at(n, path, "is " + node_kind(n) + "; expected true or false");
  try {
    out = n.as<bool>();
  } catch (const YAML::Exception&) {
    fail_at(n, path, "is " + node_kind(n) + "; expected true or false");
  }
}

void MapReader::read_value(const YAML::Node& n, const std::string& path, std::string& out) const {
  if (!n.IsScalar()) fail_at(n, path, "is " + node_kind(n) + "; expected a string");
  out = n.Scalar();
}

void MapReader::read_value(const YAML::Node& n, const std::string& path,
                           std::vector<double>& out) const {
  if (!n.IsSequence()) fail_at(n, path, "is " + node_kind(n) + "; expected a list of numbers");
  out.resize(n.size());
  for (std::size_t i = 0; i < n.size(); ++i)
    read_value(n[i], path + "[" + std::to_string(i) + "]", out[i]);
}

void MapReader::read_value(const YAML::Node& n, const std::string& path,
                           std::vector<int>& out) const {
  if (!n.IsSequence())
    fail_at(n, path, "is " + node_kind(n) + "; expected a list of whole numbers");
  out.resize(n.size());
  for (std::size_t i = 0; i < n.size(); ++i)
    read_value(n[i], path + "[" + std::to_string(i) + "]", out[i]);
}

YAML::Node parse_yaml(const std::string& text, const std::string& file) {
  try {
    YAML::Node root = YAML::Load(text);
    if (!root || root.IsNull())
      throw ConfigError(
          {LocatedIssue{file, 0, 0, "", "the file is empty; expected a YAML mapping"}});
    check_keys(root, file, 0);
    return root;
  } catch (const YAML::ParserException& e) {
    throw ConfigError({LocatedIssue{file, e.mark.line + 1, e.mark.column + 1, "",
                                    "YAML syntax error: " + e.msg}});
  }
}

std::string read_text_file(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw ConfigError({LocatedIssue{path, 0, 0, "", "is a directory; expected a YAML file"}});
  if (!std::filesystem::exists(path, ec))
    throw ConfigError(
        {LocatedIssue{path, 0, 0, "", "cannot open the file for reading; check the path"}});
  std::string text;
  try {
    text = read_file_bytes(path, kMaxTextFileBytes);
  } catch (const IoError& e) {
    throw ConfigError(e.what());
  }
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw ConfigError({LocatedIssue{path, 0, 0, "", "the file is empty; expected a YAML mapping"}});
  return text;
}

void merge_into(YAML::Node base, const YAML::Node& over, const std::string& path,
                std::set<std::string>& replaced) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    const std::string p = path.empty() ? key : path + "." + key;
    YAML::Node slot = base[key];
    if (slot && slot.IsMap() && kv.second.IsMap()) {
      merge_into(slot, kv.second, p, replaced);
    } else {
      base[key] = kv.second;
      replaced.insert(p);
    }
  }
}

}  // namespace auvplan::io::detail
