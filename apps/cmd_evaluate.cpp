// auvplan evaluate: run a saved policy without exploration noise and measure it.

#include <filesystem>
#include <iostream>
#include <optional>

#include "auvplan/eval/metrics_json.hpp"
#include "auvplan/io/files.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/runs/evaluation_files.hpp"
#include "auvplan/runs/training_run.hpp"
#include "command.hpp"
#include "parallax_model_flag.hpp"

namespace auvplan::cli {

namespace {

struct EvaluateArgs {
  std::string policy, scenario, generator, out = "out/evaluate";
  std::optional<std::string> which, cameras, parallax_model;
  std::optional<int> camera_threads;
  int episodes = 1;
  int keep = 10;
  std::uint64_t seed = 1;
};

int run_evaluate(const EvaluateArgs& a) {
  if (a.scenario.empty() == a.generator.empty())
    throw ConfigError("evaluate: give exactly one of --scenario FILE and --generator CONFIG");
  std::optional<runs::PolicyChoice> which;
  if (a.which) runs::parse_policy_choice(*a.which, which.emplace());
  runs::LoadedPolicy policy = runs::load_policy(runs::policy_path(a.policy, which));
  if (a.cameras && !env::parse_camera_source(*a.cameras, policy.config.env.camera_source))
    throw ConfigError("evaluate: --cameras " + *a.cameras + "; expected geometric or rendered");
  apply_parallax_model_flag(a.parallax_model, policy.config.env.parallax_model);
  if (a.camera_threads) policy.config.env.camera_threads = *a.camera_threads;
  const env::ScenarioSource source = runs::evaluation_source(policy, a.scenario, a.generator);
  io::check_writable_directory(a.out);  // before the work, not after it
  const runs::Evaluation ev = runs::evaluate_policy(policy, source, a.episodes, a.seed, a.keep);

  const std::string episodes_dir = (std::filesystem::path(a.out) / "episodes").string();
  runs::write_evaluation_episodes(episodes_dir, ev, policy, source);
  std::vector<eval::EpisodeMetrics> metrics;
  for (const runs::EvaluatedEpisode& ep : ev.episodes) metrics.push_back(ep.metrics);
  const std::vector<std::pair<std::string, std::string>> context = {
      {"policy", a.policy},
      {a.scenario.empty() ? "generator" : "scenario",
       a.scenario.empty() ? a.generator : a.scenario},
      {"seed", std::to_string(a.seed)},
      {"cameras", env::to_string(policy.config.env.camera_source)},
      {"parallax_model", perception::to_string(policy.config.env.parallax_model)},
      {"episodes", std::to_string(a.episodes)},
      {"snr_threshold_db", std::to_string(policy.config.env.reward.snr_threshold_db)},
      {"episode_logs",
       "episodes/episode_NNN.csv for the first " + std::to_string(std::min(a.keep, a.episodes))}};
  const std::string json_path = (std::filesystem::path(a.out) / "metrics.json").string();
  io::write_file_atomic(json_path, eval::metrics_json(metrics, ev.aggregate, context));
  std::cout << eval::format_table(metrics, ev.aggregate);
  std::vector<const Table*> logs;
  for (const runs::EvaluatedEpisode& ep : ev.episodes)
    if (!ep.log.rows.empty()) logs.push_back(&ep.log);
  if (!logs.empty()) std::cout << eval::format_reward_magnitudes(eval::reward_magnitudes(logs));
  std::cout << "evaluate: wrote " << json_path << " and " << std::min(a.keep, a.episodes)
            << " episode logs in " << episodes_dir << '\n';
  return kExitOk;
}

}  // namespace

Command add_evaluate(CLI::App& parent) {
  auto* app = parent.add_subcommand("evaluate",
                                    "Run a saved policy without exploration noise and measure it");
  auto a = std::make_shared<EvaluateArgs>();
  app->add_option("--policy", a->policy,
                  "Policy file written by `auvplan train`, or its run folder (see --which)")
      ->required();
  app->add_option("--which", a->which,
                  "With a run folder: its final policy (default) or the best on validation")
      ->check(CLI::IsMember({"best", "final"}));
  app->add_option("--cameras", a->cameras,
                  "Where the parallax comes from: the policy's own setting (default), "
                  "geometric, or rendered (pictures, detector and matcher each step)")
      ->check(CLI::IsMember({"geometric", "rendered"}));
  add_parallax_model_flag(*app, a->parallax_model);
  app->add_option("--camera-threads", a->camera_threads,
                  "Rendered cameras: measure the two stereo pairs on 1 or 2 threads (default: "
                  "the policy's cameras.threads); the results are the same")
      ->check(CLI::Range(1, 2));
  app->add_option("--scenario", a->scenario, "Scenario YAML to evaluate on");
  app->add_option("--generator", a->generator,
                  "Config YAML whose `generator` section draws a new scenario per episode (instead "
                  "of --scenario)");
  app->add_option("--episodes", a->episodes, "Episodes to run (default 1)")->check(count_in(1));
  app->add_option("--seed", a->seed,
                  "Master seed of the episodes' channels and scenarios (default 1)");
  app->add_option("--out", a->out,
                  "Output folder for metrics.json and episode logs (default out/evaluate)");
  app->add_option("--keep-episodes", a->keep,
                  "Write the step logs of this many episodes (default 10)")
      ->check(count_in(0));
  return {app, [a]() { return run_evaluate(*a); }};
}

}  // namespace auvplan::cli
