scenario: scenarios/paper_sim.yaml
survey: {points_per_buoy: 40000}
ddpg: {replay_capacity: 9223372036854775807, batch_size: 2147483647, actor_hidden: [1000000000]}
surface_grid: {sphere_n_lat: 100000, sphere_n_lon: 100000}
