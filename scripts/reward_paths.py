#!/usr/bin/python3
"""What the avoidance term (18) can pay for: returns of scripted paths (issue 11, point 2).

A waypoint pilot flies the vehicle of a config through the paper scenario along a family of
paths from the start to the target: one through the column C3 (the obstacle nearest the
straight line) and detours that pass it at growing clearance. Contacts do not end an episode
and no terminal penalty is paid, the setting of configs/experiments/reward_terms.yaml, so
the only thing against driving through C3 is (18). For each path it sums the tracking term
K1 (7) and the raw parallax sum of (18) in degrees (K2 = 1), undiscounted and discounted by
the learner's gamma, and prints the break-even K2: the weight above which the detour's
return beats the path through the obstacle. No K2 below it can make a learner go round.

  PYTHONPATH=build/python /usr/bin/python3 scripts/reward_paths.py [--config configs/paper.yaml]
"""

import argparse
import csv
import math
import os
import re
import sys
import tempfile

import numpy as np
import yaml

import auvplan


def analysis_config(config_path, too_near="unseen"):
    """The config with K2 = 1 on degrees, no terminal penalties, contacts not ending, and
    cameras.too_near as given."""
    text = open(config_path).read()
    if re.search(r"^cameras:", text, flags=re.M):
        text = re.sub(r"^cameras:\n", f"cameras:\n  too_near: {too_near}\n", text, flags=re.M)
    else:
        text += f"\ncameras:\n  too_near: {too_near}\n"
    base = os.path.dirname(os.path.abspath(config_path))
    text = re.sub(r"^scenario: (\S+)", lambda m: "scenario: " + os.path.join(base, m.group(1)),
                  text, flags=re.M)
    text = re.sub(r"^  k2: \S+", "  k2: 1\n  angle_unit: degrees", text, flags=re.M)
    text = re.sub(r"^  (collision|bounds)_penalty: \S+", r"  \1_penalty: 0", text, flags=re.M)
    text = re.sub(r"^env:\n", "env:\n  terminate_on_collision: false\n"
                  "  terminate_out_of_bounds: false\n  max_steps: 2000\n", text, flags=re.M)
    f = tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False)
    f.write(text)
    f.close()
    return f.name


def scenario_of(config_path):
    rel = yaml.safe_load(open(config_path))["scenario"]
    return os.path.join(os.path.dirname(os.path.abspath(config_path)), rel)


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def fly(env, waypoints, target, gamma, snr_threshold_db, speed, steps=None):
    """Pilot: body-frame PD on the next waypoint, yaw facing it; returns the path's sums and
    appends (x, y, clearance, (18) in degrees, contact) per step to `steps` if given."""
    low, high = env.action_space.low, env.action_space.high
    sums = dict(track=0.0, avoid=0.0, track_disc=0.0, avoid_disc=0.0, steps=0, contact_steps=0,
                min_clearance=math.inf, length=0.0, comm=0.0, comm_disc=0.0, above=0)
    obs, info = env.reset(options={"episode_seed": 1})
    eta, nu = np.asarray(info["eta"]), np.asarray(info["nu"])
    wp = 0
    discount = 1.0
    while sums["steps"] < env.max_steps:
        goal = np.asarray(waypoints[wp])
        err = goal - eta[:3]
        if wp + 1 < len(waypoints) and np.linalg.norm(err) < 0.5:
            wp += 1
            continue
        psi = eta[3]
        c, s = math.cos(psi), math.sin(psi)
        e_body = np.array([c * err[0] + s * err[1], -s * err[0] + c * err[1], err[2]])
        yaw_err = wrap(math.atan2(err[1], err[0]) - psi) if np.linalg.norm(err[:2]) > 0.3 else 0.0
        # Speed limited to `speed` so every path is flown alike.
        v_des = e_body * min(1.0, speed / max(np.linalg.norm(e_body), 1e-9))
        tau = np.array([40 * (v_des[0] - nu[0]), 40 * (v_des[1] - nu[1]),
                        40 * (v_des[2] - nu[2]), 30 * yaw_err - 20 * nu[3]])
        obs, r, term, trunc, info = env.step(np.clip(tau, low, high).astype(np.float32))
        new_eta = np.asarray(info["eta"])
        sums["length"] += float(np.linalg.norm(new_eta[:3] - eta[:3]))
        eta, nu = new_eta, np.asarray(info["nu"])
        sums["track"] += info["reward_track"]
        sums["avoid"] += info["reward_avoid"]
        sums["comm"] += info["reward_comm"]
        sums["comm_disc"] += discount * info["reward_comm"]
        sums["above"] += info["snr_max_db"] >= snr_threshold_db
        sums["track_disc"] += discount * info["reward_track"]
        sums["avoid_disc"] += discount * info["reward_avoid"]
        discount *= gamma
        sums["steps"] += 1
        sums["contact_steps"] += bool(info["collision"])
        sums["min_clearance"] = min(sums["min_clearance"], info["min_clearance"])
        if steps is not None:
            steps.append((eta[0], eta[1], info["min_clearance"], -info["reward_avoid"],
                          int(bool(info["collision"]))))
        if term or trunc:
            break
    return sums


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--config", default="configs/paper.yaml")
    ap.add_argument("--scenario", help="instead of the config's own")
    ap.add_argument("--via", default="5,5,-3",
                    help="x,y,z: the point of the obstacle the first path drives through")
    ap.add_argument("--offsets", default="1.3,1.6,2,2.5,3",
                    help="m: horizontal offsets of the detours' waypoint from --via, each side")
    ap.add_argument("--over", type=float, help="z of a path over the obstacle")
    ap.add_argument("--gamma", type=float, default=0.99)
    ap.add_argument("--speed", type=float, default=0.5, help="m/s: the pilot's cruise speed")
    ap.add_argument("--profile", help="CSV file: every path's steps (x, y, clearance, (18) in"
                    " degrees at K2 = 1, contact), to see where along a path (18) is paid")
    ap.add_argument("--hold", help="s, comma-separated: also price (18) read through a hold,"
                    " max((18) now, e^(-dt/h) x the last held value), as a second table")
    ap.add_argument("--too-near", choices=["unseen", "saturate"], default="unseen",
                    help="cameras.too_near: how (18) reads an obstacle too near for a pair")
    args = ap.parse_args()
    cfg = analysis_config(args.config, args.too_near)
    try:
        env = auvplan.AuvEnv(cfg, scenario=args.scenario)
    finally:
        os.unlink(cfg)
    snr_threshold = yaml.safe_load(open(args.config))["reward"].get("snr_threshold_db", 25.0)
    scenario = yaml.safe_load(open(args.scenario or scenario_of(args.config)))
    start = np.asarray(scenario["start"]["position"], dtype=float)
    target = np.asarray(scenario["target"]["position"], dtype=float)
    via = np.array([float(v) for v in args.via.split(",")])
    line = (target - start)[:2] / np.linalg.norm((target - start)[:2])
    normal = np.array([-line[1], line[0], 0.0])
    paths = [("through the obstacle", [via, target])]
    for offset in (float(v) for v in args.offsets.split(",")):
        for side, sign in (("left", 1), ("right", -1)):
            paths.append((f"{side} of it, {offset} m off", [via + sign * offset * normal, target]))
    if args.over is not None:
        paths.append((f"over it (z = {args.over})", [np.array([via[0], via[1], args.over]), target]))
    profiles = {name: [] for name, _ in paths}
    rows = [(name, fly(env, wps, target, args.gamma, snr_threshold, args.speed, profiles[name]))
            for name, wps in paths]
    if args.profile:
        with open(args.profile, "w", newline="") as f:
            out = csv.writer(f)
            out.writerow(["path", "step", "x", "y", "clearance_m", "avoid_deg", "contact"])
            for name, steps in profiles.items():
                for k, (x, y, clearance, avoid, contact) in enumerate(steps):
                    out.writerow([name, k, f"{x:.4f}", f"{y:.4f}", f"{clearance:.4f}",
                                  f"{avoid:.4f}", contact])
    through = rows[0][1]
    print("| path | steps | length [m] | contact steps | min clearance [m] | sum K1 (7) |"
          " sum (18) [deg] | discounted: K1 (7) | (18) [deg] | break-even K2 | discounted |"
          " sum K3 (19) | discounted | steps above SNR_th |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for name, s in rows:
        def break_even(track, avoid):
            gain_avoid = s[avoid] - through[avoid]  # > 0 when the path sees less parallax
            loss_track = through[track] - s[track]
            if s is through:
                return "-"
            if gain_avoid <= 0:
                return "never" if loss_track > 0 else "0"
            return f"{max(0.0, loss_track / gain_avoid):.3g}"
        print(f"| {name} | {s['steps']} | {s['length']:.2f} | {s['contact_steps']} |"
              f" {s['min_clearance']:.2f} | {s['track']:.1f} | {s['avoid']:.0f} |"
              f" {s['track_disc']:.1f} | {s['avoid_disc']:.0f} |"
              f" {break_even('track', 'avoid')} | {break_even('track_disc', 'avoid_disc')} |"
              f" {s['comm']:.2f} | {s['comm_disc']:.2f} | {s['above'] / max(1, s['steps']):.2f} |")
    if args.hold:
        holds = [float(v) for v in args.hold.split(",")]
        dt = env.dt
        print()
        print("| path | sum (18) [deg] | " + " | ".join(f"held, h = {h:g} s" for h in holds) + " |")
        print("|---|---|" + "---|" * len(holds))
        for name, steps in profiles.items():
            sums = []
            for h in holds:
                decay, held, total = math.exp(-dt / h), 0.0, 0.0
                for _, _, _, avoid, _ in steps:
                    held = max(avoid, decay * held)
                    total += held
                sums.append(total)
            print(f"| {name} | {sum(st[3] for st in steps):.0f} | "
                  + " | ".join(f"{v:.0f}" for v in sums) + " |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
