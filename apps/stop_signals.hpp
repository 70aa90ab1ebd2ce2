#pragma once
// SIGINT and SIGTERM as a stop request: a long command (train, experiment) installs them as
// its first step and keeps them until the process exits, so a signal at any later moment,
// while the config loads, while a checkpoint is written, while the summary prints, and a
// second signal during the stop itself, ends in the command's own clean stop (a checkpoint,
// exit 130), never in the default action mid-write. (SIGKILL is the way to end it at once;
// the atomic writes make that safe too.) Only a signal before the command starts, while the
// program loads, still takes the default action; nothing has been written then.

#include <atomic>

namespace auvplan::cli {

class StopSignals {
 public:
  StopSignals();  // installs the handlers and clears the request
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  /// Set by the first SIGINT or SIGTERM (and every later one).
  static const std::atomic<bool>& requested() noexcept;
};

}  // namespace auvplan::cli
