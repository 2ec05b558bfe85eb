#!/usr/bin/env bash
# The exact commands that made the shipped weights in results/models/ (run from the repository
# root after `make build`; about 2 h on the 2-core machine, see README "Trained models").
set -euo pipefail
BIN=${BIN:-build/nasgrasp}
# 1. The physics-labelled simulated dataset (1200 scenes, 12 attempts each; ~11 min).
$BIN dataset generate --out runs/data/sim_v1 --scenes 1200 --seed 1 --jobs 2
# 2. Model II (paper's genome), RGB-D, 12 epochs (~35 min).
$BIN train --arch B,H,SE,L,A,H,SE,K --data sim:runs/data/sim_v1 --epochs 12 --batch 16 --lr 1e-3 \
  --seed 0 --split image:5:0 --out runs/train/model_ii_sim_v1
# 3. GG-CNN, depth only, one thread (run beside the others).
$BIN train --arch ggcnn --input depth --data sim:runs/data/sim_v1 --epochs 12 --batch 16 --lr 1e-3 \
  --seed 0 --split image:5:0 --threads 1 --out runs/train/ggcnn_sim_v1
# 4. GR-ConvNet, RGB-D, a much smaller budget (half the training split, 2 epochs: its steps are
#    ~6x slower than model II here).
$BIN train --arch grconvnet --data sim:runs/data/sim_v1 --epochs 2 --milestones 1 --fraction 0.5 --batch 16 --lr 1e-3 \
  --seed 0 --split image:5:0 --out runs/train/grconvnet_sim_v1
mkdir -p results/models
cp runs/train/model_ii_sim_v1/model.pt results/models/model_ii.pt
cp runs/train/ggcnn_sim_v1/model.pt results/models/ggcnn.pt
cp runs/train/grconvnet_sim_v1/model.pt results/models/grconvnet.pt
