/*
 * Random GTE register states for the batch and decode-once tests: a seeded
 * generator (PCG32, the same numbers on every platform), words that favour
 * the edges where limiters and sign extension act, and plausible lighting
 * and geometry setups. Header-only: static functions, each test program
 * uses what it needs.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TEST_RANDOM_STATES_H
#define PSXGTE_TEST_RANDOM_STATES_H

#include <math.h>
#include <stdint.h>

#include "psxgte.h"

/* Seed with any value: rng r = {seed}. */
typedef struct rng {
    uint64_t s;
} rng;

static uint32_t rng_u32(rng *r)
{
    uint64_t old = r->s;
    r->s = old * 6364136223846793005ull + 1442695040888963407ull;
    uint32_t x = (uint32_t)(((old >> 18) ^ old) >> 27);
    unsigned rot = (unsigned)(old >> 59);
    return (x >> rot) | (x << ((32u - rot) & 31u));
}

/* 0..n-1 (n > 0), by multiply-shift: no modulo bias worth speaking of. */
static uint32_t rng_below(rng *r, uint32_t n)
{
    return (uint32_t)(((uint64_t)rng_u32(r) * n) >> 32);
}

/* Value in lo..hi (inclusive), as a 32-bit two's complement word. */
static uint32_t rng_span(rng *r, int32_t lo, int32_t hi)
{
    return (uint32_t)lo + rng_below(r, (uint32_t)hi - (uint32_t)lo + 1u);
}

static uint32_t pack16(int32_t lo, int32_t hi)
{
    return ((uint32_t)lo & 0xFFFFu) | (((uint32_t)hi & 0xFFFFu) << 16);
}

/* One 16-bit half: a limiter or sign edge, a value of random bit length,
 * or noise. */
static uint32_t rng_half16(rng *r)
{
    static const uint16_t edges[] = {0x0000, 0x0001, 0x0002, 0xFFFF, 0xFFFE, 0x7FFF, 0x8000,
                                     0x8001, 0x1000, 0x0FFF, 0x1001, 0xF000, 0xEFFF, 0x0080,
                                     0x0F80, 0x03FF, 0x0400, 0xFC00, 0xFBFF};
    uint32_t pick = rng_below(r, 8);
    if (pick < 2)
        return edges[rng_below(r, (uint32_t)(sizeof edges / sizeof edges[0]))];
    if (pick < 5) {
        uint32_t bits = 1 + rng_below(r, 15);
        uint32_t v = rng_u32(r) & ((1u << bits) - 1u);
        return (rng_below(r, 2) ? 0u - v : v) & 0xFFFFu;
    }
    return rng_u32(r) & 0xFFFFu;
}

/* A register word: 32-bit edges, two halves as above, a small signed
 * number, or noise. */
static uint32_t rng_word(rng *r)
{
    static const uint32_t edges[] = {0x00000000u, 0x00000001u, 0xFFFFFFFFu, 0x7FFFFFFFu,
                                     0x80000000u, 0x80000001u, 0x00007FFFu, 0xFFFF8000u,
                                     0x00008000u, 0x0000FFFFu, 0x7FFF7FFFu, 0x80008000u,
                                     0x00010000u, 0x7FFFF000u, 0x80000FFFu, 0x00FF0000u,
                                     0xFF000000u, 0x01000000u};
    switch (rng_below(r, 5)) {
    case 0:
        return edges[rng_below(r, (uint32_t)(sizeof edges / sizeof edges[0]))];
    case 1:
    case 2:
        return rng_half16(r) | (rng_half16(r) << 16);
    case 3:
        return rng_span(r, -0x200000, 0x200000);
    default:
        return rng_u32(r);
    }
}

/* A direction of length 0x1000 (1.0 in 1.3.12). */
static void rng_unit(rng *r, int32_t out[3])
{
    double v[3], len2;
    do {
        len2 = 0.0;
        for (int k = 0; k < 3; k++) {
            v[k] = (double)(int32_t)rng_span(r, -32768, 32768) / 32768.0;
            len2 += v[k] * v[k];
        }
    } while (len2 > 1.0 || len2 < 1.0 / 1024);
    double scale = 4096.0 / sqrt(len2);
    for (int k = 0; k < 3; k++)
        out[k] = (int32_t)floor(v[k] * scale + 0.5);
}

/* Store a 3x3 matrix (row-major, 9 values) at the five words from reg on. */
static void put_matrix(uint32_t w[64], unsigned reg, const int32_t m[9])
{
    for (unsigned k = 0; k < 4; k++)
        w[reg + k] = pack16(m[2 * k], m[2 * k + 1]);
    w[reg + 4] = pack16(m[8], 0);
}

/* A lit material: light directions as LLM rows, light colours 0..1.0,
 * a background colour near 0.5, a far colour, IR0 0..1.0, unit normals in
 * V0..V2, and random colour FIFO and RGBC. */
static void gen_lighting(rng *r, uint32_t w[64])
{
    int32_t m[9], n[3];
    for (int row = 0; row < 3; row++)
        rng_unit(r, &m[3 * row]);
    put_matrix(w, PSXGTE_L11L12, m);
    for (int k = 0; k < 9; k++)
        m[k] = (int32_t)rng_below(r, 0x1001);
    put_matrix(w, PSXGTE_LR1LR2, m);
    for (unsigned c = 0; c < 3; c++) {
        w[PSXGTE_RBK + c] = rng_span(r, 0x500, 0xB00);
        w[PSXGTE_RFC + c] = rng_below(r, 0x1000);
    }
    for (unsigned v = 0; v < 3; v++) {
        rng_unit(r, n);
        w[PSXGTE_VXY0 + 2 * v] = pack16(n[0], n[1]);
        w[PSXGTE_VZ0 + 2 * v] = pack16(n[2], 0);
        w[PSXGTE_RGB0 + v] = rng_u32(r);
    }
    for (unsigned k = 0; k < 4; k++)
        w[PSXGTE_IR0 + k] = rng_below(r, 0x1001);
    w[PSXGTE_RGBC] = rng_u32(r);
}

/* A camera: a rotation-sized matrix, a translation in front of it,
 * vertices of an object around the origin, a 320x240 screen. */
static void gen_geometry(rng *r, uint32_t w[64])
{
    int32_t m[9];
    for (int k = 0; k < 9; k++)
        m[k] = (int32_t)rng_span(r, -0x1000, 0x1000);
    put_matrix(w, PSXGTE_RT11RT12, m);
    w[PSXGTE_TRX] = rng_span(r, -0x1000, 0x1000);
    w[PSXGTE_TRY] = rng_span(r, -0x1000, 0x1000);
    w[PSXGTE_TRZ] = rng_span(r, 0, 0x3FFF);
    for (unsigned v = 0; v < 3; v++) {
        w[PSXGTE_VXY0 + 2 * v] = pack16((int32_t)rng_span(r, -0x400, 0x400),
                                        (int32_t)rng_span(r, -0x400, 0x400));
        w[PSXGTE_VZ0 + 2 * v] = rng_span(r, -0x400, 0x400) & 0xFFFFu;
    }
    w[PSXGTE_OFX] = 160u << 16;
    w[PSXGTE_OFY] = 120u << 16;
    w[PSXGTE_H] = rng_span(r, 0x100, 0x3FF);
    w[PSXGTE_DQA] = rng_span(r, -0x1FF, 0) & 0xFFFFu;
    w[PSXGTE_DQB] = rng_below(r, 0x1800000);
    w[PSXGTE_ZSF3] = 0x155;
    w[PSXGTE_ZSF4] = 0x100;
}

/* 64 register words: edge-heavy noise, a lit material, a camera, or a
 * lit material with a few registers knocked to an edge. */
static void gen_words(rng *r, uint32_t w[64])
{
    for (unsigned k = 0; k < 64; k++)
        w[k] = rng_word(r);
    uint32_t kind = rng_below(r, 4);
    if (kind == 1 || kind == 3)
        gen_lighting(r, w);
    if (kind == 2)
        gen_geometry(r, w);
    if (kind == 3) {
        for (uint32_t k = 1 + rng_below(r, 4); k > 0; k--)
            w[rng_below(r, 64)] = rng_word(r);
    }
}

/* A state holding gen_words as raw register values (the store form of a
 * write, without the side effects), with random precise colours. */
static void gen_state(rng *r, psxgte_state *s)
{
    uint32_t w[64];
    gen_words(r, w);
    psxgte_reset(s);
    for (unsigned k = 0; k < 64; k++)
        psxgte_set_raw(s, k, w[k]);
    for (unsigned fifo = 0; fifo < 3; fifo++)
        for (unsigned c = 0; c < 3; c++)
            s->precise_rgb[fifo][c] = (int32_t)rng_u32(r);
}

#endif
