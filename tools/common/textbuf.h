/*
 * Growable text buffer: the scene's trace is built in memory so that
 * nothing is written when a later step fails.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_TEXTBUF_H
#define PSXGTE_TOOLS_TEXTBUF_H

#include <stddef.h>

#include "common/platform.h"

typedef struct textbuf {
    char *p;
    size_t len, cap;
    int failed;            /* out of memory: text lost */
} textbuf;

void textbuf_printf(textbuf *b, const char *fmt, ...) PLATFORM_PRINTF(2, 3);
void textbuf_free(textbuf *b);

#endif
