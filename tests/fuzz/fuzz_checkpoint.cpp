// The checkpoint decoder (io::decode_rl_file + io::restore_checkpoint: counters, random
// streams, the env snapshot, networks, optimisers, replay memory or Q-table) into the
// trainers of the three format_v3 runs of tests/data (DDPG, DQN, Q-learning), built once;
// the input as given and resealed (fuzz_support.hpp). The header's method picks the trainer.
#include <map>
#include <memory>

#include "auvplan/env/training_env.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/io/policy_file.hpp"
#include "auvplan/runs/training_run.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

using namespace auvplan;

struct Run {
  io::RunConfig config;
  std::unique_ptr<env::TrainingEnv> env;
  std::unique_ptr<rl::Trainer> trainer;
};

Run make_run(const std::string& method) {
  Run r;
  r.config = io::load_config(AUVPLAN_SOURCE_DIR "/tests/data/format_v3/" + method + ".yaml");
  const io::ScenarioFile scenario = io::load_scenario(r.config.scenario_path);
  r.env = std::make_unique<env::TrainingEnv>(r.config.vehicle, r.config.env,
                                             runs::scenario_source(r.config, scenario));
  r.trainer = runs::make_trainer(r.config, *r.env);
  return r;
}

std::map<rl::Method, Run>& runs_by_method() {
  static std::map<rl::Method, Run> runs = [] {
    std::map<rl::Method, Run> m;
    m.emplace(rl::Method::ddpg, make_run("ddpg"));
    m.emplace(rl::Method::dqn, make_run("dqn"));
    m.emplace(rl::Method::qlearning, make_run("qlearning"));
    return m;
  }();
  return runs;
}

void restore(std::string_view bytes) {
  fuzz::expect_accept_or_refuse([&] {
    const io::RlFile file = io::decode_rl_file(bytes, "fuzz.ckpt", io::RlFileKind::checkpoint);
    Run& run = runs_by_method().at(file.header.method);
    io::restore_checkpoint(file, "fuzz.ckpt", *run.trainer,
                           runs::policy_preset_name(run.config.env));
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  restore(bytes);
  restore(fuzz::reseal_rl_file(bytes));
  return 0;
}
