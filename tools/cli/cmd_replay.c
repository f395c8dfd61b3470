/*
 * psxgte replay TRACE...: execute traces, check every expected read, report
 * per section.
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cli/commands.h"
#include "common/options.h"
#include "common/platform.h"
#include "common/util.h"
#include "formats/trace.h"
#include "psxgte.h"

static void replay_usage(FILE *f)
{
    fprintf(f,
            "usage: psxgte replay [--quiet] [--stream] [--tier T] [--bench] TRACE...\n"
            "  Executes each trace (or .vec file) from the power-on state and checks\n"
            "  every read that gives an expected value. A section passes when all its\n"
            "  checked reads match. '-' reads standard input.\n"
            "  --quiet        print only the summary line\n"
            "  --stream       print each mismatch at once; by default the report is\n"
            "                 held back until every file has been read without error\n"
            "  --tier T       exact (default), noflags (FLAG reads are not compared),\n"
            "                 precise or float\n"
            "  --bench        measure throughput instead (nothing is checked)\n"
            "  Last line: 'N passed, N failed' (sections), plus ', N not built' when\n"
            "  sections ran a command left out of this build (PSXGTE_COMMANDS); those\n"
            "  count as neither. Exit 0 all passed, 1 a section failed or was not\n"
            "  built, 2 unreadable or malformed input (no summary line).\n");
}

/* Read a whole trace for errors only. Returns 0, or -1 (message printed). */
static int validate(trace_reader *r)
{
    trace_stmt st;
    int got;
    while ((got = trace_next(r, &st)) > 0)
        ;
    if (got < 0) {
        fprintf(stderr, "%s\n", trace_error(r));
        return -1;
    }
    return 0;
}

typedef struct tally {
    unsigned long passed, failed, not_built, commands, statements, missing;
} tally;

static void tally_section(tally *t, int failed, int missing)
{
    if (missing)
        t->not_built++;
    else if (failed)
        t->failed++;
    else
        t->passed++;
}

/* Execute one open trace, mismatches to out (NULL: none); -1 on malformed
 * input (message printed). */
static int execute(trace_reader *r, FILE *out, tally *t, psxgte_tier tier)
{
    psxgte_state s;
    psxgte_reset(&s);
    psxgte_set_tier(&s, tier);
    trace_stmt st;
    /* a section that runs a command not in the build is not built, whatever
     * its reads say: they did not see that command's results */
    int got, open_section = 0, section_failed = 0, section_missing = 0;
    char section[TRACE_NAME_MAX + 1] = "";
    while ((got = trace_next(r, &st)) > 0) {
        t->statements++;
        switch (st.op) {
        case TRACE_SECTION:
            if (open_section)
                tally_section(t, section_failed, section_missing);
            open_section = 1;
            section_failed = section_missing = 0;
            snprintf(section, sizeof section, "%s", st.name);
            break;
        case TRACE_RESET:
            psxgte_reset(&s);
            psxgte_set_tier(&s, tier);
            break;
        case TRACE_WRITE:
            psxgte_write(&s, st.reg, st.value);
            break;
        case TRACE_READ: {
            uint32_t actual = psxgte_read(&s, st.reg);
            if (st.checked && actual != st.value && !section_missing &&
                !(tier == PSXGTE_TIER_NOFLAGS && st.reg == PSXGTE_FLAG)) {
                section_failed = 1;
                if (out) {
                    fprintf(out, "%s:%ld: %s:", r->name, st.line, section);
                    util_print_mismatch(out, st.reg, st.value, actual);
                }
            }
            break;
        }
        case TRACE_COMMAND:
            t->commands++;
            if (!util_opcode_available(st.command & 0x3Fu) || !util_tier_available(tier) ||
                psxgte_execute(&s, st.command) == PSXGTE_NOT_BUILT) {
                section_missing = 1;
                t->missing++;
            }
            break;
        }
    }
    if (got < 0) {
        fflush(stdout);
        fprintf(stderr, "%s\n", trace_error(r));
        return -1;
    }
    if (open_section)
        tally_section(t, section_failed, section_missing);
    return 0;
}

static double now(void)
{
    return (double)platform_now_ns() * 1e-9;
}

/* The baseline the issue measures against: read lines, split tokens. */
static int tokenise(const char *path, unsigned long *tokens, unsigned long *bytes)
{
    line_reader lr;
    if (lines_open_file(&lr, path)) {
        fprintf(stderr, "%s\n", lr.err);
        return -1;
    }
    const char *line;
    size_t len;
    int got;
    while ((got = lines_next(&lr, &line, &len)) > 0) {
        *bytes += len + 1;
        size_t i = 0;
        while (i < len) {
            while (i < len && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r'))
                i++;
            if (i < len)
                (*tokens)++;
            while (i < len && line[i] != ' ' && line[i] != '\t' && line[i] != '\r')
                i++;
        }
    }
    if (got < 0)
        fprintf(stderr, "%s\n", lr.err);
    lines_close(&lr);
    return got < 0 ? -1 : 0;
}

enum { PASS_TOKENISE, PASS_PARSE, PASS_EXECUTE, NUM_PASSES };

static int bench_pass(int pass, char **files, int nfiles, tally *t, unsigned long *tokens,
                      unsigned long *bytes)
{
    for (int f = 0; f < nfiles; f++) {
        if (pass == PASS_TOKENISE) {
            if (tokenise(files[f], tokens, bytes))
                return -1;
            continue;
        }
        trace_reader r;
        if (trace_open_file(&r, files[f])) {
            fprintf(stderr, "%s\n", trace_error(&r));
            return -1;
        }
        int bad = pass == PASS_PARSE ? validate(&r) : execute(&r, NULL, t, PSXGTE_TIER_EXACT);
        trace_close(&r);
        if (bad)
            return -1;
    }
    return 0;
}

static int bench(char **files, int nfiles)
{
    static const char *const names[NUM_PASSES] = {"read + tokenise", "parse only",
                                                  "replay (parse + execute)"};
    double secs[NUM_PASSES];
    unsigned long bytes = 0, tokens = 0, commands = 0, statements = 0;
    for (int p = 0; p < NUM_PASSES; p++) {
        /* Repeat until the pass has run for a quarter of a second. */
        unsigned long reps = 0;
        double t0 = now(), t1;
        do {
            tally t = {0, 0, 0, 0, 0, 0};
            unsigned long tok = 0, by = 0;
            if (bench_pass(p, files, nfiles, &t, &tok, &by))
                return EXIT_BAD_INPUT;
            if (p == PASS_TOKENISE) {
                bytes = by;
                tokens = tok;
            } else if (p == PASS_EXECUTE) {
                commands = t.commands;
                statements = t.statements;
                if (t.missing) /* a time for commands that never ran means nothing */
                    return EXIT_BAD_INPUT;
            }
            reps++;
            t1 = now();
        } while (t1 - t0 < 0.25);
        secs[p] = (t1 - t0) / (double)reps;
    }
    printf("bench: %d file(s), %lu bytes, %lu tokens, %lu statements, %lu commands\n", nfiles,
           bytes, tokens, statements, commands);
    for (int p = 0; p < NUM_PASSES; p++)
        printf("  %-28s %9.3f ms %9.1f MB/s %12.0f commands/s  %5.2fx tokenise\n", names[p],
               secs[p] * 1e3, (double)bytes / secs[p] / 1e6, (double)commands / secs[p],
               secs[p] / secs[PASS_TOKENISE]);
    return EXIT_PASS;
}

enum { REPLAY_QUIET, REPLAY_STREAM, REPLAY_TIER, REPLAY_BENCH };
static const opt_spec replay_options[] = {
    [REPLAY_QUIET] = {"--quiet", "-q", NULL, 0},
    [REPLAY_STREAM] = {"--stream", NULL, NULL, 0},
    [REPLAY_TIER] = {"--tier", NULL, "exact, noflags, precise or float", 0},
    [REPLAY_BENCH] = {"--bench", NULL, NULL, 0},
    {NULL, NULL, NULL, 0},
};
static const opt_command replay_command = {"replay", replay_options, 1, -1, replay_usage};

static int replay(const opt_parsed *opts)
{
    int quiet = opt_value(opts, REPLAY_QUIET) != NULL;
    int stream = opt_value(opts, REPLAY_STREAM) != NULL;
    psxgte_tier tier = PSXGTE_TIER_EXACT;
    const char *tier_name = opt_value(opts, REPLAY_TIER);
    if (tier_name) {
        int t = opt_choice("replay", "--tier", tier_name, util_tier_names, PSXGTE_NUM_TIERS);
        if (t < 0)
            return EXIT_BAD_INPUT;
        tier = (psxgte_tier)t;
    }
    char **files = opts->args;
    int nfiles = opts->nargs;
    if (opt_value(opts, REPLAY_BENCH))
        return bench(files, nfiles);

    /* One pass over the input. The report is held in a temporary file and
     * shown only once every file has been read without error, so malformed
     * input gives exit 2 and no partial report, in constant memory. */
    FILE *out = NULL;
    if (!quiet)
        out = stream ? stdout : tmpfile();
    if (!quiet && !out)
        out = stdout; /* no temporary file: report as it comes */
    tally t = {0, 0, 0, 0, 0, 0};
    int bad = 0;
    for (int f = 0; f < nfiles && !bad; f++) {
        trace_reader r;
        if (trace_open_file(&r, files[f])) {
            fprintf(stderr, "%s\n", trace_error(&r));
            bad = 1;
            break;
        }
        bad = execute(&r, out, &t, tier) != 0;
        trace_close(&r);
    }
    if (out && out != stdout) {
        if (!bad) {
            char buf[8192];
            size_t n;
            rewind(out);
            while ((n = fread(buf, 1, sizeof buf, out)) > 0)
                fwrite(buf, 1, n, stdout);
        }
        fclose(out);
    }
    if (bad)
        return EXIT_BAD_INPUT;
    if (t.not_built)
        printf("%lu passed, %lu failed, %lu not built\n", t.passed, t.failed, t.not_built);
    else
        printf("%lu passed, %lu failed\n", t.passed, t.failed);
    return t.failed || t.missing ? EXIT_MISMATCH : EXIT_PASS;
}

int cmd_replay(int argc, char **argv)
{
    return opt_run(&replay_command, argc, argv, replay);
}
