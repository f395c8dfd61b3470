/*
 * Helpers shared by the C tests: failure reporting, a deterministic PRNG,
 * random register states, and the final states of the golden vectors.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TEST_UTIL_H
#define PSXGTE_TEST_UTIL_H

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "formats/vec.h"
#include "psxgte.h"

static unsigned long test_failures;

#define CHECK(cond, ...)                                                      \
    do {                                                                      \
        if (!(cond)) {                                                        \
            if (test_failures++ < 20) {                                       \
                fprintf(stderr, "%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond); \
                fprintf(stderr, __VA_ARGS__);                                 \
                fputc('\n', stderr);                                          \
            }                                                                 \
        }                                                                     \
    } while (0)

static inline int test_finish(const char *name)
{
    if (test_failures) {
        fprintf(stderr, "%s: %lu checks failed\n", name, test_failures);
        return 1;
    }
    printf("%s: ok\n", name);
    return 0;
}

/* xorshift64*: the same sequence on every platform. */
static uint64_t test_rng_state = 0x9E3779B97F4A7C15ull;
static inline uint32_t test_rand(void)
{
    test_rng_state ^= test_rng_state >> 12;
    test_rng_state ^= test_rng_state << 25;
    test_rng_state ^= test_rng_state >> 27;
    return (uint32_t)((test_rng_state * 0x2545F4914F6CDD1Dull) >> 32);
}

/* A register value drawn from extremes (which saturate everything), small
 * numbers (which do not) and uniform noise. */
static inline uint32_t test_rand_value(void)
{
    static const uint32_t extremes[] = {0x00000000u, 0xFFFFFFFFu, 0x7FFF7FFFu, 0x80008000u,
                                        0x55555555u, 0xAAAAAAAAu, 0x00010001u, 0x10001000u,
                                        0x7FFFFFFFu, 0x80000000u, 0x0000FFFFu, 0x00000FFFu};
    switch (test_rand() % 4) {
    case 0:
        return extremes[test_rand() % (sizeof extremes / sizeof extremes[0])];
    case 1:
        return (test_rand() & 0x0FFF0FFFu) ^ ((test_rand() & 1) ? 0xF000F000u : 0);
    default:
        return test_rand();
    }
}

/* Every register written (as MTC2/CTC2 would) with a random value. */
static inline void test_random_state(psxgte_state *s)
{
    psxgte_reset(s);
    for (unsigned r = 0; r < PSXGTE_NUM_REGS; r++)
        psxgte_write(s, r, test_rand_value());
}

/* The state after one vector case: reset, its writes, its command. */
static inline void test_case_state(const vec_case *c, psxgte_state *s)
{
    psxgte_reset(s);
    for (size_t i = 0; i < c->nwrites; i++)
        psxgte_write(s, c->writes[i].reg, c->writes[i].value);
    if (c->has_command)
        psxgte_execute(s, c->command);
}

/* Load every .vec file named on the command line into one array of cases
 * (exits with 2 on unreadable input). */
typedef struct test_vectors {
    vec_file files[8];
    size_t nfiles;
} test_vectors;

static inline void test_load_vectors(test_vectors *tv, int argc, char **argv)
{
    char err[512];
    tv->nfiles = 0;
    for (int i = 1; i < argc && tv->nfiles < 8; i++) {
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
        out[r] = psxgte_get_raw(s, r);
}

#endif
