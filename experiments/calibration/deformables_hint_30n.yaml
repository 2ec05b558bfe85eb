# Calibration of the five deformables: the hand-picked grasps of
# deformables_hint_5n.yaml at 30 N per pad, where every object must end `damaged`.
# Run: nasgrasp run experiments/calibration/deformables_hint_30n.yaml --jobs 2
name: deformables_hint_30n
seed: 3
detector: {baseline: hint}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true}}
trial: {force_limit_n: 30, lift_height_m: 0.20, hold_time_s: 1.0}
objects:
  - {name: sponge,      poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: bubble_wrap, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: tissue,      poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: plastic_box, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: paper_core,  poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: failures}
