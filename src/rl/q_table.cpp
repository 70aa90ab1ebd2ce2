#include "auvplan/rl/q_table.hpp"

#include <algorithm>
#include <cmath>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/error.hpp"
#include "auvplan/rl/discrete_params.hpp"

namespace auvplan::rl {

StateGrid::StateGrid(std::vector<int> bins, std::vector<double> low, std::vector<double> high)
    : bins_(std::move(bins)), low_(std::move(low)), high_(std::move(high)) {
  AUVPLAN_CHECK(bins_.size() == low_.size() && bins_.size() == high_.size(),
                "StateGrid: list sizes differ");
  for (std::size_t i = 0; i < bins_.size(); ++i)
    AUVPLAN_CHECK(bins_[i] >= 1 && low_[i] < high_[i], "StateGrid: need bins >= 1 and low < high");
}

std::uint64_t StateGrid::cell(const Eigen::Ref<const Eigen::VectorXf>& obs) const noexcept {
  std::uint64_t key = 0, place = 1;
  for (std::size_t i = 0; i < bins_.size(); ++i) {
    const int n = bins_[i];
    if (n > 1) {
      const double t =
          (static_cast<double>(obs(static_cast<Eigen::Index>(i))) - low_[i]) / (high_[i] - low_[i]);
      const double scaled = std::isnan(t) ? 0.0 : std::clamp(t, 0.0, 1.0) * n;
      const auto c =
          static_cast<std::uint64_t>(std::min(static_cast<double>(n - 1), std::floor(scaled)));
      key += c * place;
      place *= static_cast<std::uint64_t>(n);
    }
  }
  return key;
}

QTable::QTable(int actions, float initial_q, std::int64_t max_states)
    : actions_(actions), initial_q_(initial_q), max_states_(max_states) {
  AUVPLAN_CHECK(actions >= 1 && max_states >= 1, "QTable: need actions >= 1 and max_states >= 1");
}

std::int64_t QTable::find(std::uint64_t cell) const noexcept {
  const auto it = index_.find(cell);
  return it == index_.end() ? -1 : it->second;
}

std::int64_t QTable::find_or_add(std::uint64_t cell) {
  if (const std::int64_t r = find(cell); r >= 0) return r;
  if (states() >= max_states_) return -1;
  const std::int64_t r = states();
  keys_.push_back(cell);
  values_.resize(values_.size() + static_cast<std::size_t>(actions_), initial_q_);
  index_.emplace(cell, r);
  return r;
}

float QTable::max_value(std::uint64_t cell) const noexcept {
  const std::int64_t r = find(cell);
  return r < 0 ? initial_q_ : row(r).maxCoeff();
}

void QTable::save(ByteWriter& out) const {
  out.tag("QTABLE");
  out.pod<std::int32_t>(actions_);
  out.pod<float>(initial_q_);
  out.pod<std::int64_t>(max_states_);
  out.pod<std::int64_t>(states());
  out.raw(keys_.data(), keys_.size() * sizeof(std::uint64_t));
  out.raw(values_.data(), values_.size() * sizeof(float));
}

void QTable::load(ByteReader& in) {
  in.expect_tag("QTABLE");
  const auto actions = in.pod<std::int32_t>("table action count");
  if (actions != actions_)
    in.fail("the table has " + std::to_string(actions) + " actions, expected " +
            std::to_string(actions_));
  initial_q_ = in.pod<float>("initial value");
  max_states_ = in.pod<std::int64_t>("table capacity");
  const auto n = in.pod<std::int64_t>("table size");
  // The capacity bounds what training may grow the table to: it obeys the config's bounds.
  if (max_states_ < 1 || max_states_ > kMaxQStates ||
      max_states_ > kMaxQValues / std::max(actions_, 1))
    in.fail(
        "table capacity " + std::to_string(max_states_) + " is not in [1, " +
        std::to_string(std::min<std::int64_t>(kMaxQStates, kMaxQValues / std::max(actions_, 1))) +
        "] (qlearning.max_states' bounds); corrupt file");
  if (n < 0 || n > max_states_)
    in.fail("table size " + std::to_string(n) + " is not in [0, " + std::to_string(max_states_) +
            "]; corrupt file");
  // Each cell is its key and one value per action: the bytes left bound the size.
  in.checked_count(static_cast<std::uint64_t>(n), "table size",
                   static_cast<std::size_t>(max_states_),
                   sizeof(std::uint64_t) + sizeof(float) * static_cast<std::size_t>(actions_));
  keys_.resize(static_cast<std::size_t>(n));
  values_.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(actions_));
  in.raw(keys_.data(), keys_.size() * sizeof(std::uint64_t), "table cells");
  in.raw(values_.data(), values_.size() * sizeof(float), "table values");
  if (!std::isfinite(initial_q_) ||
      !Eigen::Map<const Eigen::VectorXf>(values_.data(), static_cast<Eigen::Index>(values_.size()))
           .allFinite())
    in.fail("non-finite table values (NaN or infinity); corrupt file");
  index_.clear();
  for (std::size_t r = 0; r < keys_.size(); ++r)
    if (!index_.emplace(keys_[r], static_cast<std::int64_t>(r)).second)
      in.fail("a cell appears twice in the table; corrupt file");
}

int argmax(const Eigen::Ref<const Eigen::VectorXf>& values) noexcept {
  int best = 0;
  for (int i = 1; i < values.size(); ++i)
    if (values(i) > values(best)) best = i;
  return best;
}

}  // namespace auvplan::rl
