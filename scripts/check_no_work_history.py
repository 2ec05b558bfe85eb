#!/usr/bin/env python3
"""Fail when a tracked file speaks of how the project was written instead of what it is.

The project speaks to its users in versions, dates and commits (docs/CHANGELOG.md); a line that
numbers a working session (the word followed by its number), or names the work item a change
came from (an issue number), means nothing to a reader of the code and cannot be looked up.
History files (docs/CHANGELOG.md, docs/*_history.md) may. Usage: check_no_work_history.py
REPO_ROOT. Exit 1 lists file:line: text.
"""
import os
import re
import subprocess
import sys

# Built from parts so that this file does not match itself.
PATTERN = re.compile(r"\b" + "sess" + r"ions?[ -]?(\d|by\b)", re.IGNORECASE)
ISSUE = re.compile(r"\b" + "iss" + r"ues? #\d|\(#\d+\)|\bbefore #\d", re.IGNORECASE)
HISTORY = re.compile(r"^docs/(CHANGELOG|\w+_history)\.md$")
SKIP_DIRS = {".git", "build", "build-sanitize", "runs", "node_modules"}


def tracked_files(root):
    try:
        out = subprocess.run(["git", "-C", root, "ls-files", "-z"], check=True,
                             capture_output=True).stdout.decode()
        return [f for f in out.split("\0") if f]
    except (OSError, subprocess.CalledProcessError):
        files = []
        for base, dirs, names in os.walk(root):
            dirs[:] = [d for d in dirs if d not in SKIP_DIRS]
            files += [os.path.relpath(os.path.join(base, n), root) for n in names]
        return files


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    hits = []
    for rel in tracked_files(root):
        history = HISTORY.match(rel)
        path = os.path.join(root, rel)
        try:
            with open(path, encoding="utf-8") as f:
                for number, line in enumerate(f, 1):
                    if PATTERN.search(line) or (not history and ISSUE.search(line)):
                        hits.append(f"{rel}:{number}: {line.strip()[:100]}")
        except (UnicodeDecodeError, IsADirectoryError, FileNotFoundError):
            continue  # binary files (models, images) and removed paths
    for hit in hits:
        print(hit)
    if hits:
        print(f"{len(hits)} line(s) number working sessions or issues: say the version, date or commit "
              "instead (docs/CHANGELOG.md)", file=sys.stderr)
        return 1
    print("no tracked file numbers a working session")
    return 0


if __name__ == "__main__":
    sys.exit(main())
