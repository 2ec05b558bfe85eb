#!/usr/bin/env python3
"""A small mutation check: does the test suite notice when critical code is broken?

Each mutant below changes one spot of code whose failure would corrupt results (the statistics,
check's decision, merge's shard bookkeeping, resume's comparison, outcome classification, the
pixel-to-world rule, ...). For each, the script applies it to a copy of the checkout, rebuilds the
binary and the named test targets, runs the named tests (the ones that exercise that code; the
whole suite would take hours per mutant on 2 cores), and restores the file. A mutant is killed when
a test fails; it survives when every test passes. Usage:

    scripts/mutants.py --tree /var/tmp/nasgrasp/mutants   # a git worktree with a configured build/
    scripts/mutants.py --tree DIR --only 3,7 --out docs/mutants.md

The tree must be a separate checkout (git worktree add): the source files are edited in place.
Writes the table (markdown) to --out, row by row, and resumes after a kill (mutants already in
the table are skipped).
"""
import argparse
import json
import os
import subprocess
import sys
import time

RUNS = "ExperimentRunTest|ReportTest|RunCommandTest|RegressTest|CommandsTest"
# (file, the code as it is, the mutant, targets to build besides the binaries of the tests run,
# tests to run (ctest -R), what it breaks)
MUTANTS = [
    ("common/statistics.cc", "const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);",
     "const double centre = (p + z2 / n) / (1 + z2 / n);", "calibration_report_test statistics_test",
     "Wilson|DetectableDrop|CalibrationReport|ResultsTable|" + RUNS, "Wilson interval's centre"),
    ("common/statistics.cc", "for (int x = std::max(0, K - n2); x <= std::min(k1, K); ++x) {",
     "for (int x = std::max(0, K - n2); x < std::min(k1, K); ++x) {", "statistics_test",
     "DetectableDrop|" + RUNS, "Fisher tail leaves out the observed count"),
    ("common/statistics.cc", "const double baseline = static_cast<double>(k2) / n2;",
     "const double baseline = (k2 + 1.0) / n2;", "statistics_test",
     "DetectableDrop|" + RUNS, "detectable drop measured from the wrong baseline rate"),
    ("runner/runs/report.cc", "const bool drop = line(d + \"/\" + o, summary[\"per_detector\"][d][\"per_object\"][o], base, alpha / std::max(1, count));",
     "const bool drop = line(d + \"/\" + o, summary[\"per_detector\"][d][\"per_object\"][o], base, alpha);",
     "experiment_run_test run_command_test regress_test", RUNS, "check without the Bonferroni correction"),
    ("runner/runs/report.cc", "out.regressed = out.regressed || drop;", "out.regressed = drop;",
     "experiment_run_test run_command_test regress_test", RUNS, "check forgets an earlier object's drop"),
    ("runner/runs/report.cc", "out.significant = line(better + \" > \" + worse, a, b) < alpha;",
     "out.significant = line(better + \" > \" + worse, a, b) <= 1.0;", "experiment_run_test commands_test",
     RUNS, "check --compare always significant"),
    ("runner/runs/run_merge.cc", "if (!seen.count(i)) problems.push_back(",
     "if (false) problems.push_back(", "run_merge_test commands_test", "RunMerge|CommandsTest",
     "merge accepts a missing shard"),
    ("runner/runs/run_merge.cc", "if (!fresh) problems.push_back(", "if (false) problems.push_back(",
     "run_merge_test", "RunMerge", "merge accepts a duplicated shard"),
    ("runner/runs/run_merge.cc", "if (s.items() != p.shard_trials) {",
     "if (s.items() > p.shard_trials) {", "run_merge_test", "RunMerge",
     "merge accepts an unfinished shard"),
    ("experiments/experiment_file.cc",
     "std::vector<std::string> ExperimentDifferences(const Experiment& a, const Experiment& b) { return DiffFields(a, b); }",
     "std::vector<std::string> ExperimentDifferences(const Experiment& a, const Experiment& b) { return {}; }",
     "experiment_file_test experiment_run_test run_command_test", "ExperimentFileTest|" + RUNS,
     "resume's experiment comparison finds nothing"),
    ("runner/runs/run_provenance.cc", "  for (auto& d : FileHashDifferences(before.detector_files, now.detector_files)) out.push_back(std::move(d));",
     "", "run_merge_test", "RunMerge|RunIdentity", "resume ignores a changed model file"),
    ("runner/runs/run_identity.cc", "  for (auto& d : FileHashDifferences(base.detector_files, run.detector_files)) out.push_back(std::move(d));",
     "", "run_identity_test run_command_test", "RunIdentity|RunCommandTest", "check ignores another detector's baseline"),
    ("sim/robot/grasp_executor.cc", "    if (Rise() < config_.success_lift_fraction * config_.lift_height_m) {\n      throw Abort{FailureReason::kSlipped,",
     "    if (Rise() < 0.1 * config_.success_lift_fraction * config_.lift_height_m) {\n      throw Abort{FailureReason::kSlipped,",
     "grasp_sequence_outcome_test", "GraspSequenceOutcome", "an object that barely rose counts as lifted"),
    ("sim/robot/grasp_executor.cc", "if (hand_->Opening() < config_.missed_opening_m || !fingers_on_object_) {",
     "if (hand_->Opening() < config_.missed_opening_m) {", "grasp_sequence_outcome_test", "GraspSequenceOutcome",
     "a close on nothing but the other finger is not a miss"),
    ("sim/robot/grasp_executor.cc", "    if (!fingers_on_object_) {\n      throw Abort{FailureReason::kDropped,",
     "    if (false) {\n      throw Abort{FailureReason::kDropped,", "grasp_sequence_outcome_test",
     "GraspSequenceOutcome", "a drop during the hold is not a failure"),
    ("sim/render/camera.cc", "return Eigen::Vector3d((u - k.cx) / k.fx * depth_m, (v - k.cy) / k.fy * depth_m, depth_m);",
     "return Eigen::Vector3d((u - k.cx) / k.fx * depth_m, (k.cy - v) / k.fy * depth_m, depth_m);",
     "camera_test pixel_grasp_command_test", "Camera|PixelGrasp", "pixel to world with v flipped"),
    ("runner/trials/command_detector.cc", "if (replies_ == 0 && ++failures_before_reply_ >= kTriesBeforeGivingUp) {",
     "if (replies_ == 0 && ++failures_before_reply_ > 100) {", "command_detector_test run_external_detectors_test",
     "CommandDetector|CommandRun", "a command that never answers runs on"),
    ("experiments/experiment_file.h", "a->Require(TiltFromDownDeg() <= kMaxTiltDeg, \"target\",",
     "a->Require(TiltFromDownDeg() <= 180.0, \"target\",", "experiment_file_test", "ExperimentFileTest",
     "a camera looking sideways is accepted"),
    ("common/calibration.cc", "wins += a.score > b.score ? 1.0 : (a.score == b.score ? 0.5 : 0.0);",
     "wins += a.score >= b.score ? 1.0 : 0.0;", "calibration_test calibration_report_test", "Calibration",
     "AUROC counts ties as wins"),
    ("common/calibration.cc", "std::abs(static_cast<double>(bin.successes) / bin.count - bin.mean_score);",
     "(static_cast<double>(bin.successes) / bin.count - bin.mean_score);", "calibration_test calibration_report_test",
     "Calibration", "ECE without the absolute value"),
    ("runner/trials/trial_record.cc", "if (line.rfind(TrialCsvHeader(), 0) == 0) return;",
     "if (line.rfind(\"index,\", 0) == 0 && false) return;", "experiment_run_test run_merge_test",
     "ExperimentRunTest|RunMerge", "trials.csv's header read as a trial"),
    ("common/seeding.h", "return SplitMix64Mix(seed * 0x9E3779B97F4A7C15ULL + index * 0xBF58476D1CE4E5B9ULL + salt + 0x94D049BB133111EBULL);",
     "return SplitMix64Mix(seed * 0x9E3779B97F4A7C15ULL + index + salt + 0x94D049BB133111EBULL);",
     "seeding_test", "Seeding", "item seeds of neighbouring indices correlate"),
    ("sim/trial/clutter_scene.cc", "result.lifted.size() > 1)", "result.lifted.size() > 2)", "clutter_scene_test",
     "ClutterScene", "two objects held at once are not a double lift"),
    ("sim/trial/clutter_scene.cc", "    if (InWorkspace(config, X_WB.translation()) && X_WB.translation().z() > 0.0) {",
     "    if (X_WB.translation().z() > 0.0) {", "clutter_scene_test", "ClutterScene",
     "an object out of the workspace stays"),
    ("sim/trial/clutter_scene.cc",
     "      for (const auto& other : taken) free = free && Separated(corners, other, config.packed_gap_m);",
     "      for (const auto& other : taken) free = free || Separated(corners, other, config.packed_gap_m);",
     "clutter_scene_test", "ClutterScene", "packed objects may overlap"),
    ("runner/clutter/clutter_round.cc", "if (failures_in_a_row >= clutter.max_failures)",
     "if (failures_in_a_row > clutter.max_failures)", "clutter_round_test", "ClutterRound",
     "a round goes on after max_failures failures in a row"),
    ("runner/clutter/clutter_round.cc", "    round.cleared += r.success;", "    round.cleared += r.detected;",
     "clutter_round_test", "ClutterRound", "a failed attempt counts as cleared"),
    ("runner/runs/clutter_run.cc",
     "    if (rounds.count(key.first)) run.attempts.push_back(std::move(a));  // an unfinished round's are dropped",
     "    run.attempts.push_back(std::move(a));", "clutter_run_test", "ClutterRun",
     "an unfinished round's attempts are read"),
    ("runner/runs/clutter_report.cc", "    t.cleared += r.cleared;", "    t.cleared += r.placed;", "clutter_run_test",
     "ClutterRun", "GSR and DR count the objects placed as cleared"),
    ("runner/runs/clutter_report.cc",
     "    if (!a.trial.detected) continue;  // a round that found no grasp ends without an attempt", "",
     "clutter_run_test", "ClutterRun", "a step without a grasp counts as an attempt"),
]


def run(cmd, cwd, log):
    with open(log, "a") as f:
        return subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT, shell=True).returncode


def test_targets(build, tests):
    """The build targets of the test binaries `ctest -R tests` runs: every one of them must be
    rebuilt with the mutant, or a stale binary would pass for it."""
    out = subprocess.run(["ctest", "-R", tests, "--show-only=json-v1"], cwd=build, capture_output=True, text=True)
    targets = set()
    for test in json.loads(out.stdout).get("tests", []):
        command = test.get("command") or []
        if command and command[0].startswith(build) and os.path.basename(command[0]) != "nasgrasp":
            targets.add(os.path.basename(command[0]))
    return sorted(targets)


def failed_tests(build, log):
    names = []
    path = os.path.join(build, "Testing", "Temporary", "LastTestsFailed.log")
    if os.path.exists(path):
        names = [line.strip().split(":", 1)[-1] for line in open(path) if line.strip()]
    return names


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tree", required=True, help="a separate checkout with a configured build/")
    ap.add_argument("--out", default="docs/mutants.md", help="the table (relative to the tree's parent checkout)")
    ap.add_argument("--only", default="", help="comma-separated mutant numbers (1-based)")
    args = ap.parse_args()
    tree, build = args.tree, os.path.join(args.tree, "build")
    if not os.path.isdir(build):
        sys.exit(f"mutants: {build}: no build folder (cmake -S {tree} -B {build} -DCMAKE_BUILD_TYPE=Release)")
    done = set()
    if os.path.exists(args.out):
        for line in open(args.out):
            if line.startswith("| ") and line.split("|")[1].strip().isdigit():
                done.add(int(line.split("|")[1]))
    else:
        with open(args.out, "w") as f:
            f.write("| # | file | what the mutant breaks | tests run | result |\n|---|---|---|---|---|\n")
    chosen = [int(x) for x in args.only.split(",") if x] or range(1, len(MUTANTS) + 1)
    log = os.path.join(tree, "mutants.log")
    start = time.time()
    todo = [m for m in chosen if m not in done]
    # Every original must still be in the tree, once, before an hour of builds starts.
    stale = [f"#{n} ({MUTANTS[n - 1][0]}: {open(os.path.join(tree, MUTANTS[n - 1][0])).read().count(MUTANTS[n - 1][1])} times)"
             for n in todo if open(os.path.join(tree, MUTANTS[n - 1][0])).read().count(MUTANTS[n - 1][1]) != 1]
    if stale:
        sys.exit("mutants: the original code of these is not in the tree once (update them): " + ", ".join(stale))
    for count, number in enumerate(todo, 1):
        path, before, after, targets, tests, what = MUTANTS[number - 1]
        source = os.path.join(tree, path)
        text = open(source).read()
        if text.count(before) != 1:
            sys.exit(f"mutants: #{number}: {path} holds the original {text.count(before)} times (update the mutant)")
        open(source, "w").write(text.replace(before, after))
        try:
            binaries = " ".join(sorted(set(targets.split()) | set(test_targets(build, tests))))
            if run(f"cmake --build build -j2 --target nasgrasp {binaries}", tree, log) != 0:
                result = "does not build (not counted)"
            elif run(f"ctest -R '{tests}' -j2 --timeout 600", build, log) != 0:
                result = "killed by " + ", ".join(failed_tests(build, log)[:3])
            else:
                result = "**survived**"
        finally:
            open(source, "w").write(text)
        with open(args.out, "a") as f:
            escaped = tests.replace("|", "\\|")  # a pipe would end the table's cell
            f.write(f"| {number} | `{path}` | {what} | `{escaped}` | {result} |\n")
        elapsed = time.time() - start
        print(f"mutants {count}/{len(todo)}  #{number}: {result}  {elapsed / count:.0f} s each, "
              f"left {elapsed / count * (len(todo) - count) / 60:.0f} min", flush=True)
    run(f"cmake --build build -j2 --target nasgrasp", tree, log)  # the tree's binary unmutated again
    rows = [l for l in open(args.out) if l.startswith("| ") and l.split("|")[1].strip().isdigit()]
    counted = [r for r in rows if "not counted" not in r]
    killed = [r for r in counted if "killed by" in r]
    print(f"mutants: {len(killed)} of {len(counted)} killed ({100.0 * len(killed) / max(1, len(counted)):.0f} %)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
