/*
 * The error-against-run-time plot of psxgte report (SVG).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_REPORT_PLOT_H
#define PSXGTE_REPORT_PLOT_H

#include <stdio.h>

/* One point: a command in one tier on one suite of cases. */
typedef struct report_point {
    const char *label; /* command mnemonic */
    unsigned tier;     /* psxgte_tier */
    int stiff;         /* 1: the stiff/extreme suite (timed on the scene corpus) */
    int ir_units;      /* the error is in IR units (MVMVA), not 8-bit colour */
    int exact_bytes;   /* every register (FLAG aside for noflags) equals the exact tier */
    double ns, ns_min, ns_max; /* median, min and max of the timing runs */
    double err;        /* mean absolute error against the exact tier */
} report_point;

/* Writes the plot. machine names the CPU the times come from, runs says
 * how many timing runs the ranges span, fraction_bits is what the precise
 * tier adds to the exact bytes. */
void report_plot_svg(FILE *f, const report_point *pts, unsigned n, const char *machine,
                     unsigned runs, unsigned fraction_bits);

#endif
