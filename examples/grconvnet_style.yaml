# A network written in PyTorch (examples/networks.py: GRConvNetStyle), exported by
# examples/export_networks.py to TorchScript and ONNX, run through both paths on the same trials.
# Its weights are seeded random ones (a template: train it, export it the same way), so expect
# few successes; what this shows is the path, and that both files give the same trials.
# Run: /usr/bin/python3 examples/export_networks.py && nasgrasp run examples/grconvnet_style.yaml
name: grconvnet_style
seed: 1
detectors:
  - {name: grconvnet_style_ts, torchscript: models/grconvnet_style.pt, preset: grconvnet}
  - {name: grconvnet_style_onnx, onnx: models/grconvnet_style.onnx, preset: grconvnet}
camera:
  position: [0.5, 0.0, 0.70]
  target: [0.5, 0.0, 0.0]
  noise: {enabled: true}
objects:
  - {name: carton, poses: random, count: 3, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
  - {name: mug,    poses: random, count: 3, x: [0.45, 0.55], y: [-0.05, 0.05], yaw: [-3.1416, 3.1416]}
outputs: {strips: all}
