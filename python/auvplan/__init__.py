"""auvplan from Python: the environment of a config file with the Gymnasium API, n of them
stepped on C++ threads, saved policies, and the CLI's evaluate and simulate.

    import auvplan
    env = auvplan.AuvEnv(config="configs/paper.yaml")
    obs, info = env.reset(seed=1)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Errors from the library arrive as auvplan.ConfigError (a ValueError), auvplan.IoError (an
OSError) or auvplan.Error (a RuntimeError), each with the library's one-line message.
"""

from ._core import ConfigError, Error, IoError, evaluation_seed, training_episode_seed
from ._envs import AuvEnv, VecAuvEnv
from ._policy import Policy, evaluate, load_policy, simulate
from ._spaces import Box, HAVE_GYMNASIUM

__all__ = [
    "AuvEnv",
    "Box",
    "ConfigError",
    "Error",
    "HAVE_GYMNASIUM",
    "IoError",
    "Policy",
    "VecAuvEnv",
    "evaluate",
    "evaluation_seed",
    "load_policy",
    "simulate",
    "training_episode_seed",
]
