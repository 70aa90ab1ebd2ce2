name: fuzz
base_config: ../paper.yaml
seeds: 2147483647
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
methods:
  - {name: a, overrides: {reward: {k3: 0}}}
  - {name: a, overrides: {reward: {k3: 0}, reward: {k3: 1}}}
