/*
 * Lighting and colour commands: NCS/NCT, NCCS/NCCT, NCDS/NCDT, CC, CDP,
 * DCPL, DPCS/DPCT, INTPL, GPF and GPL. Every one ends in a colour FIFO push.
 * SPDX-License-Identifier: MIT
 */
#include "blocks.h"

#define CMD_ARGS unsigned sh = cmd_sh(cmd); int lm = (int)PSXGTE_CMD_LM(cmd); uint32_t fl = 0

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

PSXGTE_INLINE void ncs_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    nc_pass(s, 0, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void nct_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    for (unsigned k = 0; k < 3; k++)
        nc_pass(s, k, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void nccs_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    ncc_pass(s, 0, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void ncct_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    for (unsigned k = 0; k < 3; k++)
        ncc_pass(s, k, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void ncds_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    ncd_pass(s, 0, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void ncdt_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    for (unsigned k = 0; k < 3; k++)
        ncd_pass(s, k, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

/* BK + LCM * IR: the light colour stage alone (CC, CDP). */
PSXGTE_INLINE void light_colour(psxgte_state *s, unsigned sh, int lm, uint32_t *fl)
{
    int32_t m[9], v[3];
    int64_t bk[3];
    load_matrix(s, MAT_LCM, m);
    load_ir(s, v);
    load_translation(s, PSXGTE_RBK, bk);
    matvec(s, m, v, bk, sh, lm, fl);
}

PSXGTE_INLINE void cc_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    light_colour(s, sh, lm, &fl);
    colmul(s, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void cdp_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    int64_t base[3];
    light_colour(s, sh, lm, &fl);
    colour_times_ir(s, base);
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void dcpl_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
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
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)colour_byte(colour, r) * 65536;
    depthcue(s, base, sh, lm, fl);
    push_colour(s, fl, mode);
}

PSXGTE_INLINE void dpcs_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    dpc_pass(s, s->reg[PSXGTE_RGBC], sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

/* Each pass reads RGB0, which the previous pass's push has just moved on. */
PSXGTE_INLINE void dpct_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    for (unsigned k = 0; k < 3; k++)
        dpc_pass(s, s->reg[PSXGTE_RGB0], sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void intpl_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    int64_t base[3];
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)lo16(s->reg[PSXGTE_IR1 + r]) * 4096;
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void gpf_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    int32_t mac[3];
    int64_t ir0 = lo16(s->reg[PSXGTE_IR0]);
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64(a44(lo16(s->reg[PSXGTE_IR1 + r]) * ir0, (int)r + 1, &fl), sh));
    store_mac_ir(s, mac, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void gpl_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    int32_t mac[3];
    int64_t ir0 = lo16(s->reg[PSXGTE_IR0]);
    for (unsigned r = 0; r < 3; r++) {
        int64_t m = (int64_t)s32(s->reg[PSXGTE_MAC1 + r]) * ((int64_t)1 << sh);
        mac[r] = s32(asr64(a44(m + lo16(s->reg[PSXGTE_IR1 + r]) * ir0, (int)r + 1, &fl), sh));
    }
    store_mac_ir(s, mac, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_DEFINE_CMD(ncs)
PSXGTE_DEFINE_CMD(nct)
PSXGTE_DEFINE_CMD(nccs)
PSXGTE_DEFINE_CMD(ncct)
PSXGTE_DEFINE_CMD(ncds)
PSXGTE_DEFINE_CMD(ncdt)
PSXGTE_DEFINE_CMD(cc)
PSXGTE_DEFINE_CMD(cdp)
PSXGTE_DEFINE_CMD(dcpl)
PSXGTE_DEFINE_CMD(dpcs)
PSXGTE_DEFINE_CMD(dpct)
PSXGTE_DEFINE_CMD(intpl)
PSXGTE_DEFINE_CMD(gpf)
PSXGTE_DEFINE_CMD(gpl)
