#!/usr/bin/env bash
# The main job until batch experiments land: scripted top-down grasps of the primitive objects,
# plus the three reference cases (success, missed, unreachable). Prints one line per trial.
set -euo pipefail
BUILD=${1:-build}
BIN="$BUILD/nasgrasp"
run() {
  local label=$1; shift
  local json
  json=$("$BIN" grasp "$@" --json)
  printf '%-28s %s\n' "$label" "$json"
}
"$BIN" info
echo
run "box, centred"            --object box      --object-pose 0.5,0,0     --grasp 0.5,0,0.025,0,0.08
run "cylinder, yawed"         --object cylinder --object-pose 0.45,0.1,0  --grasp 0.45,0.1,0.07,0.6,0.08
run "sphere"                  --object sphere   --object-pose 0.55,-0.1,0 --grasp 0.55,-0.1,0.03,1.0,0.08
run "box, 12 cm beside"       --object box      --object-pose 0.5,0,0     --grasp 0.5,0.12,0.025,0,0.08
run "box, out of reach"       --object box      --object-pose 0.5,0,0     --grasp 1.6,0,0.025,0,0.08
