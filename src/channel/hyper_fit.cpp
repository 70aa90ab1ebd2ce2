// Hyperparameter fit of the SNR predictor's covariance (s, L, m) by maximum (restricted)
// likelihood with NLopt's LN_BOBYQA, a bounded derivative-free trust-region method. The
// search runs on log-parameters so one step means the same relative change at any scale.

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <nlopt.hpp>

#include "auvplan/core/rng.hpp"
#include "channel/predictor_detail.hpp"

namespace auvplan::channel::detail {

namespace {

// Objective value returned where the likelihood cannot be evaluated; finite so BOBYQA's
// quadratic model stays usable and simply moves away.
constexpr double kBadObjective = 1e300;

struct Problem {
  std::span<SnrPredictor> group;
  bool shared = false;
  HyperObjective objective = HyperObjective::reml;
  KrigingHyperparams base;  // values of the parameters not being fitted
  std::vector<int> active;  // 0 = s, 1 = L, 2 = m
  int evaluations = 0;
  double best_f = std::numeric_limits<double>::infinity();
  std::vector<double> best_x;

  KrigingHyperparams to_hyper(const double* x) const {
    KrigingHyperparams h = base;
    for (std::size_t k = 0; k < active.size(); ++k) {
      const double v = std::exp(x[k]);
      if (active[k] == 0)
        h.sigma_sh_db = v;
      else if (active[k] == 1)
        h.correlation_length = v;
      else
        h.sigma_mp_db = v;
    }
    return h;
  }

  // Negative log-likelihood at x; refactorises every predictor of the group.
  double evaluate(const double* x) {
    ++evaluations;
    const KrigingHyperparams h = to_hyper(x);
    for (SnrPredictor& p : group)
      if (!PredictorAccess::refactor(p, h)) return kBadObjective;
    const double ll = group_log_likelihood(
        std::span<const SnrPredictor>(group.data(), group.size()), shared, objective);
    const double f = std::isfinite(ll) ? -ll : kBadObjective;
    if (f < best_f) {
      best_f = f;
      best_x.assign(x, x + active.size());
    }
    return f;
  }
};

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  (void)grad;  // derivative-free algorithm: grad is always null
  return static_cast<Problem*>(data)->evaluate(x);
}

const char* result_name(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "success";
    case nlopt::STOPVAL_REACHED:
      return "stopval reached";
    case nlopt::FTOL_REACHED:
      return "ftol reached";
    case nlopt::XTOL_REACHED:
      return "xtol reached";
    case nlopt::MAXEVAL_REACHED:
      return "maxeval reached";
    case nlopt::MAXTIME_REACHED:
      return "maxtime reached";
    case nlopt::ROUNDOFF_LIMITED:
      return "roundoff limited";
    case nlopt::FORCED_STOP:
      return "forced stop";
    case nlopt::OUT_OF_MEMORY:
      return "out of memory";
    case nlopt::INVALID_ARGS:
      return "invalid arguments";
    case nlopt::FAILURE:
      return "failure";
    default:
      return "unknown";
  }
}

}  // namespace

HyperFitResult fit_hyperparameters(std::span<SnrPredictor> group, bool shared,
                                   const HyperFitOptions& options) {
  const Issues issues = validate(options, "hyper_fit");
  if (!issues.empty())
    throw ConfigError("SnrPredictor::fit_hyperparameters: " + format_issues(issues));
  AUVPLAN_CHECK(!group.empty(), "fit_hyperparameters on an empty group");
  const std::span<const SnrPredictor> cgroup(group.data(), group.size());

  Problem prob{group, shared, options.objective, group.front().hyperparameters(), {}, 0, 0.0, {}};
  prob.best_f = std::numeric_limits<double>::infinity();
  std::vector<double> lo, hi, x0;
  const KrigingHyperparams& cur = prob.base;
  // Current values clamped into the box are the first start.
  auto add = [&](int which, bool on, double value, double vmin, double vmax) {
    if (!on) return;
    prob.active.push_back(which);
    lo.push_back(std::log(vmin));
    hi.push_back(std::log(vmax));
    x0.push_back(std::clamp(std::log(std::max(value, 1e-300)), std::log(vmin), std::log(vmax)));
  };
  add(0, options.fit_sigma_sh, cur.sigma_sh_db, options.sigma_sh_min_db, options.sigma_sh_max_db);
  add(1, options.fit_correlation_length, cur.correlation_length, options.correlation_length_min,
      options.correlation_length_max);
  add(2, options.fit_sigma_mp, cur.sigma_mp_db, options.sigma_mp_min_db, options.sigma_mp_max_db);

  HyperFitResult result;
  result.initial_log_likelihood = group_log_likelihood(cgroup, shared, options.objective);
  const std::size_t dim = prob.active.size();
  if (dim == 0) {
    result.hyper = cur;
    result.theta = group.front().theta();
    result.log_likelihood = result.initial_log_likelihood;
    result.converged = true;
    result.message = "nothing to fit";
    return result;
  }

  // BOBYQA needs >= 2 variables; a single one goes to Subplex.
  const nlopt::algorithm algo = dim >= 2 ? nlopt::LN_BOBYQA : nlopt::LN_SBPLX;
  Rng rng(options.seed);
  for (int start = 0; start < options.multistarts; ++start) {
    std::vector<double> x = x0;
    if (start > 0)
      for (std::size_t k = 0; k < dim; ++k) x[k] = rng.uniform(lo[k], hi[k]);
    nlopt::opt opt(algo, static_cast<unsigned>(dim));
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_min_objective(nlopt_objective, &prob);
    opt.set_maxeval(options.max_evaluations);
    opt.set_xtol_rel(options.x_tol_rel);
    opt.set_ftol_abs(1e-9);
    std::vector<double> step(dim);
    for (std::size_t k = 0; k < dim; ++k) step[k] = std::min(0.5, 0.25 * (hi[k] - lo[k]));
    opt.set_initial_step(step);
    nlopt::result r = nlopt::FAILURE;
    double f = 0.0;
    const double before = prob.best_f;
    try {
      r = opt.optimize(x, f);
    } catch (const nlopt::roundoff_limited&) {
      r = nlopt::ROUNDOFF_LIMITED;
    } catch (const std::bad_alloc&) {
      throw;
    } catch (const std::exception&) {
      r = nlopt::FAILURE;
    }
    ++result.starts;
    const bool tol = r == nlopt::SUCCESS || r == nlopt::FTOL_REACHED || r == nlopt::XTOL_REACHED;
    result.converged = result.converged || tol;
    // The message describes the start that produced the overall best point.
    if (prob.best_f < before) result.message = result_name(r);
  }
  result.evaluations = prob.evaluations;

  // Install the best point and the theta that goes with it.
  const KrigingHyperparams best = prob.best_x.empty() ? cur : prob.to_hyper(prob.best_x.data());
  for (SnrPredictor& p : group) {
    const bool ok = PredictorAccess::refactor(p, best);
    AUVPLAN_CHECK(ok, "fit_hyperparameters: best point no longer factorises");
  }
  assign_theta(group, shared, "SnrPredictor::fit_hyperparameters");
  result.hyper = best;
  result.theta = group.front().theta();
  result.log_likelihood = group_log_likelihood(cgroup, shared, options.objective);
  return result;
}

}  // namespace auvplan::channel::detail
