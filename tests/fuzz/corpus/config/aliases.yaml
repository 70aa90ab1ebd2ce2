a: &a {k1: 1, k2: 2}
scenario: scenarios/paper_sim.yaml
reward: *a
ddpg: {actor_hidden: [16, 16], critic_hidden: [16, 16]}
