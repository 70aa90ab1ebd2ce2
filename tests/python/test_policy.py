"""load_policy, evaluate and simulate against the CLI."""

import json

import numpy as np
import pytest

import auvplan
from conftest import PAPER_CONFIG, PAPER_POLICY, PAPER_SCENARIO


@pytest.fixture(scope="module")
def policy():
    return auvplan.load_policy(PAPER_POLICY)


def test_policy_matches_its_config(policy):
    assert policy.method == "ddpg"
    assert policy.observation_names == auvplan.AuvEnv(PAPER_CONFIG).observation_names
    assert "observation: general" in policy.config


def test_act_is_deterministic_batched_and_in_the_box(policy):
    rng = np.random.default_rng(3)
    batch = rng.normal(size=(16, policy.observation_size)).astype(np.float32)
    actions = policy.act(batch)
    assert actions.shape == (16, 4) and actions.dtype == np.float32
    for i in range(16):
        assert policy.act(batch[i]).tobytes() == actions[i].tobytes()
    assert np.all(np.abs(actions) <= np.array([80, 80, 80, 40]))
    with pytest.raises(ValueError, match=r"shape \(13,\) or \(B, 13\)"):
        policy.act(np.zeros(5, np.float32))


def test_python_loop_reproduces_evaluate(policy):
    """The shipped policy driven from Python on evaluate's episodes gives evaluate's
    per-episode end, steps, return and path length."""
    report = auvplan.evaluate(PAPER_POLICY, scenario=PAPER_SCENARIO, episodes=2, seed=1)
    env = auvplan.AuvEnv(PAPER_CONFIG, scenario=PAPER_SCENARIO)
    for i, episode in enumerate(report["episodes"]):
        obs, info = env.reset(options={"episode_seed": auvplan.evaluation_seed(1, i)})
        steps, episode_return, length = 0, 0.0, 0.0
        position = np.array(info["eta"][:3])
        while True:
            obs, reward, terminated, truncated, info = env.step(policy.act(obs))
            steps += 1
            episode_return += reward
            here = np.array(info["eta"][:3])
            length += float(np.linalg.norm(here - position))
            position = here
            if terminated or truncated:
                break
        assert episode["end"] == info["end"]
        assert episode["steps"] == steps
        assert episode["episode_return"] == pytest.approx(episode_return, rel=1e-12)
        assert episode["path_length_m"] == pytest.approx(length, rel=1e-9)


def test_evaluate_equals_the_cli(tmp_path, cli):
    out = tmp_path / "eval"
    cli("evaluate", "--policy", PAPER_POLICY, "--scenario", PAPER_SCENARIO, "--episodes", 3,
        "--seed", 4, "--out", out)
    written = json.loads((out / "metrics.json").read_text())
    report = auvplan.evaluate(PAPER_POLICY, scenario=PAPER_SCENARIO, episodes=3, seed=4)
    assert report["aggregate"] == written["aggregate"]
    assert report["episodes"] == written["episodes"]
    with pytest.raises(auvplan.ConfigError, match="exactly one"):
        auvplan.evaluate(PAPER_POLICY)


def test_simulate_equals_the_cli(tmp_path, cli):
    actions = np.array([[40, 5.5, -12.25, 3], [40, 5.5, -12.25, 3], [80, -20, 10, -8.5]])
    path = tmp_path / "actions.csv"
    path.write_text("tau_u,tau_v,tau_w,tau_r\n" +
                    "".join(",".join(repr(v) for v in row) + "\n" for row in actions.tolist()))
    cli("simulate", "--scenario", PAPER_SCENARIO, "--config", PAPER_CONFIG, "--actions", path,
        "--out", tmp_path / "sim.csv", "--seed", 7)
    table = np.genfromtxt(tmp_path / "sim.csv", delimiter=",", names=True)
    run = auvplan.simulate(PAPER_SCENARIO, actions, config=PAPER_CONFIG, seed=7)
    assert run["steps"] == 3 and run["end"] == "running"
    assert list(run["log"]) == list(table.dtype.names)
    for name in table.dtype.names:
        np.testing.assert_array_equal(run["log"][name], table[name], err_msg=name)
    with pytest.raises(ValueError, match=r"\(N, 4\)"):
        auvplan.simulate(PAPER_SCENARIO, np.zeros((2, 3)))


def test_a_missing_policy_file_is_an_error():
    with pytest.raises((auvplan.IoError, auvplan.ConfigError), match="nothing.auvpol"):
        auvplan.load_policy("nothing.auvpol")
