# Drift source, swept over the 100 target trials for every detector: the objects' glossiness, the
# share of light every target reflects specularly (camera.look.object_gloss; nominal 0: matte): a
# coated, polished or wet surface. Its highlights brighten the RGB, and where they saturate the
# sensor (every channel at 250 or more) the depth returns nothing, as a stereo sensor's
# saturated pixels do (camera.noise.highlight_hole_probability 1, at every value).
# Run: nasgrasp run experiments/drift/object_gloss.yaml --jobs 2 (docs/experiments.md, "Sweeps").
name: drift_object_gloss
seed: 1
detectors:
  - {name: model_ii,  model: ../../results/models/model_ii.pt}
  - {name: ggcnn,     model: ../../results/models/ggcnn.pt}
  - {name: grconvnet, model: ../../results/models/grconvnet.pt}
  - {name: ggcnn_released, torchscript: ../../results/models/ggcnn_cornell_released/ggcnn_cornell.pt, preset: ggcnn}
  - {name: antipodal, baseline: antipodal}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true, highlight_hole_probability: 1.0}}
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
sweep: {field: camera.look.object_gloss, values: [0.0, 0.1, 0.25, 0.5, 1.0]}
