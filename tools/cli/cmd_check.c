/*
 * psxgte check FILE.vec...: replay golden vectors from the power-on state.
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "common/util.h"
#include "formats/vec.h"
#include "psxgte.h"
#include "suites/stiff.h"

static void check_usage(FILE *f)
{
    fprintf(f,
            "usage: psxgte check [--opcode OP[,OP...]]... [--tier T] [--quiet] FILE.vec...\n"
            "  Replays each case from the power-on state: writes in order, the\n"
            "  command (if any), then compares every listed read.\n"
            "  --opcode OP  only cases whose command has this opcode (mnemonic or\n"
            "               number; 'none' selects register-only cases); repeatable\n"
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

int cmd_check(int argc, char **argv)
{
    int quiet = 0, filtered = 0;
    psxgte_tier tier = PSXGTE_TIER_EXACT;
    unsigned char want[65] = {0}; /* 64 = register-only cases */
    int first_file = argc;
    for (int i = 1, got; i < argc; i++) {
        const char *a = argv[i];
        if (!strcmp(a, "--help") || !strcmp(a, "-h")) {
            check_usage(stdout);
            return EXIT_PASS;
        } else if (!strcmp(a, "--quiet") || !strcmp(a, "-q") || !strcmp(a, "--summary")) {
            quiet = 1;
        } else if (!strcmp(a, "--opcode") || !strncmp(a, "--opcode=", 9)) {
            const char *list = a[8] == '=' ? a + 9 : (i + 1 < argc ? argv[++i] : NULL);
            if (!list) {
                fprintf(stderr, "psxgte check: --opcode needs a value\n");
                return EXIT_BAD_INPUT;
            }
            char *copy = util_strndup(list, strlen(list));
            if (!copy)
                return EXIT_BAD_INPUT;
            for (char *tok = strtok(copy, ","); tok; tok = strtok(NULL, ",")) {
                int op = !strcmp(tok, "none") ? 64 : util_parse_opcode(tok);
                if (op < 0) {
                    fprintf(stderr, "psxgte check: unknown opcode '%s'\n", tok);
                    free(copy);
                    return EXIT_BAD_INPUT;
                }
                want[op] = 1;
            }
            free(copy);
            filtered = 1;
        } else if ((got = util_tier_option("check", argc, argv, &i, &tier)) != 0) {
            if (got < 0)
                return EXIT_BAD_INPUT;
        } else if (!strcmp(a, "--")) {
            first_file = i + 1;
            break;
        } else if (a[0] == '-' && a[1]) {
            fprintf(stderr, "psxgte check: unknown option '%s'\n", a);
            check_usage(stderr);
            return EXIT_BAD_INPUT;
        } else {
            first_file = i;
            break;
        }
    }
    if (first_file >= argc) {
        check_usage(stderr);
        return EXIT_BAD_INPUT;
    }

    /* Read every file before running anything, so malformed input gives
     * exit 2 and no partial report. */
    int nfiles = argc - first_file;
    vec_file *files = calloc((size_t)nfiles, sizeof *files);
    if (!files)
        return EXIT_BAD_INPUT;
    char err[512];
    for (int f = 0; f < nfiles; f++) {
        if (vec_load(argv[first_file + f], &files[f], err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            for (int g = 0; g < f; g++)
                vec_free(&files[g]);
            free(files);
            return EXIT_BAD_INPUT;
        }
    }
    unsigned long passed = 0, failed = 0, not_built = 0;
    for (int f = 0; f < nfiles; f++) {
        for (size_t k = 0; k < files[f].ncases; k++) {
            const vec_case *c = &files[f].cases[k];
            if (filtered && !want[c->has_command ? (c->command & 0x3F) : 64])
                continue;
            int r = run_case(argv[first_file + f], c, tier, quiet);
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
