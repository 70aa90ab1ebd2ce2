#pragma once
// Small formatting helpers for the CLI's progress and summary lines.

#include <cmath>
#include <cstdio>
#include <string>

namespace auvplan::cli {

/// "42s", "7m05s", "2h13m"; "?" for a negative or non-finite duration.
inline std::string format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = std::lround(seconds);
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%lds", s);
  else if (s < 3600)
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s % 3600) / 60);
  return buf;
}

}  // namespace auvplan::cli
