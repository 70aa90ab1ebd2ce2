#include "auvplan/experiment/run_result.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>

#include "auvplan/core/error.hpp"
#include "auvplan/io/files.hpp"

namespace auvplan::experiment {

namespace {

using Json = nlohmann::ordered_json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr const char* kFormat = "auvplan-experiment-run/1";

Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

void add_summary(NamedValues& out, const std::string& name, const eval::Summary& s) {
  out.emplace_back(name + "_mean", s.mean);
  out.emplace_back(name + "_std", s.std);
}

Json values_json(const NamedValues& values) {
  Json j = Json::object();
  for (const auto& [k, v] : values) j[k] = number(v);
  return j;
}

NamedValues values_from(const Json& j) {
  NamedValues out;
  for (const auto& [k, v] : j.items()) out.emplace_back(k, v.is_null() ? kNaN : v.get<double>());
  return out;
}

double find(const NamedValues& values, const std::string& key) {
  for (const auto& [k, v] : values)
    if (k == key) return v;
  return kNaN;
}

}  // namespace

NamedValues aggregate_values(const eval::AggregateMetrics& a) {
  NamedValues out = {
      {"episodes", static_cast<double>(a.episodes)}, {"success_rate", a.success_rate},
      {"collision_rate", a.collision_rate},          {"timeout_rate", a.timeout_rate},
      {"out_of_bounds_rate", a.out_of_bounds_rate},  {"non_finite_rate", a.non_finite_rate}};
  add_summary(out, "steps", a.steps);
  add_summary(out, "duration_s", a.duration_s);
  add_summary(out, "path_length_m", a.path_length_m);
  add_summary(out, "energy", a.energy);
  add_summary(out, "min_clearance_m", a.min_clearance_m);
  out.emplace_back("min_clearance_m_min", a.min_clearance_m.min);
  add_summary(out, "final_distance_m", a.final_distance_m);
  add_summary(out, "snr_fraction_above", a.snr_fraction_above);
  add_summary(out, "snr_mean_db", a.snr_mean_db);
  add_summary(out, "episode_return", a.episode_return);
  add_summary(out, "snr_settle_step", a.snr_settle_step);
  add_summary(out, "success_steps", a.success_steps);
  add_summary(out, "success_path_length_m", a.success_path_length_m);
  add_summary(out, "success_energy", a.success_energy);
  out.emplace_back("successes", static_cast<double>(a.success_steps.count));
  add_summary(out, "success_min_clearance_m", a.success_min_clearance_m);
  out.emplace_back("success_min_clearance_m_min", a.success_min_clearance_m.min);
  add_summary(out, "clean_min_clearance_m", a.clean_min_clearance_m);
  out.emplace_back("clean_min_clearance_m_min", a.clean_min_clearance_m.min);
  return out;
}

double compute_us_per_step(const RunResult& r) noexcept {
  return r.env_steps > 0 ? 1e6 * r.train_wall_s / static_cast<double>(r.env_steps) : kNaN;
}

double metric_value(const RunResult& r, const std::string& key) {
  if (key == "train_wall_s") return r.train_wall_s;
  if (key == "compute_us_per_step") return compute_us_per_step(r);
  if (key == "env_steps") return static_cast<double>(r.env_steps);
  if (key.rfind("gen_", 0) == 0) return find(r.generalisation, key.substr(4));
  return find(r.metrics, key);
}

const std::vector<MetricInfo>& summary_metrics() {
  static const std::vector<MetricInfo> kMetrics = {
      {"success_rate", "success", true},
      {"collision_rate", "collision", true},
      {"out_of_bounds_rate", "out of bounds", true},
      {"steps_mean", "steps", true},
      {"path_length_m_mean", "path [m]", true},
      {"energy_mean", "energy E_total", true},
      {"clean_min_clearance_m_min", "min clearance, no contact [m]", true},
      {"snr_fraction_above_mean", "SNR >= th", true},
      {"episode_return_mean", "return", true},
      {"compute_us_per_step", "train us/step", true},
      {"train_wall_s", "train wall [s]", true},
      {"success_steps_mean", "steps (successes)", false},
      {"success_path_length_m_mean", "path [m] (successes)", false},
      {"success_energy_mean", "energy (successes)", false},
      {"successes", "successful episodes", false},
      {"success_min_clearance_m_min", "closest pass (successes) [m]", false},
      {"snr_mean_db_mean", "mean SNR_max [dB]", false},
      {"snr_settle_step_mean", "SNR stays >= th from step", false},
      {"gen_success_rate", "held-out success", false},
      {"gen_collision_rate", "held-out collision", false},
  };
  return kMetrics;
}

bool is_metric_key(const std::string& key) {
  if (key == "train_wall_s" || key == "compute_us_per_step" || key == "env_steps") return true;
  const std::string k = key.rfind("gen_", 0) == 0 ? key.substr(4) : key;
  const NamedValues names = aggregate_values(eval::AggregateMetrics{});
  for (const auto& [name, v] : names)
    if (name == k) return true;
  return false;
}

std::string to_json(const RunResult& r) {
  char hash[17];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(r.config_hash));
  Json j;
  j["format"] = kFormat;
  j["method"] = r.method;
  j["scenario"] = r.scenario;
  j["seed"] = r.seed;
  j["config_hash"] = hash;
  j["evaluation_key"] = r.evaluation_key;
  j["train"] = {{"budget", r.train_budget},
                {"episodes", r.train_episodes},
                {"env_steps", r.env_steps},
                {"updates", r.updates},
                {"wall_s", number(r.train_wall_s)}};
  j["metrics"] = values_json(r.metrics);
  j["generalisation"] = values_json(r.generalisation);
  return j.dump(2) + "\n";
}

RunResult parse_run_result(const std::string& json, const std::string& name) {
  try {
    const Json j = Json::parse(json);
    if (j.at("format").get<std::string>() != kFormat)
      throw IoError(name + ": format is not " + std::string(kFormat));
    RunResult r;
    r.method = j.at("method").get<std::string>();
    r.scenario = j.at("scenario").get<std::string>();
    r.seed = j.at("seed").get<std::uint64_t>();
    r.config_hash = std::stoull(j.at("config_hash").get<std::string>(), nullptr, 16);
    r.evaluation_key = j.at("evaluation_key").get<std::string>();
    const Json& t = j.at("train");
    r.train_budget = t.at("budget").get<std::int64_t>();
    r.train_episodes = t.at("episodes").get<std::int64_t>();
    r.env_steps = t.at("env_steps").get<std::int64_t>();
    r.updates = t.at("updates").get<std::int64_t>();
    r.train_wall_s = t.at("wall_s").is_null() ? kNaN : t.at("wall_s").get<double>();
    r.metrics = values_from(j.at("metrics"));
    r.generalisation = values_from(j.at("generalisation"));
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw IoError(name + ": not an experiment run result (" + e.what() +
                  "); delete it to redo the run");
  } catch (const std::logic_error& e) {
    throw IoError(name + ": bad config_hash (" + e.what() + "); delete it to redo the run");
  }
}

std::optional<RunResult> read_run_result(const std::string& path) {
  if (!std::filesystem::exists(path)) return std::nullopt;
  return parse_run_result(io::read_file_bytes(path, io::kMaxTextFileBytes), path);
}

}  // namespace auvplan::experiment
