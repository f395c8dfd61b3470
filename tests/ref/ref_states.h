/*
 * Random GTE states for the differential and batch tests: a fixed-seed
 * generator, random words biased towards limiter edges, and realistic
 * lighting / geometry setups. Header-only (static functions) so each test
 * program takes what it needs.
 * SPDX-License-Identifier: MIT
 */
#ifndef REF_STATES_H
#define REF_STATES_H

#include <math.h>
#include <stdint.h>

#include "psxgte.h"

typedef struct rng { uint64_t s; } rng;

static uint64_t rng_next(rng *r)
{
    /* splitmix64: tiny, fixed output for a fixed seed on every platform */
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}

static uint32_t rng_u32(rng *r) { return (uint32_t)(rng_next(r) >> 32); }
static uint32_t rng_below(rng *r, uint32_t n) { return (uint32_t)(((rng_next(r) >> 32) * n) >> 32); }

/* A 16-bit half: limiter edges, small values, or anything. */
static uint32_t rng_half(rng *r)
{
    static const uint16_t edge[] = {0x0000, 0x0001, 0xFFFF, 0x7FFF, 0x8000, 0x8001, 0x7FFE,
                                    0x1000, 0x0FFF, 0x1001, 0xF000, 0x00FF, 0x0100, 0x0400,
                                    0xFC00, 0x03FF};
    switch (rng_below(r, 4)) {
    case 0: return edge[rng_below(r, sizeof edge / sizeof edge[0])];
    case 1: return (uint32_t)(int32_t)(rng_below(r, 0x2001) - 0x1000) & 0xFFFFu;
    default: return rng_u32(r) & 0xFFFFu;
    }
}

/* A whole word: 32-bit edges, two biased halves, or anything. */
static uint32_t rng_word(rng *r)
{
    static const uint32_t edge[] = {0u, 1u, 0xFFFFFFFFu, 0x7FFFFFFFu, 0x80000000u,
                                    0x7FFFu, 0x8000u, 0xFFFFu, 0xFFFF8000u, 0x7FFF7FFFu,
                                    0x80008000u, 0x00010000u, 0x7FFFF000u, 0x80001000u,
                                    0x00800000u, 0xFF800000u};
    switch (rng_below(r, 4)) {
    case 0: return edge[rng_below(r, sizeof edge / sizeof edge[0])];
    case 1: return rng_half(r) | rng_half(r) << 16;
    case 2: return (uint32_t)(int32_t)(rng_below(r, 0x200001) - 0x100000);
    default: return rng_u32(r);
    }
}

static uint32_t pack16(int32_t lo, int32_t hi)
{
    return ((uint32_t)lo & 0xFFFFu) | ((uint32_t)hi & 0xFFFFu) << 16;
}

/* Unit vector in 1.3.12 from a random direction. */
static void rng_unit(rng *r, int32_t out[3])
{
    double v[3], n = 0;
    do {
        n = 0;
        for (int i = 0; i < 3; i++) {
            v[i] = (double)rng_below(r, 20001) / 10000.0 - 1.0;
            n += v[i] * v[i];
        }
    } while (n < 1e-3 || n > 1.0);
    n = sqrt(n);
    for (int i = 0; i < 3; i++)
        out[i] = (int32_t)lround(v[i] / n * 4096.0);
}

/* Realistic lighting setup: light matrix rows are normalised directions,
 * colour matrix entries 0..0x1000, BK around 0x800, FC, IR0 0..0x1000, unit
 * normals, a material colour. */
static void gen_lighting(rng *r, uint32_t w[64])
{
    int32_t d[3][3], n[3];
    for (int i = 0; i < 3; i++)
        rng_unit(r, d[i]);
    w[PSXGTE_L11L12] = pack16(d[0][0], d[0][1]);
    w[PSXGTE_L13L21] = pack16(d[0][2], d[1][0]);
    w[PSXGTE_L22L23] = pack16(d[1][1], d[1][2]);
    w[PSXGTE_L31L32] = pack16(d[2][0], d[2][1]);
    w[PSXGTE_L33] = pack16(d[2][2], 0);
    int32_t c[9];
    for (int i = 0; i < 9; i++)
        c[i] = (int32_t)rng_below(r, 0x1001);
    w[PSXGTE_LR1LR2] = pack16(c[0], c[1]);
    w[PSXGTE_LR3LG1] = pack16(c[2], c[3]);
    w[PSXGTE_LG2LG3] = pack16(c[4], c[5]);
    w[PSXGTE_LB1LB2] = pack16(c[6], c[7]);
    w[PSXGTE_LB3] = pack16(c[8], 0);
    for (int i = 0; i < 3; i++) {
        w[PSXGTE_RBK + i] = 0x600 + rng_below(r, 0x400);
        w[PSXGTE_RFC + i] = rng_below(r, 0x1000);
    }
    for (int k = 0; k < 3; k++) {
        rng_unit(r, n);
        w[PSXGTE_VXY0 + 2 * k] = pack16(n[0], n[1]);
        w[PSXGTE_VZ0 + 2 * k] = pack16(n[2], 0);
        w[PSXGTE_RGB0 + k] = rng_u32(r);
    }
    w[PSXGTE_IR0] = rng_below(r, 0x1001);
    for (int i = 0; i < 3; i++)
        w[PSXGTE_IR1 + i] = rng_below(r, 0x1001);
    w[PSXGTE_RGBC] = rng_u32(r);
}

/* Realistic geometry: small rotation-like matrix, moderate translation,
 * model-space vertices, a screen setup. */
static void gen_geometry(rng *r, uint32_t w[64])
{
    int32_t m[9];
    for (int i = 0; i < 9; i++)
        m[i] = (int32_t)rng_below(r, 0x2001) - 0x1000;
    w[PSXGTE_RT11RT12] = pack16(m[0], m[1]);
    w[PSXGTE_RT13RT21] = pack16(m[2], m[3]);
    w[PSXGTE_RT22RT23] = pack16(m[4], m[5]);
    w[PSXGTE_RT31RT32] = pack16(m[6], m[7]);
    w[PSXGTE_RT33] = pack16(m[8], 0);
    w[PSXGTE_TRX] = (uint32_t)((int32_t)rng_below(r, 0x2001) - 0x1000);
    w[PSXGTE_TRY] = (uint32_t)((int32_t)rng_below(r, 0x2001) - 0x1000);
    w[PSXGTE_TRZ] = rng_below(r, 0x4000);
    for (int k = 0; k < 3; k++) {
        w[PSXGTE_VXY0 + 2 * k] = pack16((int32_t)rng_below(r, 0x801) - 0x400,
                                        (int32_t)rng_below(r, 0x801) - 0x400);
        w[PSXGTE_VZ0 + 2 * k] = pack16((int32_t)rng_below(r, 0x801) - 0x400, 0);
    }
    w[PSXGTE_OFX] = (uint32_t)(160 << 16);
    w[PSXGTE_OFY] = (uint32_t)(120 << 16);
    w[PSXGTE_H] = 0x100 + rng_below(r, 0x300);
    w[PSXGTE_DQA] = (uint32_t)(-(int32_t)rng_below(r, 0x200)) & 0xFFFFu;
    w[PSXGTE_DQB] = rng_below(r, 0x1800000);
    w[PSXGTE_ZSF3] = 0x155;
    w[PSXGTE_ZSF4] = 0x100;
}

/* Fill w[64] with one random state of kind 0..3 (3 kinds + a mixture). */
static void gen_words(rng *r, uint32_t w[64])
{
    for (int i = 0; i < 64; i++)
        w[i] = rng_word(r);
    switch (rng_below(r, 4)) {
    case 0: break;
    case 1: gen_lighting(r, w); break;
    case 2: gen_geometry(r, w); break;
    default:
        gen_lighting(r, w);
        /* a few registers pushed to an edge */
        for (int k = 0, n = 1 + (int)rng_below(r, 4); k < n; k++)
            w[rng_below(r, 64)] = rng_word(r);
        break;
    }
}

/* Load words into a state as raw register values (store form applied). */
static void gen_state(rng *r, psxgte_state *s)
{
    uint32_t w[64];
    gen_words(r, w);
    psxgte_reset(s);
    for (unsigned i = 0; i < 64; i++)
        psxgte_set_raw(s, i, w[i]);
    for (unsigned f = 0; f < 3; f++)
        for (unsigned c = 0; c < 3; c++)
            s->precise_rgb[f][c] = (int32_t)rng_u32(r);
}

#endif
