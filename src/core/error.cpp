#include "auvplan/core/error.hpp"

namespace auvplan {

namespace {
std::string one_line(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 && c != '\t') {
      static const char kHex[] = "0123456789abcdef";
      out += "\\x";
      out += kHex[u >> 4];
      out += kHex[u & 15];
    } else {
      out += c;
    }
  }
  return out;
}

std::string first_line(const std::vector<LocatedIssue>& issues) {
  if (issues.empty()) return "invalid input";
  std::string line = to_string(issues.front());
  if (issues.size() > 1)
    line += " (and " + std::to_string(issues.size() - 1) +
            " more problem(s); check-config lists them all)";
  return line;
}
}  // namespace

Error::Error(const std::string& what) : std::runtime_error(one_line(what)) {}

std::string to_string(const LocatedIssue& issue) {
  std::string out = issue.file;
  if (issue.line > 0) out += ":" + std::to_string(issue.line) + ":" + std::to_string(issue.column);
  if (!out.empty()) out += ": ";
  if (!issue.path.empty()) out += issue.path + ": ";
  return one_line(out + issue.message);
}

ConfigError::ConfigError(const std::string& message)
    : Error(message),
      issues_(std::make_shared<const std::vector<LocatedIssue>>(
          1, LocatedIssue{"", 0, 0, "", message})) {}

ConfigError::ConfigError(std::vector<LocatedIssue> issues)
    : Error(first_line(issues)),
      issues_(std::make_shared<const std::vector<LocatedIssue>>(std::move(issues))) {
  AUVPLAN_CHECK(!issues_->empty(), "ConfigError needs at least one issue");
}

std::string format_issues(const Issues& issues) {
  std::string out;
  for (const Issue& issue : issues) {
    if (!out.empty()) out += "; ";
    out += issue.path + ": " + issue.message;
  }
  return out;
}

namespace detail {
void check_failed(const char* file, int line, const char* cond, const std::string& msg) {
  // The library never prints on normal paths; a failed invariant is a bug and
  // must leave a trace before abort() takes the process down.
  std::fprintf(stderr, "%s:%d: check failed: %s: %s\n", file, line, cond, msg.c_str());
  std::abort();
}
}  // namespace detail

}  // namespace auvplan
