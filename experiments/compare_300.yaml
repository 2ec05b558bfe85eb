# Each detector's grasps on the same 300 trials (the 10 target objects x 30 poses), executed as
# predicted (planner: off: no finger check, the TCP at the grasp's own pixel, as the paper's
# robot ran them) and with the planner (planner: on: the finger check over the ranked grasps,
# the TCP moved to the middle of what lies on the closing line). 300 trials a detector let
# `check --compare` separate a few points: docs/results.md. Poses of seed 41, which no other
# experiment draws. Run: nasgrasp run experiments/compare_300.yaml --jobs 2
name: compare_300
seed: 41
detectors:
  - {name: model_ii,               model: ../results/models/model_ii.pt, planner: off}
  - {name: model_ii_planner,       model: ../results/models/model_ii.pt, planner: on}
  - {name: ggcnn,                  model: ../results/models/ggcnn.pt, planner: off}
  - {name: ggcnn_planner,          model: ../results/models/ggcnn.pt, planner: on}
  - {name: grconvnet,              model: ../results/models/grconvnet.pt, planner: off}
  - {name: grconvnet_planner,      model: ../results/models/grconvnet.pt, planner: on}
  - {name: ggcnn_released,         torchscript: ../results/models/ggcnn_cornell_released/ggcnn_cornell.pt, preset: ggcnn, planner: off}
  - {name: ggcnn_released_planner, torchscript: ../results/models/ggcnn_cornell_released/ggcnn_cornell.pt, preset: ggcnn, planner: on}
  - {name: antipodal,              baseline: antipodal, planner: off}
  - {name: antipodal_planner,      baseline: antipodal, planner: on}
  - {name: hint,                   baseline: hint}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true}}
trial: {force_limit_n: 40, lift_height_m: 0.20, hold_time_s: 1.0}
objects:
  - {name: carton,    poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: can,       poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: bottle,    poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: mug,       poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: banana,    poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: hammer,    poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: ball,      poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: remote,    poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: toy_block, poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: cup,       poses: random, count: 30, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: failures}
