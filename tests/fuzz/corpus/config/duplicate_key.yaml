scenario: scenarios/paper_sim.yaml
seed: 1
seed: 2
