#!/usr/bin/env bash
# The exact commands that made the shipped weights in results/models/ (run from the repository
# root after `make build`; about 1 h on the 2-core machine, see README "Results"). Steps 2 and 3
# ran side by side on one thread each, then step 4.
set -euo pipefail
BIN=${BIN:-build/nasgrasp}
# 1. The physics-labelled simulated dataset (1200 scenes, 12 attempts each; ~12 min). This is the
#    issue #6 generator: run this step with a build of commit ae32727 or earlier (today's generator
#    makes the issue #13 data; the retrained models of issue #14 will use that).
$BIN dataset generate --out runs/data/sim_v1 --scenes 1200 --seed 1 --jobs 2
# 2. Model II (paper's genome), RGB-D, depth as height above the table, 12 epochs (~20 min).
$BIN train --arch B,H,SE,L,A,H,SE,K --depth-scaling support --data sim:runs/data/sim_v1 --epochs 12 --batch 16 \
  --lr 1e-3 --seed 0 --split image:5:0 --threads 1 --out runs/train/model_ii_support
# 3. GR-ConvNet, RGB-D, on the 224 px region resized to 112 px (its steps at 224 px are ~6x
#    slower than model II's here), 12 epochs (~35 min).
$BIN train --arch grconvnet --depth-scaling support --network-size 112 --data sim:runs/data/sim_v1 --epochs 12 \
  --batch 16 --lr 1e-3 --seed 0 --split image:5:0 --threads 1 --out runs/train/grconvnet_support
# 4. GG-CNN, depth only, 12 epochs.
$BIN train --arch ggcnn --input depth --depth-scaling support --data sim:runs/data/sim_v1 --epochs 12 --batch 16 \
  --lr 1e-3 --seed 0 --split image:5:0 --threads 1 --out runs/train/ggcnn_support
mkdir -p results/models
cp runs/train/model_ii_support/model.pt results/models/model_ii.pt
cp runs/train/ggcnn_support/model.pt results/models/ggcnn.pt
cp runs/train/grconvnet_support/model.pt results/models/grconvnet.pt
