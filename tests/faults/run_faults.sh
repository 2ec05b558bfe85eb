#!/usr/bin/env bash
# Faults a batch run must survive, driven through the command line as a user meets them:
#   full_disk       the run folder on a full filesystem (a 64 KiB tmpfs): a clear error, a non-zero
#                   exit, every finished trial intact, and --resume completes once space is freed
#   lock            a second `nasgrasp run --resume` on a folder another run is writing: refused
#   kill_resume     SIGKILL at 10 random moments of a 40-trial run, each followed by --resume:
#                   every trial exactly once, trials.csv identical to an uninterrupted run
#   rerun_resolved  a run folder's experiment.yaml re-run reproduces its trials.csv, and a resume
#                   after changing a field is refused, naming the field
#   dataset_full_disk  `dataset generate` on a full filesystem (a 3 MiB tmpfs, about one scene):
#                   a clear error naming the file, a non-zero exit, no half-written scene, and
#                   the rerun after freeing space gives the labels of an uninterrupted run
# Usage: run_faults.sh NASGRASP_BINARY CASE. Exit 77 = skipped (no permission to mount a tmpfs).
set -uo pipefail
NASGRASP=$1
CASE=$2
WORK=$(mktemp -d /tmp/nasgrasp_faults_${CASE}_XXXX)
trap 'umount "$WORK/disk" 2>/dev/null; rm -rf "$WORK"' EXIT

fail() { echo "FAIL ($CASE): $*" >&2; exit 1; }

# exp.yaml in $1: $2 random box poses for the antipodal baseline, strips $3, extra YAML lines $4.
make_experiment() {
  mkdir -p "$1"
  printf 'name: faults\nseed: 5\ndetector: {baseline: antipodal}\nobjects:\n  - {name: box, poses: random, count: %s}\noutputs: {strips: %s}\n%s' \
    "$2" "$3" "${4:-}" > "$1/exp.yaml"
}

# trials.csv without the wall-time columns (detect_s, trial_s), sorted by index.
outcomes() { cut -d, -f1-21,24 "$1" | sort -t, -k1,1n; }

# Every trial index 0..N-1 exactly once.
check_each_once() {
  local n; n=$(tail -n +2 "$1/trials.csv" | wc -l)
  [ "$n" -eq "$2" ] || fail "$1/trials.csv has $n rows, expected $2"
  local unique; unique=$(tail -n +2 "$1/trials.csv" | cut -d, -f1 | sort -u | wc -l)
  [ "$unique" -eq "$2" ] || fail "$1/trials.csv has $unique distinct trials, expected $2"
}

wait_for_unlock() {  # the kernel drops a dead run's lock once its workers are gone
  for _ in $(seq 100); do
    { [ ! -e "$1/.lock" ] || flock -n "$1/.lock" true; } && return 0  # no lock file: killed before it began
    sleep 0.1
  done
  fail "$1 stayed locked after its run was killed"
}

case "$CASE" in
full_disk)
  mkdir -p "$WORK/disk"
  mount -t tmpfs -o size=64k tmpfs "$WORK/disk" 2>/dev/null || { echo "cannot mount a tmpfs here: skipped"; exit 77; }
  make_experiment "$WORK" 6 all
  "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/reference" --jobs 2 > /dev/null 2>&1 || fail "reference run failed"
  "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/disk/run" --jobs 2 > "$WORK/full.log" 2>&1
  code=$?
  [ "$code" -ne 0 ] || fail "the run on a full disk exited 0"
  grep -q "$WORK/disk/run/" "$WORK/full.log" || fail "the error does not name the file: $(cat "$WORK/full.log")"
  grep -qi "write failed\|cannot append\|disk full\|no space" "$WORK/full.log" || fail "no write error in: $(cat "$WORK/full.log")"
  # What is recorded is whole rows of finished trials, each identical to the reference.
  finished=$(cat "$WORK/disk/run/trials.csv" "$WORK"/disk/run/parts/*.csv 2>/dev/null | grep -v '^index,' | sort -u)
  while IFS= read -r row; do
    [ -z "$row" ] && continue
    grep -qF "$(echo "$row" | cut -d, -f1-21)" "$WORK/reference/trials.csv" || fail "a recorded row differs: $row"
  done <<< "$finished"
  mount -o remount,size=64m "$WORK/disk" || fail "cannot grow the tmpfs"
  "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/disk/run" --jobs 2 --resume > "$WORK/resume.log" 2>&1 \
    || fail "resume after freeing space failed: $(cat "$WORK/resume.log")"
  check_each_once "$WORK/disk/run" 6
  diff <(outcomes "$WORK/disk/run/trials.csv") <(outcomes "$WORK/reference/trials.csv") > /dev/null \
    || fail "the resumed run differs from the reference"
  for img in $(grep -o 'src="[^"]*"' "$WORK/disk/run/report.html" | sed 's/src="//; s/"$//'); do
    [ -f "$WORK/disk/run/$img" ] || fail "report.html shows $img, which does not exist"
  done
  [ "$(ls "$WORK/disk/run/strips" | wc -l)" -eq 6 ] || fail "strips missing after the resume"
  ;;
lock)
  make_experiment "$WORK" 16 none
  "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/run" --jobs 1 > "$WORK/first.log" 2>&1 &
  first=$!
  for _ in $(seq 200); do [ -f "$WORK/run/log.txt" ] && break; sleep 0.05; done
  [ -f "$WORK/run/log.txt" ] || fail "the first run did not start"
  "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/run" --jobs 1 --resume > "$WORK/second.log" 2>&1 \
    && fail "a second run on a folder in use was accepted"
  grep -q "in use by another run" "$WORK/second.log" || fail "unexpected refusal: $(cat "$WORK/second.log")"
  wait "$first" || fail "the first run failed: $(cat "$WORK/first.log")"
  check_each_once "$WORK/run" 16
  ;;
kill_resume)
  make_experiment "$WORK" 40 none
  start=$(date +%s%N)
  "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/reference" --jobs 2 > /dev/null 2>&1 || fail "reference run failed"
  whole_ms=$(( ($(date +%s%N) - start) / 1000000 ))
  RANDOM=1234  # the same 10 moments every time
  mid_run=0
  for k in $(seq 10); do
    "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/run" --jobs 2 --resume > "$WORK/kill_$k.log" 2>&1 &
    pid=$!
    moment_ms=$(( 50 + RANDOM % (whole_ms / 2 + 1) ))  # within the first half of a whole run
    sleep "$(printf '%d.%03d' $((moment_ms / 1000)) $((moment_ms % 1000)))"
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    wait_for_unlock "$WORK/run"
    rows=$(cat "$WORK/run/trials.csv" "$WORK"/run/parts/*.csv 2>/dev/null | grep -vc '^index,')
    [ "$rows" -gt 0 ] && [ "$rows" -lt 40 ] && mid_run=$((mid_run + 1))
  done
  [ "$mid_run" -ge 3 ] || fail "only $mid_run of the 10 kills fell in the middle of the run"
  "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/run" --jobs 2 --resume > "$WORK/last.log" 2>&1 \
    || fail "the final resume failed: $(cat "$WORK/last.log")"
  check_each_once "$WORK/run" 40
  diff <(outcomes "$WORK/run/trials.csv") <(outcomes "$WORK/reference/trials.csv") \
    || fail "trials.csv after 10 kills differs from the uninterrupted run"
  echo "10 kills ($mid_run with part of the trials done) of a 40-trial run: identical outcomes"
  ;;
rerun_resolved)
  make_experiment "$WORK" 6 none 'camera: {noise: {enabled: true, edge_jump_m: 0.02}}'
  "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/first" --jobs 2 > /dev/null 2>&1 || fail "first run failed"
  "$NASGRASP" run "$WORK/first/experiment.yaml" --out "$WORK/again" --jobs 1 > "$WORK/again.log" 2>&1 \
    || fail "the written experiment.yaml does not run: $(cat "$WORK/again.log")"
  diff <(outcomes "$WORK/again/trials.csv") <(outcomes "$WORK/first/trials.csv") \
    || fail "re-running experiment.yaml gave other outcomes"
  sed -i 's/edge_jump_m: 0.02/edge_jump_m: 0.03/' "$WORK/exp.yaml"
  "$NASGRASP" run "$WORK/exp.yaml" --out "$WORK/first" --resume > "$WORK/changed.log" 2>&1 \
    && fail "a resume with a changed field was accepted"
  grep -q "camera.noise.edge_jump_m: 0.02 -> 0.03" "$WORK/changed.log" || fail "the refusal does not name the field: $(cat "$WORK/changed.log")"
  ;;
dataset_full_disk)
  mkdir -p "$WORK/disk"
  mount -t tmpfs -o size=3m tmpfs "$WORK/disk" 2>/dev/null || { echo "cannot mount a tmpfs here: skipped"; exit 77; }
  generate() { "$NASGRASP" dataset generate --out "$1" --scenes 4 --seed 1 --candidates 6 --jobs "$2"; }
  generate "$WORK/reference" 2 > /dev/null 2>&1 || fail "reference dataset failed"
  generate "$WORK/disk/ds" 1 > "$WORK/full.log" 2>&1 && fail "the dataset on a full disk exited 0"
  grep -q "$WORK/disk/ds/" "$WORK/full.log" || fail "the error does not name the file: $(cat "$WORK/full.log")"
  grep -q "write failed (.* KiB free" "$WORK/full.log" || fail "no write error with the free space in: $(cat "$WORK/full.log")"
  # A scene is finished when its grasps are written; none may be without its attempts.
  for g in $(find "$WORK/disk/ds" -name '*_grasps.txt'); do
    [ -s "${g%_grasps.txt}_attempts.csv" ] || fail "$g is there without its attempts"
  done
  mount -o remount,size=64m "$WORK/disk" || fail "cannot grow the tmpfs"
  generate "$WORK/disk/ds" 1 > "$WORK/resume.log" 2>&1 || fail "the rerun after freeing space failed: $(cat "$WORK/resume.log")"
  [ "$(find "$WORK/disk/ds" -name '.tmp_*' | wc -l)" -eq 0 ] || fail "temporary files left behind"
  (cd "$WORK/reference" && find . -name '*_grasps.txt' -o -name '*_attempts.csv') | sort > "$WORK/files"
  [ "$(wc -l < "$WORK/files")" -eq 8 ] || fail "the reference has $(wc -l < "$WORK/files") label files, expected 8"
  while IFS= read -r f; do
    cmp -s "$WORK/reference/$f" "$WORK/disk/ds/$f" || fail "$f differs from the uninterrupted dataset"
  done < "$WORK/files"
  ;;
*)
  fail "unknown case"
  ;;
esac
echo "ok ($CASE)"
