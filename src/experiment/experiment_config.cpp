#include "auvplan/experiment/experiment_config.hpp"

#include <algorithm>
#include <cctype>
#include <set>

#include "auvplan/experiment/run_result.hpp"
#include "auvplan/io/files.hpp"
#include "io/yaml_reader.hpp"

namespace auvplan::experiment {

namespace {

using detail_reader = io::detail::MapReader;

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_' || c == '-' || c == '.';
  }) && s != "." && s != "..";
}

void require_name(detail_reader& r, const std::string& key, std::string& out) {
  r.req(key, out);
  if (!valid_name(out)) r.fail_value(key, "'" + out + "' is not a folder name; expected letters, digits, '_', '-' or '.'");
}

/// Recursively merges `over` into `base`: mappings key by key, the rest replaced.
void merge_into(YAML::Node base, const YAML::Node& over) {
  for (const auto& kv : over) {
    const std::string key = kv.first.as<std::string>();
    YAML::Node slot = base[key];
    if (slot && slot.IsMap() && kv.second.IsMap()) merge_into(slot, kv.second);
    else base[key] = YAML::Clone(kv.second);
  }
}

/// Records where every key below `node` is, so errors in the merged config can
/// point at the override that caused them.
void record_marks(const YAML::Node& node, const std::string& path, io::detail::SourceMap& map) {
  if (!node.IsMap()) return;
  for (const auto& kv : node) {
    const std::string p = path + "." + kv.first.as<std::string>();
    map.marks[p] = kv.first.Mark();
    record_marks(kv.second, p, map);
  }
}

/// "NAME:L:C: key.path: message" -> {"key.path", "message"}; {"", whole} when not of that form.
std::pair<std::string, std::string> split_config_error(const std::string& what, const std::string& name) {
  std::string rest = what;
  if (rest.rfind(name + ":", 0) == 0) rest = rest.substr(name.size() + 1);
  std::size_t i = 0;
  for (int field = 0; field < 2; ++field) {
    const std::size_t start = i;
    while (i < rest.size() && std::isdigit(static_cast<unsigned char>(rest[i])) != 0) ++i;
    if (i == start || i >= rest.size() || rest[i] != ':') return {"", what};
    ++i;
  }
  if (i < rest.size() && rest[i] == ' ') ++i;
  rest = rest.substr(i);
  const std::size_t colon = rest.find(": ");
  if (colon == std::string::npos) return {"", what};
  return {rest.substr(0, colon), rest.substr(colon + 2)};
}

std::vector<std::uint64_t> read_seeds(detail_reader& r, const YAML::Node& root) {
  std::vector<std::uint64_t> seeds;
  if (root["seeds"] && root["seeds"].IsSequence()) {
    std::vector<int> list;
    r.req("seeds", list);
    for (int s : list) {
      if (s < 0) r.fail_value("seeds", "has " + std::to_string(s) + "; expected seeds >= 0");
      seeds.push_back(static_cast<std::uint64_t>(s));
    }
    if (seeds.empty()) r.fail_value("seeds", "is an empty list; expected at least one seed");
    if (std::set<std::uint64_t>(seeds.begin(), seeds.end()).size() != seeds.size())
      r.fail_value("seeds", "repeats a seed; expected distinct seeds");
    return seeds;
  }
  int n = 5;
  r.opt("seeds", n);
  if (n < 1) r.fail_value("seeds", "must be >= 1, got " + std::to_string(n) + "; expected a count or a list");
  for (int s = 1; s <= n; ++s) seeds.push_back(static_cast<std::uint64_t>(s));
  return seeds;
}

void read_scenario(detail_reader& r, const std::string& file, ScenarioSpec& s) {
  require_name(r, "name", s.name);
  std::string f, g;
  r.opt("file", f);
  r.opt("generator", g);
  if (f.empty() == g.empty()) r.fail("file", "give exactly one of `file` (a scenario) and `generator` (a config)");
  if (!f.empty()) {
    s.file = io::resolve_relative(file, f);
    io::load_scenario(s.file);
  } else {
    s.generator = io::resolve_relative(file, g);
    if (!io::load_config(s.generator).generator)
      r.fail_value("generator", s.generator + " has no generator section; expected a config with one");
  }
}

void read_evaluation(detail_reader r, EvaluationSpec& e) {
  r.opt("episodes", e.episodes);
  r.opt("seed", e.seed);
  r.opt("keep_episodes", e.keep_episodes);
  if (e.episodes < 1) r.fail_value("episodes", "must be >= 1, got " + std::to_string(e.episodes));
  if (e.keep_episodes < 0) r.fail_value("keep_episodes", "must be >= 0, got " + std::to_string(e.keep_episodes));
  r.finish();
}

void read_generalisation(detail_reader r, const std::string& file, GeneralisationSpec& g) {
  std::string gen;
  r.req("generator", gen);
  g.generator = io::resolve_relative(file, gen);
  if (!io::load_config(g.generator).generator)
    r.fail_value("generator", g.generator + " has no generator section; expected a config with one");
  r.opt("episodes", g.episodes);
  r.opt("seed", g.seed);
  if (g.episodes < 1) r.fail_value("episodes", "must be >= 1, got " + std::to_string(g.episodes));
  r.finish();
}

void read_paper(detail_reader r, const YAML::Node& node, MetricValues& out) {
  if (!node || !node.IsMap()) return r.finish();
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    double v = 0.0;
    r.req(key, v);
    if (!is_metric_key(key)) {
      std::vector<std::string> keys;
      for (const MetricInfo& m : summary_metrics()) keys.push_back(m.key);
      const std::string near = io::detail::nearest_key(key, keys);
      r.fail(key, "unknown metric" + (near.empty() ? std::string("; expected a column of results.csv")
                                                  : "; did you mean '" + near + "'?"));
    }
    out.emplace_back(key, v);
  }
  r.finish();
}

void read_method(detail_reader& r, const YAML::Node& node, const std::string& file, MethodSpec& m) {
  require_name(r, "name", m.name);
  m.label = m.name;
  r.opt("label", m.label);
  if (r.has("base_config")) {
    std::string base;
    r.req("base_config", base);
    m.base_config = io::resolve_relative(file, base);
    m.base_config_text = io::detail::read_text_file(m.base_config);
  }
  detail_reader over = r.child("overrides");  // checks that it is a mapping
  m.overrides_yaml = "{}";
  if (node["overrides"] && node["overrides"].IsMap()) {
    record_marks(node["overrides"], over.path(), r.source());
    YAML::Emitter em;
    em << node["overrides"];
    m.overrides_yaml = em.c_str();
  }
  read_paper(r.child("paper"), node["paper"], m.paper);
}

void read_claim(detail_reader& r, ClaimSpec& c) {
  r.req("metric", c.metric);
  if (!is_metric_key(c.metric)) r.fail_value("metric", "'" + c.metric + "' is not a metric; expected a column of results.csv");
  const bool lower = r.has("lower"), higher = r.has("higher");
  if (lower == higher) r.fail("lower", "give exactly one of `lower: METHOD` and `higher: METHOD`");
  c.lower = lower;
  r.req(lower ? "lower" : "higher", c.method);
  r.req("than", c.than);
  r.opt("source", c.source);
}

/// Parses every method's config; a failure names the method's override that caused it.
void check_methods(const ExperimentConfig& e, detail_reader& r) {
  for (std::size_t i = 0; i < e.methods.size(); ++i) {
    const std::string prefix = "methods[" + std::to_string(i) + "].overrides";
    try {
      method_config(e, e.methods[i]);
    } catch (const ConfigError& err) {
      const auto [path, message] =
          split_config_error(err.what(), e.methods[i].base_config.empty() ? e.base_config : e.methods[i].base_config);
      const io::detail::SourceMap& map = r.source();
      if (!path.empty() && map.marks.count(prefix + "." + path))
        throw ConfigError(map.where(map.marks.at(prefix + "." + path)) + ": " + prefix + "." + path + ": " + message);
      throw ConfigError(map.where(map.find("methods[" + std::to_string(i) + "]")) + ": methods[" + std::to_string(i) +
                        "]: base_config with this method's overrides is not a valid config: " + err.what());
    }
  }
}

void check_names(const ExperimentConfig& e, detail_reader& r) {
  std::set<std::string> methods, scenarios;
  for (std::size_t i = 0; i < e.methods.size(); ++i)
    if (!methods.insert(e.methods[i].name).second)
      r.fail("methods", "two methods are named '" + e.methods[i].name + "'; expected unique names");
  for (const ScenarioSpec& s : e.scenarios)
    if (!scenarios.insert(s.name).second)
      r.fail("scenarios", "two scenarios are named '" + s.name + "'; expected unique names");
  for (std::size_t i = 0; i < e.claims.size(); ++i)
    for (const std::string& m : {e.claims[i].method, e.claims[i].than})
      if (!methods.count(m))
        r.fail("claims", "claims[" + std::to_string(i) + "] names the method '" + m + "', which is not in `methods`");
}

}  // namespace

std::string merge_yaml(const std::string& base_yaml, const std::string& overrides_yaml) {
  YAML::Node base = io::detail::parse_yaml(base_yaml, "base config");
  const YAML::Node over = io::detail::parse_yaml(overrides_yaml, "overrides");
  if (base.IsNull()) base = YAML::Node(YAML::NodeType::Map);
  if (!base.IsMap()) throw ConfigError("base config: expected a YAML mapping at the top level");
  if (!over.IsNull() && !over.IsMap()) throw ConfigError("overrides: expected a YAML mapping");
  if (over.IsMap()) merge_into(base, over);
  YAML::Emitter em;
  em << base;
  return std::string(em.c_str()) + "\n";
}

io::RunConfig method_config(const ExperimentConfig& exp, const MethodSpec& method) {
  if (!method.base_config.empty())
    return io::parse_config(merge_yaml(method.base_config_text, method.overrides_yaml), method.base_config);
  return io::parse_config(merge_yaml(exp.base_config_text, method.overrides_yaml), exp.base_config);
}

io::RunConfig run_config(const ExperimentConfig& exp, const MethodSpec& method, const ScenarioSpec& scenario,
                         std::uint64_t seed) {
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
  io::detail::SourceMap map{name, {}};
  const YAML::Node root = io::detail::parse_yaml(yaml, name);
  detail_reader r(root, "", map);
  ExperimentConfig e;
  e.path = name;
  require_name(r, "name", e.name);
  e.title = e.name;
  r.opt("title", e.title);
  std::string base;
  r.req("base_config", base);
  e.base_config = io::resolve_relative(name, base);
  e.base_config_text = io::detail::read_text_file(e.base_config);
  e.seeds = read_seeds(r, root);
  r.opt("train_episodes", e.train_episodes);
  if (e.train_episodes < 0) r.fail_value("train_episodes", "must be >= 0 (0 = the config's), got " + std::to_string(e.train_episodes));
  r.each("scenarios", true, [&](detail_reader& s, std::size_t) { read_scenario(s, name, e.scenarios.emplace_back()); });
  if (e.scenarios.empty()) r.fail("scenarios", "is empty; expected at least one scenario");
  read_evaluation(r.child("evaluation"), e.evaluation);
  if (r.has("generalisation")) {
    e.has_generalisation = true;
    read_generalisation(r.child("generalisation"), name, e.generalisation);
  }
  r.each("methods", true, [&](detail_reader& m, std::size_t i) { read_method(m, root["methods"][i], name, e.methods.emplace_back()); });
  if (e.methods.empty()) r.fail("methods", "is empty; expected at least one method");
  r.each("claims", false, [&](detail_reader& c, std::size_t) { read_claim(c, e.claims.emplace_back()); });
  r.opt("notes", e.notes);
  r.finish();
  check_names(e, r);
  check_methods(e, r);
  return e;
}

ExperimentConfig load_experiment(const std::string& path) {
  return parse_experiment(io::detail::read_text_file(path), path);
}

}  // namespace auvplan::experiment
