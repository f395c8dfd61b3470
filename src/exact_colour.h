/*
 * The exact colour commands: NCS, NCT, NCCS, NCCT, NCDS, NCDT, CC, CDP,
 * DCPL, DPCS, DPCT, INTPL, GPF and GPL, step by step in the hardware's
 * order (docs/gte-spec.md section 6, with the building blocks of section 5
 * in exact_blocks.h). Every one ends in a colour FIFO push (C). These are
 * the reference: the fast bodies of fast_colour.h must equal them, and
 * fall back to them (commands_gen.c) when they cannot.
 *
 * Each takes the 25-bit command word and the mode (MODE_FLAGS: store FLAG;
 * MODE_PRECISE: keep unrounded colours; internal.h).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_EXACT_COLOUR_H
#define PSXGTE_EXACT_COLOUR_H

#include "exact_blocks.h"

/* Normal colour: BK + LCM * (LLM * V). */
PSXGTE_INLINE void nc_pass(psxgte_state *s, unsigned k, unsigned sh, int lm, uint32_t *fl, unsigned mode)
{
    light(s, k, sh, lm, fl);
    push_colour(s, fl, mode);
}

/* Normal colour times the material colour RGBC. */
PSXGTE_INLINE void ncc_pass(psxgte_state *s, unsigned k, unsigned sh, int lm, uint32_t *fl, unsigned mode)
{
    light(s, k, sh, lm, fl);
    colmul(s, sh, lm, fl);
    push_colour(s, fl, mode);
}

/* Normal colour times RGBC, depth-cued towards FC by IR0. */
PSXGTE_INLINE void ncd_pass(psxgte_state *s, unsigned k, unsigned sh, int lm, uint32_t *fl, unsigned mode)
{
    int64_t base[3];
    light(s, k, sh, lm, fl);
    colour_times_ir(s, base);
    depthcue(s, base, sh, lm, fl);
    push_colour(s, fl, mode);
}

/* What follows the light stage in the NC family. */
enum { NC_PLAIN, NC_COLOUR, NC_DEPTH };

/* NCS/NCT, NCCS/NCCT, NCDS/NCDT on V0 (passes 1) or V0..V2 (passes 3),
 * step by step; kind and passes are constants of each caller. */
PSXGTE_INLINE void nc_family_exact(psxgte_state *s, uint32_t cmd, unsigned mode, int kind,
                                  unsigned passes)
{
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    uint32_t fl = 0;
    for (unsigned k = 0; k < passes; k++) {
        if (kind == NC_PLAIN)
            nc_pass(s, k, sh, lm, &fl, mode);
        else if (kind == NC_COLOUR)
            ncc_pass(s, k, sh, lm, &fl, mode);
        else
            ncd_pass(s, k, sh, lm, &fl, mode);
    }
    store_flag(s, fl, mode);
}

/* 6 NCS: LIGHT(V0); C */
PSXGTE_INLINE void exact_ncs(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    nc_family_exact(s, cmd, mode, NC_PLAIN, 1);
}

/* 6 NCT: 3x { LIGHT(Vk); C }, k = 0, 1, 2 */
PSXGTE_INLINE void exact_nct(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    nc_family_exact(s, cmd, mode, NC_PLAIN, 3);
}

/* 6 NCCS: LIGHT(V0); COLMUL; C */
PSXGTE_INLINE void exact_nccs(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    nc_family_exact(s, cmd, mode, NC_COLOUR, 1);
}

/* 6 NCCT: 3x { LIGHT(Vk); COLMUL; C } */
PSXGTE_INLINE void exact_ncct(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    nc_family_exact(s, cmd, mode, NC_COLOUR, 3);
}

/* 6 NCDS: LIGHT(V0); base = (C[r]*IRi) << 4; DEPTHCUE(base); C */
PSXGTE_INLINE void exact_ncds(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    nc_family_exact(s, cmd, mode, NC_DEPTH, 1);
}

/* 6 NCDT: 3x { LIGHT(Vk); base = (C[r]*IRi) << 4; DEPTHCUE(base); C } */
PSXGTE_INLINE void exact_ncdt(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    nc_family_exact(s, cmd, mode, NC_DEPTH, 3);
}


/* BK + LCM * IR: the light colour stage alone (CC, CDP). */
PSXGTE_INLINE void light_colour(psxgte_state *s, unsigned sh, int lm, uint32_t *fl)
{
    int32_t m[9], v[3];
    int64_t bk[3];
    load_matrix(s, PSXGTE_LR1LR2, m);
    load_ir(s, v);
    load_translation(s, PSXGTE_RBK, bk);
    matvec(s, m, v, bk, sh, lm, fl);
}

PSXGTE_INLINE void exact_cc(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    uint32_t fl = 0;
    light_colour(s, sh, lm, &fl);
    colmul(s, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void exact_cdp(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    uint32_t fl = 0;
    int64_t base[3];
    light_colour(s, sh, lm, &fl);
    colour_times_ir(s, base);
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void exact_dcpl(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    uint32_t fl = 0;
    int64_t base[3];
    colour_times_ir(s, base);
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

/* Depth cue of a colour word's own bytes (IR fixed at 1.0). */
PSXGTE_INLINE void dpc_pass(psxgte_state *s, uint32_t colour, unsigned sh, int lm,
                            uint32_t *fl, unsigned mode)
{
    int64_t base[3];
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)colour_byte(colour, r) * 65536;
    depthcue(s, base, sh, lm, fl);
    push_colour(s, fl, mode);
}

PSXGTE_INLINE void exact_dpcs(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    uint32_t fl = 0;
    dpc_pass(s, s->reg[PSXGTE_RGBC], sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

/* Each pass reads RGB0, which the previous pass's push has just moved on. */
PSXGTE_INLINE void exact_dpct(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    uint32_t fl = 0;
    PSXGTE_UNROLL
    for (unsigned k = 0; k < 3; k++)
        dpc_pass(s, s->reg[PSXGTE_RGB0], sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void exact_intpl(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    uint32_t fl = 0;
    int64_t base[3];
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)lo16(s->reg[PSXGTE_IR1 + r]) * 4096;
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void exact_gpl(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    uint32_t fl = 0;
    int32_t mac[3];
    int64_t ir0 = lo16(s->reg[PSXGTE_IR0]);
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++) {
        int64_t m = (int64_t)s32(s->reg[PSXGTE_MAC1 + r]) * ((int64_t)1 << sh);
        mac[r] = s32(asr64(a44(m + lo16(s->reg[PSXGTE_IR1 + r]) * ir0, (int)r + 1, &fl), sh));
    }
    store_mac_ir(s, mac, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

/* 6 GPF: MACi = s32(A(IRi*IR0) >> sh); IRi = limB(MACi, lm); C. */
PSXGTE_INLINE void exact_gpf(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    uint32_t fl = 0;
    int32_t mac[3];
    int64_t ir0 = lo16(s->reg[PSXGTE_IR0]);
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64(a44(lo16(s->reg[PSXGTE_IR1 + r]) * ir0, (int)r + 1, &fl), sh));
    store_mac_ir(s, mac, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

#endif
