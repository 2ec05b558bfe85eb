# The target trials (experiments/targets.yaml's seed and poses) seen through the realistic look
# (docs/sensor.md, "Appearance"): catalogue materials, a wood table, highlights, shadows, sRGB,
# ambient occlusion and colour noise. The shipped networks were trained on the plain frames, so
# this measures how much their grasps depend on the objects' flat colours.
# Run: nasgrasp run experiments/targets_realistic_look.yaml --jobs 2
name: targets_realistic_look
seed: 1
detectors:
  - {name: model_ii,  model: ../results/models/model_ii.pt}
  - {name: ggcnn_released, torchscript: ../results/models/ggcnn_cornell_released/ggcnn_cornell.pt, preset: ggcnn}
  - {name: antipodal, baseline: antipodal}
camera:
  position: [0.5, 0.0, 0.70]
  target: [0.5, 0.0, 0.0]
  noise: {enabled: true}
  shadows: true
  look: {textures: true, srgb: true, ambient_occlusion: 0.35, colour_noise: 2}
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
