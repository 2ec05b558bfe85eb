#!/usr/bin/env bash
# The exact commands that made the shipped weights in results/models/ (2026-12-17; run
# from the repository root after `make build`). The three trainings ran two at a time, one
# thread each; the times are from that run on the 2-core machine (docs/retraining.md has the
# logs' key figures).
set -euo pipefail
BIN=${BIN:-build/nasgrasp}
DATA=${DATA:-/var/tmp/nasgrasp/sim_v2}
RUNS=${RUNS:-/var/tmp/nasgrasp/train}
# 1. The sim_v2 dataset: procedural objects only (the experiments' objects are held out),
#    dense gantry labels. The models were trained on its first 968 scenes (0-967), which is what
#    this command makes (about 1 h with 2 jobs); --scenes 5000 continues the same run, and the
#    first 968 scenes stay the same. Its candidates were planned with the 2026-12-16 to 2026-12-17 footprint
#    rule (the two last flags; the trials use the 2026-12-17 rule, docs/experiments.md).
#    Labels depend on the physics too: the data the shipped weights saw was made by the code of
#    2026-12-17 (the weights are commit 7d9b3d9). Later physics changes relabel some grasps
#    (2026-12-17: objects touching in piles; 2026-12-21: the pads' rolling rows, physics_version
#    1 in _dataset.yaml), so this command with today's binary makes similar but not identical
#    data; a checkout of 7d9b3d9 is the closest code to the one that made it.
$BIN dataset generate --out "$DATA" --scenes 968 --seed 1 --jobs 2 --footprint-filter none --table-band-m 0
# Same budget for every network: 24 epochs, batch 16, Adam 1e-3 (x0.1 after epochs 12 and 18),
# object-wise split (fold 0 of 5 validates; the best epoch by its accuracy is kept), depth as
# height above the fitted table (works on the simulated and the real samples).
COMMON=(--depth-scaling support --data "sim:$DATA" --epochs 24 --batch 16 --lr 1e-3 --seed 0
        --split object:5:0 --threads 1)
# 2. Model II (the paper's genome), RGB-D, 224 px (~41 min).
$BIN train --arch B,H,SE,L,A,H,SE,K "${COMMON[@]}" --out "$RUNS/model_ii"
# 3. GG-CNN, depth only, 224 px (~54 min; its steps are limited by loading, not by the network).
$BIN train --arch ggcnn --input depth "${COMMON[@]}" --out "$RUNS/ggcnn"
# 4. GR-ConvNet, RGB-D, the 224 px region resized to 112 px (its steps at 224 px are ~6x slower
#    than model II's here).
$BIN train --arch grconvnet --network-size 112 "${COMMON[@]}" --out "$RUNS/grconvnet"
mkdir -p results/models
cp "$RUNS/model_ii/model.pt" results/models/model_ii.pt
cp "$RUNS/ggcnn/model.pt" results/models/ggcnn.pt
cp "$RUNS/grconvnet/model.pt" results/models/grconvnet.pt
