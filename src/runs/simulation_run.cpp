#include "auvplan/runs/simulation_run.hpp"

#include <algorithm>

#include "auvplan/core/error.hpp"

namespace auvplan::runs {

SimulationRun simulate_actions(const io::RunConfig& config, const io::ScenarioFile& scenario,
                               const std::vector<Vec4>& actions, std::uint64_t seed,
                               bool through_contact, const std::string& meta_name) {
  if (actions.empty())
    throw ConfigError("simulate: no actions; expected at least one commanded wrench");
  SimulationRun run;
  io::EpisodeMeta& meta = run.meta;
  meta.source = "simulate";
  meta.seed = seed;
  meta.max_steps = std::max<int>(config.env.max_steps, static_cast<int>(actions.size()));
  meta.through_contact = through_contact;
  // The config's `scenario:` key is dropped: the scenario argument is the scenario, and the
  // metadata embeds it.
  io::RunConfig embedded = config;
  embedded.scenario.clear();
  meta.config_yaml = io::to_yaml(embedded);
  meta.scenario_yaml = io::to_yaml(scenario);
  const io::RunConfig recorded = io::parse_config(meta.config_yaml, meta_name + ":config");
  const io::ScenarioFile water = io::parse_scenario(meta.scenario_yaml, meta_name + ":scenario");

  env::EnvParams params = recorded.env;
  params.max_steps = meta.max_steps;
  env::AuvEnv environment(recorded.vehicle, water.scenario, water.channel, params);
  run.rollout = env::rollout(environment, seed, actions, water.buoy_names, through_contact);
  return run;
}

}  // namespace auvplan::runs
