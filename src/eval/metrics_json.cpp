#include "auvplan/eval/metrics_json.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "auvplan/core/error.hpp"

namespace auvplan::eval {

namespace {

// ordered_json keeps keys in insertion order, so files read like the structs.
using Json = nlohmann::ordered_json;

constexpr int kIndent = 2;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// A number, or null when JSON cannot represent it.
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json summary_json(const Summary& s) {
  Json j;
  j["mean"] = number(s.mean);
  j["std"] = number(s.std);
  j["min"] = number(s.min);
  j["max"] = number(s.max);
  j["count"] = s.count;
  return j;
}

Json episode_json(const EpisodeMetrics& m) {
  Json j;
  j["end"] = env::to_string(m.end);
  j["success"] = m.success;
  j["collision"] = m.collision;
  j["steps"] = m.steps;
  j["duration_s"] = number(m.duration_s);
  j["path_length_m"] = number(m.path_length_m);
  j["energy"] = number(m.energy);
  j["energy_commanded"] = number(m.energy_commanded);
  j["final_distance_m"] = number(m.final_distance_m);
  j["min_clearance_m"] = number(m.min_clearance_m);
  j["clearance"] = Json::array();
  for (const ObstacleClearance& c : m.clearance)
    j["clearance"].push_back(Json{{"name", c.name}, {"min_clearance_m", number(c.min_clearance)}});
  j["snr_threshold_db"] = number(m.snr_threshold_db);
  j["snr_fraction_above"] = number(m.snr_fraction_above);
  j["snr_settle_step"] = m.snr_settle_step >= 0 ? Json(m.snr_settle_step) : Json(nullptr);
  j["snr_mean_db"] = number(m.snr_mean_db);
  j["snr_final_db"] = number(m.snr_final_db);
  j["episode_return"] = number(m.episode_return);
  return j;
}

Json aggregate_json(const AggregateMetrics& a) {
  Json j;
  j["episodes"] = a.episodes;
  j["success_rate"] = number(a.success_rate);
  j["collision_rate"] = number(a.collision_rate);
  j["timeout_rate"] = number(a.timeout_rate);
  j["out_of_bounds_rate"] = number(a.out_of_bounds_rate);
  j["non_finite_rate"] = number(a.non_finite_rate);
  j["steps"] = summary_json(a.steps);
  j["duration_s"] = summary_json(a.duration_s);
  j["path_length_m"] = summary_json(a.path_length_m);
  j["energy"] = summary_json(a.energy);
  j["min_clearance_m"] = summary_json(a.min_clearance_m);
  j["final_distance_m"] = summary_json(a.final_distance_m);
  j["snr_fraction_above"] = summary_json(a.snr_fraction_above);
  j["snr_mean_db"] = summary_json(a.snr_mean_db);
  j["episode_return"] = summary_json(a.episode_return);
  j["snr_settle_step"] = summary_json(a.snr_settle_step);
  j["success_steps"] = summary_json(a.success_steps);
  j["success_path_length_m"] = summary_json(a.success_path_length_m);
  j["success_energy"] = summary_json(a.success_energy);
  return j;
}

/// `v` right-aligned in `width` with `precision` decimals; "inf", "-inf" or "-" (NaN) otherwise.
std::string cell(double v, int width, int precision) {
  char buf[512];  // %f of the largest double has 309 integer digits
  if (std::isfinite(v))
    std::snprintf(buf, sizeof buf, "%*.*f", width, precision, v);
  else
    std::snprintf(buf, sizeof buf, "%*s", width, std::isnan(v) ? "-" : (v > 0 ? "inf" : "-inf"));
  return buf;
}

/// `s` left-aligned in `width` (longer strings are cut at 63 characters).
std::string text_cell(const std::string& s, int width) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%-*s", width, s.c_str());
  return buf;
}

/// A rate as a percentage, "-" when undefined.
std::string percent(double rate) {
  if (!std::isfinite(rate)) return "-";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f%%", 100.0 * rate);
  return buf;
}

// Column layout of format_table; the mean/std rows reuse the numeric columns.
constexpr int kIndexW = 5, kEndW = 16, kStepsW = 7, kPathW = 9, kEnergyW = 12, kClearW = 13,
              kFracW = 10, kSettleW = 8, kReturnW = 11;

}  // namespace

std::string to_json(const EpisodeMetrics& m) { return episode_json(m).dump(kIndent); }

std::string to_json(const AggregateMetrics& a) { return aggregate_json(a).dump(kIndent); }

std::string metrics_json(const std::vector<EpisodeMetrics>& episodes, const AggregateMetrics& agg,
                         const MetricsContext& context) {
  Json doc;
  doc["schema_version"] = 1;
  // Context strings in the caller's order.
  doc["context"] = Json::object();
  for (const auto& [key, value] : context) {
    AUVPLAN_CHECK(!doc["context"].contains(key),
                  "metrics_json: context key '" << key << "' given twice");
    doc["context"][key] = value;
  }
  doc["aggregate"] = aggregate_json(agg);
  // Episodes with their position in the batch first.
  doc["episodes"] = Json::array();
  for (std::size_t i = 0; i < episodes.size(); ++i) {
    Json e;
    e["index"] = i;
    e.update(episode_json(episodes[i]));
    doc["episodes"].push_back(std::move(e));
  }
  return doc.dump(kIndent);
}

std::string format_table(const std::vector<EpisodeMetrics>& episodes, const AggregateMetrics& agg,
                         int max_rows) {
  AUVPLAN_CHECK(max_rows >= 0, "format_table: max_rows must be >= 0, got " << max_rows);
  std::ostringstream os;
  // Header.
  char head[256];
  std::snprintf(head, sizeof head, "%*s  %-*s%*s%*s%*s%*s%*s%*s%*s\n", kIndexW, "#", kEndW, "end",
                kStepsW, "steps", kPathW, "path_m", kEnergyW, "energy", kClearW, "min_clear_m",
                kFracW, "snr_above", kSettleW, "settle", kReturnW, "return");
  os << head;
  // One line per episode, up to max_rows.
  const std::size_t shown = std::min(episodes.size(), static_cast<std::size_t>(max_rows));
  for (std::size_t i = 0; i < shown; ++i) {
    const EpisodeMetrics& m = episodes[i];
    os << cell(static_cast<double>(i), kIndexW, 0) << "  "
       << text_cell(env::to_string(m.end), kEndW) << cell(m.steps, kStepsW, 0)
       << cell(m.path_length_m, kPathW, 2) << cell(m.energy, kEnergyW, 1)
       << cell(m.min_clearance_m, kClearW, 2) << cell(m.snr_fraction_above, kFracW, 3)
       << (m.snr_settle_step >= 0 ? cell(m.snr_settle_step, kSettleW, 0) : cell(kNaN, kSettleW, 0))
       << cell(m.episode_return, kReturnW, 3) << '\n';
  }
  if (shown < episodes.size()) os << "... " << episodes.size() - shown << " more episodes\n";
  // Mean and std of each numeric column over the whole batch (finite values only).
  const auto stat_row = [&](const char* label, double Summary::*stat) {
    os << std::string(kIndexW + 2, ' ') << text_cell(label, kEndW)
       << cell(agg.steps.*stat, kStepsW, 1) << cell(agg.path_length_m.*stat, kPathW, 2)
       << cell(agg.energy.*stat, kEnergyW, 1) << cell(agg.min_clearance_m.*stat, kClearW, 2)
       << cell(agg.snr_fraction_above.*stat, kFracW, 3) << std::string(kSettleW, ' ')
       << cell(agg.episode_return.*stat, kReturnW, 3) << '\n';
  };
  stat_row("mean", &Summary::mean);
  stat_row("std", &Summary::std);
  // Outcome rates.
  os << agg.episodes << " episodes: success " << percent(agg.success_rate) << ", collision "
     << percent(agg.collision_rate) << ", timeout " << percent(agg.timeout_rate)
     << ", out_of_bounds " << percent(agg.out_of_bounds_rate) << ", non_finite "
     << percent(agg.non_finite_rate) << '\n';
  return os.str();
}

std::string format_reward_magnitudes(const RewardMagnitudes& m) {
  std::ostringstream os;
  os << "reward terms per step over " << m.steps << " steps (weighted, as in the reward):\n";
  os << "  term         mean|.|      p95|.|      max|.|   nonzero   mean/track\n";
  const std::pair<const char*, const TermMagnitude*> rows[] = {
      {"track", &m.track}, {"avoid", &m.avoid}, {"comm", &m.comm}, {"terminal", &m.terminal}};
  char line[128];
  for (const auto& [name, t] : rows) {
    std::snprintf(line, sizeof line, "  %-9s %10.4g  %10.4g  %10.4g  %8.3f  %11.3g\n", name,
                  t->mean_abs, t->p95_abs, t->max_abs, t->nonzero_fraction,
                  t->mean_abs / m.track.mean_abs);
    os << line;
  }
  return os.str();
}

}  // namespace auvplan::eval
