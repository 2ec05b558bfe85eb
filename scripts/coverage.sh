#!/usr/bin/env bash
# Line and branch coverage per library (`make coverage`): a gcov build in BUILD (default
# build-coverage), the whole test suite run in it, then gcovr's counts summed per top folder.
# Writes BUILD/coverage.json (gcovr's per-file summary) and prints the table, with the goals of
# docs/testing.md. Usage: coverage.sh [BUILD] [JOBS].
set -euo pipefail
BUILD=${1:-build-coverage}
JOBS=${2:-2}
cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=Release -DNASGRASP_COVERAGE=ON -DNASGRASP_BUILD_BENCH=OFF > /dev/null
cmake --build "$BUILD" -j "$JOBS"
find "$BUILD" -name '*.gcda' -delete
# Timeouts: the counters slow the physics tests (about 2x); a failing test still fails the target.
(cd "$BUILD" && ctest -j "$JOBS" --output-on-failure --timeout 1200)
gcovr -r . --object-directory "$BUILD" --exclude "$BUILD/" --exclude 'tests/' --exclude 'bench/' \
  --exclude-unreachable-branches --json-summary "$BUILD/coverage.json" -j "$JOBS" > /dev/null
/usr/bin/python3 - "$BUILD/coverage.json" <<'PY'
import json, sys
goals = {"runner": 80, "common": 80, "experiments": 80, "app": 80, "sim": 70, "model": 70}
rows = {}
for f in json.load(open(sys.argv[1]))["files"]:
    top = f["filename"].split("/")[0]
    r = rows.setdefault(top, [0, 0, 0, 0])
    r[0] += f["line_covered"]; r[1] += f["line_total"]
    r[2] += f["branch_covered"]; r[3] += f["branch_total"]
print(f"{'library':<12} {'lines':>14} {'line %':>7} {'branches':>16} {'branch %':>9} {'goal':>6}")
for top in sorted(rows):
    lc, lt, bc, bt = rows[top]
    goal = goals.get(top)
    print(f"{top:<12} {lc:>6}/{lt:<7} {100*lc/max(lt,1):>7.1f} {bc:>7}/{bt:<8} {100*bc/max(bt,1):>9.1f} "
          f"{(str(goal) + ' %') if goal else '':>6}")
PY
