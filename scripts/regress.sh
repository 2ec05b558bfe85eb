#!/usr/bin/env bash
# The regression gate (`make regress`): every "experiment baseline" line of the set file
# (default experiments/regress.txt) runs afresh into OUT/NAME and is checked against its baseline.
# Exit 0: no significant drop; 1: a significant drop in at least one; 2: an experiment or a
# baseline could not be used (the message names it). Usage: regress.sh [BUILD] [SET_FILE].
set -uo pipefail
BUILD=${1:-build}
SET=${2:-experiments/regress.txt}
BIN="$BUILD/nasgrasp"
OUT=${OUT:-runs/regress}
[ -f "$SET" ] || { echo "regress: $SET: no such set file" >&2; exit 2; }
[ -x "$BIN" ] || { echo "regress: $BIN: not built" >&2; exit 2; }
start=$SECONDS
worst=0
results=()
while read -r experiment baseline rest; do
  case "$experiment" in ''|'#'*) continue ;; esac
  if [ -z "$baseline" ] || [ -n "$rest" ]; then
    echo "regress: $SET: expected 'EXPERIMENT BASELINE', got '$experiment $baseline $rest'" >&2
    exit 2
  fi
  name=$(basename "$experiment" .yaml)
  t0=$SECONDS
  rm -rf "${OUT:?}/$name"
  echo "== $name against $baseline"
  if ! "$BIN" run "$experiment" --out "$OUT/$name" --jobs "${JOBS:-2}" --quiet; then
    echo "regress: $experiment did not run" >&2
    exit 2
  fi
  "$BIN" check "$OUT/$name" --baseline "$baseline"
  rc=$?
  [ "$rc" -ge 2 ] && exit 2
  [ "$rc" -gt "$worst" ] && worst=$rc
  results+=("$name: $([ "$rc" = 0 ] && echo ok || echo REGRESSED) ($((SECONDS - t0)) s)")
done < "$SET"
echo
printf '%s\n' "${results[@]}"
echo "regress: $([ "$worst" = 0 ] && echo "no significant drop" || echo "a significant drop") in $((SECONDS - start)) s"
exit "$worst"
