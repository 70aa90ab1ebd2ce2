// The policy file decoder (io::decode_rl_file + io::decode_policy: the DDPG actor, the DQN
// network and the Q-learning table), on the input as given and resealed (fuzz_support.hpp)
// so the fields behind the checksum are reached. A policy that decodes must act: an action
// inside its box for a zero observation (or NaN, see below).
#include <Eigen/Core>
#include <cmath>

#include "auvplan/io/policy_file.hpp"
#include "fuzz/fuzz_support.hpp"

namespace {

void decode_and_act(std::string_view bytes) {
  using namespace auvplan;
  fuzz::expect_accept_or_refuse([&] {
    const io::RlFile file = io::decode_rl_file(bytes, "fuzz.auvpol", io::RlFileKind::policy);
    const std::unique_ptr<rl::Policy> policy = io::decode_policy(file, "fuzz.auvpol");
    Eigen::VectorXf obs = Eigen::VectorXf::Zero(policy->observation_size());
    Eigen::VectorXf action(policy->action_size());
    policy->act(obs, action);
    // The action is computed in float (c + h u): allow its rounding at the box's edges.
    // NaN is the one value allowed outside: finite weights large enough to overflow float
    // inside the network give it, and the env ends such an episode as non_finite.
    const rl::ActionMap& box = policy->actions();
    for (int i = 0; i < action.size(); ++i) {
      if (std::isnan(action[i])) continue;
      const double slack = 1e-6 * (std::abs(box.low[i]) + std::abs(box.high[i]));
      if (!(action[i] >= box.low[i] - slack && action[i] <= box.high[i] + slack))
        fuzz::finding("a decoded " + rl::to_string(policy->method()) + " policy acts " +
                      std::to_string(action[i]) + " in [" + std::to_string(box.low[i]) + ", " +
                      std::to_string(box.high[i]) + "] (action " + std::to_string(i) + ")");
    }
  });
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  decode_and_act(bytes);
  decode_and_act(auvplan::fuzz::reseal_rl_file(bytes));
  return 0;
}
