# The paper's low-stiffness objects: 5 deformables x 10 poses, with a gentle grip (5 N per pad;
# each object's damage threshold is in objects/catalogue.yaml). The confusion matrix
# (confusion.png/.csv) shows success / damaged / slipped ... per object, as the paper's figure 9.
name: deformables
seed: 3
# model_ii executes its grasp as predicted, as the paper's robot did (planner: off: no finger
# check, the TCP at the grasp's own pixel); model_ii_planner is the same network with the
# harness's planner (finger check over its ranked grasps, centring on the closing line).
detectors:
  - {name: model_ii,         model: ../results/models/model_ii.pt, planner: off}
  - {name: model_ii_planner, model: ../results/models/model_ii.pt, planner: on}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true}}
trial: {force_limit_n: 5, lift_height_m: 0.20, hold_time_s: 1.0}
objects:
  - {name: sponge,      poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: bubble_wrap, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: tissue,      poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: plastic_box, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: paper_core,  poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: failures}
