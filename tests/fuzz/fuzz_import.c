/*
 * Fuzz a log importer (FUZZ_IMPORT_FORMAT: IMPORT_PCSX or IMPORT_AVOCADO,
 * one fuzzer each): a log is refused with a positioned error, or converted
 * to a trace that the trace reader accepts in full.
 * SPDX-License-Identifier: MIT
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "formats/import.h"
#include "formats/lines.h"
#include "formats/trace.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    line_reader in;
    lines_open_mem(&in, "fuzz", (const char *)data, size);
    char *buf = NULL;
    size_t len = 0;
    FILE *out = open_memstream(&buf, &len);
    if (!out)
        abort();
    import_format format = FUZZ_IMPORT_FORMAT;
    char err[400];
    int bad = import_convert(&in, &format, out, err, sizeof err);
    lines_close(&in);
    if (fclose(out))
        abort();
    if (bad) {
        if (strncmp(err, "fuzz:", 5))
            abort();
    } else {
        trace_reader r;
        trace_open_mem(&r, "converted", buf, len);
        trace_stmt st;
        int got;
        while ((got = trace_next(&r, &st)) > 0)
            ;
        if (got < 0) {
            fprintf(stderr, "%s\n", trace_error(&r));
            abort();
        }
        trace_close(&r);
    }
    free(buf);
    return 0;
}
