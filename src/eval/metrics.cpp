#include "auvplan/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string_view>

#include "auvplan/core/error.hpp"

namespace auvplan::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::string_view kClearancePrefix = "clearance_";

/// Index of a column the metrics need; throws ConfigError naming it when absent.
std::size_t require(const Table& log, const std::string& name) {
  const int c = log.column(name);
  if (c < 0) throw ConfigError("episode table: no column '" + name + "'");
  return static_cast<std::size_t>(c);
}

/// min(a, b), keeping a when b is NaN (start from +inf).
double min_skip_nan(double a, double b) { return b < a ? b : a; }

/// The EpisodeEnd coded in the last row, checked to be one of the six codes.
env::EpisodeEnd end_code(double v, std::size_t row) {
  if (!(v >= 0.0 && v <= 5.0) || v != std::floor(v)) {
    std::ostringstream os;
    os << "episode table: row " << row << " column 'end': expected an EpisodeEnd code 0..5, got "
       << v;
    throw ConfigError(os.str());
  }
  return static_cast<env::EpisodeEnd>(static_cast<int>(v));
}

/// Fraction of the episodes for which `pred` holds; NaN for an empty batch.
template <class Pred>
double rate(const std::vector<EpisodeMetrics>& episodes, Pred pred) {
  if (episodes.empty()) return kNaN;
  const auto n = std::count_if(episodes.begin(), episodes.end(), pred);
  return static_cast<double>(n) / static_cast<double>(episodes.size());
}

/// Summary of one field over the episodes that `keep` selects.
template <class T, class Keep>
Summary summarize_field(const std::vector<EpisodeMetrics>& episodes, T EpisodeMetrics::*field,
                        Keep keep) {
  std::vector<double> v;
  v.reserve(episodes.size());
  for (const EpisodeMetrics& m : episodes)
    if (keep(m)) v.push_back(static_cast<double>(m.*field));
  return summarize(v);
}

}  // namespace

EpisodeMetrics compute_metrics(const Table& log, double snr_threshold_db,
                               const std::optional<Vec3>& target) {
  if (!std::isfinite(snr_threshold_db)) {
    std::ostringstream os;
    os << "snr_threshold_db: must be finite, got " << snr_threshold_db;
    throw ConfigError(os.str());
  }

  // Columns first, so a wrong file fails before anything is computed.
  const std::size_t c_k = require(log, "k"), c_t = require(log, "t");
  const std::size_t c_p[3] = {require(log, "x"), require(log, "y"), require(log, "z")};
  const std::size_t c_tau[4] = {require(log, "tau_u"), require(log, "tau_v"), require(log, "tau_w"),
                                require(log, "tau_r")};
  const std::size_t c_cmd[4] = {require(log, "tau_cmd_u"), require(log, "tau_cmd_v"),
                                require(log, "tau_cmd_w"), require(log, "tau_cmd_r")};
  const std::size_t c_min_clear = require(log, "min_clearance");
  const std::size_t c_collision = require(log, "collision");
  const std::size_t c_snr = require(log, "snr_max");
  const std::size_t c_reward = require(log, "reward");
  const std::size_t c_end = require(log, "end");
  std::vector<std::size_t> c_clear;
  EpisodeMetrics m;
  for (std::size_t c = 0; c < log.header.size(); ++c)
    if (log.header[c].starts_with(kClearancePrefix)) {
      c_clear.push_back(c);
      m.clearance.push_back({log.header[c].substr(kClearancePrefix.size()), kInf});
    }

  // Rows: at least row 0, each as long as the header.
  if (log.rows.empty())
    throw ConfigError("episode table: no rows (expected at least row 0, the state after reset)");
  for (std::size_t i = 0; i < log.rows.size(); ++i)
    if (log.rows[i].size() != log.header.size()) {
      std::ostringstream os;
      os << "episode table: row " << i << " has " << log.rows[i].size()
         << " values, the header has " << log.header.size();
      throw ConfigError(os.str());
    }
  const auto& rows = log.rows;
  const std::size_t last = rows.size() - 1;

  // Outcome: the last row's end code; contact at any row.
  m.end = end_code(rows[last][c_end], last);
  m.success = m.end == env::EpisodeEnd::reached_target;
  m.collision = m.end == env::EpisodeEnd::collision;
  for (const auto& row : rows) m.collision = m.collision || row[c_collision] != 0.0;
  m.steps = static_cast<int>(last);
  m.duration_s = rows[last][c_t] - rows[0][c_t];

  // Path length: the polyline through every logged position.
  const auto position = [&](std::size_t i) {
    return Vec3(rows[i][c_p[0]], rows[i][c_p[1]], rows[i][c_p[2]]);
  };
  for (std::size_t i = 1; i <= last; ++i) m.path_length_m += (position(i) - position(i - 1)).norm();
  m.final_distance_m = target ? (position(last) - *target).norm() : kNaN;

  // Energy and return: step rows only (row 0 carries no action).
  for (std::size_t i = 1; i <= last; ++i) {
    for (int j = 0; j < 4; ++j) {
      m.energy += rows[i][c_tau[j]] * rows[i][c_tau[j]];
      m.energy_commanded += rows[i][c_cmd[j]] * rows[i][c_cmd[j]];
    }
    m.episode_return += rows[i][c_reward];
  }

  // Clearances: every row, since row 0's state can already be close.
  m.min_clearance_m = kInf;
  for (const auto& row : rows) {
    m.min_clearance_m = min_skip_nan(m.min_clearance_m, row[c_min_clear]);
    for (std::size_t o = 0; o < c_clear.size(); ++o)
      m.clearance[o].min_clearance = min_skip_nan(m.clearance[o].min_clearance, row[c_clear[o]]);
  }

  // SNR over the step rows: fraction above, mean, and the suffix that stays above.
  m.snr_threshold_db = snr_threshold_db;
  m.snr_final_db = rows[last][c_snr];
  const auto above = [&](std::size_t i) { return rows[i][c_snr] >= snr_threshold_db; };
  if (last == 0) {
    m.snr_fraction_above = kNaN;
    m.snr_mean_db = kNaN;
    return m;
  }
  int n_above = 0;
  double snr_sum = 0.0;
  for (std::size_t i = 1; i <= last; ++i) {
    n_above += above(i) ? 1 : 0;
    snr_sum += rows[i][c_snr];
  }
  m.snr_fraction_above = static_cast<double>(n_above) / static_cast<double>(last);
  m.snr_mean_db = snr_sum / static_cast<double>(last);
  std::size_t settle = last + 1;
  while (settle > 1 && above(settle - 1)) --settle;
  if (settle <= last) {
    const double k = rows[settle][c_k];
    if (!std::isfinite(k)) {
      std::ostringstream os;
      os << "episode table: row " << settle << " column 'k': expected a step index, got " << k;
      throw ConfigError(os.str());
    }
    m.snr_settle_step = static_cast<int>(std::lround(k));
  }
  return m;
}

Summary summarize(const std::vector<double>& values) {
  Summary s;
  // Mean, min and max over the finite values, then the population std about that mean.
  double sum = 0.0;
  s.min = kInf;
  s.max = -kInf;
  for (double v : values) {
    if (!std::isfinite(v)) continue;
    ++s.count;
    sum += v;
    s.min = std::min(s.min, v);
    s.max = std::max(s.max, v);
  }
  if (s.count == 0) return {kNaN, kNaN, kNaN, kNaN, 0};
  s.mean = sum / s.count;
  double sq = 0.0;
  for (double v : values)
    if (std::isfinite(v)) sq += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(sq / s.count);
  return s;
}

AggregateMetrics aggregate(const std::vector<EpisodeMetrics>& episodes) {
  using env::EpisodeEnd;
  AggregateMetrics a;
  a.episodes = static_cast<int>(episodes.size());

  // Outcome rates.
  const auto ends_in = [](EpisodeEnd e) {
    return [e](const EpisodeMetrics& m) { return m.end == e; };
  };
  a.success_rate = rate(episodes, ends_in(EpisodeEnd::reached_target));
  a.collision_rate = rate(episodes, [](const EpisodeMetrics& m) { return m.collision; });
  a.timeout_rate = rate(episodes, ends_in(EpisodeEnd::step_limit));
  a.out_of_bounds_rate = rate(episodes, ends_in(EpisodeEnd::out_of_bounds));
  a.non_finite_rate = rate(episodes, ends_in(EpisodeEnd::non_finite));

  // Summaries over all episodes.
  const auto all = [](const EpisodeMetrics&) { return true; };
  a.steps = summarize_field(episodes, &EpisodeMetrics::steps, all);
  a.duration_s = summarize_field(episodes, &EpisodeMetrics::duration_s, all);
  a.path_length_m = summarize_field(episodes, &EpisodeMetrics::path_length_m, all);
  a.energy = summarize_field(episodes, &EpisodeMetrics::energy, all);
  a.min_clearance_m = summarize_field(episodes, &EpisodeMetrics::min_clearance_m, all);
  a.final_distance_m = summarize_field(episodes, &EpisodeMetrics::final_distance_m, all);
  a.snr_fraction_above = summarize_field(episodes, &EpisodeMetrics::snr_fraction_above, all);
  a.snr_mean_db = summarize_field(episodes, &EpisodeMetrics::snr_mean_db, all);
  a.episode_return = summarize_field(episodes, &EpisodeMetrics::episode_return, all);

  // Summaries over the successful episodes.
  const auto ok = [](const EpisodeMetrics& m) { return m.success; };
  a.success_steps = summarize_field(episodes, &EpisodeMetrics::steps, ok);
  a.success_path_length_m = summarize_field(episodes, &EpisodeMetrics::path_length_m, ok);
  a.success_energy = summarize_field(episodes, &EpisodeMetrics::energy, ok);
  return a;
}

}  // namespace auvplan::eval
