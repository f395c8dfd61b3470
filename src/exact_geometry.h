/*
 * The exact geometry commands: RTPS, RTPT, NCLIP, AVSZ3, AVSZ4, MVMVA, SQR
 * and OP, step by step in the hardware's order (docs/gte-spec.md sections
 * 4, 6 and 7; the letters A..H are the primitives of section 4, arith.h).
 * Every partial sum is checked against 44 bits, every limiter sets its
 * flag. These are the reference: the fast bodies of fast_geometry.h must
 * equal them, and fall back to them (commands_gen.c) when they cannot.
 *
 * Each takes the 25-bit command word and the mode (MODE_FLAGS: store FLAG;
 * MODE_PRECISE: keep unrounded colours; internal.h).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_EXACT_GEOMETRY_H
#define PSXGTE_EXACT_GEOMETRY_H

#include "exact_blocks.h"

/* 4 E: s = leading_zeros_16(z), for 1 <= z <= 0xFFFF. */
PSXGTE_INLINE unsigned unr_shift(uint32_t z)
{
    /* clz is 16..31 and - 16 is ^ 16 (which folds into the xor that turns
     * bsr into clz) */
#if defined(__GNUC__)
    return (unsigned)__builtin_clz(z) ^ 16u;
#else
    unsigned shift = 0;
    while (!(z & (0x8000u >> shift)))
        shift++;
    return shift;
#endif
}

/* 4 E, for h < 2z (so z >= 1): the UNR reciprocal divide H / SZ3 (17-bit
 * result, 16 fraction bits). Every step stays non-negative (d * u < 2^25),
 * so the spec's arithmetic shifts are plain ones here. */
PSXGTE_INLINE uint32_t unr_quotient(uint32_t h, uint32_t z)
{
    unsigned shift = unr_shift(z);
    /* d = z << s (64-bit, so that the - 0x200 below folds into the load's
     * address) */
    uint64_t d = (uint64_t)(z << shift);
    /* u = UNR[(d - 0x7FC0) >> 7] + 0x101: psxgte_i_unr_seed holds it by d >> 6 */
    uint64_t u = psxgte_i_unr_seed[(d >> 6) - 0x200];
    /* d = (0x2000080 - d*u) >> 8; d = (0x0000080 + d*u) >> 8 */
    d = (0x2000080u - d * u) >> 8;
    d = (0x80u + d * u) >> 8;
    /* q = min(0x1FFFF, (n*d + 0x8000) >> 16) with n = h << s, no flag */
    uint64_t q = (((uint64_t)h << shift) * d + 0x8000u) >> 16;
    return q > 0x1FFFF ? 0x1FFFFu : (uint32_t)q;
}

/* 4 E: the whole divide, with its overflow case. */
PSXGTE_INLINE uint32_t unr_divide(uint32_t h, uint32_t z, uint32_t *fl)
{
    /* if h >= 2z: q = 0x1FFFF, FLAG[17] */
    if (h >= 2 * z) {
        *fl |= PSXGTE_FLAG_DIV_OVF;
        return 0x1FFFF;
    }
    return unr_quotient(h, z);
}

/* 6 RTPS/RTPT: one vertex Vk; `last` adds the depth cue of the last vertex. */
PSXGTE_INLINE void rtp_vertex(psxgte_state *s, const int32_t rt[9], const int64_t tr[3],
                              unsigned k, unsigned sh, int lm, int last, uint32_t *fl)
{
    int32_t v[3];
    int64_t acc[3];
    load_vector(s, k, v);
    /* acc[r] = A(A(A(TR[r]<<12 + RT[r][0]*Vk.x) + RT[r][1]*Vk.y) + RT[r][2]*Vk.z) */
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++) {
        int i = (int)r + 1;
        int64_t a = a44(tr[r] + (int64_t)rt[3 * r] * v[0], i, fl);
        a = a44(a + (int64_t)rt[3 * r + 1] * v[1], i, fl);
        acc[r] = a44(a + (int64_t)rt[3 * r + 2] * v[2], i, fl);
    }
    /* MACi = s32(acc[r] >> sh) */
    int32_t mac1 = s32(asr64(acc[0], sh));
    int32_t mac2 = s32(asr64(acc[1], sh));
    int32_t mac3 = s32(asr64(acc[2], sh));
    s->reg[PSXGTE_MAC1] = (uint32_t)mac1;
    s->reg[PSXGTE_MAC2] = (uint32_t)mac2;
    s->reg[PSXGTE_MAC3] = (uint32_t)mac3;
    /* IR1 = limB(MAC1, lm); IR2 = limB(MAC2, lm) */
    int32_t ir1 = lim_ir(mac1, lm, 1, fl);
    int32_t ir2 = lim_ir(mac2, lm, 2, fl);
    s->reg[PSXGTE_IR1] = (uint32_t)ir1;
    s->reg[PSXGTE_IR2] = (uint32_t)ir2;

    /* z = s32(acc[2] >> 12) whatever sf; FLAG[22] from z against the lm = 0
     * range; IR3 = clamp(MAC3, lm ? 0 : -0x8000, 0x7FFF) with no flag */
    int32_t z = s32(asr64(acc[2], 12));
    if (z < -0x8000 || z > 0x7FFF)
        *fl |= PSXGTE_FLAG_IR3_SAT;
    int32_t lo = lm ? 0 : -0x8000;
    s->reg[PSXGTE_IR3] = (uint32_t)(mac3 < lo ? lo : mac3 > 0x7FFF ? 0x7FFF : mac3);

    /* SZ FIFO: SZ0 <- SZ1, SZ1 <- SZ2, SZ2 <- SZ3, SZ3 <- limD(z) */
    s->reg[PSXGTE_SZ0] = s->reg[PSXGTE_SZ1];
    s->reg[PSXGTE_SZ1] = s->reg[PSXGTE_SZ2];
    s->reg[PSXGTE_SZ2] = s->reg[PSXGTE_SZ3];
    uint32_t sz3 = lim_sz(z, fl);
    s->reg[PSXGTE_SZ3] = sz3;

    /* q = E(H, SZ3); x = F(q*IR1 + OFX); y = F(q*IR2 + OFY) */
    int64_t q = unr_divide(s->reg[PSXGTE_H] & 0xFFFFu, sz3, fl);
    int64_t px = q * ir1;
    /* Widescreen correction (not hardware; off unless set): q*IR1 scaled by
     * 4*den / (3*num), truncated, before OFX (psxgte_set_aspect_ratio). */
    if (s->aspect[0])
        px = px * (4 * (int64_t)s->aspect[1]) / (3 * (int64_t)s->aspect[0]);
    int64_t x = chk_mac0(px + s32(s->reg[PSXGTE_OFX]), fl);
    int64_t y = chk_mac0(q * ir2 + s32(s->reg[PSXGTE_OFY]), fl);
    PSXGTE_HOOK_SXY(s, x, y);
    /* SXY FIFO: SXY0 <- SXY1, SXY1 <- SXY2, SXY2 <- (limG(x >> 16), limG(y >> 16)) */
    uint32_t sx = (uint32_t)lim_sxy(asr64(x, 16), PSXGTE_FLAG_SX2_SAT, fl);
    uint32_t sy = (uint32_t)lim_sxy(asr64(y, 16), PSXGTE_FLAG_SY2_SAT, fl);
    s->reg[PSXGTE_SXY0] = s->reg[PSXGTE_SXY1];
    s->reg[PSXGTE_SXY1] = s->reg[PSXGTE_SXY2];
    s->reg[PSXGTE_SXY2] = (sx & 0xFFFFu) | (sy << 16);

    /* if last: d = F(q*DQA + DQB); MAC0 = s32(d); IR0 = limH(d >> 12) */
    if (last) {
        int64_t d = chk_mac0(q * lo16(s->reg[PSXGTE_DQA]) + s32(s->reg[PSXGTE_DQB]), fl);
        s->reg[PSXGTE_MAC0] = (uint32_t)s32(d);
        s->reg[PSXGTE_IR0] = (uint32_t)lim_ir0(asr64(d, 12), fl);
    }
}

/* 6 RTPS: V0, last. */
PSXGTE_INLINE void exact_rtps(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    int32_t rt[9];
    int64_t tr[3];
    load_matrix(s, PSXGTE_RT11RT12, rt);
    load_translation(s, PSXGTE_TRX, tr);
    rtp_vertex(s, rt, tr, 0, cmd_sh(cmd), (int)PSXGTE_CMD_LM(cmd), 1, &fl);
    store_flag(s, fl, mode);
}

/* 6 RTPT: V0, V1, V2 in that order, the last one last. */
PSXGTE_INLINE void exact_rtpt(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    int32_t rt[9];
    int64_t tr[3];
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    load_matrix(s, PSXGTE_RT11RT12, rt);
    load_translation(s, PSXGTE_TRX, tr);
    rtp_vertex(s, rt, tr, 0, sh, lm, 0, &fl);
    rtp_vertex(s, rt, tr, 1, sh, lm, 0, &fl);
    rtp_vertex(s, rt, tr, 2, sh, lm, 1, &fl);
    store_flag(s, fl, mode);
}

/* 6 NCLIP: MAC0 = s32(F(SX0*SY1 + SX1*SY2 + SX2*SY0 - SX0*SY2 - SX1*SY0 - SX2*SY1)).
 * sf and lm are ignored. */
PSXGTE_INLINE void exact_nclip(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    uint32_t fl = 0;
    int64_t x0 = lo16(s->reg[PSXGTE_SXY0]), y0 = hi16(s->reg[PSXGTE_SXY0]);
    int64_t x1 = lo16(s->reg[PSXGTE_SXY1]), y1 = hi16(s->reg[PSXGTE_SXY1]);
    int64_t x2 = lo16(s->reg[PSXGTE_SXY2]), y2 = hi16(s->reg[PSXGTE_SXY2]);
    /* the same integer, factored: three products instead of six */
    int64_t m = chk_mac0(x0 * (y1 - y2) + x1 * (y2 - y0) + x2 * (y0 - y1), &fl);
    s->reg[PSXGTE_MAC0] = (uint32_t)s32(m);
    store_flag(s, fl, mode);
}

/* 6 AVSZ3/AVSZ4: s = F(ZSF * sum of SZ); MAC0 = s32(s); OTZ = limD(s >> 12),
 * from the full s. */
PSXGTE_INLINE void avsz(psxgte_state *s, int64_t zsf, int64_t sum, unsigned mode)
{
    uint32_t fl = 0;
    int64_t m = chk_mac0(zsf * sum, &fl);
    s->reg[PSXGTE_MAC0] = (uint32_t)s32(m);
    s->reg[PSXGTE_OTZ] = lim_sz(asr64(m, 12), &fl);
    store_flag(s, fl, mode);
}

/* 6 AVSZ3: ZSF3 * (SZ1 + SZ2 + SZ3). */
PSXGTE_INLINE void exact_avsz3(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    int64_t sum = (int64_t)s->reg[PSXGTE_SZ1] + s->reg[PSXGTE_SZ2] + s->reg[PSXGTE_SZ3];
    avsz(s, lo16(s->reg[PSXGTE_ZSF3]), sum, mode);
}

/* 6 AVSZ4: ZSF4 * (SZ0 + SZ1 + SZ2 + SZ3). */
PSXGTE_INLINE void exact_avsz4(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    int64_t sum = (int64_t)s->reg[PSXGTE_SZ0] + s->reg[PSXGTE_SZ1] + s->reg[PSXGTE_SZ2] +
                  s->reg[PSXGTE_SZ3];
    avsz(s, lo16(s->reg[PSXGTE_ZSF4]), sum, mode);
}

/* 7 MVMVA: M by mx, V by v, T by cv; MATVEC(M, V, T, lm) for cv != 2. */
PSXGTE_INLINE void exact_mvmva(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    unsigned mx = PSXGTE_CMD_MX(cmd), vs = PSXGTE_CMD_V(cmd), cv = PSXGTE_CMD_CV(cmd);
    int32_t m[9], v[3];
    int64_t t[3] = {0, 0, 0};

    if (mx == PSXGTE_MX_BAD) {
        /* mx = 3, no matrix: rows -(R<<4), R<<4, IR0 / RT13 x3 / RT22 x3 */
        int32_t r4 = colour_byte(s->reg[PSXGTE_RGBC], 0) * 16;
        int32_t rt13 = lo16(s->reg[PSXGTE_RT13RT21]);
        int32_t rt22 = lo16(s->reg[PSXGTE_RT22RT23]);
        m[0] = -r4;
        m[1] = r4;
        m[2] = lo16(s->reg[PSXGTE_IR0]);
        m[3] = m[4] = m[5] = rt13;
        m[6] = m[7] = m[8] = rt22;
    } else {
        load_matrix(s, PSXGTE_RT11RT12 + 8u * mx, m);
    }
    if (vs == PSXGTE_V_IR)
        load_ir(s, v);
    else
        load_vector(s, vs, v);

    if (cv != PSXGTE_CV_FC) {
        if (cv != PSXGTE_CV_NONE)
            load_translation(s, cv == PSXGTE_CV_TR ? PSXGTE_TRX : PSXGTE_RBK, t);
        matvec(s, m, v, t, sh, lm, &fl);
    } else {
        /* cv = 2: a = A(FC[r]<<12 + M[r][0]*V[0]) and limB(s32(a >> sh), 0)
         * reach only FLAG; acc = A(A(M[r][1]*V[1]) + M[r][2]*V[2]) */
        int32_t mac[3];
        load_translation(s, PSXGTE_RFC, t);
        PSXGTE_UNROLL
        for (unsigned r = 0; r < 3; r++) {
            int i = (int)r + 1;
            int64_t a = a44(t[r] + (int64_t)m[3 * r] * v[0], i, &fl);
            (void)lim_ir(s32(asr64(a, sh)), 0, i, &fl);
            int64_t acc = a44((int64_t)m[3 * r + 1] * v[1], i, &fl);
            acc = a44(acc + (int64_t)m[3 * r + 2] * v[2], i, &fl);
            mac[r] = s32(asr64(acc, sh));
        }
        store_mac_ir(s, mac, lm, &fl);
    }
    store_flag(s, fl, mode);
}

/* 6 SQR: MACi = s32(A(IRi*IRi) >> sh); IRi = limB(MACi, lm).
 * |IRi| <= 0x8000, so IRi*IRi <= 2^30: the 44-bit check A cannot fire. */
PSXGTE_INLINE void exact_sqr(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    unsigned sh = cmd_sh(cmd);
    int32_t v[3], mac[3];
    load_ir(s, v);
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64((int64_t)v[r] * v[r], sh));
    store_mac_ir(s, mac, (int)PSXGTE_CMD_LM(cmd), &fl);
    store_flag(s, fl, mode);
}

/* 6 OP: the cross product of IR with the diagonal D1..D3 = RT11, RT22, RT33:
 * MAC1 = s32(A(IR3*D2 - IR2*D3) >> sh), MAC2 = s32(A(IR1*D3 - IR3*D1) >> sh),
 * MAC3 = s32(A(IR2*D1 - IR1*D2) >> sh); IRi = limB(MACi, lm). */
PSXGTE_INLINE void exact_op(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    unsigned sh = cmd_sh(cmd);
    int32_t ir[3], mac[3];
    load_ir(s, ir);
    int64_t d1 = lo16(s->reg[PSXGTE_RT11RT12]);
    int64_t d2 = lo16(s->reg[PSXGTE_RT22RT23]);
    int64_t d3 = lo16(s->reg[PSXGTE_RT33]);
    /* each product is at most 2^30 in size and the difference of two at
     * most 2^31: the 44-bit checks A cannot fire */
    mac[0] = s32(asr64(ir[2] * d2 - ir[1] * d3, sh));
    mac[1] = s32(asr64(ir[0] * d3 - ir[2] * d1, sh));
    mac[2] = s32(asr64(ir[1] * d1 - ir[0] * d2, sh));
    store_mac_ir(s, mac, (int)PSXGTE_CMD_LM(cmd), &fl);
    store_flag(s, fl, mode);
}

#endif
