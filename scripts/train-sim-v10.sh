#!/usr/bin/env bash
# Trains model II, GG-CNN and GR-ConvNet on the 5,000-scene sim_v10 set, two seeds each, with
# the budget and recipe of scripts/train-shipped-models.sh (24 epochs, object-wise split, fold 0
# validates, the best epoch by its accuracy kept). Two trainings run at a time, one thread each.
# Resumable: every epoch is checkpointed, so rerunning this same command after a kill (or the end
# of a session) continues each run where it stopped and skips the finished ones. Each run's log
# is RUNS/NAME.log, its progress line in it. Run from the repository root after `make build`.
#   scripts/train-sim-v10.sh            # all six runs
#   scripts/train-sim-v10.sh --status   # where each run stands
set -euo pipefail
BIN=${BIN:-build/nasgrasp}
DATA=${DATA:-/var/tmp/nasgrasp/sim_v10}
RUNS=${RUNS:-/var/tmp/nasgrasp/train_v10}
SCENES=${SCENES:-5000}
EPOCHS=${EPOCHS:-24}

# Epochs finished by a run folder (0 when it has none).
epochs_done() {
  [ -f "$1/state.json" ] || { echo 0; return; }
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["epoch"] + 1)' "$1/state.json"
}

if [ "${1:-}" = "--status" ]; then
  for name in model_ii_s0 model_ii_s1 ggcnn_s0 ggcnn_s1 grconvnet_s0 grconvnet_s1; do
    echo "$name: $(epochs_done "$RUNS/$name")/$EPOCHS epochs"
  done
  exit 0
fi

# The set must be whole: a run's config names the folder, not its content, so training on a
# partial set and resuming on the full one would mix two datasets in one run.
scenes=$(find "$DATA/_done" -maxdepth 1 -type f 2>/dev/null | wc -l)
if [ "$scenes" -lt "$SCENES" ]; then
  echo "$DATA holds $scenes of $SCENES scenes; finish it first with:" >&2
  echo "  $BIN dataset generate --out $DATA --scenes $SCENES --seed 1 --jobs 2 --textures" >&2
  exit 2
fi

COMMON=(--depth-scaling support --data "sim:$DATA" --epochs "$EPOCHS" --batch 16 --lr 1e-3
        --split object:5:0 --threads 1)
mkdir -p "$RUNS"

# train NAME ARGS...: one run, resumed where it stopped, skipped when finished.
train() {
  local name=$1 out=$RUNS/$1
  shift
  if [ "$(epochs_done "$out")" -ge "$EPOCHS" ]; then
    echo "$name: finished ($EPOCHS epochs)"
    return
  fi
  echo "$name: training (log $out.log)"
  "$BIN" train "$@" "${COMMON[@]}" --out "$out" --resume >> "$out.log" 2>&1
}

lane() {
  local seed=$1
  train "model_ii_s$seed" --arch B,H,SE,L,A,H,SE,K --seed "$seed"
  train "ggcnn_s$seed" --arch ggcnn --input depth --seed "$seed"
  train "grconvnet_s$seed" --arch grconvnet --network-size 112 --seed "$seed"
}

lane 0 &
lane 1 &
wait
