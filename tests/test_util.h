/*
 * The one harness of the C tests: checks that count passes and failures and
 * end in an "N passed, N failed" line, one fixed-seed random generator with
 * the random register states built on it, and the vector-file helpers.
 * Header-only (static inline), so each test program takes what it uses.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TEST_UTIL_H
#define PSXGTE_TEST_UTIL_H

#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "formats/vec.h"
#include "psxgte.h"

/* ------------------------------------------------------------ checks */

static unsigned long test_passed, test_failed;

/* Only the first failures are printed: one broken formula can fail
 * thousands of checks, and the first few say where. */
enum { TEST_PRINT_FAILURES = 20 };

/* Counts one check; prints the failure (file:line, expression, message). */
static inline int test_check_at(int ok, const char *file, int line, const char *expr,
                                const char *fmt, ...)
{
    if (ok) {
        test_passed++;
        return 1;
    }
    if (test_failed++ < TEST_PRINT_FAILURES) {
        va_list ap;
        printf("%s:%d: check failed: %s: ", file, line, expr);
        va_start(ap, fmt);
        vprintf(fmt, ap);
        va_end(ap);
        putchar('\n');
    }
    return 0;
}

static inline int test_check_eq_at(unsigned long long actual, unsigned long long expected,
                                   const char *file, int line, const char *expr)
{
    return test_check_at(actual == expected, file, line, expr, "0x%llx, expected 0x%llx",
                         actual, expected);
}

/* CHECK(condition, printf format, ...): the message says what was tested. */
#define CHECK(cond, ...) test_check_at((cond) != 0, __FILE__, __LINE__, #cond, __VA_ARGS__)
/* CHECK_EQ(actual, expected): both printed in hex on failure. */
#define CHECK_EQ(actual, expected)                                                           \
    test_check_eq_at((unsigned long long)(actual), (unsigned long long)(expected), __FILE__, \
                     __LINE__, #actual)

/* The last line of every test program; the exit status for main. A program
 * that checked nothing fails: a test that cannot fail is no test. */
static inline int test_summary(void)
{
    printf("%lu passed, %lu failed\n", test_passed, test_failed);
    return test_failed || !test_passed ? 1 : 0;
}

/* ------------------------------------------------------------ random */

/* splitmix64: tiny, and the same sequence for a seed on every platform. */
typedef struct test_rng {
    uint64_t s;
} test_rng;

static inline uint64_t test_rng_next(test_rng *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static inline uint32_t test_rng_u32(test_rng *r)
{
    return (uint32_t)(test_rng_next(r) >> 32);
}

/* 0..n-1 (n >= 1), without the modulo bias. */
static inline uint32_t test_rng_below(test_rng *r, uint32_t n)
{
    return (uint32_t)(((test_rng_next(r) >> 32) * n) >> 32);
}

/* The generator of tests that need only one stream. */
static test_rng test_default_rng = {0x5053584754452D31ull};
static inline uint32_t test_rand(void)
{
    return test_rng_u32(&test_default_rng);
}

/* A 16-bit half: limiter edges, small values, or anything. */
static inline uint32_t test_rng_half(test_rng *r)
{
    static const uint16_t edge[] = {0x0000, 0x0001, 0xFFFF, 0x7FFF, 0x8000, 0x8001, 0x7FFE,
                                    0x1000, 0x0FFF, 0x1001, 0xF000, 0x00FF, 0x0100, 0x0400,
                                    0xFC00, 0x03FF};
    switch (test_rng_below(r, 4)) {
    case 0:
        return edge[test_rng_below(r, sizeof edge / sizeof edge[0])];
    case 1:
        return (uint32_t)((int32_t)test_rng_below(r, 0x2001) - 0x1000) & 0xFFFFu;
    default:
        return test_rng_u32(r) & 0xFFFFu;
    }
}

/* A whole register word: 32-bit edges, two biased halves, a moderate
 * signed number, or anything. */
static inline uint32_t test_rng_word(test_rng *r)
{
    static const uint32_t edge[] = {0u, 1u, 0xFFFFFFFFu, 0x7FFFFFFFu, 0x80000000u,
                                    0x7FFFu, 0x8000u, 0xFFFFu, 0xFFFF8000u, 0x7FFF7FFFu,
                                    0x80008000u, 0x00010000u, 0x7FFFF000u, 0x80001000u,
                                    0x00800000u, 0xFF800000u};
    switch (test_rng_below(r, 4)) {
    case 0:
        return edge[test_rng_below(r, sizeof edge / sizeof edge[0])];
    case 1:
        return test_rng_half(r) | test_rng_half(r) << 16;
    case 2:
        return (uint32_t)((int32_t)test_rng_below(r, 0x200001) - 0x100000);
    default:
        return test_rng_u32(r);
    }
}

static inline uint32_t test_pack16(int32_t lo, int32_t hi)
{
    return ((uint32_t)lo & 0xFFFFu) | ((uint32_t)hi & 0xFFFFu) << 16;
}

/* A unit vector in 1.3.12 from a random direction. */
static inline void test_rng_unit(test_rng *r, int32_t out[3])
{
    double v[3], n;
    do {
        n = 0;
        for (int i = 0; i < 3; i++) {
            v[i] = (double)test_rng_below(r, 20001) / 10000.0 - 1.0;
            n += v[i] * v[i];
        }
    } while (n < 1e-3 || n > 1.0);
    n = sqrt(n);
    for (int i = 0; i < 3; i++)
        out[i] = (int32_t)lround(v[i] / n * 4096.0);
}

/* A realistic lighting setup: light matrix rows normalised directions,
 * colour matrix entries 0..0x1000, BK around 0x800, FC, IR0 0..0x1000, unit
 * normals, a material colour. */
static inline void test_gen_lighting(test_rng *r, uint32_t w[64])
{
    int32_t d[3][3], n[3], c[9];
    for (int i = 0; i < 3; i++)
        test_rng_unit(r, d[i]);
    w[PSXGTE_L11L12] = test_pack16(d[0][0], d[0][1]);
    w[PSXGTE_L13L21] = test_pack16(d[0][2], d[1][0]);
    w[PSXGTE_L22L23] = test_pack16(d[1][1], d[1][2]);
    w[PSXGTE_L31L32] = test_pack16(d[2][0], d[2][1]);
    w[PSXGTE_L33] = test_pack16(d[2][2], 0);
    for (int i = 0; i < 9; i++)
        c[i] = (int32_t)test_rng_below(r, 0x1001);
    w[PSXGTE_LR1LR2] = test_pack16(c[0], c[1]);
    w[PSXGTE_LR3LG1] = test_pack16(c[2], c[3]);
    w[PSXGTE_LG2LG3] = test_pack16(c[4], c[5]);
    w[PSXGTE_LB1LB2] = test_pack16(c[6], c[7]);
    w[PSXGTE_LB3] = test_pack16(c[8], 0);
    for (int i = 0; i < 3; i++) {
        w[PSXGTE_RBK + i] = 0x600 + test_rng_below(r, 0x400);
        w[PSXGTE_RFC + i] = test_rng_below(r, 0x1000);
    }
    for (int k = 0; k < 3; k++) {
        test_rng_unit(r, n);
        w[PSXGTE_VXY0 + 2 * k] = test_pack16(n[0], n[1]);
        w[PSXGTE_VZ0 + 2 * k] = test_pack16(n[2], 0);
        w[PSXGTE_RGB0 + k] = test_rng_u32(r);
    }
    w[PSXGTE_IR0] = test_rng_below(r, 0x1001);
    for (int i = 0; i < 3; i++)
        w[PSXGTE_IR1 + i] = test_rng_below(r, 0x1001);
    w[PSXGTE_RGBC] = test_rng_u32(r);
}

/* Realistic geometry: a small rotation-like matrix, a moderate translation,
 * model-space vertices, a screen setup. */
static inline void test_gen_geometry(test_rng *r, uint32_t w[64])
{
    int32_t m[9];
    for (int i = 0; i < 9; i++)
        m[i] = (int32_t)test_rng_below(r, 0x2001) - 0x1000;
    w[PSXGTE_RT11RT12] = test_pack16(m[0], m[1]);
    w[PSXGTE_RT13RT21] = test_pack16(m[2], m[3]);
    w[PSXGTE_RT22RT23] = test_pack16(m[4], m[5]);
    w[PSXGTE_RT31RT32] = test_pack16(m[6], m[7]);
    w[PSXGTE_RT33] = test_pack16(m[8], 0);
    w[PSXGTE_TRX] = (uint32_t)((int32_t)test_rng_below(r, 0x2001) - 0x1000);
    w[PSXGTE_TRY] = (uint32_t)((int32_t)test_rng_below(r, 0x2001) - 0x1000);
    w[PSXGTE_TRZ] = test_rng_below(r, 0x4000);
    for (int k = 0; k < 3; k++) {
        w[PSXGTE_VXY0 + 2 * k] = test_pack16((int32_t)test_rng_below(r, 0x801) - 0x400,
                                             (int32_t)test_rng_below(r, 0x801) - 0x400);
        w[PSXGTE_VZ0 + 2 * k] = test_pack16((int32_t)test_rng_below(r, 0x801) - 0x400, 0);
    }
    w[PSXGTE_OFX] = (uint32_t)160 << 16;
    w[PSXGTE_OFY] = (uint32_t)120 << 16;
    w[PSXGTE_H] = 0x100 + test_rng_below(r, 0x300);
    w[PSXGTE_DQA] = (uint32_t)(-(int32_t)test_rng_below(r, 0x200)) & 0xFFFFu;
    w[PSXGTE_DQB] = test_rng_below(r, 0x1800000);
    w[PSXGTE_ZSF3] = 0x155;
    w[PSXGTE_ZSF4] = 0x100;
}

/* w[64]: one random state of one of four kinds (edge words, lighting,
 * geometry, lighting with a few registers pushed to an edge). */
static inline void test_gen_words(test_rng *r, uint32_t w[64])
{
    for (int i = 0; i < 64; i++)
        w[i] = test_rng_word(r);
    switch (test_rng_below(r, 4)) {
    case 0:
        break;
    case 1:
        test_gen_lighting(r, w);
        break;
    case 2:
        test_gen_geometry(r, w);
        break;
    default:
        test_gen_lighting(r, w);
        for (int k = 0, n = 1 + (int)test_rng_below(r, 4); k < n; k++)
            w[test_rng_below(r, 64)] = test_rng_word(r);
        break;
    }
}

/* A reset state holding the words w as raw register values (store form
 * applied). */
static inline void test_state_from_words(psxgte_state *s, const uint32_t w[64])
{
    psxgte_reset(s);
    for (unsigned i = 0; i < 64; i++)
        psxgte_set_raw(s, i, w[i]);
}

/* A lighting state: random words, test_gen_lighting over them. */
static inline void test_lighting_state(test_rng *r, psxgte_state *s)
{
    uint32_t w[64];
    for (int i = 0; i < 64; i++)
        w[i] = test_rng_word(r);
    test_gen_lighting(r, w);
    test_state_from_words(s, w);
}

/* n unit normals as the inputs of a single-vector light batch: VXY, VZ
 * word pairs. */
static inline void test_normal_inputs(test_rng *r, uint32_t *in, size_t n)
{
    for (size_t e = 0; e < n; e++) {
        int32_t u[3];
        test_rng_unit(r, u);
        in[2 * e] = test_pack16(u[0], u[1]);
        in[2 * e + 1] = (uint32_t)u[2] & 0xFFFFu;
    }
}

/* A random state: test_gen_words as raw register values (store form
 * applied), and random precise-colour entries. */
static inline void test_gen_state(test_rng *r, psxgte_state *s)
{
    uint32_t w[64];
    test_gen_words(r, w);
    test_state_from_words(s, w);
    for (unsigned f = 0; f < 3; f++)
        for (unsigned c = 0; c < 3; c++)
            s->precise_rgb[f][c] = (int32_t)test_rng_u32(r);
}

/* test_gen_state from the default generator. */
static inline void test_random_state(psxgte_state *s)
{
    test_gen_state(&test_default_rng, s);
}

/* Registers and precise colours equal (hooks and tier are not compared). */
static inline int test_same_state(const psxgte_state *a, const psxgte_state *b)
{
    return memcmp(a->reg, b->reg, sizeof a->reg) == 0 &&
           memcmp(a->precise_rgb, b->precise_rgb, sizeof a->precise_rgb) == 0;
}

/* ------------------------------------------------------------ vectors */

/* The state after one vector case: reset, its writes, its command. */
static inline void test_case_state(const vec_case *c, psxgte_state *s)
{
    psxgte_reset(s);
    vec_apply_writes(c, s);
    if (c->has_command)
        psxgte_execute(s, c->command);
}

/* Every .vec file named on the command line from argv[first] on, loaded
 * (exit 2 on unreadable input, as the CLI does). */
typedef struct test_vectors {
    vec_file files[8];
    size_t nfiles;
} test_vectors;

static inline void test_load_vectors(test_vectors *tv, int first, int argc, char **argv)
{
    char err[512];
    tv->nfiles = 0;
    for (int i = first; i < argc; i++) {
        if (tv->nfiles == sizeof tv->files / sizeof tv->files[0]) {
            fprintf(stderr, "%s: more than %u vector files\n", argv[i],
                    (unsigned)(sizeof tv->files / sizeof tv->files[0]));
            exit(2);
        }
        if (vec_load(argv[i], &tv->files[tv->nfiles], err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            exit(2);
        }
        tv->nfiles++;
    }
}

static inline void test_free_vectors(test_vectors *tv)
{
    for (size_t i = 0; i < tv->nfiles; i++)
        vec_free(&tv->files[i]);
}

/* Every register as a read returns it. */
static inline void test_snapshot(const psxgte_state *s, uint32_t out[PSXGTE_NUM_REGS])
{
    for (unsigned r = 0; r < PSXGTE_NUM_REGS; r++)
        out[r] = psxgte_read(s, r);
}

#endif
