#include "auvplan/experiment/experiment_config.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "auvplan/experiment/run_result.hpp"
#include "auvplan/io/files.hpp"
#include "io/document.hpp"

namespace auvplan::experiment {

namespace {

using io::detail::Need;
using io::detail::Visitor;

/// Values as written that fit the config's fields only once checked.
struct WrittenSeeds {
  bool listed = false;  // a list of seeds, not a count
  int count = 5;
  std::vector<int> list;
};

void describe(Visitor& v, ScenarioSpec& s) {
  v.text("name", s.name, Need::required);
  v.text("file", s.file);
  v.text("generator", s.generator);
  if (v.reading() && s.file.empty() == s.generator.empty())
    v.fail("file", "give exactly one of `file` (a scenario) and `generator` (a config)");
}

void describe(Visitor& v, EvaluationSpec& e) {
  v.integer("episodes", e.episodes);
  v.u64("seed", e.seed);
  v.integer("keep_episodes", e.keep_episodes);
  v.enumeration("which", e.which, {runs::PolicyChoice::final, runs::PolicyChoice::best},
                runs::to_string);
}

void describe(Visitor& v, GeneralisationSpec& g) {
  v.text("generator", g.generator, Need::required);
  v.integer("episodes", g.episodes);
  v.u64("seed", g.seed);
}

/// A mapping from metric names (the keys are data) to numbers.
void describe(Visitor& v, MetricValues& values) {
  if (v.reading())
    for (const std::string& key : v.keys()) values.emplace_back(key, 0.0);
  for (auto& [key, value] : values) v.num(key, value, Need::required);
}

void describe(Visitor& v, MethodSpec& m) {
  v.text("name", m.name, Need::required);
  if (v.reading()) m.label = m.name;
  v.text("label", m.label);
  if (v.reading() ? v.has("base_config") : !m.base_config.empty())
    v.text("base_config", m.base_config);
  v.mapping_text("overrides", m.overrides_yaml);
  v.section("paper", [&](Visitor& pv) { describe(pv, m.paper); });
}

void describe(Visitor& v, ClaimSpec& c) {
  v.text("metric", c.metric, Need::required);
  if (v.reading()) {
    if (v.has("lower") == v.has("higher"))
      v.fail("lower", "give exactly one of `lower: METHOD` and `higher: METHOD`");
    c.lower = v.has("lower");
  }
  v.text(c.lower ? "lower" : "higher", c.method, Need::required);
  v.text("than", c.than, Need::required);
  v.text("source", c.source);
}

/// The experiment file's keys. Paths are as written here; parse_experiment
/// resolves them and checks what needs more than one key or other files.
void describe(Visitor& v, ExperimentConfig& e, WrittenSeeds& seeds) {
  v.text("name", e.name, Need::required);
  if (v.reading()) e.title = e.name;
  v.text("title", e.title);
  v.text("base_config", e.base_config, Need::required);
  if (!v.reading()) seeds.list.assign(e.seeds.begin(), e.seeds.end());
  seeds.listed = v.is_list("seeds");
  if (seeds.listed)
    v.integers("seeds", seeds.list);
  else
    v.integer("seeds", seeds.count);
  v.i64("train_episodes", e.train_episodes);
  std::size_t n = e.scenarios.size();
  v.items(
      "scenarios", n,
      [&](Visitor& sv, std::size_t i) {
        if (sv.reading()) e.scenarios.resize(i + 1);
        describe(sv, e.scenarios[i]);
      },
      Need::required);
  v.section("evaluation", [&](Visitor& ev) { describe(ev, e.evaluation); });
  if (v.reading() ? v.has("generalisation") : e.has_generalisation) {
    e.has_generalisation = true;
    v.section("generalisation", [&](Visitor& gv) { describe(gv, e.generalisation); });
  }
  n = e.methods.size();
  v.items(
      "methods", n,
      [&](Visitor& mv, std::size_t i) {
        if (mv.reading()) e.methods.resize(i + 1);
        describe(mv, e.methods[i]);
      },
      Need::required);
  n = e.claims.size();
  v.items("claims", n, [&](Visitor& cv, std::size_t i) {
    if (cv.reading()) e.claims.resize(i + 1);
    describe(cv, e.claims[i]);
  });
  v.text("notes", e.notes);
}

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) {
                       return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' ||
                              c == '-' || c == '.';
                     }) &&
         s != "." && s != "..";
}

std::string item_path(const std::string& key, std::size_t i) {
  return key + "[" + std::to_string(i) + "]";
}

/// The name method_config gives a method's overrides, so that its issues can be told apart.
std::string overrides_name(const ExperimentConfig& exp, const MethodSpec& method) {
  return exp.path + " (overrides of method '" + method.name + "')";
}

/// Collects every problem of an experiment, each placed in its file.
class Checks {
 public:
  explicit Checks(const io::detail::Document& doc) : doc_(doc) {}

  void at(const std::string& path, const std::string& message) {
    issues_.push_back(doc_.locate({path, message}));
  }
  /// The problems of another file (a scenario, a config) as they were placed there.
  void add(const ConfigError& err) {
    issues_.insert(issues_.end(), err.issues().begin(), err.issues().end());
  }
  void add(LocatedIssue issue) { issues_.push_back(std::move(issue)); }
  void name(const std::string& path, const std::string& value) {
    if (!valid_name(value))
      at(path, "'" + value + "' is not a folder name; expected letters, digits, '_', '-' or '.'");
  }
  /// The text of the file `path` names (as written, resolved here against `file`); "" when
  /// unreadable.
  std::string read(const std::string& file, std::string& path) {
    path = io::resolve_relative(file, path);
    try {
      return io::detail::read_text_file(path);
    } catch (const ConfigError& err) {
      add(err);
      return "";
    }
  }
  /// Whether `path` (already resolved) is a config with a generator section.
  void generator(const std::string& key, const std::string& path) {
    try {
      if (!io::load_config(path).generator)
        at(key, path + " has no generator section; expected a config with one");
    } catch (const ConfigError& err) {
      add(err);
    }
  }
  const std::vector<LocatedIssue>& issues() const { return issues_; }

 private:
  const io::detail::Document& doc_;
  std::vector<LocatedIssue> issues_;
};

void check_seeds(const WrittenSeeds& w, std::vector<std::uint64_t>& seeds, Checks& c) {
  if (!w.listed) {
    if (w.count < 1 || w.count > kMaxSeeds)
      c.at("seeds", "must be in [1, " + std::to_string(kMaxSeeds) + "], got " +
                        std::to_string(w.count) + "; expected a count or a list");
    for (int s = 1; s <= std::min(w.count, kMaxSeeds); ++s)
      seeds.push_back(static_cast<std::uint64_t>(s));
    return;
  }
  for (int s : w.list) {
    if (s < 0)
      c.at("seeds", "has " + std::to_string(s) + "; expected seeds >= 0");
    else
      seeds.push_back(static_cast<std::uint64_t>(s));
  }
  if (w.list.empty()) c.at("seeds", "is an empty list; expected at least one seed");
  if (w.list.size() > static_cast<std::size_t>(kMaxSeeds))
    c.at("seeds", "lists " + std::to_string(w.list.size()) + " seeds; expected at most " +
                      std::to_string(kMaxSeeds));
  if (std::set<std::uint64_t>(seeds.begin(), seeds.end()).size() != seeds.size())
    c.at("seeds", "repeats a seed; expected distinct seeds");
}

void check_scenarios(ExperimentConfig& e, Checks& c) {
  if (e.scenarios.empty()) c.at("scenarios", "is empty; expected at least one scenario");
  for (std::size_t i = 0; i < e.scenarios.size(); ++i) {
    ScenarioSpec& s = e.scenarios[i];
    c.name(item_path("scenarios", i) + ".name", s.name);
    if (!s.file.empty()) {
      s.file = io::resolve_relative(e.path, s.file);
      try {
        io::load_scenario(s.file);
      } catch (const ConfigError& err) {
        c.add(err);
      }
    } else {
      s.generator = io::resolve_relative(e.path, s.generator);
      c.generator(item_path("scenarios", i) + ".generator", s.generator);
    }
  }
}

void check_methods(ExperimentConfig& e, Checks& c) {
  if (e.methods.empty()) c.at("methods", "is empty; expected at least one method");
  std::vector<std::string> metric_keys;
  for (const MetricInfo& m : summary_metrics()) metric_keys.push_back(m.key);
  for (std::size_t i = 0; i < e.methods.size(); ++i) {
    MethodSpec& m = e.methods[i];
    c.name(item_path("methods", i) + ".name", m.name);
    if (!m.base_config.empty()) m.base_config_text = c.read(e.path, m.base_config);
    for (const auto& [key, value] : m.paper) {
      if (is_metric_key(key)) continue;
      const std::string near = io::detail::nearest_key(key, metric_keys);
      c.at(item_path("methods", i) + ".paper." + key,
           "unknown metric" + (near.empty() ? std::string("; expected a column of results.csv")
                                            : "; did you mean '" + near + "'?"));
    }
  }
}

void check_names(const ExperimentConfig& e, Checks& c) {
  std::set<std::string> methods, scenarios;
  for (const MethodSpec& m : e.methods)
    if (!methods.insert(m.name).second)
      c.at("methods", "two methods are named '" + m.name + "'; expected unique names");
  for (const ScenarioSpec& s : e.scenarios)
    if (!scenarios.insert(s.name).second)
      c.at("scenarios", "two scenarios are named '" + s.name + "'; expected unique names");
  for (std::size_t i = 0; i < e.claims.size(); ++i) {
    const ClaimSpec& claim = e.claims[i];
    if (!is_metric_key(claim.metric))
      c.at(item_path("claims", i) + ".metric",
           "'" + claim.metric + "' is not a metric; expected a column of results.csv");
    for (const std::string& m : {claim.method, claim.than})
      if (!methods.count(m))
        c.at("claims",
             item_path("claims", i) + " names the method '" + m + "', which is not in `methods`");
  }
}

/// Parses every method's config. An issue at a key the method's overrides set is
/// placed at that key in the experiment file; any other stays in its base config.
void check_method_configs(const ExperimentConfig& e, Checks& c) {
  for (std::size_t i = 0; i < e.methods.size(); ++i) {
    const MethodSpec& m = e.methods[i];
    if ((m.base_config.empty() ? e.base_config_text : m.base_config_text).empty())
      continue;  // already reported
    try {
      const io::RunConfig config = method_config(e, m);
      if (e.evaluation.which == runs::PolicyChoice::best && config.train.eval_every_episodes <= 0)
        c.at("evaluation.which", "best needs validation, but method '" + m.name +
                                     "' trains with train.eval_every_episodes: 0; set it or use "
                                     "which: final");
    } catch (const ConfigError& err) {
      const std::string prefix = item_path("methods", i) + ".overrides";
      for (const LocatedIssue& issue : err.issues()) {
        if (issue.file == overrides_name(e, m)) {
          c.at(issue.path.empty() ? prefix : prefix + "." + issue.path, issue.message);
        } else {
          LocatedIssue in_base = issue;
          in_base.message += " (in the config of " + item_path("methods", i) + " '" + m.name +
                             "': its base config with its overrides)";
          c.add(std::move(in_base));
        }
      }
    }
  }
}

}  // namespace

io::RunConfig method_config(const ExperimentConfig& exp, const MethodSpec& method) {
  const bool own_base = !method.base_config.empty();
  return io::parse_config(own_base ? method.base_config_text : exp.base_config_text,
                          own_base ? method.base_config : exp.base_config, method.overrides_yaml,
                          overrides_name(exp, method));
}

io::RunConfig run_config(const ExperimentConfig& exp, const MethodSpec& method,
                         const ScenarioSpec& scenario, std::uint64_t seed) {
  io::RunConfig c = method_config(exp, method);
  c.seed = seed;
  if (exp.train_episodes > 0) c.train.max_episodes = exp.train_episodes;
  if (!scenario.file.empty()) {
    c.scenario = c.scenario_path = scenario.file;
    c.generator.reset();
  } else {
    c.generator = io::load_config(scenario.generator).generator;
    c.generator->params.hull = c.vehicle.hull;
    c.scenario.clear();
    c.scenario_path.clear();
  }
  return c;
}

ExperimentConfig parse_experiment(const std::string& yaml, const std::string& name) {
  // Read: the file's shape (types, required and unknown keys) fails at the first problem.
  io::detail::Document doc(yaml, name);
  ExperimentConfig e;
  e.path = name;
  WrittenSeeds seeds;
  doc.read([&](Visitor& v) { describe(v, e, seeds); });

  // Check: every problem of the values and of the files they name, then all at once.
  Checks c(doc);
  c.name("name", e.name);
  e.base_config_text = c.read(name, e.base_config);
  check_seeds(seeds, e.seeds, c);
  if (e.train_episodes < 0)
    c.at("train_episodes",
         "must be >= 0 (0 = the config's), got " + std::to_string(e.train_episodes));
  check_scenarios(e, c);
  if (e.evaluation.episodes < 1)
    c.at("evaluation.episodes", "must be >= 1, got " + std::to_string(e.evaluation.episodes));
  if (e.evaluation.keep_episodes < 0)
    c.at("evaluation.keep_episodes",
         "must be >= 0, got " + std::to_string(e.evaluation.keep_episodes));
  if (e.has_generalisation) {
    e.generalisation.generator = io::resolve_relative(name, e.generalisation.generator);
    c.generator("generalisation.generator", e.generalisation.generator);
    if (e.generalisation.episodes < 1)
      c.at("generalisation.episodes",
           "must be >= 1, got " + std::to_string(e.generalisation.episodes));
  }
  check_methods(e, c);
  check_names(e, c);
  check_method_configs(e, c);
  if (!c.issues().empty()) throw ConfigError(c.issues());
  return e;
}

ExperimentConfig load_experiment(const std::string& path) {
  return parse_experiment(io::detail::read_text_file(path), path);
}

}  // namespace auvplan::experiment
