#!/usr/bin/env bash
# The paper's tables 4 (input modality) and 5 (RSC ablation) as one reproducible run: model II
# trained with each input and each RSC variant on the simulated dataset, SEEDS seeds each (one
# split for all: --split-seed 0), scored on the same held-out fold with both crops, written as
# Markdown with mean +- std.
#   scripts/tables-4-5.sh [DATA_DIR] [OUT_DIR]   (env: SEEDS, EPOCHS, FRACTION, NETWORK_SIZE, JOBS, BIN)
# The defaults fit the 2-core machine: the 224 px region resized to a 112 px input (a quarter of
# the arithmetic), 4 epochs on the whole training split, two trainings at a time on one thread
# each: about 2 min per training, 18 trainings. NETWORK_SIZE=224 is the paper's setting.
set -euo pipefail
DATA=${1:-runs/data/sim_v1}
OUT=${2:-runs/tables}
BIN=${BIN:-build/nasgrasp}
SEEDS=${SEEDS:-3}
EPOCHS=${EPOCHS:-4}
FRACTION=${FRACTION:-1}
NETWORK_SIZE=${NETWORK_SIZE:-112}
JOBS=${JOBS:-2}
mkdir -p "$OUT"
run_dir() { echo "$OUT/$(echo "$1" | tr ' ,/()+' '_______')_s$2"; }
train_all() {  # label, then train flags: every seed, JOBS at a time
  local label=$1; shift
  for seed in $(seq 0 $((SEEDS - 1))); do
    local dir; dir=$(run_dir "$label" "$seed")
    "$BIN" train --data "sim:$DATA" --epochs "$EPOCHS" --fraction "$FRACTION" --seed "$seed" --split-seed 0 \
      --split image:5:0 --network-size "$NETWORK_SIZE" --threads 1 --out "$dir" --resume "$@" > "$dir.log" 2>&1 &
    while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || true; done
  done
}
mean_std() {  # crop, models: "mean +- std" in percent
  local json mean std
  json=$("$BIN" eval --model "$2" --data "sim:$DATA" --split image:5:0 --crop "$1" --json)
  mean=$(echo "$json" | sed -n 's/^  "mean": \([^,]*\),*$/\1/p')
  std=$(echo "$json" | sed -n 's/^  "std": \([^,]*\),*$/\1/p')
  printf '%.1f +- %.1f' "$(echo "$mean * 100" | bc -l)" "$(echo "$std * 100" | bc -l)"
}
row() {  # label [label of the runs, when another row trained the same config]: one table row
  local models=""
  for seed in $(seq 0 $((SEEDS - 1))); do models="$models${models:+,}$(run_dir "${2:-$1}" "$seed")/model.pt"; done
  printf '| %s | %s | %s |\n' "$1" "$(mean_std center "$models")" "$(mean_std gt "$models")"
}
CONFIGS=("depth|--input depth" "RGB|--input rgb" "RGB-D|--input rgbd --rsc full"
         "convolution only|--rsc conv" "Swin only|--rsc swin" "removed|--rsc none")
for c in "${CONFIGS[@]}"; do
  # shellcheck disable=SC2086
  train_all "${c%%|*}" ${c#*|}
done
wait
for c in "${CONFIGS[@]}"; do
  for seed in $(seq 0 $((SEEDS - 1))); do
    dir=$(run_dir "${c%%|*}" "$seed")
    [ -f "$dir/model.pt" ] || { echo "training failed: see $dir.log" >&2; exit 1; }
  done
done
{
  echo "Model II on the simulated dataset, $SEEDS seeds, $EPOCHS epochs on $FRACTION of the training split,"
  echo "${NETWORK_SIZE} px network input; rectangle-metric accuracy (%) on the held-out fold (image:5:0),"
  echo "mean +- std over the seeds."
  echo
  echo "| table 4: input | centre crop | gt crop |"
  echo "|---|---|---|"
  row "depth"
  row "RGB"
  row "RGB-D"
  echo
  echo "| table 5: RSC blocks | centre crop | gt crop |"
  echo "|---|---|---|"
  row "full (Swin + conv)" "RGB-D"
  row "convolution only"
  row "Swin only"
  row "removed"
} | tee "$OUT/tables.md"
