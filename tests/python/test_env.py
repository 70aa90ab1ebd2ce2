"""AuvEnv against the Gymnasium API, the C++ environment and its own seeding."""

import csv

import numpy as np
import pytest

import auvplan
from conftest import PAPER_CONFIG, PAPER_SCENARIO, config_with


@pytest.fixture(scope="module")
def env():
    return auvplan.AuvEnv(PAPER_CONFIG)


def test_spaces_describe_the_observation_and_action(env):
    obs_space, act_space = env.observation_space, env.action_space
    assert obs_space.shape == (len(env.observation_names),) == (13,)
    assert obs_space.dtype == np.float32 and act_space.dtype == np.float32
    assert act_space.shape == (4,)
    # configs/paper.yaml: tau_max = [80, 80, 80, 40] (N, N, N, N m).
    np.testing.assert_array_equal(act_space.high, [80, 80, 80, 40])
    np.testing.assert_array_equal(act_space.low, [-80, -80, -80, -40])
    assert np.all(np.isinf(obs_space.low)) and np.all(np.isinf(obs_space.high))
    assert act_space.contains(act_space.sample())


def test_reset_and_step_have_the_gymnasium_signatures(env):
    obs, info = env.reset(seed=3)
    assert isinstance(info, dict) and "episode_seed" in info
    # configs/scenarios/paper_sim.yaml starts at rest at (0, 0, -3) heading 0.
    assert info["eta"] == (0.0, 0.0, -3.0, 0.0) and info["nu"] == (0.0, 0.0, 0.0, 0.0)
    assert obs.dtype == np.float32 and obs.shape == env.observation_space.shape
    out = env.step(np.zeros(4, np.float32))
    assert len(out) == 5
    obs, reward, terminated, truncated, info = out
    assert obs.dtype == np.float32 and obs.shape == (13,)
    assert isinstance(reward, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    for key in ("reward_track", "reward_avoid", "reward_comm", "reward_terminal", "snr_max_db",
                "min_clearance", "distance_to_target", "end", "eta", "nu", "step"):
        assert key in info, key
    # The reward is the sum of its terms, eq. (20).
    terms = info["reward_track"] + info["reward_avoid"] + info["reward_comm"] + info["reward_terminal"]
    assert reward == pytest.approx(terms, abs=1e-12)
    assert info["end"] == "running" and info["step"] == 1


def test_each_step_returns_a_new_array(env):
    obs0, _ = env.reset(seed=1)
    obs1 = env.step(np.zeros(4, np.float32))[0]
    keep = obs1.copy()
    env.step(np.full(4, 20, np.float32))
    np.testing.assert_array_equal(obs1, keep)
    assert obs0 is not obs1


def run_episode(env, seed, actions):
    obs, info = env.reset(seed=seed)
    trace = [obs]
    for a in actions:
        obs, r, te, tr, info = env.step(a)
        trace.append(obs)
        trace.append(np.array([r], np.float32))
        if te or tr:
            break
    return np.concatenate(trace), info["episode_seed"]


def test_one_seed_gives_one_episode_bit_for_bit():
    rng = np.random.default_rng(5)
    actions = rng.uniform(-60, 60, size=(120, 4)).astype(np.float32)
    a, seed_a = run_episode(auvplan.AuvEnv(PAPER_CONFIG), 11, actions)
    b, seed_b = run_episode(auvplan.AuvEnv(PAPER_CONFIG), 11, actions)
    assert seed_a == seed_b
    assert a.tobytes() == b.tobytes()
    c, seed_c = run_episode(auvplan.AuvEnv(PAPER_CONFIG), 12, actions)
    assert seed_c != seed_a and c.tobytes() != a.tobytes()


def test_reset_without_a_seed_continues_the_training_stream(env):
    _, info0 = env.reset(seed=21)
    _, info1 = env.reset()
    assert info0["episode_seed"] == auvplan.training_episode_seed(21, 0)
    assert info1["episode_seed"] == auvplan.training_episode_seed(21, 1)
    _, info = env.reset(options={"episode_seed": 7})
    assert info["episode_seed"] == 7


def test_truncated_at_the_step_limit_and_terminated_at_a_collision(tmp_path):
    short = config_with(tmp_path, PAPER_CONFIG, "max_steps: 800", "max_steps: 6")
    env = auvplan.AuvEnv(short, scenario=PAPER_SCENARIO)
    env.reset(seed=1)
    for k in range(6):
        _, _, terminated, truncated, info = env.step(np.zeros(4, np.float32))
        assert terminated is False
        assert truncated is (k == 5)
    assert info["end"] == "step_limit"
    with pytest.raises(ValueError, match="reset"):
        env.step(np.zeros(4, np.float32))
    # Full surge from the paper scenario's start runs into its obstacles or out of the
    # water: a true terminal state, which must not be reported as truncated.
    env = auvplan.AuvEnv(PAPER_CONFIG)
    env.reset(seed=1)
    for _ in range(env.max_steps):
        _, reward, terminated, truncated, info = env.step(np.array([80, 0, 0, 0], np.float32))
        if terminated or truncated:
            break
    assert terminated and not truncated
    assert info["end"] in ("collision", "out_of_bounds")
    assert info["reward_terminal"] < 0


def test_equals_the_cpp_environment_on_a_recorded_episode(tmp_path, cli):
    """`auvplan simulate` (the C++ env) records an episode; the Python env, stepped with the
    same actions from the same reset seed, reports the same state and reward to the bit."""
    rng = np.random.default_rng(9)
    # Actions that float32 holds exactly, so both sides apply the same wrench.
    actions = np.round(rng.uniform(-70, 70, size=(60, 4)) * 4) / 4
    actions[:, 3] = np.clip(actions[:, 3], -40, 40)
    path = tmp_path / "actions.csv"
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["tau_u", "tau_v", "tau_w", "tau_r"])
        w.writerows(actions.tolist())
    log_path = tmp_path / "episode.csv"
    cli("simulate", "--scenario", PAPER_SCENARIO, "--config", PAPER_CONFIG, "--actions", path,
        "--out", log_path, "--seed", 7)
    with open(log_path) as f:
        rows = list(csv.DictReader(f))
    env = auvplan.AuvEnv(PAPER_CONFIG, scenario=PAPER_SCENARIO)
    env.reset(options={"episode_seed": 7})
    steps = 0
    for k, a in enumerate(actions.astype(np.float32), start=1):
        _, reward, terminated, truncated, info = env.step(a)
        row = rows[k]
        assert float(row["reward"]) == reward
        for name, value in zip(("x", "y", "z", "psi"), info["eta"]):
            assert float(row[name]) == value, (k, name)
        for name, value in zip(("u", "v", "w", "r"), info["nu"]):
            assert float(row[name]) == value, (k, name)
        for term in ("track", "avoid", "comm", "terminal"):
            assert float(row["reward_" + term]) == info["reward_" + term]
        assert float(row["snr_max"]) == info["snr_max_db"]
        assert float(row["min_clearance"]) == info["min_clearance"]
        steps = k
        if terminated or truncated:
            break
    assert steps == len(rows) - 1


def test_rollout_equals_stepping_from_python():
    rng = np.random.default_rng(2)
    actions = rng.uniform(-50, 50, size=(80, 4)).astype(np.float32)
    env = auvplan.AuvEnv(PAPER_CONFIG)
    observations, rewards, k = env.rollout(actions, 123)
    env.reset(options={"episode_seed": 123})
    for i in range(k):
        obs, reward, *_ = env.step(actions[i])
        assert obs.tobytes() == observations[i].tobytes()
        assert reward == rewards[i]


def test_render_draws_the_scene_as_rgb(env):
    env.reset(seed=1)
    for _ in range(30):
        if any(env.step(np.array([30, 0, 0, 0], np.float32))[2:4]):
            break
    img = env.render(width=400, height=360)
    assert img.shape == (360, 400, 3) and img.dtype == np.uint8
    # Not blank: the scene has obstacles, buoys and a path in several colours.
    assert len(np.unique(img.reshape(-1, 3), axis=0)) > 20
    with pytest.raises(ValueError, match="300"):
        env.render(width=10, height=10)


def test_bad_actions_and_configs_raise_with_the_one_line_message(tmp_path, env):
    env.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(3,\); expected \(4,\)"):
        env.step(np.zeros(3, np.float32))
    bad = config_with(tmp_path, PAPER_CONFIG, "max_steps: 800", "max_steps: -5")
    with pytest.raises(auvplan.ConfigError) as caught:
        auvplan.AuvEnv(bad, scenario=PAPER_SCENARIO)
    message = str(caught.value)
    assert "\n" not in message
    assert str(bad) in message and "env.max_steps" in message
    with pytest.raises(auvplan.ConfigError, match="no_such_config.yaml: cannot open"):
        auvplan.AuvEnv(tmp_path / "no_such_config.yaml")
    with pytest.raises(auvplan.ConfigError, match="generator"):
        auvplan.AuvEnv(PAPER_CONFIG, generator=True)
