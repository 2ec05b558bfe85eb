# The tissue's hand-picked grasp at 20 N per pad (the target: no `unstable` outcome in 10 tissue
# trials at each of 5, 10, 20 and 40 N; 5 N is in deformables_hint_5n.yaml). Over its 8 N limit
# the grasp must end `damaged`. Run: nasgrasp run experiments/calibration/tissue_20n.yaml --jobs 2
name: tissue_20n
seed: 3
detector: {baseline: hint}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true}}
trial: {force_limit_n: 20, lift_height_m: 0.20, hold_time_s: 1.0}
objects:
  - {name: tissue, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: failures}
