scenario: scenarios/paper_sim.yaml
"unknown\nkey\r\x01": 1
