// _core.Policy, _core.evaluate and _core.simulate: a saved policy acting on numpy
// observations, and what the CLI's evaluate and simulate compute, without the files they
// write.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/eval/metrics_json.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/runs/evaluation.hpp"
#include "auvplan/runs/policy_choice.hpp"
#include "auvplan/runs/simulation_run.hpp"
#include "auvplan/runs/training_run.hpp"
#include "bindings.hpp"

namespace py = pybind11;

namespace auvplan::python {

namespace {

/// Upper bound of simulate()'s action list: its log holds ~60 doubles per step, so
/// 10^6 steps are ~0.5 GB.
constexpr py::ssize_t kMaxSimulateSteps = 1'000'000;

std::optional<runs::PolicyChoice> parse_choice(const std::optional<std::string>& which) {
  std::optional<runs::PolicyChoice> choice;
  if (which) runs::parse_policy_choice(*which, choice.emplace());
  return choice;
}

std::string method_name(rl::Method m) { return rl::to_string(m); }

/// A saved policy: deterministic actions for one observation or a batch of them.
class Policy {
 public:
  Policy(const std::string& path, const std::optional<std::string>& which)
      : loaded_(runs::load_policy(runs::policy_path(path, parse_choice(which)))),
        obs_(loaded_.policy->observation_size()),
        action_(loaded_.policy->action_size()) {}

  /// (n,) -> (4,) or (B, n) -> (B, 4), float32, in the env's action units.
  py::array_t<float> act(const py::array_t<float, py::array::c_style | py::array::forcecast>& obs) {
    const py::ssize_t n = loaded_.policy->observation_size();
    const py::ssize_t k = loaded_.policy->action_size();
    const bool single = obs.ndim() == 1;
    if (!(single && obs.shape(0) == n) && !(obs.ndim() == 2 && obs.shape(1) == n))
      throw py::value_error("Policy.act: observations must have shape (" + std::to_string(n) +
                            ",) or (B, " + std::to_string(n) + ")");
    const py::ssize_t rows = single ? 1 : obs.shape(0);
    py::array_t<float> out = single ? py::array_t<float>(k) : py::array_t<float>({rows, k});
    const float* in = obs.data();
    float* act_out = out.mutable_data();
    for (py::ssize_t i = 0; i < rows; ++i) {
      obs_ = Eigen::Map<const Eigen::VectorXf>(in + i * n, n);
      loaded_.policy->act(obs_, action_);
      Eigen::Map<Eigen::VectorXf>(act_out + i * k, k) = action_;
    }
    return out;
  }

  const std::string& path() const { return loaded_.path; }
  const std::string& config_text() const { return loaded_.config_text; }
  std::string method() const { return method_name(loaded_.policy->method()); }
  int observation_size() const { return loaded_.policy->observation_size(); }
  std::vector<std::string> observation_names() const {
    return env::observation_names(loaded_.config.env);
  }

 private:
  runs::LoadedPolicy loaded_;
  Eigen::VectorXf obs_;
  Eigen::VectorXf action_;
};

/// The metrics document `auvplan evaluate` writes as metrics.json.
std::string evaluate(const std::string& policy_path, const std::optional<std::string>& scenario,
                     const std::optional<std::string>& generator, int episodes, std::uint64_t seed,
                     const std::optional<std::string>& which) {
  runs::LoadedPolicy policy =
      runs::load_policy(runs::policy_path(policy_path, parse_choice(which)));
  const env::ScenarioSource source =
      runs::evaluation_source(policy, scenario.value_or(""), generator.value_or(""));
  runs::Evaluation ev;
  {
    py::gil_scoped_release unlocked;
    ev = runs::evaluate_policy(policy, source, episodes, seed, 0);
  }
  std::vector<eval::EpisodeMetrics> metrics;
  for (const runs::EvaluatedEpisode& ep : ev.episodes) metrics.push_back(ep.metrics);
  const eval::MetricsContext context = {
      {"policy", policy_path},
      {scenario ? "scenario" : "generator", scenario ? *scenario : generator.value_or("")},
      {"seed", std::to_string(seed)},
      {"episodes", std::to_string(episodes)},
      {"snr_threshold_db", std::to_string(policy.config.env.reward.snr_threshold_db)}};
  return eval::metrics_json(metrics, ev.aggregate, context);
}

/// `auvplan simulate` without its files: the step log as (header, rows x columns
/// float64), why the run ended and the number of actions applied.
py::tuple simulate(const std::string& scenario_path,
                   const py::array_t<double, py::array::c_style | py::array::forcecast>& actions,
                   const std::optional<std::string>& config_path, std::uint64_t seed,
                   bool through_contact) {
  if (actions.ndim() != 2 || actions.shape(1) != 4 || actions.shape(0) < 1 ||
      actions.shape(0) > kMaxSimulateSteps)
    throw py::value_error("simulate: actions must have shape (N, 4) with 1 <= N <= " +
                          std::to_string(kMaxSimulateSteps) +
                          " (tau_u, tau_v, tau_w, tau_r per step)");
  const io::ScenarioFile scenario = io::load_scenario(scenario_path);
  io::RunConfig config;
  if (config_path) config = io::load_config(*config_path);
  std::vector<Vec4> tau;
  tau.reserve(static_cast<std::size_t>(actions.shape(0)));
  for (py::ssize_t i = 0; i < actions.shape(0); ++i)
    tau.emplace_back(actions.at(i, 0), actions.at(i, 1), actions.at(i, 2), actions.at(i, 3));
  runs::SimulationRun run;
  {
    py::gil_scoped_release unlocked;
    run = runs::simulate_actions(config, scenario, tau, seed, through_contact, scenario_path);
  }
  const Table& log = run.rollout.log;
  const auto rows = static_cast<py::ssize_t>(log.rows.size());
  const auto cols = static_cast<py::ssize_t>(log.header.size());
  py::array_t<double> values({rows, cols});
  for (py::ssize_t r = 0; r < rows; ++r)
    for (py::ssize_t c = 0; c < cols; ++c)
      values.mutable_at(r, c) = log.rows[static_cast<std::size_t>(r)][static_cast<std::size_t>(c)];
  return py::make_tuple(log.header, values, env::to_string(run.rollout.end), run.rollout.steps);
}

}  // namespace

void bind_policy(py::module_& m) {
  py::class_<Policy>(m, "Policy", "A saved policy (see auvplan.load_policy)")
      .def(py::init<const std::string&, const std::optional<std::string>&>(), py::arg("path"),
           py::arg("which") = py::none())
      .def("act", &Policy::act, py::arg("obs"))
      .def_property_readonly("path", &Policy::path)
      .def_property_readonly("config_text", &Policy::config_text)
      .def_property_readonly("method", &Policy::method)
      .def_property_readonly("observation_size", &Policy::observation_size)
      .def_property_readonly("observation_names", &Policy::observation_names);
  m.def("evaluate", &evaluate, py::arg("policy"), py::arg("scenario") = py::none(),
        py::arg("generator") = py::none(), py::arg("episodes") = 1, py::arg("seed") = 1,
        py::arg("which") = py::none(), "metrics.json of `auvplan evaluate`, as text");
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("actions"),
        py::arg("config") = py::none(), py::arg("seed") = 1, py::arg("through_contact") = false,
        "`auvplan simulate`: (header, log, end, steps)");
}

}  // namespace auvplan::python
