# An external detector: the antipodal heuristic re-written in Python (examples/antipodal_detector.py),
# driven through `command:`, beside the C++ antipodal baseline on the same trials.
# Run: nasgrasp run examples/antipodal_python.yaml --jobs 2
name: antipodal_python
seed: 1
detectors:
  - {name: antipodal_cpp, baseline: antipodal}
  - {name: antipodal_py, command: "/usr/bin/python3 antipodal_detector.py", timeout_s: 30}
camera:
  position: [0.5, 0.0, 0.70]
  target: [0.5, 0.0, 0.0]
  noise: {enabled: true}
trial: {force_limit_n: 40, lift_height_m: 0.20, hold_time_s: 1.0}
objects:
  - {name: carton, poses: random, count: 3, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: mug,    poses: random, count: 3, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: banana, poses: random, count: 3, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: ball,   poses: random, count: 3, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: all}
