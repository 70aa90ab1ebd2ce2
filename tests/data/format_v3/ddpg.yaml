# Runs written by auvplan before the one-codec redesign (commit aa45f1d), kept so that
# a later version is tested to resume them exactly (tests/runs/old_files_test.cpp).
# Regenerate only with that version:
#   git worktree add /tmp/old aa45f1d && (build it) && bash tests/data/format_v3/make.sh /tmp/old/build/apps/auvplan
# The training budget stops each run inside an episode, so its checkpoint holds an env
# snapshot mid-episode.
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
train:
  max_episodes: 4
  max_env_steps: 100
  max_episode_steps: 40
