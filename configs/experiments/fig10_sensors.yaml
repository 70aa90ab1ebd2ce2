# Fig. 10: distance (sonar) against parallax obstacle avoidance, without the SNR term
# ("the SNR is removed from the reward function"), and the vehicle's size: a narrow
# (1 m) and a wide (2 m) vehicle under both sensors. The width is the hull's
# (vehicle.hull.size[1]) and the horizontal camera baseline (cameras.baseline_h,
# cameras at the hull's sides); the sonar cannot see it (docs/MODEL.md, "Sonar").
# Each method observes only the sensors its vehicle carries (env.sensors): the parallax
# agents the two stereo pairs and no sonar, the sonar agents the sonar range and no camera.
name: fig10_sensors
title: "Fig. 10: sonar distance against binocular parallax, narrow and wide vehicles"
base_config: ../paper.yaml
seeds: 10
scenarios:
  - {name: paper_sim, file: ../scenarios/paper_sim.yaml}
evaluation: {episodes: 20, seed: 1, keep_episodes: 1, which: best}
methods:
  - name: parallax
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax H+V (paper's vehicle)"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv, comm: off, k3: 0}}
  - name: sonar
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), sonar distance (paper's vehicle)"
    overrides: {env: {sensors: {cameras_h: false, cameras_v: false, sonar: true}}, reward: {avoidance: sonar, comm: off, k3: 0}}
  - name: narrow_parallax
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax, 1 m wide"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv, comm: off, k3: 0},
                vehicle: {hull: {size: [0.46, 1.0, 0.25]}},
                cameras: {baseline_h: 1.0}}
  - name: narrow_sonar
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), sonar, 1 m wide"
    overrides: {env: {sensors: {cameras_h: false, cameras_v: false, sonar: true}}, reward: {avoidance: sonar, comm: off, k3: 0},
                vehicle: {hull: {size: [0.46, 1.0, 0.25]}},
                cameras: {baseline_h: 1.0}}
  - name: wide_parallax
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), parallax, 2 m wide"
    overrides: {env: {sensors: {cameras_h: true, cameras_v: true, sonar: false}}, reward: {avoidance: parallax_hv, comm: off, k3: 0},
                vehicle: {hull: {size: [0.46, 2.0, 0.25]}},
                cameras: {baseline_h: 2.0}}
  - name: wide_sonar
    label: "DDPG (ours: TD3, penalties, shaping, general obs., best snapshot), sonar, 2 m wide"
    overrides: {env: {sensors: {cameras_h: false, cameras_v: false, sonar: true}}, reward: {avoidance: sonar, comm: off, k3: 0},
                vehicle: {hull: {size: [0.46, 2.0, 0.25]}},
                cameras: {baseline_h: 2.0}}
claims:
  # Fig. 10(c)-(d): "the vision-based solution can safely avoid collision at a closer distance".
  - {metric: clean_min_clearance_m_min, lower: parallax, than: sonar, source: "Fig. 10(c)-(d)"}
  # Abstract and Section I: parallax improves "path lengths and control efforts" over distance.
  - {metric: success_path_length_m_mean, lower: parallax, than: sonar, source: "Abstract"}
  - {metric: success_energy_mean, lower: parallax, than: sonar, source: "Abstract"}
notes: >
  Fig. 10(e)-(h) is about sensor readings, not outcomes: the sonar reads the same for
  both widths while the parallax grows with the baseline (tested in tests/vision). Here
  the question is whether that changes behaviour: a wide vehicle under parallax should
  keep more clearance than under sonar, which ignores its width.
