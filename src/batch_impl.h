/*
 * Internal interface of the lighting batch: constants prepared once per
 * batch, blocks of 8 elements in lanes (structure of arrays), and the SIMD
 * block kernels (batch_sse41.c, batch_avx2.c; only called after a run-time
 * CPU check).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_BATCH_IMPL_H
#define PSXGTE_BATCH_IMPL_H

#include "internal.h"

#define BATCH_LANES 8

enum { BATCH_NC = 0, BATCH_NCC = 1, BATCH_NCD = 2 };

typedef struct psxgte_i_bconst {
    int colour;   /* BATCH_NC, BATCH_NCC (colour multiply) or BATCH_NCD (depth cue) */
    int light1;   /* 1: LLM * V first (NC*), 0: start from IR1..3 (CC, CDP) */
    int passes;   /* 1 or 3 vectors per element */
    int flags;    /* compute FLAG */
    int sh;       /* 0 or 12 */
    int32_t lo;   /* IR lower bound: 0 or -0x8000 */
    uint32_t llm12[3], llm3[3], lcm12[3], lcm3[3]; /* row pairs (m1, m2), (m3, 0) */
    uint32_t bks[3], fcs[3]; /* BK, FC << (12 - sh), modulo 2^32 */
    uint32_t c16[3];         /* colour bytes of RGBC * 16 */
    uint32_t code;           /* RGBC & 0xFF000000 */
} psxgte_i_bconst;

typedef struct psxgte_i_block {
    uint32_t xy[3][BATCH_LANES]; /* VXYk per pass (NC*) */
    uint32_t z[3][BATCH_LANES];  /* VZk sign-extended, or IR1..3 (CC, CDP) */
    uint32_t ir0[BATCH_LANES];   /* IR0 low 16 bits, high 16 bits zero */
    uint32_t rgb[3][BATCH_LANES];
    uint32_t flag[BATCH_LANES];
} psxgte_i_block;

/* Return 1 (outputs unusable) when some lane left 32 bits (sf = 1). */
PSXGTE_INTERNAL int psxgte_i_batch_block_sse41(const psxgte_i_bconst *k, psxgte_i_block *b);
PSXGTE_INTERNAL int psxgte_i_batch_block_avx2(const psxgte_i_bconst *k, psxgte_i_block *b);

#endif
