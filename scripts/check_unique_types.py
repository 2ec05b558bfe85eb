#!/usr/bin/env python3
"""Fails when two source files define a class, struct, union or enum of the same qualified name.

Two definitions of one name with different members break the one-definition rule without any
compiler or linker message: the inline functions instantiated for each (a vector's push_back, say)
have one mangled name, the linker keeps one of them, and code built for the other layout then
copies the wrong number of bytes. `nasgrasp search` crashed that way when the dataset's grasp
candidate and the search's candidate were both `nasgrasp::Candidate`.

Types in anonymous namespaces, in functions and nested in classes are not at namespace scope and
are skipped, as are template specialisations. Usage: check_unique_types.py ROOT [FOLDER ...]; exit 1 with the list when any clash.
"""

import re
import sys
from pathlib import Path

TOKEN = re.compile(r"""
    (?P<comment>//[^\n]*|/\*.*?\*/)
  | (?P<string>"(?:\\.|[^"\\])*"|'(?:\\.|[^'\\])*')
  | (?P<raw>R"(?P<delim>[^(]*)\(.*?\)(?P=delim)")
  | (?P<preproc>^[ \t]*\#[^\n]*(?:\\\n[^\n]*)*)
  | (?P<open>\{) | (?P<close>\}) | (?P<semi>;)
  | (?P<word>[A-Za-z_]\w*(?:::[A-Za-z_]\w*)*)
""", re.VERBOSE | re.DOTALL | re.MULTILINE)

TYPE_KEYS = {"class", "struct", "union", "enum"}


def definitions(text):
    """(qualified name, line) of every type defined with a body at named-namespace scope."""
    scopes = []      # "ns:NAME", "anon" or "block" for each open brace
    pending = []     # words since the last ; { or }
    found = []
    for m in TOKEN.finditer(text):
        kind = m.lastgroup
        if kind in ("comment", "string", "raw", "delim", "preproc"):
            continue
        if kind == "word":
            specialised = text[m.end():m.end() + 64].lstrip().startswith("<")
            pending.append((m.group(), text.count("\n", 0, m.start()) + 1, specialised))
            continue
        if kind == "open":
            words = [p[0] for p in pending]
            if words[:1] == ["namespace"] or words[:2] == ["inline", "namespace"]:
                name = words[-1] if words[-1] != "namespace" else None
                scopes.extend(["ns:" + part for part in name.split("::")] if name else ["anon"])
                pending = []
                continue
            keys = [i for i, w in enumerate(words) if w in TYPE_KEYS or w == "class"]
            if keys and all(s.startswith("ns:") for s in scopes):
                # The last key names the type: `template <class T> struct X`, `enum class X : int`.
                rest = [p for p in pending[keys[-1] + 1:] if p[0] not in ("final", "alignas")]
                if rest and not rest[0][2]:  # a specialisation (`struct X<T*>`) shares its template's name
                    found.append(("::".join([s[3:] for s in scopes] + [rest[0][0]]), rest[0][1]))
            scopes.append("block")
            pending = []
        elif kind == "close":
            if scopes:
                scopes.pop()
            pending = []
        else:
            pending = []
    return found


def main(argv):
    root = Path(argv[1])
    folders = argv[2:] or ["app", "bench", "common", "experiments", "model", "objects", "robots", "runner", "sim"]
    seen = {}
    for folder in folders:
        for path in sorted((root / folder).rglob("*")):
            if path.suffix not in (".h", ".cc"):
                continue
            for name, line in definitions(path.read_text(errors="replace")):
                seen.setdefault(name, []).append(f"{path.relative_to(root)}:{line}")
    clashes = {name: where for name, where in seen.items() if len(where) > 1}
    for name, where in sorted(clashes.items()):
        print(f"{name} is defined {len(where)} times: {', '.join(where)}")
    if clashes:
        print("check_unique_types: rename one of each pair (one definition rule)", file=sys.stderr)
        return 1
    print(f"check_unique_types: {len(seen)} types at namespace scope, each defined once")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
