#!/usr/bin/env python3
"""Drives a saved policy through auvplan.AuvEnv from Python, episode by episode, and checks
the outcome against auvplan.evaluate (what `auvplan evaluate` computes in C++).

    PYTHONPATH=build/python python3 examples/python/evaluate_policy.py \
        --policy data/paper_policy.auvpol --config configs/paper.yaml --episodes 5
"""

import argparse
import sys

import numpy as np

import auvplan


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--policy", default="data/paper_policy.auvpol")
    parser.add_argument("--config", default="configs/paper.yaml",
                        help="the config the policy was trained with")
    parser.add_argument("--scenario", help="scenario file (default: the config's)")
    parser.add_argument("--episodes", type=int, default=5)
    parser.add_argument("--seed", type=int, default=1, help="as `auvplan evaluate --seed`")
    args = parser.parse_args()

    policy = auvplan.load_policy(args.policy)
    env = auvplan.AuvEnv(args.config, scenario=args.scenario)
    if policy.observation_names != env.observation_names:
        sys.exit(f"{args.policy}: observes {policy.observation_names}; {args.config} gives "
                 f"{env.observation_names}")
    outcomes = []
    for i in range(args.episodes):
        obs, _ = env.reset(options={"episode_seed": auvplan.evaluation_seed(args.seed, i)})
        total, clearance = 0.0, np.inf
        while True:
            obs, reward, terminated, truncated, info = env.step(policy.act(obs))
            total += reward
            clearance = min(clearance, info["min_clearance"])
            if terminated or truncated:
                break
        outcomes.append(info["end"])
        print(f"episode {i}: {info['end']:<14} steps {info['step']:3d}  return {total:8.1f}  "
              f"closest pass {clearance:.2f} m  final SNR_max {info['snr_max_db']:.1f} dB")

    success = outcomes.count("reached_target") / len(outcomes)
    if args.scenario is None:
        print(f"success {success:.2f} over {len(outcomes)} episodes")
        return
    report = auvplan.evaluate(args.policy, scenario=args.scenario, episodes=args.episodes,
                              seed=args.seed)
    expected = [e["end"] for e in report["episodes"]]
    print(f"success {success:.2f} over {len(outcomes)} episodes; auvplan.evaluate: "
          f"{report['aggregate']['success_rate']:.2f}")
    if outcomes != expected:
        sys.exit(f"the Python loop ended {outcomes}, auvplan.evaluate {expected}")


if __name__ == "__main__":
    main()
