// Scheduling, result files, seed statistics and the report's text.

#include "auvplan/experiment/report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "auvplan/experiment/run_result.hpp"
#include "auvplan/experiment/schedule.hpp"
#include "support/tolerance.hpp"

namespace auvplan::experiment {
namespace {

MethodSpec method(const std::string& name, const std::string& label, MetricValues paper = {}) {
  MethodSpec m;
  m.name = name;
  m.label = label;
  m.overrides_yaml = "{}";
  m.paper = std::move(paper);
  return m;
}

using ::testing::HasSubstr;
using ::testing::Not;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(Schedule, EveryRunOnceForAnyWorkerCount) {
  for (std::size_t n : {0u, 1u, 7u, 20u}) {
    for (int k = 1; k <= 5; ++k) {
      std::multiset<std::size_t> seen;
      for (int w = 0; w < k; ++w)
        for (std::size_t i : runs_for_worker(n, w, k)) {
          EXPECT_EQ(static_cast<int>(i % static_cast<std::size_t>(k)), w);
          seen.insert(i);
        }
      ASSERT_EQ(seen.size(), n);
      for (std::size_t i = 0; i < n; ++i) EXPECT_EQ(seen.count(i), 1u);
    }
  }
}

TEST(Schedule, FixedOrderSeedsInnermost) {
  ExperimentConfig e;
  e.methods = {method("a", "a"), method("b", "b")};
  e.scenarios = {{"s", "f", ""}};
  e.seeds = {4, 9};
  const std::vector<RunSpec> runs = enumerate_runs(e);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[1].method, 0u);
  EXPECT_EQ(runs[1].seed, 9u);
  EXPECT_EQ(runs[2].method, 1u);
  EXPECT_EQ(runs[2].seed, 4u);
  EXPECT_EQ(run_dir("out", e, runs[3]), "out/runs/b/s/seed_9");
}

TEST(SeedStats, HandComputed) {
  // 1, 2, 4: mean 7/3, sample variance ((4/3)^2 + (1/3)^2 + (5/3)^2) / 2 = 7/3.
  const SeedStats s = seed_stats({1.0, 2.0, kNaN, 4.0});
  EXPECT_EQ(s.n, 3);
  EXPECT_NEAR(s.mean, 7.0 / 3.0, test::tol::kDouble);
  EXPECT_NEAR(s.std, std::sqrt(7.0 / 3.0), test::tol::kDouble);
  EXPECT_EQ(seed_stats({5.0}).std, 0.0);
  EXPECT_EQ(seed_stats({kNaN}).n, 0);
  EXPECT_TRUE(std::isnan(seed_stats({}).mean));
}

RunResult result(const std::string& method, std::uint64_t seed, double steps, double success) {
  RunResult r;
  r.method = method;
  r.scenario = "s";
  r.seed = seed;
  r.config_hash = 0xabcdef0123456789ULL;
  r.evaluation_key = "episodes=2";
  r.train_budget = 10;
  r.train_episodes = 10;
  r.env_steps = 1000;
  r.train_wall_s = 2.0;
  eval::AggregateMetrics a;
  a.episodes = 2;
  a.success_rate = success;
  a.steps = {steps, 1.0, steps - 1, steps + 1, 2};
  a.min_clearance_m = {std::numeric_limits<double>::infinity(), kNaN, kNaN, kNaN, 0};
  r.metrics = aggregate_values(a);
  return r;
}

TEST(RunResult, JsonRoundTrip) {
  const RunResult r = result("a", 3, 280.0, 0.5);
  const RunResult back = parse_run_result(to_json(r), "r.json");
  EXPECT_EQ(back.method, "a");
  EXPECT_EQ(back.seed, 3u);
  EXPECT_EQ(back.config_hash, r.config_hash);
  EXPECT_EQ(back.train_budget, 10);
  ASSERT_EQ(back.metrics.size(), r.metrics.size());
  EXPECT_EQ(metric_value(back, "steps_mean"), 280.0);
  EXPECT_TRUE(std::isnan(metric_value(back, "min_clearance_m_mean")));  // +inf is stored as null
  EXPECT_DOUBLE_EQ(compute_us_per_step(back), 2000.0);
  EXPECT_THROW(parse_run_result("{\"format\": 1}", "bad.json"), IoError);
  EXPECT_THROW(parse_run_result("not json", "bad.json"), IoError);
}

TEST(Report, CsvHasOneRowPerRunAndEveryColumn) {
  const std::vector<RunResult> rs = {result("a", 1, 280, 1), result("a", 2, 290, 1)};
  const std::string csv = results_csv(rs);
  std::istringstream in(csv);
  std::string header, row;
  std::getline(in, header);
  for (const char* col :
       {"method,scenario,seed,episodes,success_rate,collision_rate,timeout_rate", "steps_mean",
        "path_length_m_mean", "energy_mean", "min_clearance_m_min", "snr_fraction_above_mean",
        "success_steps_mean", "train_wall_s,compute_us_per_step"})
    EXPECT_THAT(header, HasSubstr(col));
  EXPECT_THAT(header, ::testing::Not(HasSubstr("gen_")));
  int rows = 0;
  while (std::getline(in, row)) {
    ++rows;
    EXPECT_EQ(std::count(row.begin(), row.end(), ','),
              std::count(header.begin(), header.end(), ','));
  }
  EXPECT_EQ(rows, 2);
  EXPECT_THAT(csv, HasSubstr("a,s,2,2,1,"));
  std::vector<RunResult> gen = rs;
  gen[0].generalisation = gen[0].metrics;
  EXPECT_THAT(results_csv(gen), HasSubstr(",gen_success_rate,"));
}

TEST(Report, ResultsCsvReadsBackIntoTheSameResults) {
  std::vector<RunResult> rs = {result("a", 1, 280.125, 1), result("b", 2, 1.0 / 3.0, 0.25)};
  rs[1].generalisation = rs[1].metrics;
  rs[0].train_wall_s = 12.5;
  const std::string csv = results_csv(rs);
  const std::vector<RunResult> back = parse_results_csv(csv, "results.csv");
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].method, "b");
  EXPECT_EQ(back[1].seed, 2u);
  EXPECT_EQ(metric_value(back[1], "steps_mean"), 1.0 / 3.0);  // shortest round-trip digits
  EXPECT_EQ(back[0].train_wall_s, 12.5);
  EXPECT_EQ(compute_us_per_step(back[0]), compute_us_per_step(rs[0]));
  EXPECT_EQ(results_csv(back), csv);
  ExperimentConfig e;
  e.title = "t";
  e.seeds = {1, 2};
  e.scenarios = {{"s", "f", ""}};
  e.methods = {method("a", "A"), method("b", "B")};
  EXPECT_EQ(summary_markdown(e, back), summary_markdown(e, rs));
}

TEST(Report, DamagedResultsCsvIsNamedAtItsLine) {
  const std::string good = results_csv({result("a", 1, 280, 1)});
  const auto error_of = [](const std::string& text) {
    try {
      parse_results_csv(text, "r.csv");
    } catch (const IoError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(error_of(""), HasSubstr("r.csv: empty"));
  EXPECT_THAT(error_of("a,b,c\n"), HasSubstr("r.csv:1: not a results.csv header"));
  const std::string header = good.substr(0, good.find('\n') + 1);
  EXPECT_THAT(error_of(header + "a,s,1\n"), HasSubstr("r.csv:2: 3 fields, the header has"));
  std::string bad_number = good;
  bad_number.replace(bad_number.find("a,s,1,2,1,"), 10, "a,s,1,2,x,");
  EXPECT_THAT(error_of(bad_number), HasSubstr("r.csv:2: 'x' is not a number"));
  std::string bad_seed = good;
  bad_seed.replace(bad_seed.find("a,s,1,"), 6, "a,s,-1,");
  EXPECT_THAT(error_of(bad_seed), HasSubstr("r.csv:2: seed '-1'"));
  for (const char* huge : {"1e30", "nan", "inf", "2.5"}) {
    std::string bad = good;
    bad.replace(bad.find("a,s,1,"), 6, std::string("a,s,") + huge + ",");
    EXPECT_THAT(error_of(bad), HasSubstr("is not an integer in [0, 2^53]")) << huge;
  }
  std::string bad_budget = good;
  bad_budget.replace(bad_budget.rfind(",10,10,"), 7, ",1e300,10,");
  EXPECT_THAT(error_of(bad_budget), HasSubstr("train_budget '1e300'"));
}

/// An experiment `name` of two seeds on one scenario "s" with these methods.
ExperimentConfig two_seed_experiment(const std::string& name, std::vector<MethodSpec> methods) {
  ExperimentConfig e;
  e.name = name;
  e.title = name;
  e.seeds = {1, 2};
  e.scenarios = {{"s", "f", ""}};
  e.methods = std::move(methods);
  return e;
}

TEST(Report, SummaryTablesPaperFiguresAndClaims) {
  ExperimentConfig e =
      two_seed_experiment("fig11", {method("hv", "H+V", {{"steps_mean", 285.0}}),
                                    method("h", "H only", {{"steps_mean", 354.0}})});
  e.title = "Fig. 11";
  e.claims = {{"steps_mean", "hv", "h", true, "Fig. 11(d)"}};
  const std::vector<RunResult> rs = {result("hv", 1, 280, 1), result("hv", 2, 300, 1),
                                     result("h", 1, 350, 0.25), result("h", 2, 370, 0.25)};
  const std::string md = summary_markdown(e, rs);
  // hv: mean 290, s = sqrt(200), t_{0.975, 1} = 12.7062047: 290 +- 127.06.
  EXPECT_THAT(md, HasSubstr("| H+V (n=2) | 1.00 |"));
  EXPECT_THAT(md, HasSubstr("290 [163, 417]"));
  EXPECT_THAT(md, HasSubstr("steps_mean 285"));
  EXPECT_THAT(md, HasSubstr("against the paper's 285 (ratio 1.02: agrees within 10 %)"));
  EXPECT_THAT(
      md, HasSubstr("Fig. 11(d): the paper finds steps (steps_mean) of H+V lower than of H only"));
  // 290 against 360, variances 200 and 200: t = -70 / sqrt(200) = -4.95 on df = 2, whose
  // two-sided p is 1 - |t| / sqrt(2 + t^2) = 0.0385 in closed form.
  EXPECT_THAT(md, HasSubstr("we agree (Welch's t = -4.95, df = 2.0, p = 0.0385)"));
  EXPECT_THAT(md, HasSubstr("H only reaches the target in 25.0 % of evaluation episodes"));
}

TEST(Report, AMethodWithoutSuccessesIsToldHowItsEpisodesEnd) {
  const ExperimentConfig e = two_seed_experiment("ends", {method("a", "A"), method("b", "B")});
  std::vector<RunResult> rs = {result("a", 1, 11, 0.0), result("a", 2, 13, 0.0),
                               result("b", 1, 50, 1.0), result("b", 2, 60, 1.0)};
  // a: collisions 0.5 and 0.1 (mean 30 %), out of bounds 0.5 and 0.9 (70 %), no timeouts.
  const auto set = [](RunResult& r, const std::string& key, double value) {
    for (auto& [k, v] : r.metrics)
      if (k == key) v = value;
  };
  const double collided[] = {0.5, 0.1};
  for (std::size_t k = 0; k < 2; ++k) {
    set(rs[k], "collision_rate", collided[k]);
    set(rs[k], "out_of_bounds_rate", 1.0 - collided[k]);
    set(rs[k], "timeout_rate", 0.0);
  }
  const std::string md = summary_markdown(e, rs);
  EXPECT_THAT(md, HasSubstr("A reaches the target in 0.00 % of evaluation episodes"));
  EXPECT_THAT(md, HasSubstr("they end in a collision in 30.0 %, out of bounds in 70.0 % and at "
                            "the step limit in 0.00 %."));
  EXPECT_THAT(md, Not(HasSubstr("B reaches the target")));
}

TEST(Report, ARatesIntervalIsClippedToZeroOne) {
  const ExperimentConfig e = two_seed_experiment("rates", {method("a", "A"), method("b", "B")});
  // a: success 1.0 and 0.8, mean 0.9, s = sqrt(0.02), t_{0.975, 1} = 12.7062047: +- 1.27,
  // so [-0.37, 2.17] unclipped; b: 0.1 and 0.0, [-0.59, 0.69]. Steps are not a share.
  const std::vector<RunResult> rs = {result("a", 1, 280, 1.0), result("a", 2, 300, 0.8),
                                     result("b", 1, 350, 0.1), result("b", 2, 370, 0.0)};
  const std::string md = summary_markdown(e, rs);
  EXPECT_THAT(md, HasSubstr("| A (n=2) | 0.90 [0.00, 1.00] |"));
  EXPECT_THAT(md, HasSubstr("| B (n=2) | 0.05 [0.00, 0.69] |"));
  EXPECT_THAT(md, HasSubstr("290 [163, 417]")) << "not clipped";
}

TEST(Report, ResultsThatDoNotFitTheExperimentAreRefused) {
  ExperimentConfig e =
      two_seed_experiment("fit", {method("a", "A", {{"steps_mean", 285.0}}), method("b", "B")});
  e.path = "e.yaml";
  e.claims = {{"success_rate", "a", "b", true, ""}};
  const std::vector<RunResult> fit = {result("a", 1, 280, 1), result("a", 2, 300, 1),
                                      result("b", 1, 350, 0.5), result("b", 2, 370, 0.5)};
  EXPECT_NO_THROW(check_results_fit(e, fit, "r.csv"));
  auto refusal = [&](const std::vector<RunResult>& rs) {
    try {
      check_results_fit(e, rs, "r.csv");
    } catch (const IoError& err) {
      return std::string(err.what());
    }
    return std::string();
  };
  std::vector<RunResult> rs = fit;
  rs[3].method = "c";
  EXPECT_THAT(refusal(rs), HasSubstr("r.csv: the run of method 'c', scenario 's', seed 2: e.yaml "
                                     "names no such method (it has a, b)"));
  rs = fit;
  rs[0].scenario = "t";
  EXPECT_THAT(refusal(rs), HasSubstr("e.yaml names no such scenario"));
  rs = fit;
  rs[1].metrics.erase(std::find_if(rs[1].metrics.begin(), rs[1].metrics.end(),
                                   [](const auto& v) { return v.first == "steps_mean"; }));
  EXPECT_THAT(refusal(rs), HasSubstr("r.csv: no column 'steps_mean', which e.yaml compares"));
  rs = fit;
  rs.pop_back();
  EXPECT_THAT(refusal(rs), HasSubstr("method 'b' has 1 seed(s) on scenario 's'; the claim on "
                                     "success_rate needs at least 2 to be tested"));
}

TEST(Report, EveryVerdictPath) {
  const ClaimSpec lower{"steps_mean", "a", "b", true, ""};
  const ClaimSpec higher{"steps_mean", "a", "b", false, ""};
  // Significant (p = 0.0385, as above): agree when the direction matches, else disagree.
  EXPECT_EQ(claim_verdict(lower, {280, 300}, {350, 370}),
            "we agree (Welch's t = -4.95, df = 2.0, p = 0.0385)");
  EXPECT_EQ(claim_verdict(higher, {280, 300}, {350, 370}),
            "we disagree (Welch's t = -4.95, df = 2.0, p = 0.0385)");
  // 290 against 305, variances 200 and 450: t = -15 / sqrt(325) = -0.832, df = 325^2 /
  // (100^2 + 225^2) = 1.742; p = 0.5038 by quadrature of the t density.
  EXPECT_EQ(claim_verdict(lower, {280, 300}, {290, 320}),
            "not significant (Welch's t = -0.83, df = 1.7, p = 0.5038)");
  EXPECT_EQ(claim_verdict(lower, {280}, {290, 320}),
            "undecided (fewer than 2 seeds with a value on a side)");
  EXPECT_EQ(claim_verdict(lower, {280, kNaN}, {290, 320}),
            "undecided (fewer than 2 seeds with a value on a side)");
  // Identical constant sides are no difference at all.
  EXPECT_EQ(claim_verdict(lower, {1, 1}, {1, 1}),
            "not significant (Welch's t = 0.00, df = 2.0, p = 1.0000)");
}

}  // namespace
}  // namespace auvplan::experiment
