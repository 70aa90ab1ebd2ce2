// auvplan simulate: roll the vehicle forward from a scenario's start under a CSV
// of commanded wrenches and write one row per step, plus the episode metadata
// (io/episode_meta.hpp) that lets `auvplan replay` re-run it from the CSV alone.

#include <iostream>

#include "auvplan/env/episode_log.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/episode_meta.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/runs/simulation_run.hpp"
#include "command.hpp"

namespace auvplan::cli {

namespace {

struct SimulateArgs {
  std::string scenario, actions, out, config;
  bool through_contact = false;
  std::uint64_t seed = 1;
};

std::vector<Vec4> read_actions(const std::string& path) {
  const io::CsvTable t = io::read_csv(path);
  const std::vector<std::string> need = {"tau_u", "tau_v", "tau_w", "tau_r"};
  if (t.header != need) {
    std::string got;
    for (const auto& h : t.header) got += (got.empty() ? "" : ",") + h;
    throw ConfigError(path + ":1: header is '" + got +
                      "'; expected exactly tau_u,tau_v,tau_w,tau_r");
  }
  if (t.rows.empty())
    throw ConfigError(path + ": no action rows after the header; expected at least one");
  std::vector<Vec4> actions;
  actions.reserve(t.rows.size());
  for (const auto& r : t.rows) actions.emplace_back(r[0], r[1], r[2], r[3]);
  return actions;
}

int run_simulate(const SimulateArgs& a) {
  // Load and check everything before writing anything.
  const io::ScenarioFile scenario = io::load_scenario(a.scenario);
  io::RunConfig config;
  if (!a.config.empty()) config = io::load_config(a.config);
  const std::vector<Vec4> actions = read_actions(a.actions);

  const std::string meta_path = io::episode_meta_path(a.out);
  const runs::SimulationRun run =
      runs::simulate_actions(config, scenario, actions, a.seed, a.through_contact, meta_path);
  const env::RolloutResult& r = run.rollout;
  io::make_parent_directories(a.out);
  io::write_csv(a.out, r.log);
  io::write_episode_meta(meta_path, run.meta);
  const std::string why = r.end == env::EpisodeEnd::running ? "the last action" : to_string(r.end);
  std::cout << "simulate: " << r.steps << " of " << actions.size() << " steps, ended by " << why
            << "; wrote " << r.log.rows.size() << " rows to " << a.out << " and its metadata to "
            << meta_path << '\n';
  return r.end == env::EpisodeEnd::non_finite ? kExitFailure : kExitOk;
}

}  // namespace

Command add_simulate(CLI::App& parent) {
  auto* app = parent.add_subcommand("simulate",
                                    "Roll the vehicle forward under a CSV of commanded wrenches");
  auto a = std::make_shared<SimulateArgs>();
  app->add_option("--scenario", a->scenario, "Scenario YAML file")->required();
  app->add_option("--actions", a->actions,
                  "CSV with header tau_u,tau_v,tau_w,tau_r, one row per step")
      ->required();
  app->add_option("--out", a->out,
                  "Output CSV (one row per step); its metadata goes beside it (.meta.yaml)")
      ->required();
  app->add_option("--config", a->config, "Config YAML for the vehicle (default: Table II values)");
  app->add_option("--seed", a->seed, "Seed of the channel's shadowing and the survey (default 1)");
  app->add_flag("--through-contact", a->through_contact,
                "Keep going after a collision or leaving the bounds (default: stop there)");
  return {app, [a]() { return run_simulate(*a); }};
}

}  // namespace auvplan::cli
