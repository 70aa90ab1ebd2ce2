#include "auvplan/channel/multi_buoy_predictor.hpp"

#include <cmath>
#include <string>

#include "auvplan/core/validate.hpp"
#include "channel/predictor_detail.hpp"

namespace auvplan::channel {

namespace {

// validate(PredictorParams) makes this unreachable short of rounding beyond the jitter
// ladder's margin; it is a numerical failure of the run, not a bug.
[[noreturn]] void throw_not_positive_definite(const char* where) {
  throw Error(std::string("MultiBuoyPredictor::") + where +
              ": Omega not positive definite even with the maximum jitter; raise "
              "channel.predictor.jitter_max_rel");
}

}  // namespace

MultiBuoyPredictor::MultiBuoyPredictor(const PredictorParams& params,
                                       const std::vector<Vec3>& buoys, int capacity_per_buoy)
    : params_(params) {
  Issues issues;
  const IssueSink sink(issues, "channel");
  if (buoys.empty()) sink.add("buoys", "must list at least one buoy, got none");
  if (!issues.empty()) throw ConfigError("MultiBuoyPredictor: " + format_issues(issues));
  preds_.reserve(buoys.size());
  for (const Vec3& b : buoys) preds_.emplace_back(params_, b, capacity_per_buoy);
}

const SnrPredictor& MultiBuoyPredictor::predictor(int buoy) const {
  AUVPLAN_CHECK(buoy >= 0 && buoy < num_buoys(),
                "buoy index " << buoy << " not in [0, " << num_buoys() << ")");
  return preds_[static_cast<std::size_t>(buoy)];
}

void MultiBuoyPredictor::fit(std::span<const SnrMeasurement> survey) {
  // Split the survey by buoy.
  const std::size_t m = preds_.size();
  std::vector<std::vector<Vec3>> pos(m);
  std::vector<std::vector<double>> snr(m);
  for (std::size_t i = 0; i < survey.size(); ++i) {
    const SnrMeasurement& s = survey[i];
    if (s.buoy < 0 || s.buoy >= num_buoys())
      throw ConfigError("MultiBuoyPredictor::fit: survey[" + std::to_string(i) +
                        "].buoy: must be in [0, " + std::to_string(num_buoys() - 1) + "], got " +
                        std::to_string(s.buoy));
    pos[static_cast<std::size_t>(s.buoy)].push_back(s.pos);
    snr[static_cast<std::size_t>(s.buoy)].push_back(s.snr_db);
  }
  fitted_ = false;
  for (std::size_t j = 0; j < m; ++j)
    detail::PredictorAccess::load(preds_[j], pos[j], snr[j], "MultiBuoyPredictor::fit");
  detail::assign_theta(preds_, params_.share_theta, "MultiBuoyPredictor::fit");
  for (SnrPredictor& p : preds_) detail::PredictorAccess::set_fitted(p, true);
  fitted_ = true;
}

AddStatus MultiBuoyPredictor::add_measurement(int buoy, const Vec3& pos, double snr_db) {
  AUVPLAN_CHECK(fitted_, "MultiBuoyPredictor::add_measurement before fit()");
  AUVPLAN_CHECK(buoy >= 0 && buoy < num_buoys(),
                "buoy index " << buoy << " not in [0, " << num_buoys() << ")");
  if (!pos.allFinite() || !std::isfinite(snr_db)) return AddStatus::rejected_non_finite;
  SnrPredictor& p = preds_[static_cast<std::size_t>(buoy)];
  const bool ok = detail::PredictorAccess::append(p, pos, snr_db);
  if (!ok) throw_not_positive_definite("add_measurement");
  if (params_.share_theta)
    detail::assign_theta(preds_, true, "MultiBuoyPredictor::add_measurement");
  else
    detail::assign_theta(std::span<SnrPredictor>(&p, 1), false,
                         "MultiBuoyPredictor::add_measurement");
  return AddStatus::added;
}

SnrMax MultiBuoyPredictor::predict_max(const Vec3& pos) const noexcept {
  SnrMax best;
  for (int j = 0; j < num_buoys(); ++j) {
    const double s = preds_[static_cast<std::size_t>(j)].predict_mean(pos);
    if (best.buoy < 0 || s > best.snr_db) best = {s, j};
  }
  return best;
}

void MultiBuoyPredictor::predict_all(const Vec3& pos, std::span<double> out_db) const noexcept {
  AUVPLAN_DCHECK(out_db.size() >= preds_.size(),
                 "output of size " << out_db.size() << " for " << preds_.size() << " buoys");
  for (std::size_t j = 0; j < preds_.size(); ++j) out_db[j] = preds_[j].predict_mean(pos);
}

HyperFitResult MultiBuoyPredictor::fit_hyperparameters(const HyperFitOptions& options) {
  AUVPLAN_CHECK(fitted_, "MultiBuoyPredictor::fit_hyperparameters before fit()");
  return detail::fit_hyperparameters(preds_, params_.share_theta, options);
}

void MultiBuoyPredictor::set_hyperparameters(const KrigingHyperparams& hyper) {
  const Issues issues = validate(hyper, "channel.predictor.hyper");
  if (!issues.empty())
    throw ConfigError("MultiBuoyPredictor::set_hyperparameters: " + format_issues(issues));
  for (SnrPredictor& p : preds_) {
    const bool ok = detail::PredictorAccess::refactor(p, hyper);
    if (!ok) throw_not_positive_definite("set_hyperparameters");
  }
  if (fitted_)
    detail::assign_theta(preds_, params_.share_theta, "MultiBuoyPredictor::set_hyperparameters");
}

double MultiBuoyPredictor::log_likelihood(HyperObjective objective) const noexcept {
  return detail::group_log_likelihood(preds_, params_.share_theta, objective);
}

}  // namespace auvplan::channel
