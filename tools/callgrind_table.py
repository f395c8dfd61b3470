#!/usr/bin/env python3
"""Instructions per command (callgrind Ir) for the issue's table.

For every row and tier, runs
    valgrind --tool=callgrind psxgte bench --command WORD --tier T --iterations N
for two loop lengths N1 < N2 and prints (Ir(N2) - Ir(N1)) / (N2 - N1) minus
the same difference for `--command none` (the per-iteration input refresh),
so the figure is the cost of one psxgte_execute call (call included).

usage: tools/callgrind_table.py [--bench build/psxgte] [--path execute|decoded]
                                [--n1 1000] [--n2 3000] [--format md|csv]
Standard library only; needs valgrind on PATH.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

# (label, word, best exact peer, goal exact, best flag-less peer, goal flag-less)
ROWS = [
    ("NCDS 0x0E80413", "0x0E80413", 413, 206, 298, 149),
    ("NCDT 0x0F80416", "0x0F80416", 1169, 584, 789, 394),
    ("NCCS 0x108041B", "0x108041B", 329, 164, 248, 124),
    ("NCCT 0x118043F", "0x118043F", 878, 439, 642, 321),
    ("CDP 0x1280414", "0x1280414", 344, 172, 243, 121),
    ("CC 0x138041C", "0x138041C", 272, 136, 170, 85),
    ("MVMVA 0x04A6412 (sf=1 lm=1 mx=1 v=0 cv=3)", "0x04A6412", 229, 114, 177, 88),
    ("MVMVA 0x04DA412 (sf=1 lm=1 mx=2 v=3 cv=1)", "0x04DA412", 229, 114, 177, 88),
    ("DCPL 0x0680029", "0x0680029", 180, 90, 168, 84),
    ("DPCS 0x0780010", "0x0780010", 159, 79, 155, 77),
    ("DPCT 0x0F8002A", "0x0F8002A", 422, 211, 336, 168),
    ("INTPL 0x0980011", "0x0980011", 175, 87, 163, 81),
]


def ir(bench, word, tier, path, n):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cg.out")
        cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out,
               bench, "bench", "--command", word, "--tier", tier, "--path", path,
               "--iterations", str(n)]
        subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        with open(out) as f:
            for line in f:
                m = re.match(r"(?:summary|totals):\s+(\d+)", line)
                if m:
                    return int(m.group(1))
    raise RuntimeError("no Ir total in callgrind output")


def per_command(bench, word, tier, path, n1, n2, base):
    d = ir(bench, word, tier, path, n2) - ir(bench, word, tier, path, n1)
    return d / (n2 - n1) - base


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bench", default="build/psxgte")
    ap.add_argument("--path", default="execute", choices=["execute", "decoded"])
    ap.add_argument("--n1", type=int, default=1000)
    ap.add_argument("--n2", type=int, default=3000)
    ap.add_argument("--format", default="md", choices=["md", "csv"])
    a = ap.parse_args()
    if a.n2 <= a.n1:
        sys.exit("callgrind_table: --n2 must be larger than --n1")
    base = {}
    for tier in ("exact", "noflags"):
        base[tier] = (ir(a.bench, "none", tier, a.path, a.n2) -
                      ir(a.bench, "none", tier, a.path, a.n1)) / (a.n2 - a.n1)
    if a.format == "md":
        print("| command word | best exact peer (Ir) | goal exact | psxgte exact (Ir) "
              "| best flag-less peer (Ir) | goal flag-less | psxgte noflags (Ir) |")
        print("|---|---|---|---|---|---|---|")
    else:
        print("command,peer_exact,goal_exact,exact,peer_noflags,goal_noflags,noflags")
    ok = True
    for label, word, pe, ge, pn, gn in ROWS:
        e = per_command(a.bench, word, "exact", a.path, a.n1, a.n2, base["exact"])
        n = per_command(a.bench, word, "noflags", a.path, a.n1, a.n2, base["noflags"])
        ok = ok and e <= ge and n <= gn
        if a.format == "md":
            print("| %s | %d | <= %d | %.0f | %d | <= %d | %.0f |" % (label, pe, ge, e, pn, gn, n))
        else:
            print("%s,%d,%d,%.1f,%d,%d,%.1f" % (word, pe, ge, e, pn, gn, n))
        sys.stdout.flush()
    print("(refresh baseline subtracted: %.1f Ir exact, %.1f Ir noflags; N = %d and %d)"
          % (base["exact"], base["noflags"], a.n1, a.n2), file=sys.stderr)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
