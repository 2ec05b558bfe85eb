#!/usr/bin/env python3
"""How long a dataset generator has been running, from its scenes' `_done` markers.

Usage: scripts/dataset_wall_time.py DIR [--gap-s 120]

Each finished scene leaves DIR/_done/<index>, written when the scene is done. Sorted by time,
a gap between two markers longer than --gap-s is a pause (a stopped generator, a stop)
and is left out, with the first scene of each stretch; the rest is running time. Prints the
scenes, the stretches, the running time and seconds per scene, and the time 5,000 scenes would
take at that rate.
"""
import argparse
import os
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dir")
    parser.add_argument("--gap-s", type=float, default=120.0)
    args = parser.parse_args()
    done = os.path.join(args.dir, "_done")
    if not os.path.isdir(done):
        sys.exit(f"{done}: no such folder (not a dataset, or no scene finished yet)")
    times = sorted(os.path.getmtime(os.path.join(done, name)) for name in os.listdir(done))
    if len(times) < 2:
        sys.exit(f"{done}: fewer than two finished scenes")
    running, stretches, start = 0.0, [], times[0]
    for before, after in zip(times, times[1:]):
        if after - before > args.gap_s:
            stretches.append((start, before))
            start = after
        else:
            running += after - before
    stretches.append((start, times[-1]))
    per_scene = running / (len(times) - len(stretches))
    print(f"{args.dir}: {len(times)} scenes, {len(stretches)} stretches (gaps over {args.gap_s:.0f} s left out)")
    print(f"running {running / 3600:.2f} h, {per_scene:.2f} s a scene, {5000 * per_scene / 3600:.2f} h for 5,000")


if __name__ == "__main__":
    main()
