#include "auvplan/runs/training_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "auvplan/io/files.hpp"
#include "auvplan/io/policy_file.hpp"
#include "auvplan/rl/ddpg_trainer.hpp"
#include "auvplan/rl/discrete_trainer.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/viz/figures.hpp"
#include "auvplan/viz/image.hpp"

namespace auvplan::runs {

namespace {

constexpr int kSuccessWindow = 50;
constexpr std::size_t kValSuccessColumn = 20, kValReturnColumn = 21;
// Logs written before validation existed end at wall_s; they resume with NaN there.
constexpr std::size_t kColumnsBeforeValidation = 20;

rl::ActionMap action_box(const rl::Env& env) {
  return rl::ActionMap(env.action_low(), env.action_high());
}

double nan_to(double v, double fallback) { return std::isnan(v) ? fallback : v; }

}  // namespace

std::unique_ptr<rl::Trainer> make_trainer(const io::RunConfig& c, rl::Env& env) {
  auto discrete = [&](auto params, auto make_agent) {
    params.seed = c.seed;
    return std::make_unique<rl::DiscreteTrainer>(
        make_agent(params, env.observation_size(), action_box(env)), params.epsilon, c.seed,
        c.train, env, params.shaping, params.gamma);
  };
  switch (c.method) {
    case rl::Method::dqn:
      return discrete(c.dqn, &rl::make_dqn_agent);
    case rl::Method::qlearning:
      return discrete(c.qlearning, &rl::make_qlearning_agent);
    case rl::Method::ddpg:
      break;
  }
  rl::DdpgParams p = c.ddpg;
  p.seed = c.seed;
  return std::make_unique<rl::DdpgTrainer>(p, c.train, env);
}

std::string policy_preset_name(const env::EnvParams& env) {
  // The preset's own suite keeps the bare name, so files written before still match.
  env::EnvParams preset_default;
  preset_default.observation = env.observation;
  const env::SensorSuite& s = env.sensors;
  const bool sonar = env::has_sonar(env);
  std::string name = "auv_" + env::to_string(env.observation);
  if (s.cameras_h == preset_default.sensors.cameras_h &&
      s.cameras_v == preset_default.sensors.cameras_v && sonar == env::has_sonar(preset_default))
    return name;
  name += "[";
  if (s.cameras_h) name += "cameras_h,";
  if (s.cameras_v) name += "cameras_v,";
  if (sonar) name += "sonar,";
  if (name.back() == ',') name.pop_back();
  return name + "]";
}

env::ScenarioSource fixed_source(const io::ScenarioFile& scenario) {
  env::ScenarioSource src;
  src.fixed = scenario.scenario;
  src.channel = scenario.channel;
  src.buoy_names = scenario.buoy_names;
  src.water = scenario.water.value_or(perception::WaterParams{});
  return src;
}

env::ScenarioSource generated_source(const io::GeneratedScenarios& generator) {
  env::ScenarioSource src;
  src.generator = generator.params;
  src.channel = generator.channel;
  return src;
}

env::ScenarioSource scenario_source(const io::RunConfig& config,
                                    const std::optional<io::ScenarioFile>& scenario) {
  if (config.generator) return generated_source(*config.generator);
  if (!scenario)
    throw ConfigError(
        config.path +
        ": scenario: no scenario file and no generator section; expected one of them");
  return fixed_source(*scenario);
}

std::string resolved_config_text(const io::RunConfig& config, bool has_scenario) {
  io::RunConfig copy = config;
  copy.scenario = has_scenario ? "scenario.yaml" : "";
  return io::to_yaml(copy);
}

std::vector<std::string> train_log_header() {
  return {"episode",        "return",          "reward_track", "reward_avoid",
          "reward_comm",    "reward_terminal", "steps",        "end",
          "success",        "min_clearance",   "snr_mean",     "snr_final",
          "final_distance", "critic_loss",     "actor_loss",   "mean_q",
          "noise_sigma",    "env_steps",       "updates",      "wall_s",
          "val_success",    "val_return"};
}

std::string run_policy_path(const std::string& run_dir, PolicyChoice choice) {
  const TrainPaths p = train_paths(run_dir);
  const std::string& path = choice == PolicyChoice::best ? p.best_policy : p.policy;
  if (std::filesystem::is_regular_file(path)) return path;
  if (choice == PolicyChoice::best)
    throw IoError(path +
                  ": no best policy; the run was trained without validation "
                  "(train.eval_every_episodes: 0), use the final one");
  throw IoError(path + ": no final policy; the run has not finished training");
}

std::string policy_path(const std::string& file_or_run_dir, std::optional<PolicyChoice> choice) {
  if (!std::filesystem::is_directory(file_or_run_dir)) {
    if (choice)
      throw ConfigError("--which: applies to a run folder, but --policy " + file_or_run_dir +
                        " is a file; give the run folder or drop --which");
    return file_or_run_dir;
  }
  return run_policy_path(file_or_run_dir, choice.value_or(PolicyChoice::final));
}

bool ValidationScore::better_than(const ValidationScore& other) const noexcept {
  if (success != other.success) return success > other.success;
  return mean_return > other.mean_return;
}

std::uint64_t run_config_hash(const io::RunConfig& config,
                              const std::optional<io::ScenarioFile>& scenario) {
  const bool has_scenario = !config.generator.has_value();
  io::RunConfig unbudgeted = config;
  unbudgeted.train.max_episodes = 1;
  unbudgeted.train.max_env_steps = 0;
  const std::string scenario_text =
      has_scenario && scenario ? io::to_yaml(*scenario) : std::string();
  return fnv1a64(resolved_config_text(unbudgeted, has_scenario) + "\n---\n" + scenario_text);
}

std::optional<std::uint64_t> folder_config_hash(const std::string& run_dir) {
  const TrainPaths p = train_paths(run_dir);
  if (!std::filesystem::exists(p.config)) return std::nullopt;
  const io::RunConfig c = io::load_config(p.config);
  std::optional<io::ScenarioFile> scenario;
  if (std::filesystem::exists(p.scenario)) scenario = io::load_scenario(p.scenario);
  return run_config_hash(c, scenario);
}

TrainPaths train_paths(const std::string& out_dir) {
  const std::filesystem::path d(out_dir);
  return {out_dir,
          (d / "config.yaml").string(),
          (d / "scenario.yaml").string(),
          (d / "train_log.csv").string(),
          (d / "checkpoint.ckpt").string(),
          (d / "policy.auvpol").string(),
          (d / "policy_best.auvpol").string(),
          (d / "learning_curve.png").string()};
}

TrainingRun::TrainingRun(io::RunConfig config, std::optional<io::ScenarioFile> scenario,
                         std::string out_dir)
    : config_(std::move(config)), scenario_(std::move(scenario)), paths_(train_paths(out_dir)) {
  config_.ddpg.seed = config_.dqn.seed = config_.qlearning.seed = config_.seed;
  const bool has_scenario = !config_.generator.has_value();
  config_text_ = resolved_config_text(config_, has_scenario);
  if (has_scenario && scenario_) scenario_text_ = io::to_yaml(*scenario_);
  // The budget is left out of the hash: a run continues exactly under a larger
  // budget (nothing before the last episode depends on it), so --resume may extend it.
  config_hash_ = run_config_hash(config_, scenario_);
  env_ = std::make_unique<env::TrainingEnv>(config_.vehicle, config_.env,
                                            scenario_source(config_, scenario_));
  trainer_ = make_trainer(config_, *env_);
  trainer_->set_episode_callback([this](const rl::EpisodeStats& s) { on_episode(s); });
  trainer_->set_checkpoint_callback([this](const rl::Trainer&) {
    write_checkpoint();
    write_snapshot();
  });
  log_.header = train_log_header();
}

TrainingRun::~TrainingRun() = default;

void TrainingRun::on_episode(const rl::EpisodeStats& s) {
  const env::EpisodeSummary& e = env_->summary();
  const bool success = e.end == env::EpisodeEnd::reached_target;
  log_.rows.push_back({static_cast<double>(s.episode),
                       s.episode_return,
                       e.reward_sum.track,
                       e.reward_sum.avoid,
                       e.reward_sum.comm,
                       e.reward_sum.terminal,
                       static_cast<double>(s.length),
                       static_cast<double>(static_cast<int>(e.end)),
                       success ? 1.0 : 0.0,
                       e.min_clearance,
                       e.snr_mean_db(),
                       e.snr_final_db,
                       e.final_distance,
                       s.mean_critic_loss,
                       s.mean_actor_loss,
                       s.mean_q,
                       s.noise_sigma,
                       static_cast<double>(s.env_steps),
                       static_cast<double>(s.updates),
                       s.wall_seconds,
                       std::numeric_limits<double>::quiet_NaN(),
                       std::numeric_limits<double>::quiet_NaN()});
  const std::int64_t every = config_.train.eval_every_episodes;
  if (every > 0 && (s.episode + 1) % every == 0) validate_policy(log_.rows.back());
  if (log_every_ > 0 && (s.episode + 1) % log_every_ == 0) write_log();
  if (!on_progress_) return;
  TrainProgress p;
  p.stats = s;
  p.episode = e;
  p.max_episodes = config_.train.max_episodes;
  p.success_window = kSuccessWindow;
  const std::size_t n = std::min<std::size_t>(log_.rows.size(), kSuccessWindow);
  double wins = 0;
  for (std::size_t i = log_.rows.size() - n; i < log_.rows.size(); ++i) wins += log_.rows[i][8];
  p.success_rate = n > 0 ? wins / static_cast<double>(n) : 0.0;
  const double wall = s.wall_seconds - start_wall_;
  if (wall > 0) {
    p.env_steps_per_s = static_cast<double>(s.env_steps - start_env_steps_) / wall;
    p.updates_per_s = static_cast<double>(s.updates - start_updates_) / wall;
    const double done = static_cast<double>(s.episode + 1 - start_episodes_);
    p.eta_s = done > 0 ? wall / done * static_cast<double>(p.max_episodes - s.episode - 1) : 0.0;
  }
  on_progress_(p);
}

void TrainingRun::validate_policy(std::vector<double>& row) {
  if (!validation_env_)
    validation_env_ = std::make_unique<env::TrainingEnv>(config_.vehicle, config_.env,
                                                         scenario_source(config_, scenario_));
  const std::unique_ptr<rl::Policy> policy = trainer_->learner().make_policy();
  const int n = config_.train.eval_episodes;
  ValidationScore score;
  for (int i = 0; i < n; ++i) {
    const eval::EpisodeMetrics m =
        evaluate_episode(*policy, *validation_env_, validation_seed(config_.seed, i)).metrics;
    if (m.success && !m.collision) score.success += 1.0;
    score.mean_return += m.episode_return;
  }
  score.success /= n;
  score.mean_return /= n;
  row[kValSuccessColumn] = score.success;
  row[kValReturnColumn] = score.mean_return;
  if (best_ && !score.better_than(*best_)) return;
  best_ = score;
  write_policy(paths_.best_policy);
}

void TrainingRun::write_log() const { io::write_csv(paths_.log, log_); }

void TrainingRun::write_checkpoint() {
  // The log first: a checkpoint never refers to episodes its log lacks.
  write_log();
  io::save_checkpoint_file(paths_.checkpoint, *trainer_, policy_preset_name(config_.env),
                           config_hash_, config_text_);
}

void TrainingRun::write_policy(const std::string& path) const {
  io::save_policy_file(path, *trainer_->learner().make_policy(), policy_preset_name(config_.env),
                       config_hash_, config_text_);
}

void TrainingRun::write_snapshot() const {
  // DDPG's learning curve is not monotone: keep the policy of every checkpoint so the
  // best one can be chosen by evaluating them (scripts/evaluate_snapshots.sh).
  char name[64];
  std::snprintf(name, sizeof name, "policy_e%06lld.auvpol",
                static_cast<long long>(trainer_->episodes()));
  const std::string dir = (std::filesystem::path(paths_.dir) / "policies").string();
  io::make_directories(dir);
  write_policy((std::filesystem::path(dir) / name).string());
}

void TrainingRun::write_curve() const {
  viz::Series returns;
  returns.name = "return";
  for (const auto& r : log_.rows) {
    returns.x.push_back(r[0]);
    returns.y.push_back(r[1]);
  }
  if (returns.x.empty()) return;
  viz::LearningCurveOptions opt;
  opt.title = "Learning curve (" + std::to_string(log_.rows.size()) + " episodes)";
  opt.moving_average = kSuccessWindow;
  viz::write_png(paths_.curve, viz::render_learning_curve({returns}, opt).image);
}

void TrainingRun::restore_log() {
  Table old = io::read_csv(paths_.log, /*allow_infinite=*/true, /*allow_nan=*/true);
  const std::vector<std::string> before_validation(log_.header.begin(),
                                                   log_.header.begin() + kColumnsBeforeValidation);
  if (old.header == before_validation) {
    for (auto& r : old.rows) r.resize(log_.header.size(), std::numeric_limits<double>::quiet_NaN());
    old.header = log_.header;
  }
  if (old.header != log_.header)
    throw IoError(paths_.log + ": its columns are not those of a train log; cannot resume");
  const auto episodes = static_cast<std::size_t>(trainer_->episodes());
  if (old.rows.size() < episodes)
    throw IoError(paths_.log + ": has " + std::to_string(old.rows.size()) +
                  " episodes, the checkpoint " + std::to_string(episodes) + "; cannot resume");
  log_.rows.assign(old.rows.begin(), old.rows.begin() + static_cast<std::ptrdiff_t>(episodes));
  // The best score so far is in the log; policy_best.auvpol on disk may be newer than the
  // checkpoint, and the replayed episodes write it again, identically.
  best_.reset();
  for (const auto& r : log_.rows) {
    if (std::isnan(r[kValSuccessColumn])) continue;
    const ValidationScore s{r[kValSuccessColumn], r[kValReturnColumn]};
    if (!best_ || s.better_than(*best_)) best_ = s;
  }
}

void TrainingRun::check_checkpoint_config(const io::RlFileHeader& header) const {
  if (header.config_hash == config_hash_) return;
  // A checkpoint of an earlier version hashed its config as that version wrote it: its own
  // config text, read by this version, decides (as for the folder's config).
  const std::uint64_t own = run_config_hash(
      io::parse_config(header.config_text, paths_.checkpoint + " (its config)"), scenario_);
  if (own != config_hash_)
    throw IoError(paths_.checkpoint + ": a checkpoint of another config (hash " +
                  std::to_string(own) + ", this folder's " + std::to_string(config_hash_) +
                  "); was it copied from another run folder? Resume a checkpoint in its own "
                  "folder");
}

TrainOutcome TrainingRun::run(bool resume, const std::atomic<bool>* stop) {
  namespace fs = std::filesystem;
  // Held to the end of training: a second train or experiment on this folder is refused.
  const io::FolderLock lock(paths_.dir);
  io::remove_stale_temporaries(paths_.dir);
  if (resume) {
    if (!fs::exists(paths_.checkpoint))
      throw IoError(paths_.checkpoint +
                    ": no checkpoint to resume from; train without --resume first");
    // The folder's own config, read by this version, decides: a checkpoint written by a
    // version that lacked some keys (their defaults unchanged) still resumes.
    if (folder_config_hash(paths_.dir) != config_hash_)
      throw IoError(paths_.config + ": written with another config (hash " +
                    std::to_string(folder_config_hash(paths_.dir).value_or(0)) + ", this one " +
                    std::to_string(config_hash_) + "); resume with the checkpoint's own config");
    const io::RlFile checkpoint = io::read_rl_file(paths_.checkpoint, io::RlFileKind::checkpoint);
    check_checkpoint_config(checkpoint.header);
    io::restore_checkpoint(checkpoint, paths_.checkpoint, *trainer_,
                           policy_preset_name(config_.env));
    restore_log();
    io::write_file_atomic(paths_.config, config_text_);  // the budget may have grown
  } else {
    if (fs::exists(paths_.checkpoint) || fs::exists(paths_.policy))
      throw ConfigError(
          paths_.dir +
          ": holds a training run already; resume it with --resume or choose another --out");
    io::make_directories(paths_.dir);
    io::write_file_atomic(paths_.config, config_text_);
    if (!scenario_text_.empty()) io::write_file_atomic(paths_.scenario, scenario_text_);
  }
  start_env_steps_ = trainer_->env_steps();
  start_updates_ = trainer_->updates();
  start_episodes_ = trainer_->episodes();
  start_wall_ = log_.rows.empty() ? 0.0 : nan_to(log_.rows.back()[19], 0.0);

  TrainOutcome out;
  out.paths = paths_;
  out.result = trainer_->run(stop);
  write_log();
  switch (out.result.status) {
    case rl::TrainStatus::non_finite:
      break;  // keep the last good checkpoint untouched
    case rl::TrainStatus::stopped:
      write_checkpoint();
      out.checkpoint_written = true;
      break;
    case rl::TrainStatus::budget_reached:
      write_checkpoint();
      out.checkpoint_written = true;
      write_policy(paths_.policy);
      out.policy_written = true;
      break;
  }
  write_curve();
  out.best = best_;
  return out;
}

}  // namespace auvplan::runs
