scenario: scenarios/paper_sim.yaml
? [a, b]
: 1
