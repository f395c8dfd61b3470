#!/usr/bin/env python3
"""How far RTPS and RTPT are from the least work their arithmetic needs.

Compiles tools/rtp_floor.c (the unconditional arithmetic of the two
commands: no limiter, no saturation, no FLAG; see the file) with the
compiler and -O level given, and counts under callgrind the instructions
of one call of each floor function, with the seed-table divide and with a
128 KB reciprocal table. Beside them, from `psxgte bench` on the given
psxgte program: the instructions of psxgte's own handlers for the same
words (self cost of x_rtps_s10, x_rtpt_s10 and their _nf forms) and of
psxgte_execute's dispatch per call. Every figure is
(Ir(N2) - Ir(N1)) / (N2 - N1) of the function's self cost.

A row of tools/callgrind_table.py is a handler plus the dispatch and the
call: a goal below floor + dispatch cannot be met by any implementation
with this divide and data flow.

usage: rtp_floor.py [--psxgte build/psxgte] [--cc cc] [--opt=-O3]
Exit 0, or 2 when a build or run fails.
"""
import argparse
import collections
import os
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
N1, N2 = 1000, 2000


def self_costs(cmd, outfile):
    """Self Ir per function of one callgrind run of cmd."""
    subprocess.run(["valgrind", "--tool=callgrind", "--compress-strings=no",
                    "--compress-pos=no", "--callgrind-out-file=" + outfile] + cmd,
                   check=True, capture_output=True)
    costs, fn = collections.Counter(), None
    with open(outfile) as f:
        for line in f:
            if line.startswith("fn="):
                fn = line[3:].strip()
            elif line.startswith(("cfn=", "cfl=", "cob=", "calls=")):
                if line.startswith("calls="):
                    next(f)  # the inclusive cost of that call: not this function's
            elif fn and re.match(r"^[+-]?\d", line):
                costs[fn] += int(line.split()[1])
    return costs


def per_call(run, names, tmp):
    """(Ir(N2) - Ir(N1)) / (N2 - N1) of each function in names."""
    a = self_costs(run(N1), os.path.join(tmp, "a.out"))
    b = self_costs(run(N2), os.path.join(tmp, "b.out"))
    return {n: (b[n] - a[n]) / (N2 - N1) for n in names}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--psxgte", default=os.path.join(ROOT, "build", "psxgte"))
    ap.add_argument("--cc", default="cc")
    ap.add_argument("--opt", default="-O3")
    args = ap.parse_args()
    try:
        with tempfile.TemporaryDirectory() as tmp:
            floors = {}
            for label, extra in (("seed table", []), ("reciprocal table", ["-DFLOOR_RECIPROCAL"])):
                exe = os.path.join(tmp, "floor")
                subprocess.run([args.cc, args.opt, "-I", os.path.join(ROOT, "include")] + extra +
                               [os.path.join(ROOT, "tools", "rtp_floor.c"), "-o", exe],
                               check=True)
                for cmd in ("rtps", "rtpt"):
                    r = per_call(lambda n: [exe, cmd, str(n)], ["floor_" + cmd], tmp)
                    floors[(label, cmd)] = r["floor_" + cmd]
            psx = {}
            for word, cmd in (("0x0180001", "rtps"), ("0x0280030", "rtpt")):
                for tier, suffix in (("exact", ""), ("noflags", "_nf")):
                    fn = "x_%s_s10%s" % (cmd, suffix)
                    r = per_call(lambda n: [args.psxgte, "bench", "--command", word, "--tier",
                                            tier, "--iterations", str(n)],
                                 [fn, "psxgte_execute"], tmp)
                    psx[(cmd, tier)] = r[fn]
                    psx["dispatch"] = r["psxgte_execute"]
    except (subprocess.CalledProcessError, OSError) as e:
        print("rtp_floor: %s" % e, file=sys.stderr)
        return 2
    cc = subprocess.run([args.cc, "--version"], capture_output=True, text=True).stdout
    print("floor: %s %s; psxgte: %s" % (cc.splitlines()[0], args.opt, args.psxgte))
    print("| command | floor, seed table | floor, reciprocal table | psxgte no-flags handler "
          "| psxgte exact handler |")
    print("|---|--:|--:|--:|--:|")
    for cmd in ("rtps", "rtpt"):
        print("| %s | %.0f | %.0f | %.0f | %.0f |" % (
            cmd.upper(), floors[("seed table", cmd)], floors[("reciprocal table", cmd)],
            psx[(cmd, "noflags")], psx[(cmd, "exact")]))
    print()
    print("psxgte_execute's dispatch: %.0f instructions per call, and the caller's call."
          % psx["dispatch"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
