/*
 * .vec reader. Strict: every malformed line is an error with its position,
 * so a corrupt vector file can never pass silently.
 * SPDX-License-Identifier: MIT
 */
#include "formats/vec.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/platform.h"
#include "common/util.h"

typedef struct parser {
    const char *name;
    long line;
    const char *start; /* first byte of the current line, for columns */
    char *err;
    size_t errlen;
} parser;

/* "NAME:LINE:COL: message", COL the 1-based byte column of at in the line. */
static int fail(parser *p, const char *at, const char *fmt, ...) PLATFORM_PRINTF(3, 4);
static int fail(parser *p, const char *at, const char *fmt, ...)
{
    va_list ap;
    long col = at ? (long)(at - p->start) + 1 : 1;
    int n = snprintf(p->err, p->errlen, "%s:%ld:%ld: ", p->name, p->line, col);
    va_start(ap, fmt);
    if (n >= 0 && (size_t)n < p->errlen)
        vsnprintf(p->err + n, p->errlen - (size_t)n, fmt, ap);
    va_end(ap);
    return -1;
}


static int parse_pairs(parser *p, const char *s, const char *end, vec_pair **out, size_t *n)
{
    size_t cap = 0;
    *out = NULL;
    *n = 0;
    for (;;) {
        const char *tok;
        size_t len = util_next_token(&s, end, &tok);
        if (len == 0)
            return 0;
        unsigned reg;
        uint32_t value;
        char why[160];
        size_t at;
        if (util_parse_vec_pair(tok, len, &reg, &value, &at, why, sizeof why))
            return fail(p, tok + at, "%s", why);
        if (*n == cap) {
            cap = cap ? cap * 2 : 16;
            vec_pair *grown = realloc(*out, cap * sizeof **out);
            if (!grown)
                return fail(p, tok, "out of memory");
            *out = grown;
        }
        (*out)[*n].reg = (uint8_t)reg;
        (*out)[*n].value = value;
        (*n)++;
    }
}

static void free_case(vec_case *c)
{
    free(c->name);
    free(c->writes);
    free(c->reads);
}

void vec_free(vec_file *f)
{
    for (size_t i = 0; i < f->ncases; i++)
        free_case(&f->cases[i]);
    free(f->cases);
    f->cases = NULL;
    f->ncases = 0;
}

int vec_parse(const char *name, const char *buf, size_t len, vec_file *out, char *err,
              size_t errlen)
{
    size_t bom = util_bom_length(buf, len);
    buf += bom;
    len -= bom;
    parser p = {name, 0, buf, err, errlen};
    const char *end = buf + len;
    size_t cap = 0;
    /* 0: expect case, 1: expect w, 2: expect r */
    int want = 0;
    vec_case *cur = NULL;
    out->cases = NULL;
    out->ncases = 0;

    if (memchr(buf, '\0', len)) {
        const char *z = memchr(buf, '\0', len);
        p.line = 1;
        for (const char *q = buf; q < z; q++)
            if (*q == '\n') {
                p.line++;
                p.start = q + 1;
            }
        fail(&p, z, "binary data (NUL byte) in a text file");
        goto error;
    }
    for (const char *s = buf; s < end;) {
        const char *nl = memchr(s, '\n', (size_t)(end - s));
        const char *eol = nl ? nl : end;
        p.line++;
        p.start = s;
        const char *pos = s, *tok;
        size_t tlen = util_next_token(&pos, eol, &tok);
        s = nl ? nl + 1 : end;
        if (tlen == 0 || tok[0] == '#')
            continue;
        if (want == 0) {
            if (tlen != 4 || memcmp(tok, "case", 4) != 0) {
                fail(&p, tok, "expected 'case NAME OPCODE', got '%.*s'", (int)(tlen > 20 ? 20 : tlen),
                     tok);
                goto error;
            }
            const char *nm, *op, *extra;
            size_t nlen = util_next_token(&pos, eol, &nm);
            size_t olen = util_next_token(&pos, eol, &op);
            if (nlen == 0 || olen == 0) {
                fail(&p, op, "'case' needs a name and an opcode");
                goto error;
            }
            if (util_next_token(&pos, eol, &extra) != 0) {
                fail(&p, extra, "unexpected text after the opcode");
                goto error;
            }
            if (out->ncases == cap) {
                cap = cap ? cap * 2 : 64;
                vec_case *grown = realloc(out->cases, cap * sizeof *grown);
                if (!grown) {
                    fail(&p, tok, "out of memory");
                    goto error;
                }
                out->cases = grown;
            }
            cur = &out->cases[out->ncases++];
            memset(cur, 0, sizeof *cur);
            cur->line = p.line;
            cur->name = util_strndup(nm, nlen);
            if (!cur->name) {
                fail(&p, nm, "out of memory");
                goto error;
            }
            if (olen == 4 && memcmp(op, "none", 4) == 0) {
                cur->has_command = 0;
            } else {
                int r = util_parse_hex32(op, olen, &cur->command);
                if (r != UTIL_HEX_OK || cur->command > 0x1FFFFFFu) {
                    fail(&p, op, "opcode '%.*s' is neither 'none' nor a 25-bit hex command word",
                         (int)(olen > 20 ? 20 : olen), op);
                    goto error;
                }
                cur->has_command = 1;
            }
            want = 1;
        } else {
            char expect = want == 1 ? 'w' : 'r';
            if (tlen != 1 || tok[0] != expect) {
                fail(&p, tok, "expected the '%c' line of case '%s', got '%.*s'", expect, cur->name,
                     (int)(tlen > 20 ? 20 : tlen), tok);
                goto error;
            }
            int r = want == 1 ? parse_pairs(&p, pos, eol, &cur->writes, &cur->nwrites)
                              : parse_pairs(&p, pos, eol, &cur->reads, &cur->nreads);
            if (r)
                goto error;
            want = want == 1 ? 2 : 0;
        }
    }
    if (want != 0) {
        p.line++;
        fail(&p, NULL, "file ends inside case '%s' (missing its '%c' line)", cur->name,
             want == 1 ? 'w' : 'r');
        goto error;
    }
    if (out->ncases == 0) { /* nothing but blank lines and comments */
        snprintf(err, errlen, "%s: empty input", name);
        goto error;
    }
    return 0;
error:
    vec_free(out);
    return -1;
}

int vec_load(const char *path, vec_file *out, char *err, size_t errlen)
{
    char *buf;
    size_t len;
    if (util_read_file(path, &buf, &len, err, errlen))
        return -1;
    int r = vec_parse(util_input_name(path), buf, len, out, err, errlen);
    free(buf);
    return r;
}

void vec_apply_writes(const vec_case *c, psxgte_state *s)
{
    for (size_t i = 0; i < c->nwrites; i++)
        psxgte_write(s, c->writes[i].reg, c->writes[i].value);
}
