/*
 * Fuzz the trace reader: any input either parses into well-formed
 * statements or stops with a "NAME:LINE:COL: message" error (or "NAME:
 * empty input").
 * SPDX-License-Identifier: MIT
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "formats/trace.h"
#include "psxgte.h"

/* "fuzz:LINE:COL: text", or "fuzz: empty input" for an input without a
 * statement */
static void check_error(const char *e)
{
    if (!strcmp(e, "fuzz: empty input"))
        return;
    if (strncmp(e, "fuzz:", 5))
        abort();
    const char *p = e + 5;
    for (int part = 0; part < 2; part++) {
        if (*p < '0' || *p > '9')
            abort();
        while (*p >= '0' && *p <= '9')
            p++;
        if (*p++ != ':')
            abort();
    }
    if (*p != ' ' || !p[1])
        abort();
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    trace_reader r;
    trace_open_mem(&r, "fuzz", (const char *)data, size);
    psxgte_state s;
    psxgte_reset(&s);
    trace_stmt st;
    int got;
    while ((got = trace_next(&r, &st)) > 0) {
        switch (st.op) {
        case TRACE_SECTION:
            if (!st.name || strlen(st.name) > TRACE_NAME_MAX)
                abort();
            break;
        case TRACE_RESET:
            psxgte_reset(&s);
            break;
        case TRACE_WRITE:
            if (st.reg > 63)
                abort();
            psxgte_write(&s, st.reg, st.value);
            break;
        case TRACE_READ:
            if (st.reg > 63)
                abort();
            (void)psxgte_read(&s, st.reg);
            break;
        case TRACE_COMMAND:
            if (st.command > 0x1FFFFFFu)
                abort();
            psxgte_execute(&s, st.command);
            break;
        default:
            abort();
        }
    }
    if (got < 0)
        check_error(trace_error(&r));
    trace_close(&r);
    return 0;
}
