scenario: scenarios/paper_sim.yaml
seed: 0x10
train: {max_episode_steps: 010}
