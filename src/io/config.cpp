#include "auvplan/io/config.hpp"

#include <set>

#include "auvplan/core/validate.hpp"
#include "auvplan/io/files.hpp"
#include "io/describe.hpp"
#include "io/yaml_visitors.hpp"

namespace auvplan::io {

using detail::Need;
using detail::Visitor;

namespace {

void describe_scenario_file(Visitor& v, ScenarioFile& f) {
  detail::describe(v, f.scenario, f.buoy_names);
  v.section("channel", [&](Visitor& cv) { detail::describe(cv, f.channel); });
  if (v.reading() ? v.has("water") : f.water.has_value()) {
    if (!f.water) f.water.emplace();
    v.section("water", [&](Visitor& wv) { detail::describe(wv, *f.water); });
  }
}

void describe_config(Visitor& v, RunConfig& c) {
  v.text("scenario", c.scenario);
  v.u64("seed", c.seed);
  v.section("vehicle", [&](Visitor& vv) {
    detail::describe(vv, c.vehicle.dynamics);
    vv.section("hull", [&](Visitor& hv) { detail::describe(hv, c.vehicle.hull); });
  });
  v.section("thrusters", [&](Visitor& tv) { detail::describe(tv, c.vehicle.thrusters); });
  detail::describe(v, c.env);
  v.enumeration("method", c.method, {rl::Method::ddpg, rl::Method::dqn, rl::Method::qlearning},
                rl::to_string);
  // Only the chosen learner's section is written; any present is read (and checked).
  if (v.reading() ? v.has("ddpg") : c.method == rl::Method::ddpg)
    v.section("ddpg", [&](Visitor& dv) { detail::describe(dv, c.ddpg); });
  if (v.reading() ? v.has("dqn") : c.method == rl::Method::dqn)
    v.section("dqn", [&](Visitor& dv) { detail::describe(dv, c.dqn); });
  if (v.reading() ? v.has("qlearning") || c.method == rl::Method::qlearning
                  : c.method == rl::Method::qlearning)
    v.section(
        "qlearning", [&](Visitor& qv) { detail::describe(qv, c.qlearning); }, Need::required);
  v.section("train", [&](Visitor& tv) { detail::describe(tv, c.train); });
  if (v.reading() ? v.has("generator") : c.generator.has_value()) {
    if (!c.generator) c.generator.emplace();
    v.section("generator", [&](Visitor& gv) {
      detail::describe(gv, c.generator->params);
      gv.section("channel", [&](Visitor& cv) { detail::describe(cv, c.generator->channel); });
    });
  }
}

Issues validate_config(const RunConfig& c) {
  Issues issues = env::validate(c.vehicle);
  append(issues, env::validate(c.env));
  switch (c.method) {
    case rl::Method::ddpg:
      append(issues, rl::validate(c.ddpg, "ddpg"));
      append(issues, rl::validate(c.ddpg.shaping, env::observation_size(c.env), "ddpg.shaping"));
      break;
    case rl::Method::dqn:
      append(issues, rl::validate(c.dqn, "dqn"));
      append(issues, rl::validate(c.dqn.shaping, env::observation_size(c.env), "dqn.shaping"));
      append(issues, rl::validate_for_actions(c.dqn.action_levels, 4, "dqn"));
      break;
    case rl::Method::qlearning:
      append(issues, rl::validate(c.qlearning, "qlearning"));
      append(issues,
             rl::validate(c.qlearning.shaping, env::observation_size(c.env), "qlearning.shaping"));
      append(issues, rl::validate_for_observation(c.qlearning, env::observation_size(c.env)));
      append(issues, rl::validate_for_actions(c.qlearning.action_levels, 4, "qlearning"));
      break;
  }
  append(issues, rl::validate(c.train, "train"));
  if (c.generator) {
    IssueSink(issues).include("generator", world::validate(c.generator->params));
    append(issues, channel::validate(c.generator->channel, "generator.channel"));
  }
  return issues;
}

Issues validate_scenario_file(const ScenarioFile& f) {
  Issues issues = world::validate(f.scenario);
  append(issues, channel::validate(f.channel));
  if (f.water) IssueSink(issues).include("water", perception::validate(*f.water));
  return issues;
}

/// The config `root` (of the file `name`), placed by `map`.
RunConfig read_config(const YAML::Node& root, detail::SourceMap& map, const std::string& name) {
  RunConfig c;
  c.path = name;
  detail::read_with(root, map, [&](Visitor& v) { describe_config(v, c); });
  if (!c.scenario.empty()) c.scenario_path = resolve_relative(name, c.scenario);
  // Drawn scenarios are collision-checked against the vehicle this config describes.
  if (c.generator) c.generator->params.hull = c.vehicle.hull;
  const Issues issues = validate_config(c);
  if (!issues.empty()) detail::throw_issues(issues, map);
  return c;
}

YAML::Node parse_overrides(const std::string& yaml, const std::string& name) {
  const YAML::Node over = detail::parse_yaml(yaml, name);
  if (!over.IsMap()) throw ConfigError({LocatedIssue{name, 0, 0, "", "expected a YAML mapping"}});
  return over;
}

}  // namespace

ScenarioFile parse_scenario(const std::string& yaml, const std::string& name) {
  detail::SourceMap map{name, {}};
  const YAML::Node root = detail::parse_yaml(yaml, name);
  ScenarioFile f;
  f.path = name;
  detail::read_with(root, map, [&](Visitor& v) { describe_scenario_file(v, f); });
  const Issues issues = validate_scenario_file(f);
  if (!issues.empty()) detail::throw_issues(issues, map);
  return f;
}

ScenarioFile load_scenario(const std::string& path) {
  return parse_scenario(detail::read_text_file(path), path);
}

RunConfig parse_config(const std::string& yaml, const std::string& name) {
  detail::SourceMap map{name, {}};
  return read_config(detail::parse_yaml(yaml, name), map, name);
}

RunConfig parse_config(const std::string& yaml, const std::string& name,
                       const std::string& overrides_yaml, const std::string& overrides_name) {
  detail::SourceMap map{name, {}};
  map.overlay_file = overrides_name;
  const YAML::Node root = detail::parse_yaml(yaml, name);
  if (!root.IsMap())
    throw ConfigError({LocatedIssue{name, 0, 0, "", "expected a YAML mapping at the top level"}});
  detail::merge_into(root, parse_overrides(overrides_yaml, overrides_name), "", map.overlay);
  return read_config(root, map, name);
}

std::string merge_yaml(const std::string& base_yaml, const std::string& overrides_yaml) {
  const YAML::Node base = detail::parse_yaml(base_yaml, "base config");
  if (!base.IsMap()) throw ConfigError("base config: expected a YAML mapping at the top level");
  std::set<std::string> replaced;
  detail::merge_into(base, parse_overrides(overrides_yaml, "overrides"), "", replaced);
  YAML::Emitter em;
  em << base;
  return std::string(em.c_str()) + "\n";
}

RunConfig load_config(const std::string& path) {
  return parse_config(detail::read_text_file(path), path);
}

FileKind detect_file_kind(const std::string& path) {
  const YAML::Node root = detail::parse_yaml(detail::read_text_file(path), path);
  if (!root.IsMap()) throw ConfigError(path + ": expected a YAML mapping at the top level");
  if (root["start"]) return FileKind::scenario;
  return root["methods"] ? FileKind::experiment : FileKind::config;
}

std::string to_yaml(const ScenarioFile& file) {
  ScenarioFile copy = file;
  return detail::write_with([&](Visitor& v) { describe_scenario_file(v, copy); });
}

std::string to_yaml(const RunConfig& config) {
  RunConfig copy = config;
  return detail::write_with([&](Visitor& v) { describe_config(v, copy); });
}

}  // namespace auvplan::io
