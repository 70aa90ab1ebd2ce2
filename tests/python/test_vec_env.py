"""VecAuvEnv against n single AuvEnvs, autoreset included."""

import numpy as np
import pytest

import auvplan
from conftest import PAPER_CONFIG, PAPER_SCENARIO, config_with


@pytest.fixture(scope="module")
def short_config(tmp_path_factory):
    # Episodes of at most 25 steps, so that every environment resets within the test.
    return config_with(tmp_path_factory.mktemp("vec"), PAPER_CONFIG, "max_steps: 800",
                       "max_steps: 25")


@pytest.mark.parametrize("threads", [1, 2])
def test_equals_n_single_environments(short_config, threads):
    n, steps, seed = 3, 80, 40
    vec = auvplan.VecAuvEnv(n, short_config, scenario=PAPER_SCENARIO, threads=threads)
    singles = [auvplan.AuvEnv(short_config, scenario=PAPER_SCENARIO) for _ in range(n)]
    assert vec.threads == threads and vec.num_envs == n
    assert vec.observation_space.shape == (n, 13) and vec.action_space.shape == (n, 4)
    assert vec.single_action_space == singles[0].action_space
    obs, _ = vec.reset(seed=seed)
    for i, env in enumerate(singles):
        single_obs, _ = env.reset(seed=seed + i)
        assert single_obs.tobytes() == obs[i].tobytes()
    rng = np.random.default_rng(1)
    resets = 0
    for _ in range(steps):
        actions = rng.uniform(-80, 80, size=(n, 4)).astype(np.float32)
        obs, rewards, terminated, truncated, infos = vec.step(actions)
        assert obs.dtype == np.float32 and obs.shape == (n, 13)
        for i, env in enumerate(singles):
            o, r, te, tr, info = env.step(actions[i])
            assert rewards[i] == r and terminated[i] == te and truncated[i] == tr
            assert infos["reward_track"][i] == info["reward_track"]
            assert infos["end"][i] == info["end"]
            assert infos["episode_seed"][i] == info["episode_seed"]
            assert infos["_final_observation"][i] == (te or tr)
            if te or tr:
                resets += 1
                assert infos["final_observation"][i].tobytes() == o.tobytes()
                o, _ = env.reset()
            assert obs[i].tobytes() == o.tobytes()
    assert resets >= n * (steps // 25)


def test_bad_arguments_raise(short_config):
    with pytest.raises(ValueError, match="n = 0"):
        auvplan.VecAuvEnv(0, short_config, scenario=PAPER_SCENARIO)
    with pytest.raises(ValueError, match="threads = 0"):
        auvplan.VecAuvEnv(2, short_config, scenario=PAPER_SCENARIO, threads=0)
    vec = auvplan.VecAuvEnv(2, short_config, scenario=PAPER_SCENARIO)
    with pytest.raises(ValueError, match="reset"):
        vec.step(np.zeros((2, 4), np.float32))
    vec.reset(seed=1)
    with pytest.raises(ValueError, match=r"shape \(4,\); expected \(2, 4\)"):
        vec.step(np.zeros(4, np.float32))
