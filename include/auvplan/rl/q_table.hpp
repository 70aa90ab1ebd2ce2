#pragma once
// The state-action table of tabular Q-learning: a regular grid over the observation
// (StateGrid) and a sparse table holding a row of action values for each visited cell.

#include <Eigen/Core>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "auvplan/core/byte_codec.hpp"

namespace auvplan::rl {

/// Entry i of an observation falls into one of bins[i] equal cells over [low[i], high[i]];
/// values outside go to the end cells, NaN to cell 0. A state's cell is the mixed-radix
/// number of its per-entry cells (entry 0 least significant).
class StateGrid {
 public:
  StateGrid() = default;
  /// Aborts unless the three lists have one size, bins >= 1 and low < high (validate
  /// QLearningParams first for a message).
  StateGrid(std::vector<int> bins, std::vector<double> low, std::vector<double> high);

  int dimensions() const noexcept { return static_cast<int>(bins_.size()); }
  const std::vector<int>& bins() const noexcept { return bins_; }
  const std::vector<double>& low() const noexcept { return low_; }
  const std::vector<double>& high() const noexcept { return high_; }
  /// The cell of `obs` (dimensions() entries).
  std::uint64_t cell(const Eigen::Ref<const Eigen::VectorXf>& obs) const noexcept;

 private:
  std::vector<int> bins_;
  std::vector<double> low_, high_;
};

/// Rows of `actions` float values, one per visited cell, in the order cells were first
/// seen (so the saved table does not depend on hash-map iteration order).
class QTable {
 public:
  QTable() = default;
  /// Aborts unless actions >= 1 and max_states >= 1.
  QTable(int actions, float initial_q, std::int64_t max_states);

  int actions() const noexcept { return actions_; }
  float initial_q() const noexcept { return initial_q_; }
  std::int64_t states() const noexcept { return static_cast<std::int64_t>(keys_.size()); }
  std::int64_t max_states() const noexcept { return max_states_; }
  /// The row of `cell`, or -1 when it was never added.
  std::int64_t find(std::uint64_t cell) const noexcept;
  /// The row of `cell`, added with every value initial_q when new; -1 when the table is
  /// full (the caller then learns nothing for that cell). Allocates when a new cell
  /// outgrows the storage (amortised; the table grows as exploration reaches new cells).
  std::int64_t find_or_add(std::uint64_t cell);
  Eigen::Map<Eigen::VectorXf> row(std::int64_t r) noexcept {
    return {values_.data() + r * actions_, actions_};
  }
  Eigen::Map<const Eigen::VectorXf> row(std::int64_t r) const noexcept {
    return {values_.data() + r * actions_, actions_};
  }
  /// max_a Q(cell, a); initial_q for an unseen cell.
  float max_value(std::uint64_t cell) const noexcept;

  /// Binary, bit-exact. load() throws auvplan::IoError (named by the reader) on a corrupt stream
  /// or another action count.
  void save(ByteWriter& out) const;
  void load(ByteReader& in);

 private:
  int actions_ = 0;
  float initial_q_ = 0.0f;
  std::int64_t max_states_ = 0;
  std::vector<std::uint64_t> keys_;
  std::vector<float> values_;
  std::unordered_map<std::uint64_t, std::int64_t> index_;
};

/// Index of the largest entry; the lowest index among ties.
int argmax(const Eigen::Ref<const Eigen::VectorXf>& values) noexcept;

}  // namespace auvplan::rl
