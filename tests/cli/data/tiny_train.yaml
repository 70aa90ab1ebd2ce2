# A training config small enough for a CLI test: the paper's vehicle, sensors and
# reward on the paper scenario, with tiny networks and a few short episodes.
scenario: ../../../configs/scenarios/paper_sim.yaml
seed: 3
surface_grid: {sphere_n_lat: 4, sphere_n_lon: 6, column_n_theta: 6, column_n_z: 2, column_cap_rings: 0}
reward: {collision_penalty: 1000, bounds_penalty: 1000}
ddpg:
  actor_hidden: [16, 16]
  critic_hidden: [16, 16]
  batch_size: 16
  warmup_episodes: 1
  update_every: 5
  gradient_steps: 5
env: {max_steps: 40}
train:
  max_episodes: 4
  checkpoint_every_episodes: 2
