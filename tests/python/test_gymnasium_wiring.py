"""With gymnasium importable, AuvEnv is a gymnasium.Env and its spaces are gymnasium Boxes.

Debian 12 has no gymnasium package, so this runs against a stand-in module with the two
names auvplan takes from it; it checks auvplan's wiring, not gymnasium itself."""

import os
import subprocess
import sys
import textwrap

from conftest import PAPER_CONFIG

STAND_IN = textwrap.dedent("""
    class Env:
        pass

    class _Spaces:
        class Box:
            def __init__(self, low, high, shape=None, dtype=None, seed=None):
                self.low, self.high, self.shape, self.dtype = low, high, shape, dtype

    spaces = _Spaces()
""")


def test_auvenv_uses_gymnasium_when_it_is_there(tmp_path):
    (tmp_path / "gymnasium.py").write_text(STAND_IN)
    script = textwrap.dedent(f"""
        import gymnasium, auvplan
        env = auvplan.AuvEnv({str(PAPER_CONFIG)!r})
        assert auvplan.HAVE_GYMNASIUM
        assert isinstance(env, gymnasium.Env)
        assert isinstance(env.action_space, gymnasium.spaces.Box)
        assert env.action_space.shape == (4,) and env.observation_space.shape == (13,)
        print("ok")
    """)
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), env.get("PYTHONPATH", "")])
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, env=env)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == "ok"
