#!/usr/bin/env python3
"""Instructions per command (callgrind Ir) for the issue's table.

For every row and tier, runs
    valgrind --tool=callgrind psxgte bench --command WORD --tier T --iterations N
for two loop lengths N1 < N2 and prints (Ir(N2) - Ir(N1)) / (N2 - N1) minus
the same difference for `--command none` (the per-iteration input refresh),
so the figure is the cost of one psxgte_execute call (call included).

With --batch IMPL (avx2 or sse4.1), instead the batch table: instructions
per element of `--path batch --impl IMPL` against the single calls, for
the lighting commands (per element against psxgte_execute, baseline
subtracted) and for whole triangles (RTPT then NCDT, against the two
psxgte_execute calls; the batch also does the twelve input writes), exact
and no-flags; exit 1 if a ratio is below 4. valgrind runs no AVX-512, so that kernel is measured
in wall time only (psxgte bench).

usage: tools/callgrind_table.py [--bench build/psxgte] [--path execute|decoded]
                                [--batch avx2|sse4.1]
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


BATCH_ROWS = [("NCDS", "0x0E80413"), ("NCDT", "0x0F80416"), ("NCCS", "0x108041B"),
              ("NCCT", "0x118043F"), ("CC", "0x138041C"), ("CDP", "0x1280414")]
TRIANGLE = ("RTPT + NCDT (triangle)", "0x0280030")


def ir(bench, word, tier, path, n, impl=None):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "cg.out")
        cmd = ["valgrind", "--tool=callgrind", "--callgrind-out-file=" + out,
               bench, "bench", "--command", word, "--tier", tier, "--path", path,
               "--iterations", str(n)]
        if impl:
            cmd += ["--impl", impl]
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


def per_element(bench, word, tier, impl, n1, n2):
    return (ir(bench, word, tier, "batch", n2, impl) -
            ir(bench, word, tier, "batch", n1, impl)) / (n2 - n1)


def batch_table(a):
    """Instructions per element of the batch path against single calls."""
    # batches are 256 elements: lengths that are whole batches
    n1, n2 = 256 * (a.n1 // 256 or 1), 256 * (a.n2 // 256 or 5)
    if n2 <= n1:
        n2 = n1 + 1024
    base = {}
    for tier in ("exact", "noflags"):
        base[tier] = (ir(a.bench, "none", tier, "execute", a.n2) -
                      ir(a.bench, "none", tier, "execute", a.n1)) / (a.n2 - a.n1)
    if a.format == "md":
        print("| command | single exact | %s exact | ratio | single noflags | %s noflags | ratio |"
              % (a.batch, a.batch))
        print("|---|---|---|---|---|---|---|")
    else:
        print("command,single_exact,batch_exact,ratio_exact,single_noflags,batch_noflags,"
              "ratio_noflags")
    ok = True
    for label, word in BATCH_ROWS + [TRIANGLE]:
        cells = []
        for tier in ("exact", "noflags"):
            if word == TRIANGLE[1]:
                # RTPT then NCDT through psxgte_execute, input writes not counted
                single = (per_command(a.bench, word, tier, "execute", a.n1, a.n2, base[tier]) +
                          per_command(a.bench, "0x0F80416", tier, "execute", a.n1, a.n2,
                                      base[tier]))
            else:
                single = per_command(a.bench, word, tier, "execute", a.n1, a.n2, base[tier])
            batch = per_element(a.bench, word, tier, a.batch, n1, n2)
            ok = ok and single >= 4 * batch
            cells += [single, batch, single / batch]
        if a.format == "md":
            print("| %s | %.0f | %.1f | %.1fx | %.0f | %.1f | %.1fx |" % ((label,) + tuple(cells)))
        else:
            print("%s,%.1f,%.1f,%.2f,%.1f,%.1f,%.2f" % ((word,) + tuple(cells)))
        sys.stdout.flush()
    sys.exit(0 if ok else 1)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bench", default="build/psxgte")
    ap.add_argument("--path", default="execute", choices=["execute", "decoded"])
    ap.add_argument("--batch", choices=["avx2", "sse4.1"])
    ap.add_argument("--n1", type=int, default=1000)
    ap.add_argument("--n2", type=int, default=3000)
    ap.add_argument("--format", default="md", choices=["md", "csv"])
    a = ap.parse_args()
    if a.n2 <= a.n1:
        sys.exit("callgrind_table: --n2 must be larger than --n1")
    if a.batch:
        batch_table(a)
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
