// _core.Env and _core.VecEnv: the environment of a config file for Python. Observations
// are written by the C++ step straight into the numpy array that Python receives, so a
// step copies nothing beyond that one array.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "auvplan/core/error.hpp"
#include "auvplan/core/worker_pool.hpp"
#include "auvplan/env/training_env.hpp"
#include "auvplan/io/config.hpp"
#include "auvplan/rl/trainer.hpp"
#include "auvplan/runs/training_run.hpp"
#include "auvplan/viz/figures.hpp"
#include "auvplan/viz/scene_adapter.hpp"
#include "bindings.hpp"

namespace py = pybind11;

namespace auvplan::python {

namespace {

/// Upper bounds of what a caller may ask for (README, "From Python").
constexpr int kMaxVecEnvs = 1024;
constexpr int kMaxThreads = 256;
constexpr int kMaxRenderSide = 4000;  // px

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

/// A config file and the water it runs on.
struct EnvSpec {
  io::RunConfig config;
  env::ScenarioSource source;
};

EnvSpec load_env_spec(const std::string& config_path, const std::optional<std::string>& scenario,
                      bool generator) {
  EnvSpec spec;
  spec.config = io::load_config(config_path);
  if (generator) {
    if (scenario)
      throw ConfigError("AuvEnv: scenario= and generator=True both given; expected one of them");
    if (!spec.config.generator)
      throw ConfigError(config_path +
                        ": generator: missing; expected a generator section for generator=True");
    spec.source = runs::generated_source(*spec.config.generator);
    return spec;
  }
  const std::string path = scenario ? *scenario : spec.config.scenario_path;
  if (path.empty())
    throw ConfigError(config_path +
                      ": scenario: missing; expected a scenario key, scenario=FILE or "
                      "generator=True");
  spec.source = runs::fixed_source(io::load_scenario(path));
  return spec;
}

std::unique_ptr<env::TrainingEnv> make_env(const EnvSpec& spec) {
  return std::make_unique<env::TrainingEnv>(spec.config.vehicle, spec.config.env, spec.source);
}

/// The episode seeds of one environment: Gymnasium's reset(seed) reseeds, a reset
/// without a seed takes the next episode of the same stream (the trainer's stream, so
/// episode e of master seed s is the episode `auvplan train` would start with).
struct EpisodeSeeds {
  std::uint64_t master = 1;
  std::int64_t next = 0;
  void reseed(std::uint64_t seed) noexcept {
    master = seed;
    next = 0;
  }
  std::uint64_t draw() noexcept { return rl::training_episode_seed(master, next++); }
};

/// What a step reports beside the observation, as plain numbers, so that a worker
/// thread records it without touching Python.
struct StepRecord {
  double reward = 0.0;
  reward::RewardBreakdown terms;
  double snr_max_db = 0.0;
  double min_clearance = 0.0;
  double distance_to_target = 0.0;
  int step = 0;
  env::EpisodeEnd end = env::EpisodeEnd::running;
  bool terminated = false;
  bool truncated = false;
  bool collision = false;
  bool out_of_bounds = false;
  Vec4 eta = Vec4::Zero();
  Vec4 nu = Vec4::Zero();
  std::uint64_t episode_seed = 0;
};

StepRecord record_step(const env::TrainingEnv& e, const rl::StepOutcome& o,
                       std::uint64_t episode_seed) noexcept {
  const env::AuvEnv& a = e.current();
  const env::StepInfo& info = a.info();
  const env::Simulator& sim = a.simulator();
  StepRecord r;
  r.reward = o.reward;
  r.terms = info.reward;
  r.snr_max_db = info.snr_max_db;
  r.min_clearance = sim.clearance().min_clearance;
  r.distance_to_target = info.distance_to_target;
  r.step = info.step;
  r.end = info.end;
  r.terminated = o.terminated;
  r.truncated = o.truncated;
  r.collision = sim.last_step().collision;
  r.out_of_bounds = sim.last_step().out_of_bounds;
  r.eta = sim.state().eta;
  r.nu = sim.state().nu;
  r.episode_seed = episode_seed;
  return r;
}

py::tuple vec4_tuple(const Vec4& v) { return py::make_tuple(v[0], v[1], v[2], v[3]); }

/// The info dict of one step: every reward term of (20), SNR_max, clearance, the end
/// reason and the vehicle's state.
py::dict info_dict(const StepRecord& r) {
  py::dict d;
  d["step"] = r.step;
  d["end"] = env::to_string(r.end);
  d["reward_track"] = r.terms.track;
  d["reward_avoid"] = r.terms.avoid;
  d["reward_comm"] = r.terms.comm;
  d["reward_terminal"] = r.terms.terminal;
  d["snr_max_db"] = r.snr_max_db;
  d["min_clearance"] = r.min_clearance;
  d["distance_to_target"] = r.distance_to_target;
  d["collision"] = r.collision;
  d["out_of_bounds"] = r.out_of_bounds;
  d["eta"] = vec4_tuple(r.eta);
  d["nu"] = vec4_tuple(r.nu);
  d["episode_seed"] = r.episode_seed;
  return d;
}

py::array_t<float> float_array(const Eigen::VectorXd& v) {
  py::array_t<float> out(v.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) out.mutable_at(i) = static_cast<float>(v[i]);
  return out;
}

Eigen::Map<Eigen::VectorXf> as_vector(py::array_t<float>& a) {
  return {a.mutable_data(), static_cast<Eigen::Index>(a.size())};
}

void require_shape(const FloatArray& a, std::initializer_list<py::ssize_t> shape, const char* who) {
  bool ok = a.ndim() == static_cast<py::ssize_t>(shape.size());
  std::string want = "(";
  std::size_t k = 0;
  for (py::ssize_t s : shape) {
    ok = ok && a.shape(static_cast<py::ssize_t>(k)) == s;
    want += (k++ ? ", " : "") + std::to_string(s);
  }
  want += shape.size() == 1 ? ",)" : ")";
  if (ok) return;
  std::string got = "(";
  for (py::ssize_t i = 0; i < a.ndim(); ++i) got += (i ? ", " : "") + std::to_string(a.shape(i));
  got += a.ndim() == 1 ? ",)" : ")";
  throw py::value_error(std::string(who) + ": shape " + got + "; expected " + want);
}

/// One environment, stepped from Python.
class Env {
 public:
  Env(const std::string& config, const std::optional<std::string>& scenario, bool generator)
      : spec_(load_env_spec(config, scenario, generator)), env_(make_env(spec_)) {
    seeds_.reseed(spec_.config.seed);
    path_x_.reserve(static_cast<std::size_t>(spec_.config.env.max_steps) + 1);
    path_y_.reserve(path_x_.capacity());
  }

  int observation_size() const { return env_->observation_size(); }
  int action_size() const { return env_->action_size(); }

  py::array_t<float> reset(std::optional<std::uint64_t> seed,
                           std::optional<std::uint64_t> episode_seed) {
    if (seed) seeds_.reseed(*seed);
    episode_seed_ = episode_seed ? *episode_seed : seeds_.draw();
    py::array_t<float> obs(observation_size());
    env_->reset(episode_seed_, as_vector(obs));
    running_ = true;
    path_x_.clear();
    path_y_.clear();
    remember_position();
    return obs;
  }

  py::tuple step(const FloatArray& action) {
    require_shape(action, {action_size()}, "AuvEnv.step: action");
    if (!running_)
      throw py::value_error(
          "AuvEnv.step: the episode has ended (or never started); expected reset() first");
    py::array_t<float> obs(observation_size());
    const Eigen::Map<const Eigen::VectorXf> a(action.data(), action_size());
    const rl::StepOutcome o = env_->step(a, as_vector(obs));
    running_ = !o.done();
    remember_position();
    const StepRecord r = record_step(*env_, o, episode_seed_);
    return py::make_tuple(obs, o.reward, o.terminated, o.truncated, info_dict(r));
  }

  /// `actions` (N x 4) applied in order from reset(episode_seed) without returning to
  /// Python: the observations after each step (k x n), the rewards (k) and k, where k
  /// stops at the episode's end.
  py::tuple rollout(const FloatArray& actions, std::uint64_t episode_seed) {
    if (actions.ndim() != 2 || actions.shape(1) != action_size())
      throw py::value_error("AuvEnv.rollout: actions must have shape (N, " +
                            std::to_string(action_size()) + ")");
    const py::ssize_t n = actions.shape(0);
    const int dim = observation_size();
    py::array_t<float> observations({n, static_cast<py::ssize_t>(dim)});
    py::array_t<double> rewards(n);
    Eigen::VectorXf first(dim);
    py::ssize_t k = 0;
    {
      py::gil_scoped_release unlocked;
      env_->reset(episode_seed, first);
      for (; k < n; ++k) {
        const Eigen::Map<const Eigen::VectorXf> a(actions.data(k, 0), action_size());
        Eigen::Map<Eigen::VectorXf> next(observations.mutable_data(k, 0), dim);
        const rl::StepOutcome o = env_->step(a, next);
        rewards.mutable_at(k) = o.reward;
        if (o.done()) {
          ++k;
          break;
        }
      }
    }
    running_ = false;
    return py::make_tuple(observations, rewards, k);
  }

  /// The scene from above with the path of the episode so far, as height x width x 3 RGB.
  py::array_t<std::uint8_t> render(int width, int height) const {
    if (width < 300 || width > kMaxRenderSide || height < 300 || height > kMaxRenderSide)
      throw py::value_error("AuvEnv.render: size " + std::to_string(width) + " x " +
                            std::to_string(height) + "; expected each side in [300, " +
                            std::to_string(kMaxRenderSide) + "] px");
    viz::SceneTopOptions options;
    options.width = width;
    options.height = height;
    options.title = "Top view, step " + std::to_string(env_->current().info().step);
    viz::PathView path;
    path.name = "vehicle";
    path.x = path_x_;
    path.y = path_y_;
    const viz::Figure f = viz::render_scene_top(
        viz::scene_view(env_->scenario(), env_->buoy_names()), nullptr, {path}, options);
    py::array_t<std::uint8_t> rgb({static_cast<py::ssize_t>(f.image.height),
                                   static_cast<py::ssize_t>(f.image.width), py::ssize_t{3}});
    std::uint8_t* out = rgb.mutable_data();
    const std::vector<std::uint8_t>& bgr = f.image.bgr;
    for (std::size_t i = 0; i < bgr.size(); i += 3) {
      out[i] = bgr[i + 2];
      out[i + 1] = bgr[i + 1];
      out[i + 2] = bgr[i];
    }
    return rgb;
  }

  const env::TrainingEnv& first() const { return *env_; }
  const EnvSpec& spec() const { return spec_; }
  double dt() const { return env_->current().simulator().dt(); }
  std::uint64_t config_seed() const { return spec_.config.seed; }
  std::uint64_t episode_seed() const { return episode_seed_; }
  /// (eta, nu) of the vehicle now.
  py::tuple state() const {
    const dynamics::VehicleState& s = env_->current().simulator().state();
    return py::make_tuple(vec4_tuple(s.eta), vec4_tuple(s.nu));
  }
  std::string config_text() const { return io::to_yaml(spec_.config); }

 private:
  void remember_position() {
    const Vec4& eta = env_->current().simulator().state().eta;
    path_x_.push_back(eta[0]);
    path_y_.push_back(eta[1]);
  }

  EnvSpec spec_;
  std::unique_ptr<env::TrainingEnv> env_;
  EpisodeSeeds seeds_;
  std::uint64_t episode_seed_ = 0;
  bool running_ = false;
  std::vector<double> path_x_, path_y_;
};

int default_threads(int n) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return std::min(n, cores);
}

/// n environments of one config, stepped together on a pool of threads with the GIL
/// released. An episode that ends is reset at once from its environment's next seed
/// (Gymnasium's same-step autoreset); the step returns the new episode's first
/// observation and puts the last one of the old episode in the infos.
class VecEnv {
 public:
  VecEnv(int n, const std::string& config, const std::optional<std::string>& scenario,
         bool generator, std::optional<int> threads)
      : spec_(load_env_spec(config, scenario, generator)),
        pool_(checked_threads(n, threads.value_or(default_threads(std::max(n, 1))))) {
    envs_.reserve(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) envs_.push_back(make_env(spec_));
    seeds_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) seeds_[static_cast<std::size_t>(i)].reseed(spec_.config.seed + i);
    episode_seed_.assign(static_cast<std::size_t>(n), 0);
    records_.resize(static_cast<std::size_t>(n));
  }

  int num_envs() const { return static_cast<int>(envs_.size()); }
  int threads() const { return pool_.threads(); }
  int observation_size() const { return envs_.front()->observation_size(); }
  int action_size() const { return envs_.front()->action_size(); }
  const env::TrainingEnv& first() const { return *envs_.front(); }
  const EnvSpec& spec() const { return spec_; }

  /// Environment i starts from master seed seed + i (config seed + i when none is given
  /// and none was before; otherwise its stream continues).
  py::array_t<float> reset(std::optional<std::uint64_t> seed) {
    const int dim = observation_size();
    py::array_t<float> obs({static_cast<py::ssize_t>(num_envs()), static_cast<py::ssize_t>(dim)});
    float* out = obs.mutable_data();
    {
      py::gil_scoped_release unlocked;
      pool_.run(num_envs(), [&](int i) {
        const auto k = static_cast<std::size_t>(i);
        if (seed) seeds_[k].reseed(*seed + static_cast<std::uint64_t>(i));
        episode_seed_[k] = seeds_[k].draw();
        envs_[k]->reset(episode_seed_[k], Eigen::Map<Eigen::VectorXf>(
                                              out + static_cast<std::ptrdiff_t>(i) * dim, dim));
      });
    }
    started_ = true;
    return obs;
  }

  py::tuple step(const FloatArray& actions) {
    require_shape(actions, {num_envs(), action_size()}, "VecAuvEnv.step: actions");
    if (!started_) throw py::value_error("VecAuvEnv.step: expected reset() first");
    const int n = num_envs();
    const int dim = observation_size();
    const py::ssize_t rows = n;
    py::array_t<float> obs({rows, static_cast<py::ssize_t>(dim)});
    py::array_t<float> final_obs({rows, static_cast<py::ssize_t>(dim)});
    py::array_t<double> rewards(rows);
    py::array_t<bool> terminated(rows), truncated(rows), done(rows);
    float* obs_out = obs.mutable_data();
    float* final_out = final_obs.mutable_data();
    std::fill(final_out, final_out + static_cast<std::ptrdiff_t>(n) * dim, 0.0f);
    double* reward_out = rewards.mutable_data();
    bool* terminated_out = terminated.mutable_data();
    bool* truncated_out = truncated.mutable_data();
    bool* done_out = done.mutable_data();
    const float* in = actions.data();
    {
      py::gil_scoped_release unlocked;
      pool_.run(n, [&](int i) {
        const auto k = static_cast<std::size_t>(i);
        const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(i) * dim;
        Eigen::Map<Eigen::VectorXf> next(obs_out + row, dim);
        const rl::StepOutcome o =
            envs_[k]->step(Eigen::Map<const Eigen::VectorXf>(
                               in + static_cast<std::ptrdiff_t>(i) * action_size(), action_size()),
                           next);
        records_[k] = record_step(*envs_[k], o, episode_seed_[k]);
        reward_out[i] = o.reward;
        terminated_out[i] = o.terminated;
        truncated_out[i] = o.truncated;
        done_out[i] = o.done();
        if (!o.done()) return;
        std::copy(next.data(), next.data() + dim, final_out + row);
        episode_seed_[k] = seeds_[k].draw();
        envs_[k]->reset(episode_seed_[k], next);
      });
    }
    return py::make_tuple(obs, rewards, terminated, truncated, infos(final_obs, done));
  }

 private:
  static int checked_threads(int n, int threads) {
    if (n < 1 || n > kMaxVecEnvs)
      throw py::value_error("VecAuvEnv: n = " + std::to_string(n) + "; expected 1.." +
                            std::to_string(kMaxVecEnvs));
    if (threads < 1 || threads > kMaxThreads)
      throw py::value_error("VecAuvEnv: threads = " + std::to_string(threads) + "; expected 1.." +
                            std::to_string(kMaxThreads));
    return threads;
  }

  /// Gymnasium's vector infos: one array per key over the environments, the finished
  /// episodes' last observations under "final_observation" with the mask
  /// "_final_observation".
  py::dict infos(const py::array_t<float>& final_obs, const py::array_t<bool>& done) const {
    const py::ssize_t n = num_envs();
    auto column = [&](auto field) {
      using T = decltype(field(records_.front()));
      py::array_t<T> a(n);
      for (py::ssize_t i = 0; i < n; ++i)
        a.mutable_at(i) = field(records_[static_cast<std::size_t>(i)]);
      return a;
    };
    py::dict d;
    d["step"] = column([](const StepRecord& r) { return r.step; });
    py::list ends;
    for (const StepRecord& r : records_) ends.append(env::to_string(r.end));
    d["end"] = ends;
    d["reward_track"] = column([](const StepRecord& r) { return r.terms.track; });
    d["reward_avoid"] = column([](const StepRecord& r) { return r.terms.avoid; });
    d["reward_comm"] = column([](const StepRecord& r) { return r.terms.comm; });
    d["reward_terminal"] = column([](const StepRecord& r) { return r.terms.terminal; });
    d["snr_max_db"] = column([](const StepRecord& r) { return r.snr_max_db; });
    d["min_clearance"] = column([](const StepRecord& r) { return r.min_clearance; });
    d["distance_to_target"] = column([](const StepRecord& r) { return r.distance_to_target; });
    d["collision"] = column([](const StepRecord& r) { return r.collision; });
    d["out_of_bounds"] = column([](const StepRecord& r) { return r.out_of_bounds; });
    d["episode_seed"] = column([](const StepRecord& r) { return r.episode_seed; });
    d["final_observation"] = final_obs;
    d["_final_observation"] = done;
    return d;
  }

  EnvSpec spec_;
  std::vector<std::unique_ptr<env::TrainingEnv>> envs_;
  std::vector<EpisodeSeeds> seeds_;
  std::vector<std::uint64_t> episode_seed_;
  std::vector<StepRecord> records_;
  WorkerPool pool_;
  bool started_ = false;
};

/// What Env and VecEnv both report: the spaces of one of their environments and the config's
/// step limit.
template <class T>
void def_spaces(py::class_<T>& cls) {
  cls.def_property_readonly("observation_size", &T::observation_size)
      .def_property_readonly("action_size", &T::action_size)
      .def_property_readonly("action_low",
                             [](const T& t) { return float_array(t.first().action_low()); })
      .def_property_readonly("action_high",
                             [](const T& t) { return float_array(t.first().action_high()); })
      .def_property_readonly("observation_names",
                             [](const T& t) { return t.first().observation_names(); })
      .def_property_readonly("max_steps", [](const T& t) { return t.spec().config.env.max_steps; });
}

}  // namespace

void bind_env(py::module_& m) {
  py::class_<Env> env(m, "Env", "One environment of a config file (see auvplan.AuvEnv)");
  def_spaces(env);
  env.def(py::init<const std::string&, const std::optional<std::string>&, bool>(),
          py::arg("config"), py::arg("scenario") = py::none(), py::arg("generator") = false)
      .def("reset", &Env::reset, py::arg("seed") = py::none(), py::arg("episode_seed") = py::none())
      .def("step", &Env::step, py::arg("action"))
      .def("rollout", &Env::rollout, py::arg("actions"), py::arg("episode_seed"))
      .def("render", &Env::render, py::arg("width") = 640, py::arg("height") = 600)
      .def_property_readonly("dt", &Env::dt)
      .def_property_readonly("config_seed", &Env::config_seed)
      .def_property_readonly("episode_seed", &Env::episode_seed)
      .def_property_readonly("state", &Env::state)
      .def_property_readonly("config_text", &Env::config_text);

  py::class_<VecEnv> vec(m, "VecEnv",
                         "n environments stepped on C++ threads (see auvplan.VecAuvEnv)");
  def_spaces(vec);
  vec.def(py::init<int, const std::string&, const std::optional<std::string>&, bool,
                   std::optional<int>>(),
          py::arg("n"), py::arg("config"), py::arg("scenario") = py::none(),
          py::arg("generator") = false, py::arg("threads") = py::none())
      .def("reset", &VecEnv::reset, py::arg("seed") = py::none())
      .def("step", &VecEnv::step, py::arg("actions"))
      .def_property_readonly("num_envs", &VecEnv::num_envs)
      .def_property_readonly("threads", &VecEnv::threads);
}

}  // namespace auvplan::python
