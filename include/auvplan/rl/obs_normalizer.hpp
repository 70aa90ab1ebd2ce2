#pragma once
// Running observation normalisation: the networks see standardised inputs whatever
// the units of the environment's observation entries.

#include <Eigen/Core>
#include <cstdint>

#include "auvplan/core/byte_codec.hpp"

namespace auvplan::rl {

/// Per-entry running mean and variance of the observations seen so far (Welford's
/// algorithm, in double), and the map
///   n_i = clip((s_i - mean_i) / sqrt(var_i + eps), -clip, clip)
/// applied to the networks' inputs. var is the population variance M2 / count; while
/// fewer than two samples are in, the map uses mean 0 and var 1 (it only clips).
///
/// A disabled normaliser (enabled() false) is the identity map, n = s. A frozen one
/// keeps its statistics: update() does nothing (a saved policy, evaluation).
/// update() and normalize() never allocate.
class ObsNormalizer {
 public:
  /// An identity normaliser of size 0; assign a real one before use.
  ObsNormalizer() = default;
  /// `size` >= 1 entries; clip > 0 and eps > 0 (aborts otherwise). Starts with count 0.
  ObsNormalizer(int size, bool enabled, double clip, double eps);

  int size() const noexcept { return static_cast<int>(mean_.size()); }
  bool enabled() const noexcept { return enabled_; }
  bool frozen() const noexcept { return frozen_; }
  double clip() const noexcept { return clip_; }
  double eps() const noexcept { return eps_; }
  /// Number of observations folded in (as a double: the Welford weight).
  double count() const noexcept { return count_; }
  /// Running mean (size()).
  const Eigen::VectorXd& mean() const noexcept { return mean_; }
  /// The variance the map uses (size()): M2 / count, or 1 while count < 2.
  Eigen::VectorXd variance() const;

  /// Stops (true) or resumes (false) the statistics updates.
  void set_frozen(bool frozen) noexcept { frozen_ = frozen; }

  /// Folds one observation (size()) into the statistics unless disabled or frozen.
  /// Non-finite observations are ignored (they would poison the mean for good).
  void update(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept;

  /// Writes the normalised copy of each column of `in` (size() x B) into `out` (same
  /// shape; may be a block with an outer stride, e.g. the top rows of a critic input).
  /// `in` and `out` must not overlap unless identical.
  void normalize(const Eigen::Ref<const Eigen::MatrixXf>& in,
                 Eigen::Ref<Eigen::MatrixXf> out) const noexcept;
  void normalize(const Eigen::Ref<const Eigen::MatrixXd>& in,
                 Eigen::Ref<Eigen::MatrixXd> out) const noexcept;

  /// Replaces the statistics by a frozen snapshot (a policy file's): mean and var
  /// (size() each, var >= 0) as the map's, count as given.
  void set_statistics(const Eigen::Ref<const Eigen::VectorXd>& mean,
                      const Eigen::Ref<const Eigen::VectorXd>& var, double count);

  /// Writes the complete state (flags, clip, eps, count, mean, M2), binary and bit-exact.
  /// Throws auvplan::IoError if the stream fails.
  void save(ByteWriter& out) const;
  /// Restores what save() wrote. Throws auvplan::IoError on another size, a truncated
  /// or corrupt stream; this normaliser is unchanged then.
  void load(ByteReader& in);

 private:
  void refresh() noexcept;

  bool enabled_ = false;
  bool frozen_ = false;
  double clip_ = 10.0;
  double eps_ = 1e-8;
  double count_ = 0.0;
  Eigen::VectorXd mean_;
  Eigen::VectorXd m2_;  // sum of squared deviations (Welford); var = m2 / count
  // The map's coefficients n = clip((s - shift) * scale), recomputed after every update,
  // in both scalar types so that normalize() does no conversion of its own.
  Eigen::VectorXd shift_d_, scale_d_;
  Eigen::VectorXf shift_f_, scale_f_;
};

}  // namespace auvplan::rl
