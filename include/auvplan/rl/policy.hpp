#pragma once
// What `evaluate` runs: a trained policy, whatever learned it. An observation goes
// in, an action in the env's box comes out, with no exploration. Each kind of policy
// also writes and reads its own payload of a policy file (io/policy_file.hpp); the
// file's header carries the policy's contract.

#include <Eigen/Core>
#include <memory>
#include <optional>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/nn/mlp_spec.hpp"
#include "auvplan/rl/action_map.hpp"
#include "auvplan/rl/method.hpp"
#include "auvplan/rl/obs_normalizer.hpp"

namespace auvplan::rl {

/// What a policy file records of a policy outside its payload.
struct PolicyContract {
  Method method = Method::ddpg;
  int observation_size = 0;
  ActionMap actions;                   // the env's action box
  std::optional<nn::MlpSpec> network;  // DDPG's actor, DQN's Q-network; none for a table
  ObsNormalizer normalizer;            // frozen statistics; disabled when the policy has none
};

class Policy {
 public:
  virtual ~Policy() = default;
  virtual int observation_size() const noexcept = 0;
  virtual int action_size() const noexcept = 0;
  /// The env's action box and the map from the policy's [-1, 1] units to it.
  virtual const ActionMap& actions() const noexcept = 0;
  /// obs (observation_size()) -> action (action_size(), env units, inside the box).
  /// No heap allocation after the first call.
  virtual void act(const Eigen::Ref<const Eigen::VectorXf>& obs,
                   Eigen::Ref<Eigen::VectorXf> action) noexcept = 0;

  virtual Method method() const noexcept = 0;
  virtual PolicyContract contract() const = 0;
  /// Everything the contract does not hold (network parameters, tables).
  virtual void save_payload(ByteWriter& out) const = 0;
};

/// Rebuilds the policy of `contract.method` from its contract and the payload its
/// save_payload wrote. Throws auvplan::IoError (named by the reader's owner) when the
/// payload is corrupt or does not fit the contract.
std::unique_ptr<Policy> load_policy_payload(const PolicyContract& contract, ByteReader& payload);

}  // namespace auvplan::rl
