"""Exports grasp networks written in PyTorch to TorchScript and ONNX for `nasgrasp`.

    /usr/bin/python3 examples/export_networks.py [--out examples/models] [--ggcnn-weights FILE]

Writes, for each network NAME:
  NAME.pt              TorchScript (torch.jit.trace), for `torchscript: NAME.pt` in an experiment file
  NAME.onnx            ONNX (opset 11), for `onnx: NAME.onnx`
  NAME.reference.json  with --test-networks: a fixed input and the PyTorch model's maps on it
                       (NAME.input.f32, NAME.maps.f32: raw float32, shapes in the JSON), so a test
                       can check that both exported files give the same maps as the Python model

Networks (examples/networks.py):
  grconvnet_style   a GR-ConvNet-style RGB-D network with seeded random weights (a template for
                    your own: train it, then export it the same way); preset `grconvnet`
  ggcnn_cornell     the GG-CNN authors' released weights (trained on real Cornell images), when
                    --ggcnn-weights names the state dict (default: the one in ../shared/models
                    beside the checkout or in /work/shared; skipped when there is none); preset `ggcnn`
  ggcnn_random      with --test-networks: GG-CNN with seeded random weights (its four maps as a
                    tuple, where grconvnet_style returns one 4-channel tensor), for the tests

Needs only Debian's python3-torch (no onnx package: torch.onnx.export writes the file itself).
"""
import argparse
import json
import os
import sys

import torch

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from networks import GGCNN, GRConvNetStyle  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
WEIGHTS_FILE = os.path.join("models", "ggcnn_cornell", "ggcnn_epoch_23_cornell_statedict.pt")
# ../shared beside the checkout, else the workplace's /work/shared (as the tests look for data)
DEFAULT_WEIGHTS = next((p for p in (os.path.join(HERE, "..", "..", "shared", WEIGHTS_FILE),
                                    os.path.join("/work/shared", WEIGHTS_FILE)) if os.path.exists(p)),
                       os.path.join(HERE, "..", "..", "shared", WEIGHTS_FILE))


def reference_input(channels, size):
    """A fixed input with structure (a raised disc on a ramp), the same on every machine."""
    ys, xs = torch.meshgrid(torch.linspace(-1, 1, size), torch.linspace(-1, 1, size), indexing="ij")
    disc = ((xs * xs + ys * ys) < 0.2).float()
    planes = [0.3 * xs - 0.5 * disc + 0.05 * torch.sin(7 * ys)]
    for c in range(1, channels):
        planes.append(0.4 * torch.cos((c + 2) * xs + ys) * (1 - 0.5 * disc))
    return torch.stack(planes).unsqueeze(0).contiguous()  # [1, C, S, S] float32


def maps_of(output):
    """[K, H, W] from a tuple of [1, 1, H, W] maps or one [1, K, H, W] tensor."""
    if isinstance(output, (tuple, list)):
        return torch.cat([o.reshape(1, -1, o.shape[-2], o.shape[-1]) for o in output], 1)[0]
    return output[0]


def export(model, name, channels, size, out_dir, output_names, reference):
    model.eval()
    x = reference_input(channels, size)
    with torch.no_grad():
        maps = maps_of(model(x)).contiguous()
        traced = torch.jit.trace(model, x)
    pt = os.path.join(out_dir, name + ".pt")
    onnx = os.path.join(out_dir, name + ".onnx")
    traced.save(pt)
    torch.onnx.export(model, x, onnx, opset_version=11, input_names=["input"], output_names=output_names)
    if not reference:
        print(f"export_networks: {name}: {pt}, {onnx}")
        return
    x.numpy().tofile(os.path.join(out_dir, name + ".input.f32"))
    maps.numpy().tofile(os.path.join(out_dir, name + ".maps.f32"))
    with open(os.path.join(out_dir, name + ".reference.json"), "w") as f:
        json.dump({"input": name + ".input.f32", "input_shape": list(x.shape),
                   "maps": name + ".maps.f32", "maps_shape": list(maps.shape),
                   "torchscript": name + ".pt", "onnx": name + ".onnx",
                   "parameters": sum(p.numel() for p in model.parameters())}, f, indent=1)
    print(f"export_networks: {name}: {pt}, {onnx} and the reference maps")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--out", default=os.path.join(HERE, "models"))
    parser.add_argument("--ggcnn-weights", default=DEFAULT_WEIGHTS)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--only", choices=["grconvnet_style", "ggcnn_cornell"])
    parser.add_argument("--test-networks", action="store_true")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    torch.set_num_threads(2)

    if args.only in (None, "grconvnet_style"):
        torch.manual_seed(args.seed)
        export(GRConvNetStyle(), "grconvnet_style", 4, 224, args.out, ["maps"], args.test_networks)
    if args.test_networks:
        torch.manual_seed(args.seed)
        export(GGCNN(), "ggcnn_random", 1, 300, args.out, ["quality", "cos2", "sin2", "width"], True)
    if args.only in (None, "ggcnn_cornell"):
        if not os.path.exists(args.ggcnn_weights):
            print(f"export_networks: no GG-CNN weights at {args.ggcnn_weights}: ggcnn_cornell skipped")
            return 0 if args.only is None else 1
        model = GGCNN()
        model.load_state_dict(torch.load(args.ggcnn_weights, map_location="cpu"))
        export(model, "ggcnn_cornell", 1, 300, args.out, ["quality", "cos2", "sin2", "width"], args.test_networks)
    return 0


if __name__ == "__main__":
    sys.exit(main())
