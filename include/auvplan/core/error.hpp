#pragma once
// Errors and validation issues. Bad input at a boundary throws a subclass of
// auvplan::Error; broken invariants abort through AUVPLAN_CHECK.

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace auvplan {

/// Base of every exception auvplan throws on bad input. what() is one line: line breaks and
/// other control characters in `what` (a key or value quoted from the input may hold
/// them) are escaped as \n, \r and \xHH.
class Error : public std::runtime_error {
 public:
  explicit Error(const std::string& what);
};

/// One problem in an input and where it is, e.g.
/// {"scenario.yaml", 12, 5, "obstacles[1].radius", "must be > 0, got -1.2"}.
struct LocatedIssue {
  std::string file;     // the file it is in; "" when the input is not a file
  int line = 0;         // 1-based; 0 when unknown
  int column = 0;       // 1-based; 0 when unknown
  std::string path;     // dotted key path; "" when it concerns the whole input
  std::string message;  // what is wrong and what was expected
};

/// "file:line:col: key.path: message", leaving out the parts that are unknown.
std::string to_string(const LocatedIssue& issue);

/// A config, scenario or CLI value is missing, malformed or out of range.
/// `what()` is one line: "file:line:col: key.path: problem; expected ..." for the
/// first problem, with a count of the others; issues() holds all of them.
class ConfigError : public Error {
 public:
  /// One problem known only by its text (e.g. a bad command-line value).
  explicit ConfigError(const std::string& message);
  /// Every problem found in one input; precondition: at least one.
  explicit ConfigError(std::vector<LocatedIssue> issues);

  /// Never empty; one issue with only a message when built from text.
  const std::vector<LocatedIssue>& issues() const { return *issues_; }

 private:
  // Shared so that copying the exception, as throw and catch may, cannot throw.
  std::shared_ptr<const std::vector<LocatedIssue>> issues_;
};

/// A file could not be read or written, or its content is corrupt.
class IoError : public Error {
 public:
  using Error::Error;
};

/// One validation problem: the dotted key path and what is wrong with it,
/// e.g. {"thrusters.f_max[2]", "must be > 0, got -5"}.
struct Issue {
  std::string path;
  std::string message;
};

using Issues = std::vector<Issue>;

/// Appends `from` (another validate()'s issues, already keyed) to `to`.
inline void append(Issues& to, const Issues& from) {
  to.insert(to.end(), from.begin(), from.end());
}

/// Joins issues into one line, "path: message; path: message".
std::string format_issues(const Issues& issues);

namespace detail {
[[noreturn]] void check_failed(const char* file, int line, const char* cond,
                               const std::string& msg);
}  // namespace detail

}  // namespace auvplan

/// Always-on invariant check for programmer errors; aborts with file:line.
#define AUVPLAN_CHECK(cond, msg)                                                           \
  do {                                                                                     \
    if (!(cond)) {                                                                         \
      std::ostringstream auvplan_check_os_;                                                \
      auvplan_check_os_ << msg;                                                            \
      ::auvplan::detail::check_failed(__FILE__, __LINE__, #cond, auvplan_check_os_.str()); \
    }                                                                                      \
  } while (0)

#ifdef NDEBUG
#define AUVPLAN_DCHECK(cond, msg) \
  do {                            \
  } while (0)
#else
#define AUVPLAN_DCHECK(cond, msg) AUVPLAN_CHECK(cond, msg)
#endif
