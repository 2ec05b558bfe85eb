#!/usr/bin/env bash
# Trains model II, GG-CNN and GR-ConvNet on the 5,000-scene sim_v10 set, two seeds each, with
# the budget and recipe of scripts/train-shipped-models.sh (24 epochs, object-wise split, fold 0
# validates, the best epoch by its accuracy kept). LANES=1 (the default) runs them one after the
# other at two LibTorch threads (model II: 1.02 steps/s, about 5 min an epoch). LANES=2 runs two
# at a time at one thread each, for machines with 32 GB or more: a model II run peaks at 12-13 GB
# resident (7 GB of it data), and two of them were killed for memory on a 24 GB machine.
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
LANES=${LANES:-1}

# Epochs finished by a run folder (0 when it has none).
epochs_done() {
  [ -f "$1/state.json" ] || { echo 0; return; }
  /usr/bin/python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["epoch"])' "$1/state.json"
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
        --split object:5:0 --threads $((3 - LANES)))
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

# run_one NET SEED: one network at one seed.
run_one() {
  case $1 in
    model_ii) train "model_ii_s$2" --arch B,H,SE,L,A,H,SE,K --seed "$2" ;;
    ggcnn) train "ggcnn_s$2" --arch ggcnn --input depth --seed "$2" ;;
    grconvnet) train "grconvnet_s$2" --arch grconvnet --network-size 112 --seed "$2" ;;
  esac
}

NETS=(model_ii ggcnn grconvnet)
if [ "$LANES" = 1 ]; then
  # Both seeds of a network before the next network: its spread is known first.
  for net in "${NETS[@]}"; do
    run_one "$net" 0
    run_one "$net" 1
  done
else
  for seed in 0 1; do
    (for net in "${NETS[@]}"; do run_one "$net" "$seed"; done) &
  done
  wait
fi
