#include "auvplan/io/episode_meta.hpp"

#include <cstdio>
#include <sstream>
#include <string_view>

#include "auvplan/core/error.hpp"
#include "auvplan/io/files.hpp"
#include "io/visitor.hpp"
#include "io/yaml_reader.hpp"
#include "io/yaml_visitors.hpp"

namespace auvplan::io {

using detail::Need;
using detail::Visitor;

namespace {

const std::vector<std::string> kSources = {"simulate", "evaluate"};

/// The keys of the file, read in this order. Writing is done by hand (to_yaml
/// below) because yaml-cpp's emitter cannot pick a block scalar's chomping
/// indicator, which the embedded texts need to read back byte for byte.
void describe_meta(Visitor& v, EpisodeMeta& m) {
  std::string format;
  v.text("format", format, Need::required);
  // A wrong format line means another kind of file; say so before anything else.
  if (format != kEpisodeMetaFormat)
    v.fail("format",
           "is '" + format + "'; expected " + kEpisodeMetaFormat +
               " (the metadata auvplan simulate or evaluate writes beside an episode CSV)");
  v.choice("source", m.source, kSources, Need::required);
  v.u64("seed", m.seed, Need::required);
  v.integer("max_steps", m.max_steps, Need::required);
  if (m.max_steps < 1) v.fail("max_steps", "must be >= 1, got " + std::to_string(m.max_steps));
  v.boolean("through_contact", m.through_contact, Need::required);
  v.text("policy", m.policy);
  v.text("config", m.config_yaml, Need::required);
  if (m.config_yaml.empty())
    v.fail("config", "is empty; expected the resolved config as YAML text");
  v.text("scenario", m.scenario_yaml, Need::required);
  if (m.scenario_yaml.empty())
    v.fail("scenario", "is empty; expected the resolved scenario as YAML text");
}

/// A YAML double-quoted scalar: every byte below 0x20, '"', '\\' and DEL escaped.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c < 0x20 || c == 0x7f) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02x", static_cast<unsigned>(c));
      out += buf;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

/// Whether a literal block can carry `s` exactly: some visible content and no
/// control character but tab and newline (a '\r' would read as a line break).
bool block_friendly(const std::string& s) {
  bool visible = false;
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    if ((c < 0x20 && c != '\n' && c != '\t') || c == 0x7f) return false;
    if (c != '\n' && c != ' ' && c != '\t') visible = true;
  }
  return visible;
}

/// `key: |` and the text indented by two spaces (YAML 1.2, 8.1.2 literal style).
/// The chomping indicator keeps the trailing newlines exactly: "-" for none,
/// nothing for one, "+" for more. An indentation indicator is added when the
/// first non-empty line starts with a space, which would fool auto-detection.
void write_block(std::ostream& os, const std::string& key, const std::string& text) {
  if (!block_friendly(text)) {
    os << key << ": " << quoted(text) << '\n';
    return;
  }
  std::size_t trailing = 0;
  while (trailing < text.size() && text[text.size() - 1 - trailing] == '\n') ++trailing;
  bool leading_space = false;
  for (std::size_t at = 0; at < text.size();) {
    if (text[at] == '\n') {
      ++at;
      continue;
    }
    leading_space = text[at] == ' ';
    break;
  }
  os << key << ": |" << (leading_space ? "2" : "")
     << (trailing == 0  ? "-"
         : trailing > 1 ? "+"
                        : "")
     << '\n';
  // One output line per input line; empty lines stay empty (no trailing blanks).
  std::size_t begin = 0;
  while (begin < text.size()) {
    const std::size_t end = text.find('\n', begin);
    const std::size_t stop = end == std::string::npos ? text.size() : end;
    if (stop > begin) os << "  " << std::string_view(text).substr(begin, stop - begin);
    os << '\n';
    if (end == std::string::npos) break;
    begin = end + 1;
  }
}

}  // namespace

std::string episode_meta_path(const std::string& csv_path) {
  const std::string ext = ".csv";
  const bool has_ext = csv_path.size() > ext.size() &&
                       csv_path.compare(csv_path.size() - ext.size(), ext.size(), ext) == 0 &&
                       csv_path[csv_path.size() - ext.size() - 1] != '/';
  return (has_ext ? csv_path.substr(0, csv_path.size() - ext.size()) : csv_path) + ".meta.yaml";
}

std::string to_yaml(const EpisodeMeta& m) {
  // Refuse what the reader would refuse, so every written file loads.
  if (m.source != "simulate" && m.source != "evaluate")
    throw ConfigError("episode metadata: source is '" + m.source +
                      "'; expected simulate or evaluate");
  if (m.max_steps < 1)
    throw ConfigError("episode metadata: max_steps must be >= 1, got " +
                      std::to_string(m.max_steps));
  if (m.config_yaml.empty() || m.scenario_yaml.empty())
    throw ConfigError("episode metadata: the embedded config and scenario must not be empty");

  std::ostringstream os;
  os << "# Written by auvplan " << m.source
     << ": what `auvplan replay` needs to re-run the episode\n"
     << "# in the CSV beside this file. config and scenario are the resolved files, verbatim.\n";
  os << "format: " << kEpisodeMetaFormat << '\n';
  os << "source: " << m.source << '\n';
  os << "seed: " << m.seed << '\n';
  os << "max_steps: " << m.max_steps << '\n';
  os << "through_contact: " << (m.through_contact ? "true" : "false") << '\n';
  os << "policy: " << quoted(m.policy) << '\n';
  write_block(os, "config", m.config_yaml);
  write_block(os, "scenario", m.scenario_yaml);
  return os.str();
}

void write_episode_meta(const std::string& path, const EpisodeMeta& m) {
  write_file_atomic(path, to_yaml(m));
}

EpisodeMeta parse_episode_meta(const std::string& yaml, const std::string& name) {
  detail::SourceMap map{name, {}};
  const YAML::Node root = detail::parse_yaml(yaml, name);
  EpisodeMeta m;
  detail::read_with(root, map, [&](Visitor& v) { describe_meta(v, m); });
  return m;
}

EpisodeMeta load_episode_meta(const std::string& path) {
  return parse_episode_meta(detail::read_text_file(path), path);
}

}  // namespace auvplan::io
