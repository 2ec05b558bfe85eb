#!/usr/bin/env bash
# The paper's tables 4 (input modality) and 5 (RSC ablation) as one reproducible run: model II
# trained with each input and each RSC variant on the simulated dataset, SEEDS seeds each, scored
# on the same held-out split (centre crop), written as Markdown with mean +- std.
#   scripts/tables-4-5.sh [DATA_DIR] [OUT_DIR]      (env: SEEDS, EPOCHS, FRACTION, BIN)
# Budget on the 2-core machine: about 4 min per training at EPOCHS=3 FRACTION=0.3 (7 x SEEDS runs).
set -euo pipefail
DATA=${1:-runs/data/sim_v1}
OUT=${2:-runs/tables}
BIN=${BIN:-build/nasgrasp}
SEEDS=${SEEDS:-3}
EPOCHS=${EPOCHS:-3}
FRACTION=${FRACTION:-0.3}
mkdir -p "$OUT"
row() {  # label, then train flags
  local label=$1; shift
  local models=""
  for seed in $(seq 0 $((SEEDS - 1))); do
    local dir="$OUT/$(echo "$label" | tr ' ,/' '___')_s$seed"
    "$BIN" train --data "sim:$DATA" --epochs "$EPOCHS" --fraction "$FRACTION" --seed "$seed" \
      --split image:5:0 --out "$dir" --resume "$@" > "$dir.log" 2>&1
    models="$models${models:+,}$dir/model.pt"
  done
  local json mean std
  json=$("$BIN" eval --model "$models" --data "sim:$DATA" --split image:5:0 --crop center --json)
  mean=$(echo "$json" | sed -n 's/^  "mean": \([^,]*\),*$/\1/p')
  std=$(echo "$json" | sed -n 's/^  "std": \([^,]*\),*$/\1/p')
  printf '| %s | %.1f +- %.1f |\n' "$label" "$(echo "$mean * 100" | bc -l)" "$(echo "$std * 100" | bc -l)"
}
{
  echo "Model II on the simulated dataset, $SEEDS seeds, $EPOCHS epochs on $FRACTION of the training split,"
  echo "rectangle-metric accuracy (%) on the held-out fold (image:5:0, centre crop)."
  echo
  echo "| table 4: input | accuracy |"
  echo "|---|---|"
  row "depth" --input depth
  row "RGB" --input rgb
  row "RGB-D" --input rgbd
  echo
  echo "| table 5: RSC blocks | accuracy |"
  echo "|---|---|"
  row "full (Swin + conv)" --rsc full
  row "convolution only" --rsc conv
  row "Swin only" --rsc swin
  row "removed" --rsc none
} | tee "$OUT/tables.md"
