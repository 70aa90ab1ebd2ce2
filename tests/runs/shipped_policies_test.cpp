// The policies in data/ are what their config files train today: each file's embedded
// config, read by this version, resolves to exactly what its config file resolves to.
// A key added with a default that changes nothing keeps them equal; a changed preset
// does not, and then the shipped policy must be retrained (data/README.md).

#include <gtest/gtest.h>

#include <string>

#include "auvplan/io/config.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/runs/training_run.hpp"
#include "support/files.hpp"

namespace auvplan::runs {
namespace {

using test::kSource;

class ShippedPolicyConfig : public ::testing::TestWithParam<std::pair<std::string, std::string>> {};

TEST_P(ShippedPolicyConfig, EmbedsTheConfigItsConfigFileResolvesTo) {
  const auto& [policy_file, config_file] = GetParam();
  const LoadedPolicy policy = load_policy(kSource + "/" + policy_file);
  const io::RunConfig config = io::load_config(kSource + "/" + config_file);
  const bool has_scenario = !config.generator.has_value();
  EXPECT_EQ(resolved_config_text(policy.config, has_scenario),
            resolved_config_text(config, has_scenario))
      << policy_file << " was trained with another config than " << config_file
      << " resolves to; retrain it (data/README.md)";
}

INSTANTIATE_TEST_SUITE_P(
    Data, ShippedPolicyConfig,
    ::testing::Values(std::make_pair("data/paper_policy.auvpol", "configs/paper.yaml"),
                      std::make_pair("data/general_policy.auvpol", "configs/general.yaml")),
    [](const auto& p) {
      const std::string& f = p.param.first;
      return f.substr(f.find('/') + 1, f.find('_') - f.find('/') - 1);
    });

}  // namespace
}  // namespace auvplan::runs
