#pragma once
// Reading YAML files for modules outside io: a Document reads a file through a
// describe(Visitor&, T&) and places issues found afterwards. yaml-cpp stays
// behind this header, as it does behind the public ones.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "io/visitor.hpp"

namespace auvplan::io::detail {

/// Levenshtein distance, for "did you mean" suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);

/// The valid key closest to `key`, or "" when none is close enough to be a typo.
std::string nearest_key(const std::string& key, const std::vector<std::string>& valid);

/// Reads a whole file; an unreadable or empty file is a ConfigError.
std::string read_text_file(const std::string& path);

class Document {
 public:
  /// Parses `yaml`, the text of the file `name`; a syntax error throws ConfigError.
  Document(const std::string& yaml, const std::string& name);
  ~Document();
  Document(const Document&) = delete;
  Document& operator=(const Document&) = delete;

  /// Reads the whole document with `describe`; a malformed value or an unknown
  /// key throws ConfigError at its line.
  void read(const std::function<void(Visitor&)>& describe);
  /// `issue`, found after reading, placed at the line of its path (or of the
  /// nearest ancestor that was read).
  LocatedIssue locate(const Issue& issue) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace auvplan::io::detail
