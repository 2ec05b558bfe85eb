#!/usr/bin/env bash
# The main job (`make run`): the paper's 100-trial target experiment with the shipped model II,
# in simulation, its grasps executed as predicted and with the planner on the same trials.
# Prints each success count out of 100 and where the report is. It shows what this
# build and the shipped model do: an earlier run folder is resumed only when it was made by the
# same build, experiment and model file (provenance.json); otherwise it is set aside and the
# trials run afresh.
set -euo pipefail
BUILD=${1:-build}
BIN="$BUILD/nasgrasp"
OUT=runs/targets
"$BIN" info
echo
if [ -f "$OUT/trials.csv" ] || [ -d "$OUT/parts" ]; then
  refusal=$(mktemp)
  trap 'rm -f "$refusal"' EXIT
  if "$BIN" run experiments/targets.yaml --out "$OUT" --jobs "${JOBS:-2}" --resume 2> >(tee "$refusal" >&2); then
    echo
    echo "open $OUT/report.html (confusion matrix: $OUT/confusion.png, trials: $OUT/trials.csv)"
    exit 0
  fi
  wait  # for tee
  grep -qE "made by another build|different experiment|without provenance" "$refusal" || exit 2
  rm -rf "$OUT.stale"
  mv "$OUT" "$OUT.stale"
  echo "make run: $OUT was made by another build or model; kept as $OUT.stale, running afresh"
fi
"$BIN" run experiments/targets.yaml --out "$OUT" --jobs "${JOBS:-2}"
echo
echo "open $OUT/report.html (confusion matrix: $OUT/confusion.png, trials: $OUT/trials.csv)"
