#!/usr/bin/env python3
"""tests/check_layers.py ROOT: fails on an include cycle between units and on an include against the layers.

A unit is a source file (.c/.cpp) with its header of the same name; unit A depends on unit B when A's source
or header includes B's header (directly, or through a header that has no source of its own). A cycle of such dependencies (a.c includes b.h, b.c includes a.h, directly or
through other units) is an error, and so is an include from a folder of a lower layer into a higher one:

    base  <  physics, fit, vision  <  explorer/cli, explorer/io  <  explorer/store  <  explorer/study
          <  explorer/report  <  explorer/sweep  <  explorer/commands  <  explorer/main.c

Each folder may include its own headers and those of the folders ALLOWED lists. Headers outside the project
(<...>) are not checked. `--self-test` checks that the checker itself catches both kinds of error.
Exit status: 0 clean, 1 errors (each printed as "FILE: ..."), 2 bad usage.
"""
import os
import re
import sys
import tempfile

# What each folder may include besides itself (design.md §2; explorer/CMakeLists.txt links the same graph).
LIBS = ["base", "physics", "fit", "vision"]
ALLOWED = {
    "base": [],
    "physics": ["base"],
    "fit": ["base"],
    "vision": ["base"],
    "explorer/cli": ["base"],
    "explorer/io": ["base", "physics"],
    "explorer/store": ["base", "explorer/io", "vision"],
    "explorer/study": ["base", "physics", "explorer/cli", "explorer/io", "explorer/store"],
    "explorer/report": ["base", "physics", "vision", "explorer/cli", "explorer/io", "explorer/store",
                        "explorer/study"],
    "explorer/sweep": ["base", "physics", "vision", "explorer/cli", "explorer/io", "explorer/store",
                       "explorer/study", "explorer/report"],
    "explorer/commands": ["base", "physics", "fit", "vision", "explorer/cli", "explorer/io", "explorer/store",
                          "explorer/study", "explorer/report", "explorer/sweep"],
    "explorer": ["explorer/commands", "base"],
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
SOURCE_DIRS = ["base", "physics", "fit", "vision", "explorer"]


def folder_of(path):
    """The layer folder of a project path ("explorer/study/cases.c" -> "explorer/study")."""
    return os.path.dirname(path)


def project_files(root):
    for top in SOURCE_DIRS:
        for d, _, names in os.walk(os.path.join(root, top)):
            for n in sorted(names):
                if n.endswith((".c", ".cpp", ".h")):
                    yield os.path.relpath(os.path.join(d, n), root)


def check(root):
    errors = []
    files = list(project_files(root))
    includes = {}
    for f in files:
        with open(os.path.join(root, f), encoding="utf-8", errors="replace") as fp:
            includes[f] = INCLUDE.findall(fp.read())
    # layers
    for f, incs in includes.items():
        own = folder_of(f)
        allowed = ALLOWED.get(own)
        if allowed is None:
            errors.append(f"{f}: folder {own} is not a known layer (add it to tests/check_layers.py)")
            continue
        for inc in incs:
            target = folder_of(inc)
            if target == own or target in allowed:
                continue
            if target.split("/")[0] in SOURCE_DIRS:
                errors.append(f"{f}: includes {inc}, but {own} may include only {', '.join(allowed) or 'itself'}")
    # unit cycles: a unit has a source; a header without one (figure.h, fit_internal.h) belongs to whoever
    # includes it, so its includes count for the includer
    unit = lambda path: os.path.splitext(path)[0]
    units = {unit(f) for f in files if not f.endswith(".h")}

    def reached(f, seen):
        for inc in includes.get(f, []):
            if inc in seen:
                continue
            seen.add(inc)
            if unit(inc) not in units:
                reached(inc, seen)
        return seen

    deps = {u: set() for u in units}
    for f in files:
        if unit(f) in units:
            deps[unit(f)] |= {unit(i) for i in reached(f, set()) if unit(i) in units and unit(i) != unit(f)}
    state, stack = {}, []

    def visit(u):
        state[u] = 1
        stack.append(u)
        for v in sorted(deps[u]):
            if state.get(v) == 1:
                cycle = stack[stack.index(v):] + [v]
                errors.append(f"{u}: include cycle between units: {' -> '.join(cycle)}")
            elif v not in state:
                visit(v)
        stack.pop()
        state[u] = 2

    for u in sorted(units):
        if u not in state:
            visit(u)
    return errors


def self_test():
    with tempfile.TemporaryDirectory() as root:
        def write(path, text):
            os.makedirs(os.path.dirname(os.path.join(root, path)), exist_ok=True)
            with open(os.path.join(root, path), "w") as fp:
                fp.write(text)
        write("vision/a.h", "")
        write("vision/shared.h", '#include "vision/a.h"\n')
        write("vision/a.c", '#include "vision/b.h"\n')
        write("vision/b.h", "")
        write("vision/b.c", '#include "vision/shared.h"\n')
        write("explorer/store/s.h", '#include "explorer/sweep/w.h"\n')
        write("explorer/sweep/w.h", "")
        write("explorer/sweep/w.c", '#include "explorer/sweep/w.h"\n#include "explorer/store/s.h"\n')
        errors = check(root)
        ok = (any("include cycle" in e and "vision/a" in e for e in errors)
              and any(e.startswith("explorer/store/s.h: includes explorer/sweep/w.h") for e in errors)
              and not any(e.startswith("explorer/sweep/w.c") for e in errors))
        write("vision/b.c", "")
        write("explorer/store/s.h", "")
        ok = ok and check(root) == []
    print("self-test " + ("passed" if ok else "FAILED: " + "; ".join(errors)))
    return 0 if ok else 1


def main(argv):
    if len(argv) == 2 and argv[1] == "--self-test":
        return self_test()
    if len(argv) != 2 or not os.path.isdir(argv[1]):
        print("usage: check_layers.py ROOT | --self-test", file=sys.stderr)
        return 2
    errors = check(argv[1])
    for e in errors:
        print(e)
    print(f"{len(errors)} layering errors" if errors else "layers and units: no cycle, no upward include")
    return 1 if errors else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
