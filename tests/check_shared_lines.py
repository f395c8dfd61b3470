#!/usr/bin/env python3
"""No run of 8 or more lines in tests/ identical to one in src/.

The tests' evidence (the oracle above all) must not be a copy of the code
it checks. Lines are compared with their whitespace collapsed and blank
lines dropped; a run of WINDOW consecutive such lines of a tests/ file that
also occurs, in the same order, in a src/ file is reported with both places.
Exit 1 if there is one, 0 otherwise. --self-test plants a copy and checks
it is found.
usage: check_shared_lines.py --root DIR [--window 8] | --self-test
Standard library only.
"""
import argparse
import os
import sys
import tempfile

SUFFIXES = (".c", ".h", ".py", ".tbl", ".cmake", ".txt", ".sh", ".cpp")


def lines_of(path):
    out = []
    with open(path, encoding="utf-8", errors="replace") as f:
        for n, line in enumerate(f, 1):
            norm = " ".join(line.split())
            if norm:
                out.append((norm, n))
    return out


def files_under(top):
    for d, dirs, names in os.walk(top):
        dirs[:] = sorted(x for x in dirs if not x.startswith("build"))
        for name in sorted(names):
            if name.endswith(SUFFIXES):
                yield os.path.join(d, name)


def shared_runs(root, window):
    src = {}
    for path in files_under(os.path.join(root, "src")):
        ls = lines_of(path)
        for i in range(len(ls) - window + 1):
            key = tuple(l for l, _ in ls[i:i + window])
            src.setdefault(key, (os.path.relpath(path, root), ls[i][1]))
    found = []
    for path in files_under(os.path.join(root, "tests")):
        ls = lines_of(path)
        i = 0
        while i <= len(ls) - window:
            key = tuple(l for l, _ in ls[i:i + window])
            if key in src:
                found.append((os.path.relpath(path, root), ls[i][1]) + src[key])
                i += window  # one report per run
            else:
                i += 1
    return found


def self_test(window):
    with tempfile.TemporaryDirectory() as root:
        os.makedirs(os.path.join(root, "src"))
        os.makedirs(os.path.join(root, "tests"))
        body = ["int f%d(int x) { return x + %d; }\n" % (k, k) for k in range(window)]
        with open(os.path.join(root, "src", "a.c"), "w") as f:
            f.writelines(["/* a */\n"] + body)
        with open(os.path.join(root, "tests", "b.c"), "w") as f:
            f.writelines(["/* b */\n", "\n"] + [" " + l for l in body[:-1]])
        if shared_runs(root, window):
            print("self-test: a run of %d lines reported as shared" % (window - 1))
            return 1
        with open(os.path.join(root, "tests", "b.c"), "a") as f:
            f.write("\n" + body[-1].replace(" ", "  "))
        if len(shared_runs(root, window)) != 1:
            print("self-test: a copied run of %d lines not found" % window)
            return 1
    print("self-test passed")
    return 0


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--root")
    ap.add_argument("--window", type=int, default=8)
    ap.add_argument("--self-test", action="store_true")
    a = ap.parse_args()
    if a.self_test:
        return self_test(a.window)
    if not a.root:
        ap.error("--root is required")
    found = shared_runs(a.root, a.window)
    for t, tl, s, sl in found:
        print("%s:%d: %d lines identical to %s:%d" % (t, tl, a.window, s, sl))
    print("%d runs of %d lines shared between tests/ and src/" % (len(found), a.window))
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main())
