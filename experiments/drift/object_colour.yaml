# Drift source, swept over the 100 target trials (experiments/targets.yaml's poses) for every
# detector: the objects' colour, every target's colour turned round the hue circle with its
# saturation and value kept (camera.look.object_hue_turn_deg; nominal 0: the catalogue colours):
# the same parts made in another colour. Grey parts (the hammer's head, the remote) do not change.
# The depth image does not change, so the depth-only GG-CNNs and the antipodal heuristic are the
# control; model II and GR-ConvNet read the RGB too.
# Run: nasgrasp run experiments/drift/object_colour.yaml --jobs 2 (docs/experiments.md, "Sweeps").
name: drift_object_colour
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
sweep: {field: camera.look.object_hue_turn_deg, values: [0.0, 45.0, 90.0, 135.0, 180.0]}
