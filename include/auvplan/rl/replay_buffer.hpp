#pragma once
// Experience replay (Mnih et al. 2015; Lillicrap et al. 2016, Algorithm 1):
// the paper's "memory pool" of Step 2, from which N transitions are drawn
// uniformly to form each mini-batch.

#include <Eigen/Core>
#include <cstdint>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/rng.hpp"

namespace auvplan::rl {

/// A mini-batch, one transition per COLUMN, because the networks take a batch
/// as a matrix of column vectors. B is the batch size.
struct Batch {
  Eigen::MatrixXf obs;       // observation_size x B, s
  Eigen::MatrixXf action;    // action_size x B, a (as stored: with exploration noise)
  Eigen::MatrixXf reward;    // 1 x B, r
  Eigen::MatrixXf next_obs;  // observation_size x B, s'
  Eigen::MatrixXf done;      // 1 x B, 1 when s' is terminal (terminated), else 0
  Eigen::Matrix<std::int64_t, 1, Eigen::Dynamic> index;  // 1 x B, storage slot of each column

  /// Batch size B (number of columns).
  Eigen::Index size() const noexcept { return obs.cols(); }
  /// Shapes every member for B transitions; a no-op when they already fit.
  void resize(Eigen::Index observation_size, Eigen::Index action_size, Eigen::Index batch);
};

/// Fixed-capacity ring of transitions (s, a, r, s', done) in float storage.
///
/// All storage is allocated by the constructor; add() and sample() never touch
/// the heap (sample() only when it must reshape a Batch of the wrong size).
/// When full, each add() overwrites the oldest transition. `done` is
/// `StepOutcome::terminated`, never `truncated`: a time limit does not make s'
/// terminal (see env.hpp).
///
/// Storage slots: transition number n (counting from 0 over the buffer's life)
/// lives in slot n mod capacity. Storage is one column-major matrix whose
/// column s holds slot s's whole transition, [obs; action; reward; next_obs;
/// done]: a random draw then touches one contiguous record (two cache lines
/// for a 10-D observation) instead of five scattered ones, which is what bounds
/// sampling from a large buffer.
class ReplayBuffer {
 public:
  /// Allocates (2 observation_size + action_size + 2) x capacity floats.
  /// Throws auvplan::ConfigError when a size is < 1, naming it.
  ReplayBuffer(int observation_size, int action_size, Eigen::Index capacity);

  int observation_size() const noexcept { return obs_dim_; }
  int action_size() const noexcept { return act_dim_; }
  /// Maximum number of transitions held.
  Eigen::Index capacity() const noexcept { return capacity_; }
  /// Number of transitions held, min(total_added(), capacity()).
  Eigen::Index size() const noexcept { return size_; }
  bool full() const noexcept { return size_ == capacity_; }
  /// Slot the next add() writes; when full, the slot of the oldest transition.
  Eigen::Index cursor() const noexcept { return cursor_; }
  /// Transitions added since construction (or since the saved buffer's construction).
  std::int64_t total_added() const noexcept { return total_added_; }

  /// Stores one transition, overwriting the oldest when full. Sizes must match
  /// (checked, aborts otherwise). The reward is stored as float.
  void add(const Eigen::Ref<const Eigen::VectorXf>& obs,
           const Eigen::Ref<const Eigen::VectorXf>& action, double reward,
           const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool done) noexcept;

  /// Draws `batch` slots uniformly with replacement from the size() stored
  /// transitions (Rng::below, in column order) and gathers them into `out`,
  /// reshaping it first if needed. Requires size() >= 1 and batch >= 1.
  /// The draws depend only on rng's state and size(), so a seed fixes them.
  void sample(Eigen::Index batch, Rng& rng, Batch& out) const;

  /// Removes every transition (keeps the storage); total_added() restarts at 0.
  void clear() noexcept;

  /// Views of the stored part of each field, slots 0 .. size()-1 as columns
  /// (observation_size, action_size or 1 rows; outer stride is the record length).
  Eigen::Ref<const Eigen::MatrixXf> observations() const noexcept {
    return data_.block(0, 0, obs_dim_, size_);
  }
  Eigen::Ref<const Eigen::MatrixXf> actions() const noexcept {
    return data_.block(action_row(), 0, act_dim_, size_);
  }
  Eigen::Ref<const Eigen::MatrixXf> rewards() const noexcept {
    return data_.block(reward_row(), 0, 1, size_);
  }
  Eigen::Ref<const Eigen::MatrixXf> next_observations() const noexcept {
    return data_.block(next_obs_row(), 0, obs_dim_, size_);
  }
  Eigen::Ref<const Eigen::MatrixXf> dones() const noexcept {
    return data_.block(done_row(), 0, 1, size_);
  }

  /// Writes sizes, cursor, counters and the size() stored transitions (binary,
  /// bit-exact, little-endian). Throws auvplan::IoError if the stream fails.
  void save(ByteWriter& out) const;
  /// Replaces this buffer's content with what save() wrote. The stream must
  /// come from a buffer with the same observation_size, action_size and
  /// capacity; otherwise, or on a truncated or corrupt stream, throws
  /// auvplan::IoError and leaves this buffer empty.
  void load(ByteReader& in);

 private:
  // Rows of one transition's column in data_: [obs | action | reward | next_obs | done].
  Eigen::Index action_row() const noexcept { return obs_dim_; }
  Eigen::Index reward_row() const noexcept { return obs_dim_ + act_dim_; }
  Eigen::Index next_obs_row() const noexcept { return obs_dim_ + act_dim_ + 1; }
  Eigen::Index done_row() const noexcept { return 2 * obs_dim_ + act_dim_ + 1; }

  int obs_dim_;
  int act_dim_;
  Eigen::Index capacity_;
  Eigen::Index size_ = 0;
  Eigen::Index cursor_ = 0;
  std::int64_t total_added_ = 0;
  Eigen::MatrixXf data_;  // (2 obs_dim + act_dim + 2) x capacity, one transition per column
};

}  // namespace auvplan::rl
