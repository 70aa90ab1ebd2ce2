#!/usr/bin/python3
"""Where the cameras look while the vehicle moves: per run of an experiment folder, from the
kept test episode's step log (eval/episode_000.csv), the share of the moving steps whose heading
is more than --offset degrees off the direction of travel (the vehicle sways with its cameras
turned away), and of its contact steps (hull clearance < 0) how many see no obstacle in either
camera pair ((18) is 0 there). Used for docs/results/reward_terms_pool_saturate (issue 11,
point 2): the cameras see only ahead, so a vehicle that moves sideways can keep (18) at 0.

  /usr/bin/python3 scripts/heading_offsets.py /work/exp/reward_terms_pool_saturate [--offset 45]

Prints one line per method: per seed `seed:share/blind contact steps/contact steps`, then the
mean share and the totals; with --against METHOD, also Welch's two-sided t-test of the seeds'
shares against that method's.
"""

import argparse
import csv
import glob
import math
import os
import statistics

MOVING_M = 0.02  # m per step below which the direction of travel is not defined


def episode_stats(path, offset_rad):
    rows = list(csv.DictReader(open(path)))
    theta_columns = [k for k in rows[0] if k.startswith(("theta_h_", "theta_v_"))]
    moving = away = contact = blind = 0
    for a, b in zip(rows, rows[1:]):
        dx, dy = float(b["x"]) - float(a["x"]), float(b["y"]) - float(a["y"])
        if math.hypot(dx, dy) < MOVING_M:
            continue
        moving += 1
        off = (math.atan2(dy, dx) - float(a["psi"]) + math.pi) % (2 * math.pi) - math.pi
        away += abs(off) > offset_rad
    for r in rows:
        if float(r["min_clearance"]) < 0:
            contact += 1
            blind += all(float(r[k]) == 0 for k in theta_columns)
    return away / max(1, moving), blind, contact


def _beta_fraction(a, b, x):
    """Continued fraction of the incomplete beta function (modified Lentz)."""
    tiny = 1e-300
    c, d = 1.0, 1.0 - (a + b) * x / (a + 1.0)
    d = 1.0 / (d if abs(d) > tiny else tiny)
    h = d
    for m in range(1, 500):
        for num in (m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
                    -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))):
            d = 1.0 + num * d
            d = 1.0 / (d if abs(d) > tiny else tiny)
            c = 1.0 + num / (c if abs(c) > tiny else tiny)
            h *= d * c
        if abs(d * c - 1.0) < 1e-15:
            break
    return h


def regularized_beta(a, b, x):
    if x <= 0.0:
        return 0.0
    if x >= 1.0:
        return 1.0
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x)
                     + b * math.log1p(-x))
    if x < (a + 1.0) / (a + b + 2.0):
        return front * _beta_fraction(a, b, x) / a
    return 1.0 - front * _beta_fraction(b, a, 1.0 - x) / b


def welch(x, y):
    """Welch's t, its degrees of freedom and the two-sided p-value."""
    vx, vy = statistics.variance(x) / len(x), statistics.variance(y) / len(y)
    diff = statistics.mean(x) - statistics.mean(y)
    if vx + vy == 0.0:  # two constant columns, as eval::welch_t_test has them
        return (0.0 if diff == 0.0 else math.copysign(math.inf, diff)), len(x) + len(y) - 2.0, \
            (1.0 if diff == 0.0 else 0.0)
    t = diff / math.sqrt(vx + vy)
    df = (vx + vy) ** 2 / (vx ** 2 / (len(x) - 1) + vy ** 2 / (len(y) - 1))
    return t, df, regularized_beta(df / 2.0, 0.5, df / (df + t * t))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", help="an experiment's --out folder (its runs/ holds the run folders)")
    ap.add_argument("--offset", type=float, default=45.0, help="deg (default 45)")
    ap.add_argument("--against", help="method to test each other method's shares against")
    args = ap.parse_args()
    runs = glob.glob(os.path.join(args.folder, "runs", "*", "*", "seed_*", "eval",
                                  "episode_000.csv"))
    methods = sorted({p.split(os.sep)[-5] for p in runs})
    shares_of = {}
    for m in methods:
        cells, shares, blind_total, contact_total = [], [], 0, 0
        paths = [p for p in runs if p.split(os.sep)[-5] == m]
        for p in sorted(paths, key=lambda p: int(p.split(os.sep)[-3].split("_")[1])):
            share, blind, contact = episode_stats(p, math.radians(args.offset))
            cells.append(f"{p.split(os.sep)[-3].split('_')[1]}:{share:.2f}/{blind}/{contact}")
            shares.append(share)
            blind_total += blind
            contact_total += contact
        shares_of[m] = shares
        print(f"{m}: {' '.join(cells)}; mean share {sum(shares) / len(shares):.3f},"
              f" blind contact steps {blind_total} of {contact_total}")
    if args.against:
        for m in methods:
            if m != args.against:
                t, df, p = welch(shares_of[m], shares_of[args.against])
                print(f"{m} against {args.against}: Welch's t = {t:.2f}, df = {df:.1f},"
                      f" p = {p:.3f}")


if __name__ == "__main__":
    main()
