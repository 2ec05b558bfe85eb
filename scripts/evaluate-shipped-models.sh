#!/usr/bin/env bash
# The evaluations behind the README's results table and docs/results.md, on the weights in results/models/ (run
# from the repository root after `make build`; ~25 min on the 2-core machine). Writes the
# baselines results/*.json that `nasgrasp check --baseline` compares with. `--trials-only` skips
# step 1 (it needs the training data) and re-makes the robot trials and the baselines.
set -euo pipefail
TRIALS_ONLY=0; [ "${1:-}" = "--trials-only" ] && TRIALS_ONLY=1
BIN=${BIN:-build/nasgrasp}
DATA=${DATA:-/var/tmp/nasgrasp/sim_v2}      # scripts/train-shipped-models.sh, step 1
SHARED=${SHARED:-../shared/data}             # the real samples (optional)
OUT=${OUT:-runs/evaluate}
mkdir -p "$OUT"
# 1. Rectangle metric: the held-out object-wise fold of the training data (objects never seen in
#    training), the real Cornell and Jacquard samples; both crops.
for m in model_ii ggcnn grconvnet; do
  [ "$TRIALS_ONLY" = 1 ] && break
  for crop in center gt; do
    $BIN eval --model results/models/$m.pt --data "sim:$DATA" --split object:5:0 --crop $crop --json > "$OUT/eval_${m}_sim_$crop.json"
    if [ -d "$SHARED/cornell" ]; then
      $BIN eval --model results/models/$m.pt --data "cornell:$SHARED/cornell" --crop $crop --json > "$OUT/eval_${m}_cornell_$crop.json"
      $BIN eval --model results/models/$m.pt --data "jacquard:$SHARED/jacquard" --crop-size 448 --crop $crop --json \
        > "$OUT/eval_${m}_jacquard_$crop.json"
    fi
  done
done
# 2. Robot trials (the outcomes do not depend on --jobs), then the baselines.
for e in targets distractors deformables unseen targets_hint distractors_hint compare compare_no_finger_check \
         compare_as_predicted compare_300 targets_realistic_look ggcnn_released ggcnn_released_cornell_kinect ggcnn_released_oblique_d435 \
         clutter_pile clutter_packed; do
  $BIN run experiments/$e.yaml --out "$OUT/$e" --jobs "${JOBS:-2}"
done
for e in targets distractors deformables unseen; do cp "$OUT/$e/summary.json" results/${e}_model_ii.json; done
# The hand-picked grasps on every rigid catalogue object: the physics' own baseline (make regress).
for e in targets_hint distractors_hint; do cp "$OUT/$e/summary.json" results/$e.json; done
for e in compare compare_no_finger_check compare_as_predicted compare_300 targets_realistic_look ggcnn_released; do
  cp "$OUT/$e/summary.json" results/$e.json
  cp "$OUT/$e/comparison.md" results/$e.md
done
# (results/ggcnn_released_presets.md is the three ggcnn_released* runs side by side.)
for e in ggcnn_released_cornell_kinect ggcnn_released_oblique_d435; do cp "$OUT/$e/summary.json" results/$e.json; done
cp "$OUT/deformables/confusion_model_ii.png" docs/figures/confusion_deformables.png  # as predicted
# Clutter removal: GSR over attempts, DR over objects placed (docs/clutter.md).
for e in clutter_pile clutter_packed; do cp "$OUT/$e/summary.json" results/$e.json; done
# 3. The gaps the issue asks about (exit 1 = not significant; reported, not fatal here).
for pair in model_ii,antipodal model_ii,ggcnn model_ii,grconvnet model_ii,ggcnn_released; do
  for e in compare compare_no_finger_check compare_as_predicted; do
    echo "== $e: $pair"
    $BIN check "$OUT/$e" --compare $pair || true
  done
done
# On 300 trials each, as predicted and with the planner.
for pair in model_ii,antipodal model_ii,ggcnn model_ii,grconvnet model_ii,ggcnn_released model_ii_planner,antipodal_planner \
            model_ii_planner,model_ii; do
  echo "== compare_300: $pair"
  $BIN check "$OUT/compare_300" --compare $pair || true
done
for e in clutter_pile clutter_packed; do
  echo "== $e: model_ii,antipodal (GSR)"
  $BIN check "$OUT/$e" --compare model_ii,antipodal || true
done
