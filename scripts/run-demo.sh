#!/usr/bin/env bash
# The main job (`make run`): the paper's 100-trial target experiment with the shipped model II,
# in simulation. Prints the success count out of 100 and where the report is.
set -euo pipefail
BUILD=${1:-build}
BIN="$BUILD/nasgrasp"
OUT=runs/targets
"$BIN" info
echo
if [ -f "$OUT/trials.csv" ] || [ -d "$OUT/parts" ]; then
  RESUME=--resume   # finish (or reuse) an earlier run of the same experiment
else
  RESUME=
fi
"$BIN" run experiments/targets.yaml --out "$OUT" --jobs "${JOBS:-2}" $RESUME
echo
echo "open $OUT/report.html (confusion matrix: $OUT/confusion.png, trials: $OUT/trials.csv)"
