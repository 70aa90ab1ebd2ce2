#pragma once
// Checkpoint pieces both training loops share: the env's mid-episode snapshot and
// the steady clock behind their wall-time counters.

#include <chrono>
#include <cstdint>
#include <sstream>
#include <string>

#include "auvplan/rl/env.hpp"
#include "rl/binary_stream.hpp"

namespace auvplan::rl::detail {

inline std::int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// A flag, then (mid-episode) the env's state, length-prefixed so a foreign env is caught.
inline void write_env_state(std::ostream& out, const Env& env, bool in_episode) {
  write_pod<std::uint8_t>(out, in_episode ? 1 : 0);
  if (!in_episode) return;
  std::ostringstream state;
  env.save_state(state);
  const std::string bytes = state.str();
  write_pod<std::uint64_t>(out, bytes.size());
  write_bytes(out, bytes.data(), bytes.size());
}

inline void read_env_state(std::istream& in, Env& env, bool in_episode, const char* owner) {
  const bool has_state = read_pod<std::uint8_t>(in, owner, "env state flag") != 0;
  if (has_state != in_episode)
    throw IoError(std::string(owner) + ": checkpoint's env state does not match its episode flag; corrupt file");
  if (!has_state) return;
  const auto n = read_pod<std::uint64_t>(in, owner, "env state size");
  if (n > (std::uint64_t{1} << 32)) throw IoError(std::string(owner) + ": implausible env state size in checkpoint");
  std::string bytes(n, '\0');
  read_bytes(in, bytes.data(), n, owner, "env state");
  if (!env.supports_state_io())
    throw IoError(std::string(owner) +
                  ": checkpoint was taken mid-episode but this environment cannot restore a state snapshot");
  std::istringstream env_in(bytes);
  env.load_state(env_in);
}

}  // namespace auvplan::rl::detail
