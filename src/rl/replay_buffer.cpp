#include "auvplan/rl/replay_buffer.hpp"

#include <algorithm>
#include <string>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/error.hpp"

namespace auvplan::rl {

namespace {
constexpr const char* kOwner = "replay buffer";
constexpr const char* kTag = "AUVRB001";
constexpr const char* kEndTag = "AUVRBEND";

// Asks for every cache line of a record ahead of its use, so the misses of
// consecutive random draws overlap instead of queueing.
inline void prefetch_record(const float* rec, Eigen::Index rows) noexcept {
  const char* p = reinterpret_cast<const char*>(rec);
  const char* end = reinterpret_cast<const char*>(rec + rows);
  for (; p < end; p += 64) __builtin_prefetch(p, 0, 0);
  __builtin_prefetch(end - 1, 0, 0);
}
}  // namespace

void Batch::resize(Eigen::Index observation_size, Eigen::Index action_size, Eigen::Index batch) {
  // Eigen's resize keeps the buffer when the total size is unchanged.
  obs.resize(observation_size, batch);
  action.resize(action_size, batch);
  reward.resize(1, batch);
  next_obs.resize(observation_size, batch);
  done.resize(1, batch);
  index.resize(1, batch);
}

ReplayBuffer::ReplayBuffer(int observation_size, int action_size, Eigen::Index capacity)
    : obs_dim_(observation_size), act_dim_(action_size), capacity_(capacity) {
  std::string bad;
  if (observation_size < 1)
    bad += " observation_size must be >= 1, got " + std::to_string(observation_size) + ";";
  if (action_size < 1) bad += " action_size must be >= 1, got " + std::to_string(action_size) + ";";
  if (capacity < 1) bad += " capacity must be >= 1, got " + std::to_string(capacity) + ";";
  if (!bad.empty()) {
    bad.pop_back();
    throw ConfigError(std::string(kOwner) + ":" + bad);
  }
  // Uninitialised on purpose: only slots below size() are ever read, and
  // untouched pages of a large buffer then cost no memory until filled.
  data_.resize(2 * obs_dim_ + act_dim_ + 2, capacity_);
}

void ReplayBuffer::add(const Eigen::Ref<const Eigen::VectorXf>& obs,
                       const Eigen::Ref<const Eigen::VectorXf>& action, double reward,
                       const Eigen::Ref<const Eigen::VectorXf>& next_obs, bool done) noexcept {
  AUVPLAN_CHECK(obs.size() == obs_dim_ && next_obs.size() == obs_dim_,
                "replay buffer: observation size must be " << obs_dim_ << ", got " << obs.size()
                                                           << " and " << next_obs.size());
  AUVPLAN_CHECK(action.size() == act_dim_,
                "replay buffer: action size must be " << act_dim_ << ", got " << action.size());
  // Write the slot under the cursor, then advance the ring.
  float* rec = data_.col(cursor_).data();
  Eigen::Map<Eigen::VectorXf>(rec, obs_dim_) = obs;
  Eigen::Map<Eigen::VectorXf>(rec + action_row(), act_dim_) = action;
  rec[reward_row()] = static_cast<float>(reward);
  Eigen::Map<Eigen::VectorXf>(rec + next_obs_row(), obs_dim_) = next_obs;
  rec[done_row()] = done ? 1.0f : 0.0f;
  cursor_ = cursor_ + 1 == capacity_ ? 0 : cursor_ + 1;
  if (size_ < capacity_) ++size_;
  ++total_added_;
}

void ReplayBuffer::sample(Eigen::Index batch, Rng& rng, Batch& out) const {
  AUVPLAN_CHECK(size_ >= 1, "replay buffer: cannot sample from an empty buffer");
  AUVPLAN_CHECK(batch >= 1, "replay buffer: batch size must be >= 1, got " << batch);
  out.resize(obs_dim_, act_dim_, batch);
  // Uniform slots with replacement, drawn first so the stream of draws does not
  // depend on how the gather is organised.
  const auto n = static_cast<std::uint64_t>(size_);
  for (Eigen::Index j = 0; j < batch; ++j) out.index(j) = static_cast<std::int64_t>(rng.below(n));
  // Gather record by record: each draw reads one contiguous column of data_.
  const Eigen::Index rows = data_.rows();
  const float* base = data_.data();
  float* o = out.obs.data();
  float* a = out.action.data();
  float* no = out.next_obs.data();
  // Eight records ahead keep enough misses in flight to hide DRAM latency
  // (halves the time per batch from a 1e6-transition buffer).
  constexpr Eigen::Index kAhead = 8;
  for (Eigen::Index j = 0; j < std::min(kAhead, batch); ++j)
    prefetch_record(base + out.index(j) * rows, rows);
  for (Eigen::Index j = 0; j < batch; ++j) {
    if (j + kAhead < batch) prefetch_record(base + out.index(j + kAhead) * rows, rows);
    const float* rec = base + out.index(j) * rows;
    for (int r = 0; r < obs_dim_; ++r) o[j * obs_dim_ + r] = rec[r];
    for (int r = 0; r < act_dim_; ++r) a[j * act_dim_ + r] = rec[action_row() + r];
    out.reward(0, j) = rec[reward_row()];
    for (int r = 0; r < obs_dim_; ++r) no[j * obs_dim_ + r] = rec[next_obs_row() + r];
    out.done(0, j) = rec[done_row()];
  }
}

void ReplayBuffer::clear() noexcept {
  size_ = 0;
  cursor_ = 0;
  total_added_ = 0;
}

void ReplayBuffer::save(ByteWriter& out) const {
  // Header: tag, shapes, ring position; then the stored records, slot by slot.
  out.tag(kTag);
  out.pod<std::int64_t>(obs_dim_);
  out.pod<std::int64_t>(act_dim_);
  out.pod<std::int64_t>(capacity_);
  out.pod<std::int64_t>(size_);
  out.pod<std::int64_t>(cursor_);
  out.pod<std::int64_t>(total_added_);
  out.raw(data_.data(), static_cast<std::size_t>(data_.rows() * size_) * sizeof(float));
  out.tag(kEndTag);
}

void ReplayBuffer::load(ByteReader& in) {
  clear();
  // Header: the shapes must be this buffer's, the ring position consistent.
  in.expect_tag(kTag);
  const auto obs_dim = in.pod<std::int64_t>("observation_size");
  const auto act_dim = in.pod<std::int64_t>("action_size");
  const auto capacity = in.pod<std::int64_t>("capacity");
  if (obs_dim != obs_dim_ || act_dim != act_dim_ || capacity != capacity_)
    throw IoError(std::string(kOwner) + ": checkpoint holds observation_size " +
                  std::to_string(obs_dim) + ", action_size " + std::to_string(act_dim) +
                  ", capacity " + std::to_string(capacity) + "; this buffer has " +
                  std::to_string(obs_dim_) + ", " + std::to_string(act_dim_) + ", " +
                  std::to_string(capacity_) + "; build the buffer with the checkpoint's sizes");
  const auto size = in.pod<std::int64_t>("size");
  const auto cursor = in.pod<std::int64_t>("cursor");
  const auto total = in.pod<std::int64_t>("total_added");
  const bool consistent = size >= 0 && size <= capacity && cursor >= 0 && cursor < capacity &&
                          (size == capacity || cursor == size) && total >= size &&
                          (size < capacity ? total == size : total % capacity == cursor);
  if (!consistent)
    throw IoError(std::string(kOwner) + ": inconsistent ring state in checkpoint (size " +
                  std::to_string(size) + ", cursor " + std::to_string(cursor) + ", total_added " +
                  std::to_string(total) + ", capacity " + std::to_string(capacity) + ")");
  // Payload, then the closing tag; only then does the buffer claim the data.
  in.raw(data_.data(), static_cast<std::size_t>(data_.rows() * size) * sizeof(float),
         "transitions");
  in.expect_tag(kEndTag);
  size_ = size;
  cursor_ = cursor;
  total_added_ = total;
}

}  // namespace auvplan::rl
