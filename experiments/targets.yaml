# The paper's first robot experiment: 10 target objects x 10 positions and orientations.
# Fields: docs/experiments.md. Run: nasgrasp run experiments/targets.yaml --jobs 2
name: targets
seed: 1
# model_ii executes its grasp as predicted, as the paper's robot did (planner: off: no finger
# check, the TCP at the grasp's own pixel); model_ii_planner is the same network with the
# harness's planner (finger check over its ranked grasps, centring on the closing line).
detectors:
  - {name: model_ii,         model: ../results/models/model_ii.pt, planner: off}
  - {name: model_ii_planner, model: ../results/models/model_ii.pt, planner: on}
camera:
  position: [0.5, 0.0, 0.70]   # eye-to-hand, straight above the workspace
  target: [0.5, 0.0, 0.0]
  noise: {enabled: true}
trial: {force_limit_n: 40, lift_height_m: 0.20, hold_time_s: 1.0}
objects:
  - {name: carton,    poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: can,       poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: bottle,    poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: mug,       poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: banana,    poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: hammer,    poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: ball,      poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: remote,    poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: toy_block, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: cup,       poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: failures}
