#include "auvplan/core/error.hpp"

namespace auvplan {

std::string format_issues(const Issues& issues) {
  std::string out;
  for (const Issue& issue : issues) {
    if (!out.empty()) out += '\n';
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
