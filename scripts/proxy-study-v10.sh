#!/usr/bin/env bash
# The proxy study of results/search on the 5,000-scene sim_v10 set: model II and 30 uniformly drawn
# architectures, each trained at the reference budget (a quarter of the training split, 6 epochs
# with the recipe's learning-rate steps, 224 px; the first 10 at a second seed for the seed
# ceiling) and at three cheaper budgets, and scored untrained by the zero-cost scores. One worker
# at the lowest priority (nice 19), so that it fills what a training beside it leaves idle.
# Resumable: rerunning this same command continues where it stopped. Run from the repository
# root after `make build`; the tables land in $OUT (proxy_validation.md) when every job is done.
#   scripts/proxy-study-v10.sh
set -euo pipefail
BIN=${BIN:-build/nasgrasp}
DATA=${DATA:-/var/tmp/nasgrasp/sim_v10}
OUT=${OUT:-/var/tmp/nasgrasp/proxy_study}
WORKERS=${WORKERS:-1}
exec nice -n 19 "$BIN" proxy-study --data "sim:$DATA" --split object:5:0 --archs 30 \
  --budget reference:fraction=0.25,epochs=6,size=224,decay,seeds=2,seed_archs=10 \
  --budget short:fraction=0.25,epochs=2,size=224 \
  --budget small:fraction=0.25,epochs=6,size=112,decay \
  --budget few:fraction=0.05,epochs=6,size=224,decay \
  --val-limit 300 --seed 1 --workers "$WORKERS" --out "$OUT" --resume
