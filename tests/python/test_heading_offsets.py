"""scripts/heading_offsets.py on a hand-made step log whose answer is known."""

import importlib.util
import math

from conftest import SOURCE


def load():
    spec = importlib.util.spec_from_file_location(
        "heading_offsets", SOURCE / "scripts" / "heading_offsets.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_sideways_steps_and_blind_contacts_are_counted(tmp_path):
    # Five steps along +x: the first two facing +x, the next two facing +y (sideways, 90 deg
    # off), the last a standstill (not moving, not counted); the last two rows in contact, one
    # seeing the obstacle (theta_v > 0), one blind.
    rows = [  # x, psi, min_clearance, theta_h, theta_v
        (0.0, 0.0, 1.0, 0.1, 0.0),
        (0.1, 0.0, 0.5, 0.2, 0.0),
        (0.2, math.pi / 2, 0.2, 0.0, 0.0),
        (0.3, math.pi / 2, -0.1, 0.0, 0.3),
        (0.4, math.pi / 2, -0.2, 0.0, 0.0),
        (0.4, math.pi / 2, -0.2, 0.0, 0.0),
    ]
    path = tmp_path / "episode_000.csv"
    with open(path, "w") as f:
        f.write("k,x,y,psi,min_clearance,theta_h_C1,theta_v_C1\n")
        for k, (x, psi, clearance, th, tv) in enumerate(rows):
            f.write(f"{k},{x},0,{psi},{clearance},{th},{tv}\n")
    share, blind, contact = load().episode_stats(str(path), math.radians(45))
    assert share == 2 / 4  # of the 4 moving steps, the 2 from a sideways heading
    assert (blind, contact) == (2, 3)


def test_welch_p_values_by_hand():
    m = load()
    # Student's t with 18 degrees of freedom: two-sided p = 0.05 at t = 2.10092 (tables)
    assert abs(m.regularized_beta(9.0, 0.5, 18.0 / (18.0 + 2.10092 ** 2)) - 0.05) < 1e-5
    # equal variances and sizes: df = 2 (n - 1); x = (1, 2, 3), y = (4, 5, 6): t = -3 / sqrt(2/3),
    # df = 4, two-sided p = 0.0213 (t = 3.674 with 4 degrees of freedom)
    t, df, p = m.welch([1, 2, 3], [4, 5, 6])
    assert abs(t + 3 / math.sqrt(2 / 3)) < 1e-12 and abs(df - 4) < 1e-12
    assert abs(p - 0.02131) < 1e-4


def test_welch_of_constant_columns():
    m = load()
    # No spread in either column: equal means are no evidence (p = 1), different ones are
    # certain (t infinite, p = 0), as eval::welch_t_test decides them.
    assert m.welch([0.0, 0.0, 0.0], [0.0, 0.0]) == (0.0, 3.0, 1.0)
    t, df, p = m.welch([1.0, 1.0], [0.0, 0.0, 0.0])
    assert t == math.inf and df == 3.0 and p == 0.0
