#!/usr/bin/env bash
# The shipped experiments with candidate weights in place of one shipped network, without touching
# results/: each experiment file is copied to OUT/experiments with results/models/NET.pt replaced
# by MODEL (the other paths made absolute), then run into OUT/NAME; a rerun resumes. For choosing
# and reporting retrained networks (docs/retraining.md) before they ship.
#   scripts/evaluate-candidate.sh NET MODEL OUT [EXPERIMENT ...]
#   scripts/evaluate-candidate.sh model_ii /var/tmp/nasgrasp/train_v10/model_ii_s0/model.pt \
#     /var/tmp/nasgrasp/candidates/model_ii_s0 targets distractors
# Default experiments: targets distractors deformables unseen compare_300.
set -euo pipefail
[ $# -ge 3 ] || { sed -n 2,10p "$0" >&2; exit 2; }
NET=$1 MODEL=$(realpath "$2") OUT=$3
shift 3
EXPERIMENTS=("$@")
[ ${#EXPERIMENTS[@]} -gt 0 ] || EXPERIMENTS=(targets distractors deformables unseen compare_300)
BIN=${BIN:-build/nasgrasp}
ROOT=$(pwd)
[ -f "$MODEL" ] || { echo "$MODEL: no such model file" >&2; exit 2; }
[ -f "results/models/$NET.pt" ] || { echo "results/models/$NET.pt: no shipped network of that name" >&2; exit 2; }
mkdir -p "$OUT/experiments"
cp "$MODEL" "$OUT/$NET.pt"  # a run folder's model.pt changes while its training goes on
for e in "${EXPERIMENTS[@]}"; do
  src=experiments/$e.yaml
  [ -f "$src" ] || { echo "$src: no such experiment" >&2; exit 2; }
  sed -e "s#\.\./results/models/$NET\.pt#$(realpath "$OUT/$NET.pt")#g" -e "s#\.\./#$ROOT/#g" "$src" > "$OUT/experiments/$e.yaml"
  resume=(); [ -d "$OUT/$e" ] && resume=(--resume)
  "$BIN" run "$OUT/experiments/$e.yaml" --out "$OUT/$e" --jobs "${JOBS:-2}" "${resume[@]}"
done
