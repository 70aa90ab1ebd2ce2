#include "stop_signals.hpp"

#include <csignal>

namespace auvplan::cli {

namespace {
std::atomic<bool> g_stop{false};
static_assert(std::atomic<bool>::is_always_lock_free, "set from a signal handler");
extern "C" void request_stop(int) { g_stop.store(true); }
}  // namespace

StopSignals::StopSignals() {
  g_stop.store(false);
  std::signal(SIGINT, request_stop);
  std::signal(SIGTERM, request_stop);
}

const std::atomic<bool>& StopSignals::requested() noexcept { return g_stop; }

}  // namespace auvplan::cli
