/*
 * Streaming reader of psxgte traces (docs/trace-format.md) and of .vec
 * files read as traces: a pull API handing out one statement at a time,
 * in constant memory.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_TRACE_H
#define PSXGTE_TOOLS_TRACE_H

#include <stddef.h>
#include <stdint.h>

#include "formats/lines.h"

typedef enum trace_op {
    TRACE_SECTION = 1, /* name */
    TRACE_RESET,
    TRACE_WRITE,       /* reg, value */
    TRACE_READ,        /* reg; value if checked */
    TRACE_COMMAND      /* command (25 bits) */
} trace_op;

typedef struct trace_stmt {
    trace_op op;
    long line;          /* line of the statement in the file */
    unsigned reg;
    uint32_t value;
    int checked;
    uint32_t command;
    const char *name;   /* SECTION: NUL-terminated, valid until the next call */
} trace_stmt;

#define TRACE_NAME_MAX 255 /* longer section names are cut for reports */

typedef struct trace_reader {
    line_reader lines;
    const char *name;
    int vec;            /* 1: the input is a .vec file */
    int started;        /* format decided */
    int in_section;     /* a section statement (or the implicit one) was given */
    int any;            /* a statement was handed out (else the input is empty) */
    /* .vec state: 0 expect case, 1 expect w, 2 expect r */
    int vec_want;
    int vec_has_cmd;
    uint32_t vec_cmd;
    int vec_pending;    /* pairs of the current line still to hand out */
    struct trace_pair { uint32_t value; uint32_t reg; } *pairs; /* LINES_MAX / 4 + 1 */
    size_t npairs, next_pair;
    int vec_kind;       /* 'w' or 'r' for the pairs of the current line */
    int vec_emit_reset; /* after the case's SECTION, a RESET */
    int vec_emit_cmd;   /* after the w line, the COMMAND */
    long vec_line;
    /* the statement behind an implicit section, handed out next */
    int replay_line;
    trace_stmt held_stmt;
    char section[TRACE_NAME_MAX + 1];
    char err[320];
} trace_reader;

/* Open a file ("-" = standard input) or a buffer kept alive by the caller.
 * Return 0, or -1 with the message in trace_error(). */
int trace_open_file(trace_reader *r, const char *path);
void trace_open_mem(trace_reader *r, const char *name, const char *data, size_t len);
/* Next statement: 1, 0 at the end of the input, -1 on malformed or
 * unreadable input ("FILE:LINE:COL: what is wrong" in trace_error(), or
 * "FILE: empty input" for one without a statement: only blank lines and
 * comments). */
int trace_next(trace_reader *r, trace_stmt *st);
const char *trace_error(const trace_reader *r);
/* 1 once the first statement showed a .vec file. */
int trace_is_vec(const trace_reader *r);
void trace_close(trace_reader *r);

#endif
