#include "auvplan/env/replay.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "auvplan/core/error.hpp"
#include "auvplan/env/episode_schema.hpp"

namespace auvplan::env {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

int require_column(const Table& t, const std::string& name, const std::string& why) {
  const int c = t.column(name);
  if (c < 0) throw ConfigError("column '" + name + "' is missing; expected " + why);
  return c;
}

}  // namespace

double replay_deviation(double a, double b) noexcept {
  if (std::isnan(a) || std::isnan(b)) return kInf;
  if (a == b) return 0.0;
  return std::abs(a - b);
}

std::vector<Vec4> recorded_actions(const Table& recorded) {
  const EpisodeColumn cmd[4] = {EpisodeColumn::tau_cmd_u, EpisodeColumn::tau_cmd_v,
                                EpisodeColumn::tau_cmd_w, EpisodeColumn::tau_cmd_r};
  const EpisodeTableView view(recorded);
  for (EpisodeColumn c : cmd)
    if (!view.columns().has(c))
      throw ConfigError("column '" + std::string(name(c)) +
                        "' is missing; expected the commanded wrench " + std::string(name(cmd[0])) +
                        ".." + std::string(name(cmd[3])) + " of an episode log");
  std::vector<Vec4> actions;
  actions.reserve(recorded.rows.empty() ? 0 : recorded.rows.size() - 1);
  for (std::size_t k = 1; k < view.rows(); ++k) {
    const EpisodeRow row = view.row(k);
    actions.emplace_back(row[cmd[0]], row[cmd[1]], row[cmd[2]], row[cmd[3]]);
  }
  return actions;
}

ReplayResult replay_episode(AuvEnv& env, const Table& recorded, std::uint64_t seed,
                            const std::vector<std::string>& buoy_names, bool through_contact,
                            double tolerance) {
  // Check the inputs before running anything.
  if (!(tolerance >= 0.0))
    throw ConfigError("tolerance: must be >= 0, got " + std::to_string(tolerance));
  const std::vector<Vec4> actions = recorded_actions(recorded);
  if (recorded.rows.empty())
    throw ConfigError("the episode has no rows; expected at least row 0 (the start)");
  for (const auto& row : recorded.rows)
    AUVPLAN_CHECK(row.size() == recorded.header.size(),
                  "replay_episode: a row of " << row.size() << " values under a header of "
                                              << recorded.header.size());

  // Re-run the actions from the same reset.
  RolloutResult run = rollout(env, seed, actions, buoy_names, through_contact);
  ReplayResult r;
  r.end = run.end;
  r.steps = run.steps;
  r.log = std::move(run.log);

  // Each replayed column against the recorded one of the same name.
  const Table& replayed = r.log;
  std::vector<std::size_t> rec_col(replayed.header.size());
  for (std::size_t c = 0; c < replayed.header.size(); ++c)
    rec_col[c] = static_cast<std::size_t>(
        require_column(recorded, replayed.header[c],
                       "every env signal of the episode log (recorded with another scenario?)"));

  // Cell by cell, row-major, so "first" means the earliest step.
  const std::size_t rows = std::min(recorded.rows.size(), replayed.rows.size());
  for (std::size_t k = 0; k < rows; ++k) {
    const auto& a = recorded.rows[k];
    const auto& b = replayed.rows[k];
    for (std::size_t c = 0; c < b.size(); ++c) {
      const double d = replay_deviation(a[rec_col[c]], b[c]);
      if (d > r.max_deviation) {
        r.max_deviation = d;
        r.worst_column = replayed.header[c];
        r.worst_row = static_cast<int>(k);
      }
      if (d > tolerance && r.first_row_over < 0) {
        r.first_column_over = replayed.header[c];
        r.first_row_over = static_cast<int>(k);
      }
    }
  }

  // A replay that stops early (or runs on) does not reproduce, whatever the tolerance.
  const bool same_rows = recorded.rows.size() == replayed.rows.size();
  if (!same_rows) {
    r.max_deviation = kInf;
    r.worst_column = "rows";
    r.worst_row = static_cast<int>(rows);
    if (r.first_row_over < 0) {
      r.first_column_over = "rows";
      r.first_row_over = static_cast<int>(rows);
    }
  }

  const std::size_t end_rep = EpisodeColumns(replayed.header).index(EpisodeColumn::end);
  const std::size_t end_rec = rec_col[end_rep];
  r.same_end = recorded.rows.back()[end_rec] == replayed.rows.back()[end_rep];
  r.reproduces = same_rows && r.max_deviation <= tolerance && r.same_end;
  return r;
}

}  // namespace auvplan::env
