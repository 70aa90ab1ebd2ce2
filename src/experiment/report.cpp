#include "auvplan/experiment/report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <sstream>

#include "auvplan/eval/statistics.hpp"
#include "auvplan/io/files.hpp"

namespace auvplan::experiment {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string csv_number(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

/// A value for a table cell: about three significant digits, "-" for none.
std::string cell(double v) {
  if (!std::isfinite(v)) return "-";
  char buf[32];
  const double a = std::fabs(v);
  if (a >= 100.0)
    std::snprintf(buf, sizeof buf, "%.0f", v);
  else if (a >= 10.0)
    std::snprintf(buf, sizeof buf, "%.1f", v);
  else if (a >= 0.01 || a == 0.0)
    std::snprintf(buf, sizeof buf, "%.2f", v);
  else
    std::snprintf(buf, sizeof buf, "%.2g", v);
  return buf;
}

/// Rates and fractions (`*_rate`, `*fraction*`) are shares of episodes or steps.
bool is_share_metric(const std::string& key) {
  const std::string rate = "_rate";
  return key.find("fraction") != std::string::npos ||
         (key.size() > rate.size() &&
          key.compare(key.size() - rate.size(), rate.size(), rate) == 0);
}

/// "mean [low, high]", the 95% Student-t interval over seeds; "(n=k)" when fewer than
/// `runs` seeds have a value (e.g. success_* metrics of seeds without a success). A share's
/// interval is clipped to [0, 1], where it lives: near 0 or 1 the t-interval of a few seeds
/// otherwise reaches past the ends.
std::string mean_ci(const std::vector<double>& values, std::size_t runs, const std::string& key) {
  eval::MeanInterval m = eval::mean_interval(values);
  if (m.n == 0) return "-";
  if (is_share_metric(key)) {
    m.low = std::max(m.low, 0.0);
    m.high = std::min(m.high, 1.0);
  }
  std::string out = cell(m.mean);
  if (m.n > 1 && m.low != m.high) out += " [" + cell(m.low) + ", " + cell(m.high) + "]";
  if (static_cast<std::size_t>(m.n) < runs) out += " (n=" + std::to_string(m.n) + ")";
  return out;
}

std::string p_text(double p) {
  char buf[32];
  if (p < 1e-4)
    std::snprintf(buf, sizeof buf, "p < 0.0001");
  else
    std::snprintf(buf, sizeof buf, "p = %.4f", p);
  return buf;
}

bool any_generalisation(const std::vector<RunResult>& results) {
  for (const RunResult& r : results)
    if (!r.generalisation.empty()) return true;
  return false;
}

const MetricInfo* metric_info(const std::string& key) {
  for (const MetricInfo& m : summary_metrics())
    if (m.key == key) return &m;
  return nullptr;
}

std::string metric_title(const std::string& key) {
  const MetricInfo* m = metric_info(key);
  return m ? m->title + " (" + key + ")" : key;
}

std::string method_label(const ExperimentConfig& exp, const std::string& name) {
  for (const MethodSpec& m : exp.methods)
    if (m.name == name) return m.label;
  return name;
}

// ---- summary.md pieces -------------------------------------------------------

std::string header_text(const ExperimentConfig& exp, const std::vector<RunResult>& results) {
  std::ostringstream o;
  o << "# " << exp.title << "\n\n";
  o << "Experiment `" << exp.name << "`: " << exp.methods.size() << " method(s) x "
    << exp.scenarios.size() << " scenario(s) x " << exp.seeds.size() << " training seed(s) (";
  for (std::size_t i = 0; i < exp.seeds.size(); ++i) o << (i ? ", " : "") << exp.seeds[i];
  o << "), " << results.size() << " runs; ";
  if (!results.empty())
    o << "training budget " << results.front().train_budget << " episodes per run; ";
  o << "evaluation: " << exp.evaluation.episodes << " deterministic episode(s) per run (seed "
    << exp.evaluation.seed << ")";
  if (exp.has_generalisation)
    o << "; held out: " << exp.generalisation.episodes << " generated scenarios (seed "
      << exp.generalisation.seed << ") the policy never saw";
  o << ".\n\nEach cell is the mean over seeds of the per-run mean over its evaluation episodes, "
       "with its 95% Student-t confidence interval [low, high] (clipped to [0, 1] for rates and "
       "fractions; n = the seeds with a value, shown "
       "beside a method and in a cell that has fewer); min clearance is the smallest over a run's "
       "episodes; `-` is no value (e.g. nothing ever in sensing range, or no successful episode). "
       "`train us/step` is training wall time per environment step (network updates included). "
       "A claim of the paper is decided by Welch's two-sided t-test on the per-seed values: we "
       "agree or disagree only at p < 0.05. results.csv has every run and metric.\n";
  return o.str();
}

std::string paper_cell(const MethodSpec& m) {
  std::string s;
  for (const auto& [k, v] : m.paper) s += (s.empty() ? "" : "; ") + k + " " + cell(v);
  return s.empty() ? "-" : s;
}

std::string table_text(const ExperimentConfig& exp, const std::vector<RunResult>& results,
                       const std::string& scenario, bool main_table) {
  std::vector<const MetricInfo*> cols;
  const bool gen = any_generalisation(results);
  for (const MetricInfo& m : summary_metrics())
    if (m.in_table == main_table && (gen || m.key.rfind("gen_", 0) != 0)) cols.push_back(&m);
  std::ostringstream o;
  o << "| method |";
  for (const MetricInfo* m : cols) o << ' ' << m->title << " |";
  if (main_table) o << " paper |";
  o << "\n|---|";
  for (std::size_t i = 0; i < cols.size() + (main_table ? 1 : 0); ++i) o << "---|";
  o << '\n';
  for (const MethodSpec& m : exp.methods) {
    const std::size_t runs = seed_values(results, m.name, scenario, "episodes").size();
    o << "| " << m.label << " (n=" << runs << ") |";
    for (const MetricInfo* c : cols)
      o << ' ' << mean_ci(seed_values(results, m.name, scenario, c->key), runs, c->key) << " |";
    if (main_table) o << ' ' << paper_cell(m) << " |";
    o << '\n';
  }
  return o.str();
}

std::string ratio_text(double ours, double theirs) {
  const double r = ours / theirs;
  if (!std::isfinite(r)) return "no ratio";
  char buf[96];
  if (std::fabs(r - 1.0) <= 0.1)
    std::snprintf(buf, sizeof buf, "ratio %.2f: agrees within 10 %%", r);
  else
    std::snprintf(buf, sizeof buf, "ratio %.2f: ours is %.0f %% %s", r, 100.0 * std::fabs(r - 1.0),
                  r > 1 ? "higher" : "lower");
  return buf;
}

}  // namespace

Verdict decide_claim(const ClaimSpec& c, const eval::WelchTest& w) {
  if (!w.valid) return Verdict::undecided;
  if (w.p >= 0.05) return Verdict::not_significant;
  return (w.t < 0) == c.lower ? Verdict::agree : Verdict::disagree;
}

std::string to_string(Verdict v) {
  switch (v) {
    case Verdict::agree:
      return "agree";
    case Verdict::disagree:
      return "disagree";
    case Verdict::not_significant:
      return "not significant";
    case Verdict::undecided:
      return "undecided";
  }
  return "?";
}

std::string claim_verdict(const ClaimSpec& c, const std::vector<double>& a,
                          const std::vector<double>& b) {
  const eval::WelchTest w = eval::welch_t_test(a, b);
  const Verdict v = decide_claim(c, w);
  if (v == Verdict::undecided) return "undecided (fewer than 2 seeds with a value on a side)";
  char stats[96];
  std::snprintf(stats, sizeof stats, "Welch's t = %.2f, df = %.1f, %s", w.t, w.df,
                p_text(w.p).c_str());
  if (v == Verdict::not_significant) return "not significant (" + std::string(stats) + ")";
  return std::string(v == Verdict::agree ? "we agree" : "we disagree") + " (" + stats + ")";
}

namespace {

/// "literal" or "ours" as a method's label says (docs/MODEL.md, "Two presets per method").
std::string preset_of(const std::string& label) {
  if (label.find("(paper, literal)") != std::string::npos) return "literal";
  return label.find("ours") != std::string::npos ? "ours" : "?";
}

}  // namespace

std::string claim_rows_markdown(const ExperimentConfig& exp, const std::vector<RunResult>& results,
                                VerdictCounts& counts) {
  std::ostringstream o;
  for (const ScenarioSpec& sc : exp.scenarios)
    for (const ClaimSpec& c : exp.claims) {
      const std::vector<double> av = seed_values(results, c.method, sc.name, c.metric);
      const std::vector<double> bv = seed_values(results, c.than, sc.name, c.metric);
      const eval::WelchTest w = eval::welch_t_test(av, bv);
      const Verdict v = decide_claim(c, w);
      ++counts.of[static_cast<std::size_t>(v)];
      const auto side = [&](const std::string& name, const std::vector<double>& values) {
        return "`" + name + "` (" + preset_of(method_label(exp, name)) + ") " +
               cell(seed_stats(values).mean);
      };
      o << "| `" << exp.name << "` | " << sc.name << " | " << (c.source.empty() ? "-" : c.source)
        << " | " << c.metric << ' ' << (c.lower ? "lower" : "higher") << ": " << side(c.method, av)
        << " against " << side(c.than, bv) << " | **" << to_string(v) << "**"
        << (v == Verdict::undecided ? "" : ", " + p_text(w.p)) << " |\n";
    }
  return o.str();
}

namespace {

std::string paper_sentences(const ExperimentConfig& exp, const std::vector<RunResult>& results,
                            const std::string& scenario) {
  std::ostringstream o;
  for (const MethodSpec& m : exp.methods)
    for (const auto& [key, theirs] : m.paper) {
      const std::vector<double> values = seed_values(results, m.name, scenario, key);
      const SeedStats s = seed_stats(values);
      o << "- " << m.label << ", " << metric_title(key) << ": ";
      if (s.n == 0)
        o << "no run gave a value (for success_* metrics: no successful episode), so there is "
             "nothing to compare with the paper's "
          << cell(theirs) << ".\n";
      else
        o << "ours " << mean_ci(values, values.size(), key) << " (" << s.n
          << " seed(s)) against the paper's " << cell(theirs) << " (" << ratio_text(s.mean, theirs)
          << ").\n";
    }
  for (const ClaimSpec& c : exp.claims) {
    const std::vector<double> av = seed_values(results, c.method, scenario, c.metric);
    const std::vector<double> bv = seed_values(results, c.than, scenario, c.metric);
    o << "- " << (c.source.empty() ? "The paper" : c.source + ": the paper") << " finds "
      << metric_title(c.metric) << " of " << method_label(exp, c.method) << ' '
      << (c.lower ? "lower" : "higher") << " than of " << method_label(exp, c.than)
      << ". Ours: " << mean_ci(av, av.size(), c.metric) << " against "
      << mean_ci(bv, bv.size(), c.metric) << ": " << claim_verdict(c, av, bv) << ".\n";
  }
  return o.str();
}

/// Plain reasons the numbers may differ from the paper's, read off the results.
std::string hints(const ExperimentConfig& exp, const std::vector<RunResult>& results,
                  const std::string& scenario) {
  std::ostringstream o;
  for (const MethodSpec& m : exp.methods) {
    const SeedStats s = seed_stats(seed_values(results, m.name, scenario, "success_rate"));
    if (s.n == 0 || s.mean >= 0.5) continue;
    // How the episodes end says why (a budget too small times out; a reward whose optimum is
    // an early end collides or leaves), so the hint reports it instead of guessing a cure.
    const auto share = [&](const char* metric) {
      return cell(100.0 * seed_stats(seed_values(results, m.name, scenario, metric)).mean);
    };
    o << "- " << m.label << " reaches the target in " << cell(100.0 * s.mean)
      << " % of evaluation episodes, so its steps, path and energy describe mostly failed "
         "episodes (the paper shows successful ones); they end in a collision in "
      << share("collision_rate") << " %, out of bounds in " << share("out_of_bounds_rate")
      << " % and at the step limit in " << share("timeout_rate") << " %.\n";
  }
  return o.str();
}

}  // namespace

SeedStats seed_stats(const std::vector<double>& values) {
  SeedStats s;
  double sum = 0.0;
  for (double v : values)
    if (std::isfinite(v)) sum += v, ++s.n;
  if (s.n == 0) return {kNaN, kNaN, 0};
  s.mean = sum / s.n;
  double ss = 0.0;
  for (double v : values)
    if (std::isfinite(v)) ss += (v - s.mean) * (v - s.mean);
  s.std = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0.0;
  return s;
}

std::vector<double> seed_values(const std::vector<RunResult>& results, const std::string& method,
                                const std::string& scenario, const std::string& key) {
  std::vector<double> out;
  for (const RunResult& r : results)
    if (r.method == method && r.scenario == scenario) out.push_back(metric_value(r, key));
  return out;
}

std::vector<std::string> results_header(const std::vector<RunResult>& results) {
  std::vector<std::string> h = {"method", "scenario", "seed"};
  const NamedValues names = aggregate_values(eval::AggregateMetrics{});
  for (const auto& [k, v] : names) h.push_back(k);
  if (any_generalisation(results))
    for (const auto& [k, v] : names) h.push_back("gen_" + k);
  for (const char* k : {"train_budget", "train_episodes", "env_steps", "updates", "train_wall_s",
                        "compute_us_per_step"})
    h.push_back(k);
  return h;
}

std::string results_csv(const std::vector<RunResult>& results) {
  const std::vector<std::string> header = results_header(results);
  std::ostringstream o;
  for (std::size_t i = 0; i < header.size(); ++i) o << (i ? "," : "") << header[i];
  o << '\n';
  for (const RunResult& r : results) {
    o << r.method << ',' << r.scenario << ',' << r.seed;
    for (std::size_t i = 3; i < header.size(); ++i) {
      const std::string& k = header[i];
      double v = 0.0;
      if (k == "train_budget")
        v = static_cast<double>(r.train_budget);
      else if (k == "train_episodes")
        v = static_cast<double>(r.train_episodes);
      else if (k == "updates")
        v = static_cast<double>(r.updates);
      else
        v = metric_value(r, k);
      o << ',' << csv_number(v);
    }
    o << '\n';
  }
  return o.str();
}

namespace {

constexpr std::size_t kMaxResultRows = 100'000;
const char* const kTrailingColumns[] = {"train_budget", "train_episodes", "env_steps",
                                        "updates",      "train_wall_s",   "compute_us_per_step"};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  for (char c : line) {
    if (c == ',')
      out.emplace_back();
    else if (c != '\r')
      out.back() += c;
  }
  return out;
}

double csv_value(const std::string& text, const std::string& where) {
  if (text == "nan") return kNaN;
  if (text == "inf") return std::numeric_limits<double>::infinity();
  if (text == "-inf") return -std::numeric_limits<double>::infinity();
  double v = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size())
    throw IoError(where + ": '" + text + "' is not a number; expected a number, nan or inf");
  return v;
}

// A count or seed: an integer in [0, 2^53], the range a double holds exactly (a cast of
// anything larger, or of NaN, would be undefined).
std::int64_t csv_count(const std::string& text, const char* column, const std::string& where) {
  constexpr double kMax = 9007199254740992.0;  // 2^53
  const double v = csv_value(text, where);
  if (!(v >= 0 && v <= kMax && v == std::floor(v)))
    throw IoError(where + ": " + column + " '" + text +
                  "' is not an integer in [0, 2^53]; expected a count");
  return static_cast<std::int64_t>(v);
}

}  // namespace

std::vector<RunResult> parse_results_csv(const std::string& text, const std::string& name) {
  std::istringstream in(text);
  std::string line;
  if (!std::getline(in, line)) throw IoError(name + ": empty; expected a results.csv header");
  const std::vector<std::string> header = split_csv_line(line);
  const std::size_t trailing = std::size(kTrailingColumns);
  if (header.size() < 3 + trailing || header[0] != "method" || header[1] != "scenario" ||
      header[2] != "seed")
    throw IoError(name + ":1: not a results.csv header; expected method,scenario,seed,...");
  for (std::size_t i = 0; i < trailing; ++i)
    if (header[header.size() - trailing + i] != kTrailingColumns[i])
      throw IoError(name + ":1: column " + std::to_string(header.size() - trailing + i + 1) +
                    " is '" + header[header.size() - trailing + i] + "', expected '" +
                    kTrailingColumns[i] + "'");
  std::vector<RunResult> results;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty() || line == "\r") continue;
    const std::string where = name + ":" + std::to_string(number);
    if (results.size() >= kMaxResultRows)
      throw IoError(where + ": more than " + std::to_string(kMaxResultRows) + " rows");
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() != header.size())
      throw IoError(where + ": " + std::to_string(f.size()) + " fields, the header has " +
                    std::to_string(header.size()));
    RunResult r;
    r.method = f[0];
    r.scenario = f[1];
    r.seed = static_cast<std::uint64_t>(csv_count(f[2], "seed", where));
    const std::size_t metrics_end = header.size() - trailing;
    for (std::size_t i = 3; i < metrics_end; ++i) {
      const double v = csv_value(f[i], where);
      if (header[i].rfind("gen_", 0) == 0)
        r.generalisation.emplace_back(header[i].substr(4), v);
      else
        r.metrics.emplace_back(header[i], v);
    }
    const auto count = [&](std::size_t i) {
      return csv_count(f[metrics_end + i], kTrailingColumns[i], where);
    };
    r.train_budget = count(0);
    r.train_episodes = count(1);
    r.env_steps = count(2);
    r.updates = count(3);
    r.train_wall_s = csv_value(f[metrics_end + 4], where);
    results.push_back(std::move(r));
  }
  return results;
}

std::string summary_markdown(const ExperimentConfig& exp, const std::vector<RunResult>& results) {
  std::ostringstream o;
  o << header_text(exp, results);
  for (const ScenarioSpec& s : exp.scenarios) {
    o << "\n## Scenario `" << s.name << "`\n\n" << table_text(exp, results, s.name, true);
    o << "\nOver successful episodes only"
      << (any_generalisation(results) ? ", and on held-out scenarios" : "") << ":\n\n"
      << table_text(exp, results, s.name, false);
    const std::string against = paper_sentences(exp, results, s.name);
    const std::string why = hints(exp, results, s.name);
    if (!against.empty()) o << "\n### Against the paper\n\n" << against;
    if (!why.empty()) o << "\n### Why the numbers may differ\n\n" << why;
  }
  if (!exp.notes.empty())
    o << "\n## Notes\n\n" << exp.notes << (exp.notes.back() == '\n' ? "" : "\n");
  return o.str();
}

namespace {

bool has_metric(const RunResult& r, const std::string& key) {
  if (key == "train_wall_s" || key == "compute_us_per_step" || key == "env_steps") return true;
  const bool gen = key.rfind("gen_", 0) == 0;
  const NamedValues& values = gen ? r.generalisation : r.metrics;
  const std::string name = gen ? key.substr(4) : key;
  return std::any_of(values.begin(), values.end(), [&](const auto& v) { return v.first == name; });
}

std::string method_names(const ExperimentConfig& exp) {
  std::string names;
  for (const MethodSpec& m : exp.methods) names += (names.empty() ? "" : ", ") + m.name;
  return names;
}

}  // namespace

void check_results_fit(const ExperimentConfig& exp, const std::vector<RunResult>& results,
                       const std::string& source) {
  for (const RunResult& r : results) {
    const std::string row = "the run of method '" + r.method + "', scenario '" + r.scenario +
                            "', seed " + std::to_string(r.seed);
    if (std::none_of(exp.methods.begin(), exp.methods.end(),
                     [&](const MethodSpec& m) { return m.name == r.method; }))
      throw IoError(source + ": " + row + ": " + exp.path + " names no such method (it has " +
                    method_names(exp) + ")");
    if (std::none_of(exp.scenarios.begin(), exp.scenarios.end(),
                     [&](const ScenarioSpec& s) { return s.name == r.scenario; }))
      throw IoError(source + ": " + row + ": " + exp.path + " names no such scenario");
  }
  std::vector<std::string> needed;
  for (const MethodSpec& m : exp.methods)
    for (const auto& [key, value] : m.paper) needed.push_back(key);
  for (const ClaimSpec& c : exp.claims) needed.push_back(c.metric);
  for (const std::string& key : needed)
    for (const RunResult& r : results)
      if (!has_metric(r, key))
        throw IoError(source + ": no column '" + key + "', which " + exp.path +
                      " compares (a claim or a paper figure); the file is from another version "
                      "or experiment");
  for (const ClaimSpec& c : exp.claims)
    for (const std::string& method : {c.method, c.than})
      for (const ScenarioSpec& s : exp.scenarios) {
        const auto seeds = std::count_if(results.begin(), results.end(), [&](const RunResult& r) {
          return r.method == method && r.scenario == s.name;
        });
        if (seeds < 2)
          throw IoError(source + ": method '" + method + "' has " + std::to_string(seeds) +
                        " seed(s) on scenario '" + s.name + "'; the claim on " + c.metric +
                        " needs at least 2 to be tested");
      }
}

std::string rebuild_summary(const ExperimentConfig& exp, const std::string& results_dir) {
  const std::string csv = results_dir + "/results.csv";
  const std::vector<RunResult> results = parse_results_csv(io::read_file_bytes(csv), csv);
  check_results_fit(exp, results, csv);
  const std::string md = results_dir + "/summary.md";
  io::write_file_atomic(md, summary_markdown(exp, results));
  return md;
}

}  // namespace auvplan::experiment
