# Calibration of the five deformables: the catalogue's hand-picked grasp at the
# deformables experiment's gentle 5 N per pad must succeed >= 9/10 on each object; the same
# grasps at 30 N (deformables_hint_30n.yaml) must damage every one. Same poses as
# ../deformables.yaml. Run: nasgrasp run experiments/calibration/deformables_hint_5n.yaml --jobs 2
name: deformables_hint_5n
seed: 3
detector: {baseline: hint}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true}}
trial: {force_limit_n: 5, lift_height_m: 0.20, hold_time_s: 1.0}
objects:
  - {name: sponge,      poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: bubble_wrap, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: tissue,      poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: plastic_box, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: paper_core,  poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: failures}
