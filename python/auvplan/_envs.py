"""AuvEnv and VecAuvEnv: the C++ environments behind the Gymnasium API."""

import os

import numpy as np

from . import _core
from ._spaces import Box, EnvBase


def _path(p):
    return None if p is None else os.fspath(p)


def _observation_space(n):
    return Box(low=-np.inf, high=np.inf, shape=(n,), dtype=np.float32)


class AuvEnv(EnvBase):
    """The environment of a config file (configs/*.yaml), with the Gymnasium API.

    config: the config file. scenario: a scenario file to use instead of the config's own.
    generator: True draws a new scenario per episode from the config's generator section.

    reset(seed=s) starts the episode stream of master seed s (the config's seed when never
    given): episode e runs from env reset seed training_episode_seed(s, e), as `auvplan
    train` would. options={"episode_seed": k} starts from env reset seed k itself (what
    `auvplan simulate --seed k` and `auvplan evaluate` use).

    step's info holds every reward term of (20), SNR_max, the clearance to the nearest
    obstacle surface, the end reason ("running", "reached_target", "collision",
    "out_of_bounds", "step_limit", "non_finite") and the vehicle state eta, nu.
    terminated is a true terminal state (target, collision, bounds); truncated is the step
    limit env.max_steps.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 10}

    def __init__(self, config="configs/paper.yaml", scenario=None, generator=False,
                 render_mode="rgb_array"):
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"AuvEnv: render_mode {render_mode!r}; expected 'rgb_array' or None")
        self._env = _core.Env(os.fspath(config), _path(scenario), bool(generator))
        self.render_mode = render_mode
        self.observation_space = _observation_space(self._env.observation_size)
        self.action_space = Box(low=self._env.action_low, high=self._env.action_high,
                                shape=(self._env.action_size,), dtype=np.float32)
        self.observation_names = list(self._env.observation_names)
        self.max_steps = self._env.max_steps
        self.dt = self._env.dt

    def reset(self, *, seed=None, options=None):
        episode_seed = None if options is None else options.get("episode_seed")
        obs = self._env.reset(seed, episode_seed)
        eta, nu = self._env.state
        return obs, {"episode_seed": self._env.episode_seed, "eta": eta, "nu": nu}

    def step(self, action):
        return self._env.step(action)

    def rollout(self, actions, episode_seed):
        """Applies actions (N x 4) from reset(options={"episode_seed": episode_seed})
        inside C++: (observations k x n, rewards k, k), k stopping at the episode's end."""
        return self._env.rollout(actions, int(episode_seed))

    def render(self, width=640, height=600):
        """The scene from above with the path so far: height x width x 3 uint8 RGB."""
        if self.render_mode is None:
            return None
        return self._env.render(width, height)

    @property
    def config_text(self):
        """The config as the environment runs it (YAML)."""
        return self._env.config_text


class VecAuvEnv:
    """n AuvEnvs of one config stepped together on C++ threads (the GIL released).

    reset(seed=s) starts environment i from master seed s + i. An episode that ends is
    reset in the same step from its environment's next episode seed; step then returns the
    new episode's first observation, and infos["final_observation"][i] holds the old one's
    last where infos["_final_observation"][i] is True. Every other info key is an array
    over the environments of the step's values (AuvEnv's keys; "end" is a list).
    """

    def __init__(self, n, config="configs/paper.yaml", scenario=None, generator=False,
                 threads=None):
        self._vec = _core.VecEnv(int(n), os.fspath(config), _path(scenario), bool(generator),
                                 threads)
        self.num_envs = self._vec.num_envs
        self.threads = self._vec.threads
        self.single_observation_space = _observation_space(self._vec.observation_size)
        self.single_action_space = Box(low=self._vec.action_low, high=self._vec.action_high,
                                       shape=(self._vec.action_size,), dtype=np.float32)
        self.observation_space = Box(low=-np.inf, high=np.inf,
                                     shape=(self.num_envs, self._vec.observation_size),
                                     dtype=np.float32)
        self.action_space = Box(low=np.tile(self._vec.action_low, (self.num_envs, 1)),
                                high=np.tile(self._vec.action_high, (self.num_envs, 1)),
                                dtype=np.float32)
        self.observation_names = list(self._vec.observation_names)
        self.max_steps = self._vec.max_steps

    def reset(self, *, seed=None, options=None):
        if options:
            raise ValueError("VecAuvEnv.reset: no options are supported; expected None")
        return self._vec.reset(seed), {}

    def step(self, actions):
        return self._vec.step(actions)

    def close(self):
        pass
