#!/usr/bin/env python3
"""Fail when a room includes a header from a room above it.

The libraries are split into rooms with one-way dependencies (README, "Layout"): a physics file
that includes a robot header, say, would tie the bottom of the house to a floor above it, and
the split would quietly stop meaning anything. Usage: check_rooms.py REPO_ROOT. Exit 1 lists
each offending include as file:line.
"""
import os
import re
import sys

# Each folder, and the folders it may include from besides itself (common/ is open to all).
ALLOWED = {
    "common": set(),
    "sim/physics": set(),
    "sim/robot": {"sim/physics"},
    "sim/render": {"sim/physics"},
    "sim/trial": {"sim/physics", "sim/robot", "sim/render"},
    "objects": {"sim/physics", "sim/robot", "sim/render", "sim/trial"},
    "model": set(),
    "experiments": {"objects", "sim/physics", "sim/robot", "sim/render", "sim/trial", "model"},
    "runner/trials": {"experiments", "objects", "model", "sim/physics", "sim/robot", "sim/render", "sim/trial"},
    "runner/physics_check": {"objects", "sim/physics", "sim/robot", "sim/render", "sim/trial"},
    "runner/clutter": {"runner/trials", "experiments", "objects", "model", "sim/physics", "sim/robot", "sim/render",
                       "sim/trial"},
    "runner/runs": {"runner/trials", "runner/clutter", "experiments", "objects", "model", "sim/physics", "sim/robot", "sim/render",
                    "sim/trial"},
    "runner/dataset": {"runner/trials", "experiments", "objects", "model", "sim/physics", "sim/robot",
                       "sim/render", "sim/trial"},
}
INCLUDE = re.compile(r'#include "([a-z_/]+)/[a-z0-9_]+\.h"')


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    bad = []
    for room, allowed in ALLOWED.items():
        folder = os.path.join(root, room)
        if not os.path.isdir(folder):
            bad.append(f"{room}: no such folder (update scripts/check_rooms.py with the layout)")
            continue
        for name in sorted(os.listdir(folder)):
            if not name.endswith((".h", ".cc")):
                continue
            with open(os.path.join(folder, name), encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    m = INCLUDE.match(line.strip())
                    if not m or m.group(1) in ("common", room) or m.group(1) in allowed:
                        continue
                    bad.append(f"{room}/{name}:{number}: includes {m.group(0)[10:-1]} ({m.group(1)} is not below {room})")
    for b in bad:
        print(b)
    if bad:
        print(f"{len(bad)} include(s) against the rooms' one-way dependencies", file=sys.stderr)
        return 1
    print(f"{len(ALLOWED)} rooms, every include one-way")
    return 0


if __name__ == "__main__":
    sys.exit(main())
