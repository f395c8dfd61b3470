/*
 * Minimal test helpers: CHECK_EQ prints the failing expression and values,
 * main returns non-zero if any check failed.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TESTUTIL_H
#define PSXGTE_TESTUTIL_H

#include <stdint.h>
#include <stdio.h>

static int test_failures = 0;

#define CHECK_EQ(actual, expected)                                                   \
    do {                                                                             \
        unsigned long long a_ = (unsigned long long)(actual);                        \
        unsigned long long e_ = (unsigned long long)(expected);                      \
        if (a_ != e_) {                                                              \
            printf("%s:%d: %s = 0x%llx, expected 0x%llx\n", __FILE__, __LINE__,      \
                   #actual, a_, e_);                                                 \
            test_failures++;                                                         \
        }                                                                            \
    } while (0)

#define CHECK(cond)                                                                  \
    do {                                                                             \
        if (!(cond)) {                                                               \
            printf("%s:%d: check failed: %s\n", __FILE__, __LINE__, #cond);          \
            test_failures++;                                                         \
        }                                                                            \
    } while (0)

#define TEST_DONE()                                                                  \
    do {                                                                             \
        printf("%s: %s (%d failed checks)\n", __FILE__, test_failures ? "FAIL" : "ok", \
               test_failures);                                                       \
        return test_failures ? 1 : 0;                                                \
    } while (0)

/* xorshift64*: a fixed-seed generator, so every run tests the same states. */
static uint64_t test_rng_state = 0x9E3779B97F4A7C15ull;
static inline uint32_t test_rand32(void)
{
    uint64_t x = test_rng_state;
    x ^= x >> 12;
    x ^= x << 25;
    x ^= x >> 27;
    test_rng_state = x;
    return (uint32_t)((x * 0x2545F4914F6CDD1Dull) >> 32);
}

/* A random word biased towards the values where limiters switch. */
static inline uint32_t test_rand_word(void)
{
    static const uint32_t special[] = {0, 1, 0xFFFFFFFF, 0x7FFF, 0x8000, 0xFFFF,
                                       0x7FFF7FFF, 0x80008000, 0x7FFFFFFF, 0x80000000,
                                       0x1000, 0x00001000, 0x0FFF0FFF, 0x55555555};
    uint32_t r = test_rand32();
    switch (r & 7) {
    case 0:
        return special[(r >> 3) % (sizeof special / sizeof special[0])];
    case 1:
        return test_rand32() & 0x0000FFFF;
    case 2:
        return (test_rand32() & 0x1FFF) * 0x00010001u;
    default:
        return test_rand32();
    }
}

#endif
