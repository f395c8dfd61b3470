/*
 * psxgte import [pcsx|avocado] LOG -o OUT.trace: convert an emulator's GTE
 * log to a trace. The output appears whole or not at all.
 * SPDX-License-Identifier: MIT
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "common/options.h"
#include "common/platform.h"
#include "formats/import.h"
#include "formats/lines.h"

static void import_usage(FILE *f)
{
    fprintf(f,
            "usage: psxgte import [pcsx|avocado|auto] LOG -o OUT.trace\n"
            "  Converts a PCSX-family GTE dump ('* : CODE : DELAY : NAME', '+Dnn :\n"
            "  VALUE' inputs, '-Dnn : VALUE' outputs; state carries over) or an\n"
            "  Avocado / ps1-tests GTE log ('> r[NN] = 0x...', 'GTE 0xCC NAME (sf=..)',\n"
            "  '< r[NN] = 0x...'; every case from reset) to a trace whose expected\n"
            "  reads are the logged outputs. Without a format (or with 'auto') the\n"
            "  first non-blank line decides. '-' as LOG reads standard input; '-o -'\n"
            "  writes to standard output (not atomically). Exit 0, or 2 for a\n"
            "  malformed log or an output error (then no OUT is created).\n");
}

enum { IMPORT_OUTPUT };
static const opt_spec import_options[] = {
    [IMPORT_OUTPUT] = {"--output", "-o", "a file name", 0},
    {NULL, NULL, NULL, 0},
};
static const opt_command import_command = {"import", import_options, 1, 2, import_usage};

static int import(const opt_parsed *opts)
{
    const char *out = opt_value(opts, IMPORT_OUTPUT);
    int fmt = IMPORT_AUTO;
    const char *log = opts->args[0];
    if (opts->nargs == 2) {
        fmt = import_parse_format(opts->args[0]);
        if (fmt < 0) {
            fprintf(stderr, "psxgte import: unknown format '%s' (pcsx, avocado, auto)\n",
                    opts->args[0]);
            return EXIT_BAD_INPUT;
        }
        log = opts->args[1];
    }
    if (!out) {
        import_usage(stderr);
        return EXIT_BAD_INPUT;
    }
    line_reader in;
    if (lines_open_file(&in, log)) {
        fprintf(stderr, "%s\n", in.err);
        return EXIT_BAD_INPUT;
    }
    FILE *f = stdout;
    char *tmp = NULL;
    if (!strcmp(out, "-"))
        platform_binary_stdout(); /* the same bytes on every platform */
    if (strcmp(out, "-")) {
        /* a temporary file beside OUT, renamed over it when complete */
        size_t n = strlen(out) + 16;
        tmp = malloc(n);
        if (!tmp) {
            lines_close(&in);
            fprintf(stderr, "psxgte import: out of memory\n");
            return EXIT_BAD_INPUT;
        }
        snprintf(tmp, n, "%s.tmpXXXXXX", out);
        f = platform_create_temp(tmp);
        if (!f) {
            fprintf(stderr, "%s: cannot create: %s\n", out, strerror(errno));
            free(tmp);
            lines_close(&in);
            return EXIT_BAD_INPUT;
        }
    }
    import_format format = (import_format)fmt;
    char err[400];
    int bad = import_convert(&in, &format, f, err, sizeof err);
    lines_close(&in);
    if (bad)
        fprintf(stderr, "%s\n", err);
    if (fflush(f) != 0 || ferror(f)) {
        if (!bad)
            fprintf(stderr, "%s: write error: %s\n", out, strerror(errno));
        bad = 1;
    }
    if (tmp) {
        if (fclose(f) != 0 && !bad) {
            fprintf(stderr, "%s: write error: %s\n", out, strerror(errno));
            bad = 1;
        }
        if (!bad && platform_replace(tmp, out) != 0) {
            fprintf(stderr, "%s: cannot rename %s: %s\n", out, tmp, strerror(errno));
            bad = 1;
        }
        if (bad)
            remove(tmp);
        free(tmp);
    }
    return bad ? EXIT_BAD_INPUT : EXIT_PASS;
}

int cmd_import(int argc, char **argv)
{
    return opt_run(&import_command, argc, argv, import);
}
