/*
 * Reader for the .vec golden-vector format (vectors/README.md): cases of
 * `case NAME OPCODE`, `w REG:VALUE ...`, `r REG:VALUE ...`.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_VEC_H
#define PSXGTE_TOOLS_VEC_H

#include <stddef.h>
#include <stdint.h>

#include "psxgte.h"

typedef struct vec_pair {
    uint8_t reg;
    uint32_t value;
} vec_pair;

typedef struct vec_case {
    char *name;
    long line;          /* line of the `case` header */
    int has_command;    /* 0 for `none` */
    uint32_t command;
    vec_pair *writes;
    size_t nwrites;
    vec_pair *reads;
    size_t nreads;
} vec_case;

typedef struct vec_file {
    vec_case *cases;
    size_t ncases;
} vec_file;

/* Parse a whole buffer. On error returns -1 and writes
 * "NAME:LINE:COL: message" to err (size errlen), or "NAME: empty input"
 * for a file without a case; the file is left empty. */
int vec_parse(const char *name, const char *buf, size_t len, vec_file *out, char *err,
              size_t errlen);
/* Read and parse a file; the same contract, plus I/O errors. */
int vec_load(const char *path, vec_file *out, char *err, size_t errlen);
void vec_free(vec_file *f);
/* The case's register writes into s, in order, as psxgte_write does them
 * (the state a case's command runs on, from power-on). */
void vec_apply_writes(const vec_case *c, psxgte_state *s);

#endif
