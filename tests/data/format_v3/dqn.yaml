# As ddpg.yaml (see there), with the DQN baseline.
scenario: ../../../configs/scenarios/paper_sim.yaml
seed: 3
method: dqn
surface_grid: {sphere_n_lat: 4, sphere_n_lon: 6, column_n_theta: 6, column_n_z: 2, column_cap_rings: 0}
env: {observation: general}
reward: {collision_penalty: 1000, bounds_penalty: 1000}
dqn:
  action_levels: [3, 1, 3, 3]
  hidden: [16, 16]
  batch_size: 16
  warmup_steps: 20
  epsilon: {start: 1.0, end: 0.05, decay_steps: 100}
train:
  max_episodes: 4
  max_env_steps: 100
  max_episode_steps: 40
