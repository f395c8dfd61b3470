/*
 * psxgte check FILE.vec...: replay golden vectors from the power-on state.
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "common/options.h"
#include "common/util.h"
#include "formats/vec.h"
#include "psxgte.h"
#include "suites/stiff.h"

static void check_usage(FILE *f)
{
    fprintf(f,
            "usage: psxgte check [--opcode OP[,OP...]]... [--tier T] [--quiet] FILE.vec...\n"
            "  Replays each case from the power-on state: writes in order, the\n"
            "  command (if any), then compares every listed read. '-' reads\n"
            "  standard input.\n"
            "  --opcode OP  only cases whose command has this opcode: a mnemonic (any\n"
            "               case) or 0xHEX (decimal is refused: 13 could mean 0x13 or\n"
            "               0x0d); 'none' selects register-only cases; repeatable. A\n"
            "               filter that selects no case is an error (exit 2)\n"
            "  --tier T     exact (default), noflags (FLAG reads are not compared),\n"
            "               precise (also: each pushed colour's precise value must\n"
            "               round back to its byte) or float (not exact)\n"
            "  --quiet      print only the summary line\n"
            "  Last line: 'N passed, N failed', plus ', N not built' when cases ran a\n"
            "  command left out of this build (PSXGTE_COMMANDS); those count as not\n"
            "  passed. Exit 0 all passed, 1 a case failed or was not built, 2\n"
            "  unreadable or malformed input.\n");
}

/* floor() and 0..255 clamp of a precise colour channel. */
static uint32_t round_back(float v)
{
    if (!(v >= 0.0f))
        return 0;
    if (v >= 256.0f)
        return 255;
    return (uint32_t)v;
}

static void case_header(const char *tag, const char *file, const vec_case *c)
{
    const char *nm = c->has_command ? psxgte_opcode_name(c->command & 0x3F) : "none";
    printf("%s %s (%s:%ld, %s", tag, c->name, file, c->line, nm ? nm : "opcode");
    if (c->has_command)
        printf(" %07x", c->command);
    printf(")\n");
}

enum { CASE_FAIL = 0, CASE_PASS = 1, CASE_NOT_BUILT = 2 };

/* Run one case; print its differences unless quiet. */
static int run_case(const char *file, const vec_case *c, psxgte_tier tier, int quiet)
{
    psxgte_state s;
    psxgte_reset(&s);
    vec_apply_writes(c, &s);
    if (c->has_command && (!util_opcode_available(c->command & 0x3Fu) ||
                           !util_tier_available(tier) ||
                           psxgte_execute_tier(&s, c->command, tier) == PSXGTE_NOT_BUILT)) {
        if (!quiet)
            case_header("NOT BUILT", file, c);
        return CASE_NOT_BUILT;
    }
    int ok = 1;
    for (size_t i = 0; i < c->nreads; i++) {
        uint32_t actual = psxgte_read(&s, c->reads[i].reg);
        if (actual == c->reads[i].value)
            continue;
        if (tier == PSXGTE_TIER_NOFLAGS && c->reads[i].reg == PSXGTE_FLAG)
            continue;
        if (ok && !quiet)
            case_header("FAIL", file, c);
        ok = 0;
        if (!quiet)
            util_print_mismatch(stdout, c->reads[i].reg, c->reads[i].value, actual);
    }
    /* Precise: the pushed entries' precise colours round back to their bytes. */
    unsigned pushes = c->has_command && tier == PSXGTE_TIER_PRECISE
                          ? gen_colour_pushes(c->command & 0x3Fu) : 0;
    for (unsigned k = 3 - pushes; k < 3; k++) {
        float p[3];
        uint32_t rgb = psxgte_read(&s, PSXGTE_RGB0 + k);
        psxgte_precise_colour(&s, k, p);
        for (unsigned ch = 0; ch < 3; ch++) {
            uint32_t byte = (rgb >> (8 * ch)) & 0xFFu;
            if (round_back(p[ch]) == byte)
                continue;
            if (ok && !quiet)
                case_header("FAIL", file, c);
            ok = 0;
            if (!quiet)
                printf("  precise RGB%u channel %u = %.4f rounds to %u, byte is %u\n", k, ch,
                       (double)p[ch], round_back(p[ch]), byte);
        }
    }
    return ok ? CASE_PASS : CASE_FAIL;
}

enum { CHECK_OPCODE, CHECK_TIER, CHECK_QUIET };
static const opt_spec check_options[] = {
    [CHECK_OPCODE] = {"--opcode", NULL, "a list of opcodes (mnemonics or 0xHEX)", 1},
    [CHECK_TIER] = {"--tier", NULL, "exact, noflags, precise or float", 0},
    [CHECK_QUIET] = {"--quiet", "-q", NULL, 0},
    {NULL, NULL, NULL, 0},
};
static const opt_command check_command = {"check", check_options, 1, -1, check_usage};

/* The --opcode lists into want (opcodes 0..63, 64: register-only cases);
 * 0 if no --opcode was given, 1 if one was, -1 after printing an error. */
static int opcode_filter(const opt_parsed *opts, unsigned char want[65])
{
    int filtered = 0;
    for (int u = 0; u < opts->nuses; u++) {
        if (opts->uses[u].option != CHECK_OPCODE)
            continue;
        const char *list = opts->uses[u].value;
        char *copy = util_strndup(list, strlen(list));
        if (!copy)
            return -1;
        for (char *tok = strtok(copy, ","); tok; tok = strtok(NULL, ",")) {
            int op = !strcmp(tok, "none") ? 64 : util_parse_opcode(tok);
            if (op == UTIL_OPCODE_DECIMAL) {
                unsigned long long d = strtoull(tok, NULL, 10);
                fprintf(stderr, "psxgte check: --opcode '%s' is a decimal number: write opcodes "
                                "as 0xHEX or mnemonics", tok);
                if (d <= 63)
                    fprintf(stderr, " (decimal %llu is 0x%02llx)", d, d);
                fprintf(stderr, "\n");
            } else if (op == UTIL_OPCODE_RANGE) {
                fprintf(stderr, "psxgte check: --opcode %s is out of range (0x00..0x3f)\n", tok);
            } else if (op < 0) {
                fprintf(stderr, "psxgte check: unknown opcode '%s' (a mnemonic, 0x00..0x3f or "
                                "none)\n", tok);
            }
            if (op < 0) {
                free(copy);
                return -1;
            }
            want[op] = 1;
        }
        free(copy);
        filtered = 1;
    }
    return filtered;
}

static int check(const opt_parsed *opts)
{
    int quiet = opt_value(opts, CHECK_QUIET) != NULL;
    psxgte_tier tier = PSXGTE_TIER_EXACT;
    const char *tier_name = opt_value(opts, CHECK_TIER);
    if (tier_name) {
        int t = opt_choice("check", "--tier", tier_name, util_tier_names, PSXGTE_NUM_TIERS);
        if (t < 0)
            return EXIT_BAD_INPUT;
        tier = (psxgte_tier)t;
    }
    unsigned char want[65] = {0};
    int filtered = opcode_filter(opts, want);
    if (filtered < 0)
        return EXIT_BAD_INPUT;

    /* Read every file before running anything, so malformed input gives
     * exit 2 and no partial report. */
    char **names = opts->args;
    int nfiles = opts->nargs;
    vec_file *files = calloc((size_t)nfiles, sizeof *files);
    if (!files)
        return EXIT_BAD_INPUT;
    char err[512];
    for (int f = 0; f < nfiles; f++) {
        if (vec_load(names[f], &files[f], err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            for (int g = 0; g < f; g++)
                vec_free(&files[g]);
            free(files);
            return EXIT_BAD_INPUT;
        }
    }
    /* A filter that selects nothing would pass with nothing checked. */
    size_t selected = 0;
    for (int f = 0; f < nfiles; f++)
        for (size_t k = 0; k < files[f].ncases; k++) {
            const vec_case *c = &files[f].cases[k];
            selected += !filtered || want[c->has_command ? (c->command & 0x3F) : 64];
        }
    if (!selected) {
        fprintf(stderr, "psxgte check: --opcode ");
        for (int u = 0, n = 0; u < opts->nuses; u++)
            if (opts->uses[u].option == CHECK_OPCODE)
                fprintf(stderr, "%s%s", n++ ? "," : "", opts->uses[u].value);
        fprintf(stderr, " selects no case\n");
        for (int f = 0; f < nfiles; f++)
            vec_free(&files[f]);
        free(files);
        return EXIT_BAD_INPUT;
    }
    unsigned long passed = 0, failed = 0, not_built = 0;
    for (int f = 0; f < nfiles; f++) {
        for (size_t k = 0; k < files[f].ncases; k++) {
            const vec_case *c = &files[f].cases[k];
            if (filtered && !want[c->has_command ? (c->command & 0x3F) : 64])
                continue;
            int r = run_case(util_input_name(names[f]), c, tier, quiet);
            if (r == CASE_PASS)
                passed++;
            else if (r == CASE_NOT_BUILT)
                not_built++;
            else
                failed++;
        }
        vec_free(&files[f]);
    }
    free(files);
    if (not_built)
        printf("%lu passed, %lu failed, %lu not built\n", passed, failed, not_built);
    else
        printf("%lu passed, %lu failed\n", passed, failed);
    return failed || not_built ? EXIT_MISMATCH : EXIT_PASS;
}

int cmd_check(int argc, char **argv)
{
    return opt_run(&check_command, argc, argv, check);
}
