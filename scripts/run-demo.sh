#!/usr/bin/env bash
# The main job until batch experiments land (issue #8): the hand-picked top-down grasp of every
# catalogue target and distractor at three yaws, the primitives, the three reference cases
# (success, missed, unreachable), and one rendered RGB-D frame. Prints one line per trial and a
# summary; writes everything under runs/demo/.
set -euo pipefail
BUILD=${1:-build}
BIN="$BUILD/nasgrasp"
OUT=runs/demo
mkdir -p "$OUT"
: > "$OUT/trials.jsonl"
"$BIN" info
echo
total=0
successes=0
trial() {
  local label=$1; shift
  local json outcome reason
  json=$("$BIN" grasp "$@" --json)
  echo "$json" >> "$OUT/trials.jsonl"
  outcome=$(echo "$json" | sed -n 's/.*"outcome":"\([a-z]*\)".*/\1/p')
  reason=$(echo "$json" | sed -n 's/.*"reason":"\([a-z]*\)".*/\1/p')
  total=$((total + 1))
  [ "$outcome" = success ] && successes=$((successes + 1))
  printf '%-34s %-8s %s\n' "$label" "$outcome" "$reason"
}
for object in $("$BIN" objects list --json | sed -n 's/.*"name": "\([a-z_]*\)".*/\1/p'); do
  for yaw in 0.0 1.0 2.0; do
    trial "$object, yaw $yaw" --object "$object" --object-pose 0.5,0,$yaw
  done
done
trial "box, centred"       --object box      --object-pose 0.5,0,0     --grasp 0.5,0,0.025,0,0.08
trial "cylinder, yawed"    --object cylinder --object-pose 0.45,0.1,0  --grasp 0.45,0.1,0.07,0.6,0.08
trial "sphere"             --object sphere   --object-pose 0.55,-0.1,0 --grasp 0.55,-0.1,0.03,1.0,0.08
trial "box, 12 cm beside"  --object box      --object-pose 0.5,0,0     --grasp 0.5,0.12,0.025,0,0.08
trial "box, out of reach"  --object box      --object-pose 0.5,0,0     --grasp 1.6,0,0.025,0,0.08
"$BIN" render --object mug --object-pose 0.5,0,0.5 --out "$OUT/frame" > /dev/null
echo
echo "$successes/$total trials succeeded (the last two are meant to fail: missed, unreachable)"
echo "results: $OUT/trials.jsonl; rendered frame: $OUT/frame/rgb.png"
