# The GG-CNN authors' released weights (trained on real Cornell images) on the 100 target trials,
# through TorchScript, seen by the cornell_kinect camera preset (sim/render/camera.h; the same 100 poses).
# The files: results/models/ggcnn_cornell_released/README.md. Fields: docs/experiments.md.
# The grasp centre moves to the middle of what the oblique view sees (docs/experiments.md).
# Run: nasgrasp run experiments/ggcnn_released_cornell_kinect.yaml --jobs 2
name: ggcnn_released_cornell_kinect
seed: 1
detectors:
  - {name: ggcnn_released_ts, torchscript: ../results/models/ggcnn_cornell_released/ggcnn_cornell.pt, preset: ggcnn}
camera:
  preset: cornell_kinect
  noise: {enabled: true}
trial: {force_limit_n: 40, lift_height_m: 0.20, hold_time_s: 1.0, grasp_centre: view_middle}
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
outputs: {strips: all}
