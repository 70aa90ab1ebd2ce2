#include "auvplan/runs/evaluation.hpp"

#include "auvplan/core/rng.hpp"
#include "auvplan/env/episode_log.hpp"
#include "auvplan/io/policy_file.hpp"
#include "auvplan/runs/training_run.hpp"

namespace auvplan::runs {

namespace {
constexpr std::uint64_t kEvaluationStream = 0xE7A1;
constexpr std::uint64_t kValidationStream = 0x7A11D;
}  // namespace

LoadedPolicy load_policy(const std::string& path) {
  // One read and one decode: the config inside decides the environment the policy must fit.
  const io::RlFile file = io::read_rl_file(path, io::RlFileKind::policy);
  if (file.header.config_text.empty())
    throw IoError(
        path + ": holds no config text, so its environment is unknown; retrain with this version");
  LoadedPolicy p{path,
                 {},
                 io::parse_config(file.header.config_text, path + " (embedded config)"),
                 file.header.config_text};
  io::check_compatible(file.header, path, policy_preset_name(p.config.env),
                       env::observation_size(p.config.env), 4);
  p.policy = io::decode_policy(file, path);
  return p;
}

env::ScenarioSource evaluation_source(const LoadedPolicy& policy, const std::string& scenario_path,
                                      const std::string& generator_config_path) {
  if (scenario_path.empty() == generator_config_path.empty())
    throw ConfigError("evaluate: give exactly one of a scenario file and a generator config");
  if (!scenario_path.empty()) return fixed_source(io::load_scenario(scenario_path));
  io::RunConfig config = io::load_config(generator_config_path);
  if (!config.generator)
    throw ConfigError(generator_config_path +
                      ": generator: missing; expected a config with a generator section");
  config.generator->params.hull = policy.config.vehicle.hull;
  return generated_source(*config.generator);
}

std::uint64_t evaluation_seed(std::uint64_t seed, int episode) noexcept {
  const std::uint64_t base = Rng::derived(seed, kEvaluationStream).next_u64();
  return Rng::derived(base, static_cast<std::uint64_t>(episode)).next_u64();
}

std::uint64_t validation_seed(std::uint64_t seed, int episode) noexcept {
  const std::uint64_t base = Rng::derived(seed, kValidationStream).next_u64();
  return Rng::derived(base, static_cast<std::uint64_t>(episode)).next_u64();
}

EvaluatedEpisode evaluate_episode(rl::Policy& policy, env::TrainingEnv& env, std::uint64_t seed) {
  EvaluatedEpisode ep;
  ep.seed = seed;
  Eigen::VectorXf obs(env.observation_size()), next(env.observation_size()),
      action(env.action_size());
  env.reset(seed, obs);
  ep.scenario = env.scenario();
  ep.buoy_names = env.buoy_names();
  env::EpisodeLog log(env.current(), ep.buoy_names,
                      {env::kActorColumns.begin(), env::kActorColumns.end()});
  std::vector<double> actor(4, 0.0);
  log.record(env.current(), actor);
  const rl::ActionMap& map = policy.actions();
  for (;;) {
    policy.act(obs, action);
    for (int i = 0; i < 4; ++i)
      actor[static_cast<std::size_t>(i)] = (action[i] - map.center[i]) * map.inv_half_range[i];
    const rl::StepOutcome out = env.step(action, next);
    log.record(env.current(), actor);
    if (out.done()) break;
    obs.swap(next);
  }
  ep.log = std::move(log.table());
  ep.metrics = eval::compute_metrics(ep.log, env.current().params().reward.snr_threshold_db,
                                     ep.scenario.target.position);
  return ep;
}

Evaluation evaluate_policy(LoadedPolicy& policy, const env::ScenarioSource& source, int episodes,
                           std::uint64_t seed, int keep_logs) {
  if (episodes < 1) throw ConfigError("episodes: must be >= 1, got " + std::to_string(episodes));
  env::TrainingEnv env(policy.config.vehicle, policy.config.env, source);
  Evaluation result;
  std::vector<eval::EpisodeMetrics> metrics;
  for (int i = 0; i < episodes; ++i) {
    result.episodes.push_back(evaluate_episode(*policy.policy, env, evaluation_seed(seed, i)));
    metrics.push_back(result.episodes.back().metrics);
    if (i >= keep_logs) result.episodes.back().log = Table{};
  }
  result.aggregate = eval::aggregate(metrics);
  return result;
}

}  // namespace auvplan::runs
