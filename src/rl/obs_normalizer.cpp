#include "auvplan/rl/obs_normalizer.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "auvplan/core/byte_codec.hpp"
#include "auvplan/core/error.hpp"

namespace auvplan::rl {

namespace {
constexpr const char* kOwner = "observation normaliser";
constexpr const char* kTag = "AUVON001";
constexpr const char* kEndTag = "AUVONEND";

// out = clip((in - shift) .* scale) column by column; out may have an outer stride.
template <class T, class In, class Out, class V>
void apply_map(const In& in, Out& out, const V& shift, const V& scale, T clip) noexcept {
  const Eigen::Index rows = in.rows();
  for (Eigen::Index j = 0; j < in.cols(); ++j)
    for (Eigen::Index i = 0; i < rows; ++i)
      out(i, j) = std::clamp((in(i, j) - shift[i]) * scale[i], -clip, clip);
}

// The float and double normalize() share this body: identity when disabled, else the map.
template <class Mat, class Vec>
void normalize_matrix(const Eigen::Ref<const Mat>& in, Eigen::Ref<Mat> out, bool enabled,
                      Eigen::Index size, const Vec& shift, const Vec& scale, double clip) noexcept {
  AUVPLAN_CHECK(in.rows() == size && out.rows() == in.rows() && out.cols() == in.cols(),
                "ObsNormalizer::normalize: shapes " << in.rows() << "x" << in.cols() << " -> "
                                                    << out.rows() << "x" << out.cols()
                                                    << " for size " << size);
  if (!enabled) {
    if (out.data() != in.data()) out = in;
    return;
  }
  apply_map(in, out, shift, scale, static_cast<typename Mat::Scalar>(clip));
}

}  // namespace

ObsNormalizer::ObsNormalizer(int size, bool enabled, double clip, double eps)
    : enabled_(enabled), clip_(clip), eps_(eps) {
  AUVPLAN_CHECK(size >= 1, "ObsNormalizer: size must be >= 1, got " << size);
  AUVPLAN_CHECK(std::isfinite(clip) && clip > 0 && std::isfinite(eps) && eps > 0,
                "ObsNormalizer: clip and eps must be > 0, got " << clip << " and " << eps);
  mean_ = Eigen::VectorXd::Zero(size);
  m2_ = Eigen::VectorXd::Zero(size);
  shift_d_.resize(size);
  scale_d_.resize(size);
  shift_f_.resize(size);
  scale_f_.resize(size);
  refresh();
}

Eigen::VectorXd ObsNormalizer::variance() const {
  if (count_ < 2.0) return Eigen::VectorXd::Ones(mean_.size());
  return m2_ / count_;
}

void ObsNormalizer::refresh() noexcept {
  // While fewer than two samples are in, the statistics mean nothing yet: mean 0, var 1.
  const bool warm = count_ >= 2.0;
  for (Eigen::Index i = 0; i < mean_.size(); ++i) {
    const double var = warm ? m2_[i] / count_ : 1.0;
    shift_d_[i] = warm ? mean_[i] : 0.0;
    scale_d_[i] = 1.0 / std::sqrt(var + eps_);
    shift_f_[i] = static_cast<float>(shift_d_[i]);
    scale_f_[i] = static_cast<float>(scale_d_[i]);
  }
}

void ObsNormalizer::update(const Eigen::Ref<const Eigen::VectorXf>& obs) noexcept {
  if (!enabled_ || frozen_) return;
  AUVPLAN_CHECK(obs.size() == mean_.size(), "ObsNormalizer::update: expected "
                                                << mean_.size() << " entries, got " << obs.size());
  for (Eigen::Index i = 0; i < obs.size(); ++i)
    if (!std::isfinite(obs[i])) return;
  // Welford: delta against the old mean, then against the new one.
  count_ += 1.0;
  for (Eigen::Index i = 0; i < obs.size(); ++i) {
    const double x = obs[i];
    const double delta = x - mean_[i];
    mean_[i] += delta / count_;
    m2_[i] += delta * (x - mean_[i]);
  }
  refresh();
}

void ObsNormalizer::normalize(const Eigen::Ref<const Eigen::MatrixXf>& in,
                              Eigen::Ref<Eigen::MatrixXf> out) const noexcept {
  normalize_matrix<Eigen::MatrixXf>(in, out, enabled_, mean_.size(), shift_f_, scale_f_, clip_);
}

void ObsNormalizer::normalize(const Eigen::Ref<const Eigen::MatrixXd>& in,
                              Eigen::Ref<Eigen::MatrixXd> out) const noexcept {
  normalize_matrix<Eigen::MatrixXd>(in, out, enabled_, mean_.size(), shift_d_, scale_d_, clip_);
}

void ObsNormalizer::set_statistics(const Eigen::Ref<const Eigen::VectorXd>& mean,
                                   const Eigen::Ref<const Eigen::VectorXd>& var, double count) {
  AUVPLAN_CHECK(mean.size() == mean_.size() && var.size() == mean_.size(),
                "ObsNormalizer::set_statistics: expected " << mean_.size() << " entries, got "
                                                           << mean.size() << " and " << var.size());
  AUVPLAN_CHECK((var.array() >= 0).all() && mean.allFinite() && var.allFinite() && count >= 0,
                "ObsNormalizer::set_statistics: mean and var must be finite, var >= 0, count >= 0");
  mean_ = mean;
  count_ = count;
  // The map must use exactly `var`: store M2 so that M2 / count == var when warm; a
  // snapshot with count < 2 carries var = 1 by construction.
  m2_ = count >= 2.0 ? Eigen::VectorXd(var * count) : Eigen::VectorXd::Zero(mean_.size());
  refresh();
  // Division may not give back var bit for bit; pin the map to the given values.
  if (count_ >= 2.0)
    for (Eigen::Index i = 0; i < mean_.size(); ++i) {
      scale_d_[i] = 1.0 / std::sqrt(var[i] + eps_);
      scale_f_[i] = static_cast<float>(scale_d_[i]);
    }
  frozen_ = true;
}

void ObsNormalizer::save(ByteWriter& out) const {
  out.tag(kTag);
  out.pod<std::int64_t>(mean_.size());
  out.pod<std::uint8_t>(enabled_ ? 1 : 0);
  out.pod<std::uint8_t>(frozen_ ? 1 : 0);
  out.pod<double>(clip_);
  out.pod<double>(eps_);
  out.pod<double>(count_);
  out.values(mean_);
  out.values(m2_);
  out.tag(kEndTag);
}

void ObsNormalizer::load(ByteReader& in) {
  in.expect_tag(kTag);
  const auto size = in.pod<std::int64_t>("size");
  if (size != mean_.size())
    throw IoError(std::string(kOwner) + ": checkpoint has " + std::to_string(size) +
                  " entries, this one " + std::to_string(mean_.size()));
  const bool enabled = in.pod<std::uint8_t>("enabled flag") != 0;
  const bool frozen = in.pod<std::uint8_t>("frozen flag") != 0;
  const auto clip = in.pod<double>("clip");
  const auto eps = in.pod<double>("eps");
  const auto count = in.pod<double>("count");
  Eigen::VectorXd mean(size), m2(size);
  in.raw(mean.data(), static_cast<std::size_t>(size) * sizeof(double), "mean");
  in.raw(m2.data(), static_cast<std::size_t>(size) * sizeof(double), "M2");
  in.expect_tag(kEndTag);
  if (!(clip > 0 && eps > 0 && count >= 0 && mean.allFinite() && m2.allFinite() &&
        (m2.array() >= 0).all()))
    throw IoError(std::string(kOwner) + ": corrupt statistics in checkpoint");
  if (enabled != enabled_)
    throw IoError(std::string(kOwner) + ": checkpoint has normalisation " +
                  (enabled ? "on" : "off") + ", the config " + (enabled_ ? "on" : "off"));
  frozen_ = frozen;
  clip_ = clip;
  eps_ = eps;
  count_ = count;
  mean_ = mean;
  m2_ = m2;
  refresh();
}

}  // namespace auvplan::rl
