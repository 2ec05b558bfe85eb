# Drift source, swept over the 100 target trials (experiments/targets.yaml's poses) for every
# detector: Camera calibration, orientation: the camera that takes the frames is turned this far
# about its own X axis from the pose the robot believes (nominal 0).
# Run: nasgrasp run experiments/drift/camera_pose_error_deg.yaml --jobs 2 (docs/experiments.md, "Sweeps").
name: drift_camera_pose_error_deg
seed: 1
detectors:
  - {name: model_ii,  model: ../../results/models/model_ii.pt}
  - {name: ggcnn,     model: ../../results/models/ggcnn.pt}
  - {name: grconvnet, model: ../../results/models/grconvnet.pt}
  - {name: ggcnn_released, torchscript: ../../results/models/ggcnn_cornell_released/ggcnn_cornell.pt, preset: ggcnn}
  - {name: antipodal, baseline: antipodal}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true}}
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
outputs: {strips: none}
# Nominal first, then 0.5, 1 and 2 degrees: at 0.70 m each degree moves the view 12 mm on the table.
sweep: {field: camera.pose_error_deg, values: [[0.0, 0.0, 0.0], [0.5, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]}
