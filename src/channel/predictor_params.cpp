#include "auvplan/channel/predictor_params.hpp"

#include <cmath>

#include "auvplan/core/validate.hpp"

namespace auvplan::channel {

namespace {
void in_range_unit(const IssueSink& sink, const std::string& key, double v, double lo, double hi,
                   const std::string& unit) {
  if (!(std::isfinite(v) && v >= lo && v <= hi))
    sink.add(key, "must be in [" + IssueSink::num(lo) + ", " + IssueSink::num(hi) + "]" +
                      (unit.empty() ? "" : " " + unit) + ", got " + IssueSink::num(v));
}
void positive_at_most(const IssueSink& sink, const std::string& key, double v, double hi,
                      const std::string& unit) {
  if (!(std::isfinite(v) && v > 0 && v <= hi))
    sink.add(key, "must be in (0, " + IssueSink::num(hi) + "]" + (unit.empty() ? "" : " " + unit) +
                      ", got " + IssueSink::num(v));
}
// A (min, max) pair of bounds: each positive and finite, min < max.
void bound_pair(const IssueSink& sink, const std::string& lo_key, double lo,
                const std::string& hi_key, double hi, double hi_cap, const std::string& unit) {
  positive_at_most(sink, lo_key, lo, hi_cap, unit);
  positive_at_most(sink, hi_key, hi, hi_cap, unit);
  if (std::isfinite(lo) && std::isfinite(hi) && lo > 0 && hi > 0 && !(lo < hi))
    sink.add(lo_key,
             "must be < " + hi_key + " (" + IssueSink::num(hi) + "), got " + IssueSink::num(lo));
}
}  // namespace

std::string to_string(TrendMode mode) {
  switch (mode) {
    case TrendMode::gls:
      return "gls";
    case TrendMode::ols:
      return "ols";
    case TrendMode::fixed:
      return "fixed";
  }
  return "unknown";
}

bool parse_trend_mode(const std::string& text, TrendMode& out) {
  if (text == "gls")
    out = TrendMode::gls;
  else if (text == "ols")
    out = TrendMode::ols;
  else if (text == "fixed")
    out = TrendMode::fixed;
  else
    return false;
  return true;
}

std::string to_string(HyperObjective objective) {
  return objective == HyperObjective::reml ? "reml" : "ml";
}

bool parse_hyper_objective(const std::string& text, HyperObjective& out) {
  if (text == "reml")
    out = HyperObjective::reml;
  else if (text == "ml")
    out = HyperObjective::ml;
  else
    return false;
  return true;
}

Issues validate(const KrigingHyperparams& p, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  positive_at_most(s, "sigma_sh_db", p.sigma_sh_db, 50.0, "dB");
  positive_at_most(s, "correlation_length", p.correlation_length, 1e4, "m");
  in_range_unit(s, "sigma_mp_db", p.sigma_mp_db, 0.0, 50.0, "dB");
  return issues;
}

Issues validate(const PredictorParams& p, const std::string& prefix) {
  Issues issues = validate(p.hyper, prefix.empty() ? "hyper" : prefix + ".hyper");
  const IssueSink s(issues, prefix);
  s.finite("epsilon_db", p.epsilon_db);
  if (p.trend != TrendMode::gls && p.trend != TrendMode::ols && p.trend != TrendMode::fixed)
    s.add("trend", "must be 'gls', 'ols' or 'fixed', got enum value " +
                       std::to_string(static_cast<int>(p.trend)));
  s.finite_all("theta_fixed", p.theta_fixed);
  positive_at_most(s, "min_range", p.min_range, 100.0, "m");
  positive_at_most(s, "jitter_floor_rel", p.jitter_floor_rel, 1e-3, "");
  positive_at_most(s, "pivot_tol_rel", p.pivot_tol_rel, 1e-2, "");
  if (std::isfinite(p.jitter_floor_rel) && p.jitter_floor_rel > 0)
    in_range_unit(s, "jitter_max_rel", p.jitter_max_rel, p.jitter_floor_rel, 1.0, "");
  // Every pivot^2 of Omega + jI is >= m^2 + j, so a ladder that may climb to 100 x the pivot
  // tolerance always ends on a jitter the pivots clear (with room for rounding): the
  // factorisation cannot give up on a validated config.
  if (std::isfinite(p.pivot_tol_rel) && p.pivot_tol_rel > 0 &&
      p.jitter_max_rel < kJitterOverPivot * p.pivot_tol_rel)
    s.add("jitter_max_rel",
          "must be at least " + IssueSink::num(kJitterOverPivot) +
              " x pivot_tol_rel = " + IssueSink::num(kJitterOverPivot * p.pivot_tol_rel) +
              ", or the jitter ladder can give up; got " + IssueSink::num(p.jitter_max_rel));
  return issues;
}

Issues validate(const HyperFitOptions& o, const std::string& prefix) {
  Issues issues;
  const IssueSink s(issues, prefix);
  if (o.objective != HyperObjective::reml && o.objective != HyperObjective::ml)
    s.add("objective", "must be 'reml' or 'ml', got enum value " +
                           std::to_string(static_cast<int>(o.objective)));
  bound_pair(s, "sigma_sh_min_db", o.sigma_sh_min_db, "sigma_sh_max_db", o.sigma_sh_max_db, 50.0,
             "dB");
  bound_pair(s, "correlation_length_min", o.correlation_length_min, "correlation_length_max",
             o.correlation_length_max, 1e4, "m");
  bound_pair(s, "sigma_mp_min_db", o.sigma_mp_min_db, "sigma_mp_max_db", o.sigma_mp_max_db, 50.0,
             "dB");
  if (o.multistarts < 1 || o.multistarts > 100)
    s.add("multistarts", "must be in [1, 100], got " + std::to_string(o.multistarts));
  if (o.max_evaluations < 10 || o.max_evaluations > 100000)
    s.add("max_evaluations", "must be in [10, 100000], got " + std::to_string(o.max_evaluations));
  positive_at_most(s, "x_tol_rel", o.x_tol_rel, 0.1, "");
  return issues;
}

}  // namespace auvplan::channel
