# Drift source, swept over the 100 target trials (experiments/targets.yaml's poses) for every
# detector: Object mass: every target given the same mass (nominal 0: each its own, 0.04 to 0.35 kg).
# Run: nasgrasp run experiments/drift/object_mass.yaml --jobs 2 (docs/experiments.md, "Sweeps").
name: drift_object_mass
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
# Nominal first (0: each object's own mass; the drift tolerance is measured from the first
# value), then heavier: 1, 2 and 4 kg ask more of the grip's friction (at 4 kg the weight, 39 N,
# nears a pad's 40 N limit), and far more of an off-centre grasp's resistance to turning.
sweep: {field: 'objects[*].mass_kg', values: [0.0, 1.0, 2.0, 4.0]}
