# The distractor trials with the catalogue's hand-picked grasps (`hint`): what the physics and the
# grasp sequence allow when the grasp is right (the target: >= 9/10 per object). Same poses as
# distractors.yaml. Run: nasgrasp run experiments/distractors_hint.yaml --jobs 2
name: distractors_hint
seed: 2
detector: {baseline: hint}
camera: {position: [0.5, 0.0, 0.70], target: [0.5, 0.0, 0.0], noise: {enabled: true}}
trial: {force_limit_n: 40, lift_height_m: 0.20, hold_time_s: 1.0}
objects:
  - {name: thin_plate, poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: ring,       poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: star,       poses: random, count: 10, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: failures}
