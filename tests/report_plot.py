#!/usr/bin/env python3
"""The plot of psxgte report, checked as a picture.

usage: report_plot.py PSXGTE OUTDIR [EMULATOR ARGS...]

Runs `psxgte report --out OUTDIR`, then checks report.svg: a logarithmic
time axis, one label per plotted point and no two labels (or a label and
a point) overlapping, every stiff-suite point named, the error-0 band
with one row per exact tier, the machine named. Then renders it to
OUTDIR/report.png with rsvg-convert (Debian's librsvg2-bin) and checks
the PNG; exit 77 (skipped) if rsvg-convert is missing, after the SVG checks.
Standard library only.
"""
import math
import os
import re
import shutil
import struct
import subprocess
import sys
import zlib

CHAR_W = 6.9  # the width tools/report_plot.c reserves per character at 11 px


def fail(msg):
    print("report_plot: FAIL: " + msg)
    sys.exit(1)


def main():
    if len(sys.argv) < 3:
        print(__doc__)
        return 2
    psxgte, out = sys.argv[1], sys.argv[2]
    emulator = sys.argv[3:]  # a cross build's CMAKE_CROSSCOMPILING_EMULATOR
    vectors = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))),
                           "vectors")
    p = subprocess.run(emulator + [psxgte, "report", "--out", out, "--vectors", vectors],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        fail("psxgte report exit %d: %s" % (p.returncode, p.stderr))
    with open(os.path.join(out, "report.svg")) as f:
        svg = f.read()
    checks = 0

    # Labels of points: the 11 px texts with a halo.
    labels = []
    for m in re.finditer(r'<text x="([\d.]+)" y="([\d.]+)" font-size="11" stroke="white"'
                         r'[^>]*>([^<]+)</text>', svg):
        x, y, t = float(m.group(1)), float(m.group(2)), m.group(3)
        labels.append((x - 1, y + 2.5 - 12, x - 1 + CHAR_W * len(t), y + 2.5, t))
    points = [(float(m.group(1)), float(m.group(2))) for m in
              re.finditer(r'<circle cx="([\d.]+)" cy="([\d.]+)" r="4.5"', svg)]
    points += [(float(m.group(1)) + 4.5, float(m.group(2)) + 4.5) for m in
               re.finditer(r'<rect x="([\d.]+)" y="([\d.]+)" width="9" height="9" fill="[^"]*" '
                           r'stroke', svg)]
    m = re.search(r'<rect x="(\d+)" y="[\d.]+" width="(\d+)" height="[\d.]+" fill="none"', svg)
    right = float(m.group(1)) + float(m.group(2))  # the plot frame; the legend is beyond
    points = [(x, y) for (x, y) in points if x < right]
    if len(labels) != len(points):
        fail("%d points but %d labels" % (len(points), len(labels)))
    checks += 1
    for i, a in enumerate(labels):
        for b in labels[i + 1:]:
            if a[0] < b[2] and b[0] < a[2] and a[1] < b[3] and b[1] < a[3]:
                fail("labels '%s' and '%s' overlap" % (a[4], b[4]))
        for (x, y) in points:
            if a[0] < x + 4.5 and x - 4.5 < a[2] and a[1] < y + 4.5 and y - 4.5 < a[3]:
                fail("label '%s' covers the point at %.0f,%.0f" % (a[4], x, y))
    checks += 1

    names = [t for *_, t in labels]
    stiff = [t for t in names if t.endswith(" (stiff)")]
    if not stiff:
        fail("no stiff-suite point is named")
    for cmd in ("NCDS", "NCDT", "MVMVA", "DCPL", "DPCS", "INTPL"):
        if names.count(cmd) < 3:  # at least exact, noflags and one more tier
            fail("command %s is labelled %d times" % (cmd, names.count(cmd)))
    checks += 1

    # Log time axis: ticks 1, 2, 5 per decade, labelled as such.
    if "ns per command (logarithmic)" not in svg:
        fail("the time axis is not logarithmic")
    ticks = [float(t) for t in re.findall(r'text-anchor="middle">([\d.e+]+)</text>', svg)]
    decades = [t for t in ticks if t > 0 and abs(round(math.log10(t)) - math.log10(t)) < 1e-9]
    if len(decades) < 2:
        fail("fewer than two decades on the time axis: %s" % ticks)
    checks += 1

    # The error-0 band, its rows, the break; the precise tier as bytes plus fraction bits.
    for text in ("axis break", "exact: every register and FLAG as the hardware",
                 "noflags: every register but FLAG as exact",
                 "precise: the exact bytes, plus 4 fraction bits per colour"):
        if text not in svg:
            fail("missing '%s'" % text)
    m = re.search(r"median of (\d+) runs on ([^,]+),", svg)
    if not m or not m.group(2).strip():
        fail("the machine of the timing runs is not named")
    if "min..max of %s runs" % m.group(1) not in svg:
        fail("the timing range is not explained")
    checks += 1

    rsvg = shutil.which("rsvg-convert")
    if not rsvg:
        print("report_plot: %d SVG checks passed; rsvg-convert not found (Debian: "
              "librsvg2-bin), PNG not rendered: skipped" % checks)
        return 77
    png = os.path.join(out, "report.png")
    p = subprocess.run([rsvg, "-b", "white", "-o", png, os.path.join(out, "report.svg")],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE, universal_newlines=True)
    if p.returncode != 0:
        fail("rsvg-convert exit %d: %s" % (p.returncode, p.stderr))
    with open(png, "rb") as f:
        data = f.read()
    if data[:8] != b"\x89PNG\r\n\x1a\n" or data[12:16] != b"IHDR":
        fail("%s is not a PNG" % png)
    w, h = struct.unpack(">II", data[16:24])
    m = re.search(r'<svg [^>]*width="(\d+)" height="(\d+)"', svg)
    if (w, h) != (int(m.group(1)), int(m.group(2))):
        fail("PNG is %dx%d, the SVG %sx%s" % (w, h, m.group(1), m.group(2)))
    # Something was drawn: the image data is not one flat colour.
    idat = b"".join(data[i + 8:i + 8 + struct.unpack(">I", data[i:i + 4])[0]]
                    for i in [k - 4 for k in range(len(data)) if data[k:k + 4] == b"IDAT"])
    raw = zlib.decompress(idat)
    if len(set(raw[::97])) < 3:
        fail("the rendered PNG is blank")
    checks += 1
    print("report_plot: %d checks passed; rendered %s (%dx%d)" % (checks, png, w, h))
    return 0


if __name__ == "__main__":
    sys.exit(main())
