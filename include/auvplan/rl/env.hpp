#pragma once
// The environment interface the learners train against. It knows nothing about
// AUVs: an observation is a float vector, an action a float vector in a box.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "auvplan/core/byte_codec.hpp"

namespace auvplan::rl {

/// What one environment step reports besides the next observation.
///
/// `terminated` and `truncated` mean different things to a learner, and the
/// difference is what makes the TD target right (Pardo et al., "Time Limits in
/// Reinforcement Learning", 2018; cleanrl's ddpg_continuous_action.py):
/// - terminated: the next state is a true terminal state (goal, collision).
///   Its value is 0, so the target is r and bootstrapping stops. The replay
///   buffer stores done = terminated.
/// - truncated: the episode was cut for a reason outside the MDP (time limit).
///   The next state still has a value, so the target is r + gamma Q'(s', pi'(s')),
///   computed from the real next observation, which step() always writes.
/// Both can be true at once (a terminal state reached on the last allowed step).
struct StepOutcome {
  double reward = 0.0;      // reward for the transition just taken
  bool terminated = false;  // true terminal state: do not bootstrap
  bool truncated = false;   // cut by a time limit: bootstrap from next_obs
  bool non_finite = false;  // the state or reward became NaN/Inf; terminated is
                            // also set. A trainer must not store this transition.

  /// The episode is over for either reason: reset before stepping again.
  bool done() const noexcept { return terminated || truncated; }
};

/// An episodic task with a continuous observation and a box-bounded action.
///
/// Implementations keep every buffer they need from construction on, so that
/// step() does no heap allocation; reset() may allocate but should not.
/// Pass contiguous float storage (a VectorXf, a column of a MatrixXf) for the
/// Ref arguments: an expression such as `v.cast<float>()` would make Eigen
/// evaluate it into a temporary on the heap.
class Env {
 public:
  virtual ~Env() = default;

  /// Length of the observation vector, >= 1.
  virtual int observation_size() const noexcept = 0;
  /// Length of the action vector, >= 1.
  virtual int action_size() const noexcept = 0;
  /// Lower bounds of the action box (action_size()); step() clips to the box.
  virtual Eigen::VectorXd action_low() const = 0;
  /// Upper bounds of the action box (action_size()), each > the lower bound.
  virtual Eigen::VectorXd action_high() const = 0;
  /// One short snake_case name per observation entry, in order, e.g. "theta_dot".
  virtual std::vector<std::string> observation_names() const = 0;

  /// Starts an episode whose initial state is drawn from `seed` alone, so the
  /// same seed gives the same episode whatever came before. Writes the first
  /// observation into `obs` (observation_size()).
  virtual void reset(std::uint64_t seed, Eigen::Ref<Eigen::VectorXf> obs) = 0;

  /// Applies `action` (action_size(); entries outside the box are clipped) for
  /// one step and writes the resulting observation into `next_obs`
  /// (observation_size()), including on the last step of an episode: that is
  /// the observation a truncated transition bootstraps from. Requires a reset()
  /// first. No heap allocation.
  virtual StepOutcome step(const Eigen::Ref<const Eigen::VectorXf>& action,
                           Eigen::Ref<Eigen::VectorXf> next_obs) noexcept = 0;

  /// True when save_state()/load_state() are implemented, so that a training
  /// checkpoint can be taken mid-episode. Otherwise checkpoint at episode ends.
  virtual bool supports_state_io() const noexcept { return false; }
  /// Writes the complete episode state (binary, bit-exact). The default throws
  /// auvplan::IoError: the environment cannot be snapshotted.
  virtual void save_state(ByteWriter& out) const;
  /// Restores what save_state() wrote; throws auvplan::IoError on a corrupt or
  /// foreign stream. The default throws auvplan::IoError.
  virtual void load_state(ByteReader& in);
};

}  // namespace auvplan::rl
