// The policy shipped in data/ does what data/README.md says: on the paper scenario
// it reaches the target without touching an obstacle and ends above SNR_th; the
// general policy meets its target on 200 generated scenarios it was not chosen on.

#include <gtest/gtest.h>

#include "auvplan/io/config.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/runs/training_run.hpp"
#include "support/files.hpp"

namespace auvplan::runs {
namespace {

using test::kSource;

TEST(ShippedPolicy, ReachesThePaperTargetWithoutCollisionAndEndsAboveTheSnrThreshold) {
  LoadedPolicy policy = load_policy(kSource + "/data/paper_policy.auvpol");
  const io::ScenarioFile scenario =
      io::load_scenario(kSource + "/configs/scenarios/paper_sim.yaml");
  const Evaluation ev = evaluate_policy(policy, fixed_source(scenario), 5, 1, 0);
  const double threshold = policy.config.env.reward.snr_threshold_db;
  for (const EvaluatedEpisode& ep : ev.episodes) {
    const eval::EpisodeMetrics& m = ep.metrics;
    EXPECT_TRUE(m.success) << "seed " << ep.seed << " ended by " << env::to_string(m.end);
    EXPECT_FALSE(m.collision) << "seed " << ep.seed;
    EXPECT_GT(m.min_clearance_m, 0.3) << "seed " << ep.seed;
    EXPECT_GE(m.snr_final_db, threshold) << "seed " << ep.seed;
    EXPECT_GE(m.snr_settle_step, 0) << "seed " << ep.seed;
    // The straight line is 13.9 m; a path that wanders is a regression.
    EXPECT_LT(m.path_length_m, 20.0) << "seed " << ep.seed;
    EXPECT_LT(m.steps, 400) << "seed " << ep.seed;
  }
  EXPECT_DOUBLE_EQ(ev.aggregate.success_rate, 1.0);
}

TEST(ShippedPolicy,
     GeneralPolicyReachesNinetyPercentOfUnseenScenariosWithAtMostTwoPercentCollisions) {
  LoadedPolicy policy = load_policy(kSource + "/data/general_policy.auvpol");
  io::RunConfig config = io::load_config(kSource + "/configs/general.yaml");
  ASSERT_TRUE(config.generator.has_value());
  config.generator->params.hull =
      policy.config.vehicle.hull;  // as `auvplan evaluate --generator` does
  // Seed 778: not the seed the snapshot was chosen on (777); data/README.md has both.
  const Evaluation ev = evaluate_policy(policy, generated_source(*config.generator), 200, 778, 0);
  EXPECT_GE(ev.aggregate.success_rate, 0.90);
  EXPECT_LE(ev.aggregate.collision_rate, 0.02);
  EXPECT_EQ(ev.aggregate.non_finite_rate, 0.0);
}

}  // namespace
}  // namespace auvplan::runs
