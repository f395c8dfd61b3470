/*
 * Limiter and flag primitives shared by every command.
 *
 * All arithmetic is on int64_t with explicit helpers for the operations C
 * leaves undefined or implementation-defined (right shift of a negative
 * value, narrowing to 32 bits, shifting a negative value left), so the
 * results are the same on every compiler and clean under UBSan.
 *
 * Every primitive takes the flag accumulator `fl`. A command that never
 * stores it (the flag-less tier) lets the compiler drop the flag work.
 *
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_ARITH_H
#define PSXGTE_ARITH_H

#include <stdint.h>

#include "psxgte.h"

#if defined(__GNUC__)
#  define PSXGTE_INLINE static inline __attribute__((always_inline))
#else
#  define PSXGTE_INLINE static inline
#endif

/* Full unrolling of the short fixed loops (three channels, three rows)
 * that -O3 does on its own: gcc -O2 keeps them as loops, which costs the
 * vector square and the general-purpose interpolations half again.
 * Honoured by gcc and clang at every -O level. */
#if defined(__GNUC__)
#  define PSXGTE_UNROLL _Pragma("GCC unroll 16")
#else
#  define PSXGTE_UNROLL
#endif

/* c, marked as the usual case: the fast bodies' common branch then falls
 * through (gcc otherwise lays some of them out of line, two jumps more). */
PSXGTE_INLINE int usually(int c)
{
#if defined(__GNUC__)
    return __builtin_expect(c != 0, 1);
#else
    return c != 0;
#endif
}

#define MAC44_MAX ((int64_t)0x7FFFFFFFFFF)    /* 2^43 - 1 */
#define MAC44_MIN (-(int64_t)0x80000000000)   /* -2^43 */

/* Floor shift (arithmetic shift right), defined for negative values. */
PSXGTE_INLINE int64_t asr64(int64_t x, unsigned n)
{
    return x >= 0 ? x >> n : ~(~x >> n);
}

/* Keep the low 32 bits, sign-extended. */
PSXGTE_INLINE int32_t s32(int64_t x)
{
    uint32_t u = (uint32_t)(uint64_t)x;
    return u < 0x80000000u ? (int32_t)u : (int32_t)(u - 0x80000000u) + INT32_MIN;
}

/* Low / high half of a word, sign-extended (matrix pairs, VXY, SXY). */
PSXGTE_INLINE int32_t lo16(uint32_t w)
{
    /* flip-and-subtract: one movsx, and no pattern the vectoriser takes */
    return (int32_t)((w & 0xFFFFu) ^ 0x8000u) - 0x8000;
}
PSXGTE_INLINE int32_t hi16(uint32_t w)
{
    return lo16(w >> 16);
}
PSXGTE_INLINE uint32_t sext16(uint32_t w)
{
    return (uint32_t)lo16(w);
}

/* Wrap to 44 bits, sign taken from bit 43. */
PSXGTE_INLINE int64_t wrap44(int64_t x)
{
    uint64_t u = ((uint64_t)x & 0xFFFFFFFFFFFull) ^ 0x80000000000ull;
    return (int64_t)u - (int64_t)0x80000000000;
}

/* A: check one partial sum of MACi (i = 1..3) and wrap it. */
PSXGTE_INLINE int64_t a44(int64_t x, int i, uint32_t *fl)
{
    if (x > MAC44_MAX)
        *fl |= 1u << (31 - i);
    else if (x < MAC44_MIN)
        *fl |= 1u << (28 - i);
    return wrap44(x);
}

/* B: IR1..3 limiter on the 32-bit MAC value. */
PSXGTE_INLINE int32_t lim_ir(int32_t x, int lm, int i, uint32_t *fl)
{
    int32_t lo = lm ? 0 : -0x8000;
    if (x < lo) {
        *fl |= 1u << (25 - i);
        return lo;
    }
    if (x > 0x7FFF) {
        *fl |= 1u << (25 - i);
        return 0x7FFF;
    }
    return x;
}

/* C: one colour channel, MAC >> 4 clamped to a byte. */
PSXGTE_INLINE uint32_t lim_col(int32_t mac, int i, uint32_t *fl)
{
    int32_t c = (int32_t)asr64(mac, 4);
    if (c < 0) {
        *fl |= 1u << (22 - i);
        return 0;
    }
    if (c > 0xFF) {
        *fl |= 1u << (22 - i);
        return 0xFF;
    }
    return (uint32_t)c;
}

/* F: MAC0 overflow check on the full value. */
PSXGTE_INLINE int64_t chk_mac0(int64_t x, uint32_t *fl)
{
    if (x > INT32_MAX)
        *fl |= PSXGTE_FLAG_MAC0_POS;
    else if (x < INT32_MIN)
        *fl |= PSXGTE_FLAG_MAC0_NEG;
    return x;
}

/* D: SZ3 / OTZ limiter. */
PSXGTE_INLINE uint32_t lim_sz(int64_t x, uint32_t *fl)
{
    if (x < 0) {
        *fl |= PSXGTE_FLAG_SZ3_OTZ_SAT;
        return 0;
    }
    if (x > 0xFFFF) {
        *fl |= PSXGTE_FLAG_SZ3_OTZ_SAT;
        return 0xFFFF;
    }
    return (uint32_t)x;
}

/* G: SX2 / SY2 limiter; bit is FLAG_SX2_SAT or FLAG_SY2_SAT. */
PSXGTE_INLINE int32_t lim_sxy(int64_t x, uint32_t bit, uint32_t *fl)
{
    if (x < -0x400) {
        *fl |= bit;
        return -0x400;
    }
    if (x > 0x3FF) {
        *fl |= bit;
        return 0x3FF;
    }
    return (int32_t)x;
}

/* H: IR0 limiter. */
PSXGTE_INLINE int32_t lim_ir0(int64_t x, uint32_t *fl)
{
    if (x < 0) {
        *fl |= PSXGTE_FLAG_IR0_SAT;
        return 0;
    }
    if (x > 0x1000) {
        *fl |= PSXGTE_FLAG_IR0_SAT;
        return 0x1000;
    }
    return (int32_t)x;
}

/* FLAG with bit 31 recomputed from its summary bits. */
PSXGTE_INLINE uint32_t flag_final(uint32_t fl)
{
    return (fl & PSXGTE_FLAG_ERROR_MASK) ? (fl | PSXGTE_FLAG_ERROR) : fl;
}

#endif
