#include "auvplan/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "auvplan/core/error.hpp"
#include "auvplan/eval/statistics.hpp"

namespace auvplan::eval {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

/// min(a, b), keeping a when b is NaN (start from +inf).
double min_skip_nan(double a, double b) { return b < a ? b : a; }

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
  using env::EpisodeColumn;
  using env::EpisodeFamily;
  const env::EpisodeTableView view(log);
  const env::EpisodeColumns& cols = view.columns();
  if (const auto missing = cols.first_missing(
          {EpisodeColumn::k, EpisodeColumn::t, EpisodeColumn::x, EpisodeColumn::y, EpisodeColumn::z,
           EpisodeColumn::tau_u, EpisodeColumn::tau_v, EpisodeColumn::tau_w, EpisodeColumn::tau_r,
           EpisodeColumn::tau_cmd_u, EpisodeColumn::tau_cmd_v, EpisodeColumn::tau_cmd_w,
           EpisodeColumn::tau_cmd_r, EpisodeColumn::min_clearance, EpisodeColumn::collision,
           EpisodeColumn::snr_max, EpisodeColumn::reward, EpisodeColumn::end}))
    throw ConfigError("episode table: no column '" + std::string(env::name(*missing)) + "'");
  const std::size_t n_clear = cols.family(EpisodeFamily::clearance).size();
  EpisodeMetrics m;
  for (const std::string& name : cols.members(EpisodeFamily::clearance))
    m.clearance.push_back({name, kInf});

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
  const std::size_t last = view.rows() - 1;
  const auto row = [&](std::size_t i) { return view.row(i); };

  // Outcome: the last row's end code; contact at any row.
  m.end = row(last).end();
  m.success = m.end == env::EpisodeEnd::reached_target;
  m.collision = m.end == env::EpisodeEnd::collision;
  for (std::size_t i = 0; i <= last; ++i)
    m.collision = m.collision || row(i)[EpisodeColumn::collision] != 0.0;
  m.steps = static_cast<int>(last);
  m.duration_s = row(last)[EpisodeColumn::t] - row(0)[EpisodeColumn::t];

  // Path length: the polyline through every logged position.
  const auto position = [&](std::size_t i) {
    const env::EpisodeRow r = row(i);
    return Vec3(r[EpisodeColumn::x], r[EpisodeColumn::y], r[EpisodeColumn::z]);
  };
  for (std::size_t i = 1; i <= last; ++i) m.path_length_m += (position(i) - position(i - 1)).norm();
  m.final_distance_m = target ? (position(last) - *target).norm() : kNaN;

  // Energy and return: step rows only (row 0 carries no action).
  const EpisodeColumn tau[4] = {EpisodeColumn::tau_u, EpisodeColumn::tau_v, EpisodeColumn::tau_w,
                                EpisodeColumn::tau_r};
  const EpisodeColumn cmd[4] = {EpisodeColumn::tau_cmd_u, EpisodeColumn::tau_cmd_v,
                                EpisodeColumn::tau_cmd_w, EpisodeColumn::tau_cmd_r};
  for (std::size_t i = 1; i <= last; ++i) {
    const env::EpisodeRow r = row(i);
    for (int j = 0; j < 4; ++j) {
      m.energy += r[tau[j]] * r[tau[j]];
      m.energy_commanded += r[cmd[j]] * r[cmd[j]];
    }
    m.episode_return += r[EpisodeColumn::reward];
  }

  // Clearances: every row, since row 0's state can already be close.
  m.min_clearance_m = kInf;
  for (std::size_t i = 0; i <= last; ++i) {
    const env::EpisodeRow r = row(i);
    m.min_clearance_m = min_skip_nan(m.min_clearance_m, r[EpisodeColumn::min_clearance]);
    for (std::size_t o = 0; o < n_clear; ++o)
      m.clearance[o].min_clearance =
          min_skip_nan(m.clearance[o].min_clearance, r.member(EpisodeFamily::clearance, o));
  }

  // SNR over the step rows: fraction above, mean, and the suffix that stays above.
  m.snr_threshold_db = snr_threshold_db;
  const auto snr = [&](std::size_t i) { return row(i)[EpisodeColumn::snr_max]; };
  m.snr_final_db = snr(last);
  const auto above = [&](std::size_t i) { return snr(i) >= snr_threshold_db; };
  if (last == 0) {
    m.snr_fraction_above = kNaN;
    m.snr_mean_db = kNaN;
    return m;
  }
  int n_above = 0;
  double snr_sum = 0.0;
  for (std::size_t i = 1; i <= last; ++i) {
    n_above += above(i) ? 1 : 0;
    snr_sum += snr(i);
  }
  m.snr_fraction_above = static_cast<double>(n_above) / static_cast<double>(last);
  m.snr_mean_db = snr_sum / static_cast<double>(last);
  std::size_t settle = last + 1;
  while (settle > 1 && above(settle - 1)) --settle;
  if (settle <= last) {
    const double k = row(settle)[EpisodeColumn::k];
    if (!std::isfinite(k)) {
      std::ostringstream os;
      os << "episode table: row " << settle << " column '" << env::name(EpisodeColumn::k)
         << "': expected a step index, got " << k;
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
  const auto settles = [](const EpisodeMetrics& m) { return m.snr_settle_step >= 0; };
  a.snr_settle_step = summarize_field(episodes, &EpisodeMetrics::snr_settle_step, settles);

  // Summaries over the successful episodes.
  const auto ok = [](const EpisodeMetrics& m) { return m.success; };
  a.success_steps = summarize_field(episodes, &EpisodeMetrics::steps, ok);
  a.success_path_length_m = summarize_field(episodes, &EpisodeMetrics::path_length_m, ok);
  a.success_energy = summarize_field(episodes, &EpisodeMetrics::energy, ok);
  a.success_min_clearance_m = summarize_field(episodes, &EpisodeMetrics::min_clearance_m, ok);
  const auto clean = [](const EpisodeMetrics& m) { return !m.collision; };
  a.clean_min_clearance_m = summarize_field(episodes, &EpisodeMetrics::min_clearance_m, clean);
  return a;
}

namespace {

TermMagnitude magnitude_of(std::vector<double> abs_values) {
  TermMagnitude m;
  const std::size_t n = abs_values.size();
  if (n == 0) return {kNaN, kNaN, kNaN, kNaN};
  std::sort(abs_values.begin(), abs_values.end());
  double sum = 0.0;
  std::size_t nonzero = 0;
  for (double v : abs_values) {
    sum += v;
    if (v != 0.0) ++nonzero;
  }
  m.mean_abs = sum / static_cast<double>(n);
  m.p95_abs = nearest_rank_quantile(abs_values, 0.95);
  m.max_abs = abs_values.back();
  m.nonzero_fraction = static_cast<double>(nonzero) / static_cast<double>(n);
  return m;
}

}  // namespace

RewardMagnitudes reward_magnitudes(const std::vector<const Table*>& logs) {
  using env::EpisodeColumn;
  const std::vector<EpisodeColumn> kTerms = {
      EpisodeColumn::reward_track, EpisodeColumn::reward_avoid, EpisodeColumn::reward_comm,
      EpisodeColumn::reward_terminal};
  std::vector<double> values[4];
  RewardMagnitudes out;
  for (const Table* log : logs) {
    const env::EpisodeTableView view(*log);
    if (const auto missing = view.columns().first_missing(kTerms))
      throw ConfigError("episode table: no column '" + std::string(env::name(*missing)) + "'");
    for (std::size_t i = 1; i < view.rows(); ++i) {
      const env::EpisodeRow row = view.row(i);
      ++out.steps;
      for (int t = 0; t < 4; ++t) {
        const double v = row[kTerms[static_cast<std::size_t>(t)]];
        if (std::isfinite(v)) values[t].push_back(std::abs(v));  // NOLINT: t < 4
      }
    }
  }
  if (out.steps == 0) throw ConfigError("reward magnitudes: the episode logs hold no step row");
  out.track = magnitude_of(std::move(values[0]));
  out.avoid = magnitude_of(std::move(values[1]));
  out.comm = magnitude_of(std::move(values[2]));
  out.terminal = magnitude_of(std::move(values[3]));
  return out;
}

}  // namespace auvplan::eval
