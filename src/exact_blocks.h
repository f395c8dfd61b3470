/*
 * Building blocks of the exact commands (docs/gte-spec.md section 5):
 * register loads, the matrix-vector product with its 44-bit checks, the
 * colour FIFO push, colour multiply, depth cue and the light stages, each
 * in the hardware's order of operations.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_EXACT_BLOCKS_H
#define PSXGTE_EXACT_BLOCKS_H

#include "hooks.h"
#include "internal.h"

/* The matrix whose first register is base (PSXGTE_RT11RT12, PSXGTE_L11L12
 * or PSXGTE_LR1LR2). Written out: as a loop, gcc vectorises it into more
 * work than it saves. */
PSXGTE_INLINE void load_matrix(const psxgte_state *s, unsigned base, int32_t m[9])
{
    const uint32_t *w = &s->reg[base];
    m[0] = lo16(w[0]);
    m[1] = hi16(w[0]);
    m[2] = lo16(w[1]);
    m[3] = hi16(w[1]);
    m[4] = lo16(w[2]);
    m[5] = hi16(w[2]);
    m[6] = lo16(w[3]);
    m[7] = hi16(w[3]);
    m[8] = lo16(w[4]);
}

/* Vector k (0..2) from VXYk / VZk. */
PSXGTE_INLINE void load_vector(const psxgte_state *s, unsigned k, int32_t v[3])
{
    uint32_t xy = s->reg[PSXGTE_VXY0 + 2 * k];
    v[0] = lo16(xy);
    v[1] = hi16(xy);
    v[2] = lo16(s->reg[PSXGTE_VZ0 + 2 * k]);
}

PSXGTE_INLINE void load_ir(const psxgte_state *s, int32_t v[3])
{
    v[0] = lo16(s->reg[PSXGTE_IR1]);
    v[1] = lo16(s->reg[PSXGTE_IR2]);
    v[2] = lo16(s->reg[PSXGTE_IR3]);
}

/* Translation vector from three 32-bit registers, pre-shifted by 12. */
PSXGTE_INLINE void load_translation(const psxgte_state *s, unsigned base, int64_t t[3])
{
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        t[r] = (int64_t)s32(s->reg[base + r]) * 4096;
}

PSXGTE_INLINE void store_mac_ir(psxgte_state *s, const int32_t mac[3], int lm, uint32_t *fl)
{
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++) {
        s->reg[PSXGTE_MAC1 + r] = (uint32_t)mac[r];
        s->reg[PSXGTE_IR1 + r] = (uint32_t)lim_ir(mac[r], lm, (int)r + 1, fl);
    }
}

/* MATVEC: MACi = (T<<12 + M*V) >> sh with the 44-bit check after each
 * addition; IRi = limB(MACi). t may be NULL for no translation. */
PSXGTE_INLINE void matvec(psxgte_state *s, const int32_t m[9], const int32_t v[3],
                          const int64_t *t, unsigned sh, int lm, uint32_t *fl)
{
    int32_t mac[3];
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++) {
        int i = (int)r + 1;
        int64_t acc = a44((t ? t[r] : 0) + (int64_t)m[3 * r] * v[0], i, fl);
        acc = a44(acc + (int64_t)m[3 * r + 1] * v[1], i, fl);
        acc = a44(acc + (int64_t)m[3 * r + 2] * v[2], i, fl);
        mac[r] = s32(asr64(acc, sh));
    }
    store_mac_ir(s, mac, lm, fl);
}

/* C: push the colour of MAC1..3 (CODE from RGBC) into the colour FIFO.
 * The precise tier also keeps MAC1..3 themselves (the colour in 1/16 units,
 * before the >> 4 and the clamp) in a FIFO beside RGB0..2. */
PSXGTE_INLINE void push_colour(psxgte_state *s, uint32_t *fl, unsigned mode)
{
    uint32_t c = lim_col(s32(s->reg[PSXGTE_MAC1]), 1, fl) |
                 lim_col(s32(s->reg[PSXGTE_MAC2]), 2, fl) << 8 |
                 lim_col(s32(s->reg[PSXGTE_MAC3]), 3, fl) << 16 |
                 (s->reg[PSXGTE_RGBC] & 0xFF000000u);
    s->reg[PSXGTE_RGB0] = s->reg[PSXGTE_RGB1];
    s->reg[PSXGTE_RGB1] = s->reg[PSXGTE_RGB2];
    s->reg[PSXGTE_RGB2] = c;
    PSXGTE_HOOK_COLOUR(s, s32(s->reg[PSXGTE_MAC1]), s32(s->reg[PSXGTE_MAC2]),
                       s32(s->reg[PSXGTE_MAC3]));
    if (mode & MODE_PRECISE) {
        PSXGTE_UNROLL
        for (unsigned r = 0; r < 3; r++) {
            s->precise_rgb[0][r] = s->precise_rgb[1][r];
            s->precise_rgb[1][r] = s->precise_rgb[2][r];
            s->precise_rgb[2][r] = s32(s->reg[PSXGTE_MAC1 + r]);
        }
    }
}

/* Colour byte r (0..2) of a colour word. */
PSXGTE_INLINE int32_t colour_byte(uint32_t w, unsigned r)
{
    return (int32_t)((w >> (8 * r)) & 0xFFu);
}

/* base = (C * IR) << 4 from RGBC and the current IR1..3. */
PSXGTE_INLINE void colour_times_ir(const psxgte_state *s, int64_t base[3])
{
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)colour_byte(rgbc, r) * lo16(s->reg[PSXGTE_IR1 + r]) * 16;
}

/* COLMUL: MACi = (C * IRi) << 4 >> sh, IRi = limB(MACi). */
PSXGTE_INLINE void colmul(psxgte_state *s, unsigned sh, int lm, uint32_t *fl)
{
    int64_t base[3];
    int32_t mac[3];
    colour_times_ir(s, base);
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64(a44(base[r], (int)r + 1, fl), sh));
    store_mac_ir(s, mac, lm, fl);
}

/* DEPTHCUE: MAC = base + (FC - base) * IR0, the interpolation towards the
 * far colour. Step 1 limits with lm = 0 whatever the command says. */
PSXGTE_INLINE void depthcue(psxgte_state *s, const int64_t base[3], unsigned sh, int lm,
                            uint32_t *fl)
{
    int32_t ir[3], mac[3];
    int64_t ir0 = lo16(s->reg[PSXGTE_IR0]);
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++) {
        int i = (int)r + 1;
        int64_t t = a44((int64_t)s32(s->reg[PSXGTE_RFC + r]) * 4096 - base[r], i, fl);
        ir[r] = lim_ir(s32(asr64(t, sh)), 0, i, fl);
    }
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64(a44(ir[r] * ir0 + base[r], (int)r + 1, fl), sh));
    store_mac_ir(s, mac, lm, fl);
}

/* LIGHT: IR = limB(LLM * V), then MAC/IR = BK + LCM * IR. */
PSXGTE_INLINE void light(psxgte_state *s, unsigned k, unsigned sh, int lm, uint32_t *fl)
{
    int32_t m[9], v[3];
    int64_t bk[3];
    load_matrix(s, PSXGTE_L11L12, m);
    load_vector(s, k, v);
    matvec(s, m, v, NULL, sh, lm, fl);
    load_matrix(s, PSXGTE_LR1LR2, m);
    load_ir(s, v);
    load_translation(s, PSXGTE_RBK, bk);
    matvec(s, m, v, bk, sh, lm, fl);
}

#endif
