# Drift source, swept over the 100 target trials for every detector: the light's colour
# temperature, with the camera's white balance left at daylight (D65). Seen by such a camera a
# black body of T kelvin scales red, green and blue by its sRGB white point relative to D65's,
# normalised to green: 5000 K (1.12, 1, 0.90), 4000 K (1.22, 1, 0.78), 3000 K (1.42, 1, 0.59)
# (Charity's blackbody table: #ffe4ce, #ffd1a3, #ffb46b). Nominal: 6500 K, gains (1, 1, 1).
# Run: nasgrasp run experiments/drift/light_colour.yaml --jobs 2 (docs/experiments.md, "Sweeps").
name: drift_light_colour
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
sweep: {field: camera.look.white_balance, values: [[1.0, 1.0, 1.0], [1.12, 1.0, 0.90], [1.22, 1.0, 0.78], [1.42, 1.0, 0.59]]}
