/*
 * psxgte check FILE.vec...: replay golden vectors from the power-on state.
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "commands.h"
#include "psxgte.h"
#include "util.h"
#include "vec.h"

static void check_usage(FILE *f)
{
    fprintf(f,
            "usage: psxgte check [--opcode OP[,OP...]]... [--quiet] FILE.vec...\n"
            "  Replays each case from the power-on state: writes in order, the\n"
            "  command (if any), then compares every listed read.\n"
            "  --opcode OP  only cases whose command has this opcode (mnemonic or\n"
            "               number; 'none' selects register-only cases); repeatable\n"
            "  --quiet      print only the summary line\n"
            "  Last line: 'N passed, N failed'. Exit 0 all passed, 1 a case failed,\n"
            "  2 unreadable or malformed input.\n");
}

/* Run one case; print its differences unless quiet. Returns 1 if it passed. */
static int run_case(const char *file, const vec_case *c, int quiet)
{
    psxgte_state s;
    psxgte_reset(&s);
    for (size_t i = 0; i < c->nwrites; i++)
        psxgte_write(&s, c->writes[i].reg, c->writes[i].value);
    if (c->has_command)
        psxgte_execute(&s, c->command);
    int ok = 1;
    for (size_t i = 0; i < c->nreads; i++) {
        uint32_t actual = psxgte_read(&s, c->reads[i].reg);
        if (actual == c->reads[i].value)
            continue;
        if (ok && !quiet) {
            const char *nm = c->has_command ? psxgte_opcode_name(c->command & 0x3F) : "none";
            printf("FAIL %s (%s:%ld, %s", c->name, file, c->line, nm ? nm : "opcode");
            if (c->has_command)
                printf(" %07x", c->command);
            printf(")\n");
        }
        ok = 0;
        if (!quiet)
            util_print_mismatch(stdout, c->reads[i].reg, c->reads[i].value, actual);
    }
    return ok;
}

int cmd_check(int argc, char **argv)
{
    int quiet = 0, filtered = 0;
    unsigned char want[65] = {0}; /* 64 = register-only cases */
    int first_file = argc;
    for (int i = 1; i < argc; i++) {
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
    unsigned long passed = 0, failed = 0;
    for (int f = 0; f < nfiles; f++) {
        for (size_t k = 0; k < files[f].ncases; k++) {
            const vec_case *c = &files[f].cases[k];
            if (filtered && !want[c->has_command ? (c->command & 0x3F) : 64])
                continue;
            if (run_case(argv[first_file + f], c, quiet))
                passed++;
            else
                failed++;
        }
        vec_free(&files[f]);
    }
    free(files);
    printf("%lu passed, %lu failed\n", passed, failed);
    return failed ? EXIT_MISMATCH : EXIT_PASS;
}
