/*
 * Growable text buffer: the scene's trace is built in memory so that
 * nothing is written when a later step fails.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_TEXTBUF_H
#define PSXGTE_TOOLS_TEXTBUF_H

#include <stddef.h>

typedef struct textbuf {
    char *p;
    size_t len, cap;
    int failed;            /* out of memory: text lost */
} textbuf;

void textbuf_printf(textbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void textbuf_free(textbuf *b);

#endif
