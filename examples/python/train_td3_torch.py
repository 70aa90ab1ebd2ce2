#!/usr/bin/env python3
"""TD3 (Fujimoto et al., 2018) in PyTorch on auvplan.AuvEnv: the environment from Python,
the learner entirely outside auvplan. The settings follow the `ddpg` section of
configs/paper.yaml (128-128 networks, twin critics, policy delay 2, batch 128,
gamma 0.99, tau 0.005, learning rates 1e-4 / 1e-3, reward scale 0.01, potential-based
shaping on the target entries of the observation with scale 70), with Gaussian exploration
noise instead of the C++ trainer's Ornstein-Uhlenbeck process.

    PYTHONPATH=build/python python3 examples/python/train_td3_torch.py --minutes 3

prints one line per episode and, at the end, the deterministic policy's outcome on the
test episodes `auvplan evaluate --seed 1` would run. Debian's python3-torch is enough.
"""

import argparse
import time

import numpy as np
import torch
from torch import nn

import auvplan


def mlp(inputs, outputs, hidden=(128, 128), final=None):
    layers, width = [], inputs
    for h in hidden:
        layers += [nn.Linear(width, h), nn.ReLU()]
        width = h
    layers.append(nn.Linear(width, outputs))
    if final is not None:
        layers.append(final)
    return nn.Sequential(*layers)


class Replay:
    """Transitions in preallocated arrays; done marks a true terminal state only."""

    def __init__(self, capacity, obs_size, action_size):
        self.obs = np.zeros((capacity, obs_size), np.float32)
        self.next_obs = np.zeros((capacity, obs_size), np.float32)
        self.action = np.zeros((capacity, action_size), np.float32)
        self.reward = np.zeros((capacity, 1), np.float32)
        self.done = np.zeros((capacity, 1), np.float32)
        self.size, self.next, self.capacity = 0, 0, capacity

    def add(self, obs, action, reward, next_obs, done):
        i = self.next
        self.obs[i], self.action[i], self.reward[i] = obs, action, reward
        self.next_obs[i], self.done[i] = next_obs, done
        self.next = (i + 1) % self.capacity
        self.size = min(self.size + 1, self.capacity)

    def sample(self, rng, batch):
        i = rng.integers(0, self.size, size=batch)
        return [torch.from_numpy(a[i]) for a in
                (self.obs, self.action, self.reward, self.next_obs, self.done)]


class TD3:
    def __init__(self, obs_size, action_size, args):
        self.actor = mlp(obs_size, action_size, final=nn.Tanh())
        self.critics = nn.ModuleList(mlp(obs_size + action_size, 1) for _ in range(2))
        self.actor_target = mlp(obs_size, action_size, final=nn.Tanh())
        self.critic_targets = nn.ModuleList(mlp(obs_size + action_size, 1) for _ in range(2))
        self.actor_target.load_state_dict(self.actor.state_dict())
        self.critic_targets.load_state_dict(self.critics.state_dict())
        self.actor_opt = torch.optim.Adam(self.actor.parameters(), lr=1e-4)
        self.critic_opt = torch.optim.Adam(self.critics.parameters(), lr=1e-3)
        self.gamma, self.tau, self.args = args.gamma, 0.005, args
        self.updates = 0

    def act(self, obs):
        with torch.no_grad():
            return self.actor(torch.from_numpy(obs)).numpy()

    def update(self, batch):
        obs, action, reward, next_obs, done = batch
        with torch.no_grad():
            noise = (torch.randn_like(action) * 0.2).clamp(-0.5, 0.5)
            next_action = (self.actor_target(next_obs) + noise).clamp(-1, 1)
            pair = torch.cat([next_obs, next_action], 1)
            q_next = torch.min(*(c(pair) for c in self.critic_targets))
            target = reward + self.gamma * (1 - done) * q_next
        pair = torch.cat([obs, action], 1)
        critic_loss = sum(nn.functional.mse_loss(c(pair), target) for c in self.critics)
        self.critic_opt.zero_grad()
        critic_loss.backward()
        self.critic_opt.step()
        self.updates += 1
        if self.updates % 2:
            return
        actor_loss = -self.critics[0](torch.cat([obs, self.actor(obs)], 1)).mean()
        self.actor_opt.zero_grad()
        actor_loss.backward()
        self.actor_opt.step()
        with torch.no_grad():
            for net, target_net in ((self.actor, self.actor_target),
                                    (self.critics, self.critic_targets)):
                for p, tp in zip(net.parameters(), target_net.parameters()):
                    tp.mul_(1 - self.tau).add_(self.tau * p)


def potential(obs):
    """Phi(s) = -70 |target in the body frame| (ddpg.shaping of configs/paper.yaml)."""
    return -70.0 * float(np.linalg.norm(obs[:3]))


def evaluate(env, agent, scale, episodes):
    successes, returns = 0, []
    for i in range(episodes):
        obs, _ = env.reset(options={"episode_seed": auvplan.evaluation_seed(1, i)})
        total = 0.0
        while True:
            obs, reward, terminated, truncated, info = env.step(agent.act(obs) * scale)
            total += reward
            if terminated or truncated:
                break
        successes += info["end"] == "reached_target"
        returns.append(total)
    return successes / episodes, float(np.mean(returns))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--config", default="configs/paper.yaml")
    parser.add_argument("--minutes", type=float, default=3.0, help="training wall time")
    parser.add_argument("--max-steps", type=int, default=0, help="env steps, 0 = no limit")
    parser.add_argument("--warmup", type=int, default=5000, help="random-action steps first")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--gamma", type=float, default=0.99)
    parser.add_argument("--eval-episodes", type=int, default=5)
    parser.add_argument("--out", help="save the actor's state_dict here (.pt)")
    args = parser.parse_args()

    torch.manual_seed(args.seed)
    torch.set_num_threads(1)
    rng = np.random.default_rng(args.seed)
    env = auvplan.AuvEnv(args.config)
    scale = env.action_space.high
    obs_size, action_size = env.observation_space.shape[0], env.action_space.shape[0]
    agent = TD3(obs_size, action_size, args)
    replay = Replay(1_000_000, obs_size, action_size)

    start, steps, episode = time.perf_counter(), 0, 0
    obs, _ = env.reset(seed=args.seed)
    episode_return, episode_steps = 0.0, 0
    while time.perf_counter() - start < 60 * args.minutes:
        if args.max_steps and steps >= args.max_steps:
            break
        if steps < args.warmup:
            action = rng.uniform(-1, 1, action_size).astype(np.float32)
        else:
            action = np.clip(agent.act(obs) + rng.normal(0, 0.2, action_size), -1, 1)
            action = action.astype(np.float32)
        next_obs, reward, terminated, truncated, info = env.step(action * scale)
        shaped = reward + args.gamma * potential(next_obs) * (not terminated) - potential(obs)
        replay.add(obs, action, 0.01 * shaped, next_obs, float(terminated))
        obs, steps = next_obs, steps + 1
        episode_return += reward
        episode_steps += 1
        if steps >= args.warmup and replay.size >= 128:
            agent.update(replay.sample(rng, 128))
        if terminated or truncated:
            print(f"episode {episode:4d}  return {episode_return:9.1f}  steps {episode_steps:3d}  "
                  f"end {info['end']:<14}  env steps {steps:7d}  "
                  f"wall {time.perf_counter() - start:6.1f} s", flush=True)
            episode += 1
            obs, _ = env.reset()
            episode_return, episode_steps = 0.0, 0

    success, mean_return = evaluate(env, agent, scale, args.eval_episodes)
    print(f"evaluation: success {success:.2f}  mean return {mean_return:.1f}  over "
          f"{args.eval_episodes} test episodes; {episode} training episodes, {steps} env steps, "
          f"{agent.updates} gradient steps in {time.perf_counter() - start:.0f} s")
    if args.out:
        torch.save(agent.actor.state_dict(), args.out)


if __name__ == "__main__":
    main()
