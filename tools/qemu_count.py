#!/usr/bin/env python3
"""Guest instructions per command under qemu-user (no ARM timing).

Runs tests/qemu_count_driver (built for the guest) under qemu with
-singlestep (one instruction per translation block) and -d nochain,exec,
whose log has one "Trace" line per executed block, i.e. per instruction.
Each workload runs with K and with 0 repetitions; (count(K) - count(0)) / K
is the cost of one command (or one batch element), process start and set-up
cancelling out.

usage: qemu_count.py [--qemu "qemu-aarch64 -L /usr/aarch64-linux-gnu"] [--k N]
                     LABEL=DRIVER [LABEL=DRIVER...]
Prints a Markdown table, one column per driver build, and the ratio of the
first column to the last.
"""
import argparse
import contextlib
import os
import shlex
import shutil
import subprocess
import sys
import tempfile

SINGLE = ["ncs", "nct", "nccs", "ncct", "ncds", "ncdt", "cc", "cdp", "dcpl", "dpcs",
          "dpct", "intpl", "mvmva", "rtps", "rtpt"]
BATCH = ["batch-ncs", "batch-nct", "batch-nccs", "batch-ncct", "batch-ncds", "batch-ncdt",
         "batch-cc", "batch-cdp", "tri-nct", "tri-ncct", "tri-ncdt"]


def staged(driver, tmp):
    """A copy of driver in tmp, the directory of the runs' logs too.

    The guest's stack holds its environment and its program's path, so their
    lengths move the stack's alignment, and libc's copies count differently
    with it: every run is of such a copy (a path of fixed length) with an
    empty environment."""
    exe = os.path.join(tmp, "driver")
    shutil.copyfile(driver, exe)
    os.chmod(exe, 0o755)
    return exe


def count(qemu, exe, what, k):
    log = os.path.join(os.path.dirname(exe), "exec.log")
    cmd = qemu + ["-singlestep", "-d", "nochain,exec", "-D", log, exe, what, str(k)]
    r = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env={})
    if r.returncode != 0:
        sys.exit("%s: exit %d: %s" % (" ".join(cmd), r.returncode, r.stderr.decode()))
    n = 0
    with open(log, "rb") as f:
        for line in f:
            if line.startswith(b"Trace"):
                n += 1
    return n


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--qemu", default="qemu-aarch64 -L /usr/aarch64-linux-gnu")
    ap.add_argument("--k", type=int, default=64)
    ap.add_argument("drivers", nargs="+")
    a = ap.parse_args()
    qemu = shlex.split(a.qemu)
    builds = []
    for d in a.drivers:
        label, _, path = d.partition("=")
        if not path:
            sys.exit("expected LABEL=DRIVER, got %r" % d)
        builds.append((label, path))
    print("| workload | " + " | ".join(l for l, _ in builds) +
          (" | %s / %s |" % (builds[-1][0], builds[0][0]) if len(builds) > 1 else " |"))
    print("|---" * (len(builds) + 1 + (len(builds) > 1)) + "|")
    with contextlib.ExitStack() as stack:
        exes = [staged(path, stack.enter_context(tempfile.TemporaryDirectory(dir="/tmp",
                                                                             prefix="qc")))
                for _, path in builds]
        for what in SINGLE + BATCH:
            per = []
            for exe in exes:
                base = count(qemu, exe, what, 0)
                per.append((count(qemu, exe, what, a.k) - base) / a.k)
            row = "| %s | " % what + " | ".join("%.1f" % p for p in per)
            if len(per) > 1:
                row += " | %.2f" % (per[-1] / per[0])
            print(row + " |", flush=True)


if __name__ == "__main__":
    main()
