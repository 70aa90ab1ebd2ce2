"""Saved policies, and the CLI's evaluate and simulate."""

import json
import os

import numpy as np

from . import _core


class Policy:
    """A policy file written by `auvplan train` (or a run folder, with which=)."""

    def __init__(self, path, which=None):
        self._policy = _core.Policy(os.fspath(path), which)
        self.path = self._policy.path
        self.method = self._policy.method
        self.config = self._policy.config_text
        self.observation_names = list(self._policy.observation_names)
        self.observation_size = self._policy.observation_size

    def act(self, obs):
        """Deterministic actions (no exploration) in the env's units: obs of shape (n,)
        gives (4,), a batch (B, n) gives (B, 4)."""
        return self._policy.act(obs)


def load_policy(path, which=None):
    """The policy in `path`: a .auvpol file, or a run folder with which="final" or
    "best"."""
    return Policy(path, which)


def evaluate(policy, scenario=None, generator=None, episodes=1, seed=1, which=None):
    """What `auvplan evaluate` writes as metrics.json, as a dict: the deterministic policy
    for `episodes` episodes on a scenario file or on scenarios drawn from a config's
    generator section."""
    path = policy.path if isinstance(policy, Policy) else os.fspath(policy)
    text = _core.evaluate(path, None if scenario is None else os.fspath(scenario),
                          None if generator is None else os.fspath(generator),
                          int(episodes), int(seed), which)
    return json.loads(text)


def simulate(scenario, actions, config=None, seed=1, through_contact=False):
    """What `auvplan simulate` writes as its CSV: the vehicle from the scenario's start
    under actions (N x 4 commanded tau). Returns {"log": {column: array}, "end": reason,
    "steps": actions applied}."""
    header, values, end, steps = _core.simulate(
        os.fspath(scenario), np.asarray(actions, dtype=np.float64),
        None if config is None else os.fspath(config), int(seed), bool(through_contact))
    return {"log": {name: values[:, i] for i, name in enumerate(header)}, "end": end,
            "steps": steps}
