#!/usr/bin/env bash
# Fine-tunes the shipped model II on the real Cornell samples with 4-fold image-wise
# cross-validation and scores each fold's model on its held-out images only (both crops).
#   scripts/cornell-finetune.sh [CORNELL_DIR] [OUT_DIR]
# INIT (default the shipped model II) and DEPTH_SCALING (its depth scaling) pick the start.
set -euo pipefail
DATA=${1:-../shared/data/cornell}
OUT=${2:-runs/cornell_ft}
BIN=${BIN:-build/nasgrasp}
INIT=${INIT:-results/models/model_ii.pt}
DEPTH_SCALING=${DEPTH_SCALING:-support}
mkdir -p "$(dirname "$OUT")"
for fold in 0 1 2 3; do
  "$BIN" train --arch B,H,SE,L,A,H,SE,K --init "$INIT" --depth-scaling "$DEPTH_SCALING" --data "cornell:$DATA" \
    --split image:4:$fold --epochs 15 --milestones 10 --batch 4 --lr 1e-4 --seed 0 --out "$OUT/fold$fold" --resume \
    > "$OUT.fold$fold.log" 2>&1
done
for crop in gt center; do
  for fold in 0 1 2 3; do
    "$BIN" eval --model "$OUT/fold$fold/model.pt" --data "cornell:$DATA" --split image:4:$fold --crop $crop --json
  done
done | tee "$OUT.eval.json"
