# Unseen categories (paper table 8): a transparent glass (the depth sensor returns holes) and a
# flexible cable, 10 poses each. Fields: docs/experiments.md.
name: unseen
seed: 4
# model_ii executes its grasp as predicted, as the paper's robot did (planner: off: no finger
# check, the TCP at the grasp's own pixel); model_ii_planner is the same network with the
# harness's planner (finger check over its ranked grasps, centring on the closing line).
detectors:
  - {name: model_ii,         model: ../results/models/model_ii.pt, planner: off}
  - {name: model_ii_planner, model: ../results/models/model_ii.pt, planner: on}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true, transparent: holes}}
trial: {force_limit_n: 20, lift_height_m: 0.20, hold_time_s: 1.0}
objects:
  - {name: glass, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: cable, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: all}
