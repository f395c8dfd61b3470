/*
 * Lighting and colour commands: NCS/NCT, NCCS/NCCT, NCDS/NCDT, CC, CDP,
 * DCPL, DPCS/DPCT, INTPL, GPF and GPL. Every one ends in a colour FIFO push.
 *
 * Each command has a full body (every partial sum checked against 44 bits,
 * the hardware's order of operations step by step) and a fast body (see
 * the fast-path blocks in blocks.h) that falls back to the full one only
 * in the exact tiers and only when a translation is too large to rule out
 * a MAC overflow flag.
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

/* What follows the light stage in the NC family. */
enum { NC_PLAIN, NC_COLOUR, NC_DEPTH };

/* NCS/NCT, NCCS/NCCT, NCDS/NCDT on V0 (passes 1) or V0..V2 (passes 3),
 * step by step; kind and passes are constants of each caller. */
PSXGTE_INLINE void nc_family_full(psxgte_state *s, uint32_t cmd, unsigned mode, int kind,
                                  unsigned passes)
{
    CMD_ARGS;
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

/* Each NC-family command as (name, kind, passes), for M. */
#define NC_FAMILY_ALL(M)                                                      \
    M(ncs, NC_PLAIN, 1)                                                       \
    M(nct, NC_PLAIN, 3)                                                       \
    M(nccs, NC_COLOUR, 1)                                                     \
    M(ncct, NC_COLOUR, 3)                                                     \
    M(ncds, NC_DEPTH, 1)                                                      \
    M(ncdt, NC_DEPTH, 3)
#define NC_FULL_BODY(name, kind, passes)                                      \
    PSXGTE_INLINE void name##_full_body(psxgte_state *s, uint32_t cmd, unsigned mode) \
    {                                                                         \
        nc_family_full(s, cmd, mode, kind, passes);                           \
    }
NC_FAMILY_ALL(NC_FULL_BODY)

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

PSXGTE_INLINE void cc_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    light_colour(s, sh, lm, &fl);
    colmul(s, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void cdp_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    int64_t base[3];
    light_colour(s, sh, lm, &fl);
    colour_times_ir(s, base);
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void dcpl_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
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

PSXGTE_INLINE void dpcs_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    dpc_pass(s, s->reg[PSXGTE_RGBC], sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

/* Each pass reads RGB0, which the previous pass's push has just moved on. */
PSXGTE_INLINE void dpct_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    for (unsigned k = 0; k < 3; k++)
        dpc_pass(s, s->reg[PSXGTE_RGB0], sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void intpl_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    int64_t base[3];
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)lo16(s->reg[PSXGTE_IR1 + r]) * 4096;
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void gpl_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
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

/* Full bodies as out-of-line functions for the rare fallback. */
#define DEFINE_FULL(name)                                                     \
    PSXGTE_NOINLINE void name##_full(psxgte_state *s, uint32_t cmd, unsigned mode) \
    {                                                                         \
        name##_full_body(s, cmd, mode);                                       \
    }
DEFINE_FULL(ncs)
DEFINE_FULL(nct)
DEFINE_FULL(nccs)
DEFINE_FULL(ncct)
DEFINE_FULL(ncds)
DEFINE_FULL(ncdt)
DEFINE_FULL(cc)
DEFINE_FULL(cdp)
DEFINE_FULL(dcpl)
DEFINE_FULL(dpcs)
DEFINE_FULL(dpct)
DEFINE_FULL(intpl)

DEFINE_FULL(gpl)

#define FAST_ARGS                                                             \
    unsigned sh = cmd_sh(cmd);                                                \
    int32_t lo = PSXGTE_CMD_LM(cmd) ? 0 : -0x8000;                            \
    fdirt d = FDIRT_INIT

/* Fall back to the full body when FLAG is wanted and `fits` is false. */
#define NEED_FULL(name, fits)                                                 \
    do {                                                                      \
        if ((mode & MODE_FLAGS) && !(fits)) {                                 \
            name##_full(s, cmd, mode);                                        \
            return;                                                           \
        }                                                                     \
    } while (0)

/* GPF: MAC = IR * IR0 >> sh (at most 2^30: never a MAC overflow). */
PSXGTE_INLINE void gpf_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    FAST_ARGS;
    int32_t mac[3], ir[3];
    int32_t ir0 = s32(s->reg[PSXGTE_IR0]);
    fload_ir(s, ir);
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64((int64_t)(ir[r] * ir0), sh));
    fclamp3(mac, lo, ir, &d);
    fstore_mac_ir(s, mac, ir);
    fpush(s, mac, &d, mode);
    fstore_flag(s, &d, 0, mode);
}

/* GPL: MAC = (MAC << sh + IR * IR0) >> sh; MAC << 12 is a translation. */
PSXGTE_INLINE void gpl_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    FAST_ARGS;
    NEED_FULL(gpl, tr_fits(s, PSXGTE_MAC1));
    int32_t mac[3], ir[3];
    int32_t ir0 = s32(s->reg[PSXGTE_IR0]);
    fload_ir(s, ir);
    for (unsigned r = 0; r < 3; r++) {
        int64_t m = (int64_t)s32(s->reg[PSXGTE_MAC1 + r]) * ((int64_t)1 << sh);
        mac[r] = s32(asr64(m + (int64_t)(ir[r] * ir0), sh));
    }
    fclamp3(mac, lo, ir, &d);
    fstore_mac_ir(s, mac, ir);
    fpush(s, mac, &d, mode);
    fstore_flag(s, &d, 0, mode);
}

#include "simd_vec3.h"

#if !PSXGTE_I_VEC3
/* Portable bodies for targets without SSE2 or NEON (and PSXGTE_NO_SIMD builds). */
/* The matrices and vectors of the lighting pipeline, loaded once. */
typedef struct lightset {
    int32_t llm[9], lcm[9];
    int64_t bk[3], fc[3];
} lightset;

PSXGTE_INLINE void load_lightset(const psxgte_state *s, lightset *ls, int need_llm, int need_fc)
{
    if (need_llm)
        load_matrix(s, MAT_LLM, ls->llm);
    load_matrix(s, MAT_LCM, ls->lcm);
    load_translation(s, PSXGTE_RBK, ls->bk);
    if (need_fc)
        load_translation(s, PSXGTE_RFC, ls->fc);
}

/* NC: IR = limB(LLM * Vk), MAC = BK + LCM * IR. */
PSXGTE_INLINE void fnc(const psxgte_state *s, const lightset *ls, unsigned k, unsigned sh,
                       int32_t lo, int32_t mac[3], int32_t ir[3], fdirt *d)
{
    flight1(s, ls->llm, k, sh, lo, ir, d);
    flight2(ls->lcm, ls->bk, ir, sh, lo, mac, d);
}

/* Colour multiply: MAC = (C * IR) << 4 >> sh. */
PSXGTE_INLINE void fcolmul(uint32_t rgbc, unsigned sh, int32_t lo, int32_t mac[3], int32_t ir[3],
                           fdirt *d)
{
    int64_t base[3];
    fcolour_times(rgbc, ir, base);
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64(base[r], sh));
    fclamp3(mac, lo, ir, d);
}

/* Depth cue of (C * IR) << 4 towards FC. */
PSXGTE_INLINE void fcoldepth(const int64_t fc[3], uint32_t rgbc, int32_t ir0, unsigned sh,
                             int32_t lo, int32_t mac[3], int32_t ir[3], fdirt *d)
{
    int64_t base[3];
    fcolour_times(rgbc, ir, base);
    fdepthcue(fc, base, ir0, sh, lo, mac, ir, d);
}

/* The NC family without 44-bit checks (the fall-back covers them). */
PSXGTE_INLINE void nc_family_scalar(psxgte_state *s, uint32_t cmd, unsigned mode, int kind,
                                    unsigned passes,
                                    void (*full)(psxgte_state *, uint32_t, unsigned))
{
    FAST_ARGS;
    if ((mode & MODE_FLAGS) &&
        !(tr_fits(s, PSXGTE_RBK) && (kind != NC_DEPTH || tr_fits(s, PSXGTE_RFC)))) {
        full(s, cmd, mode);
        return;
    }
    lightset ls;
    int32_t mac[3], ir[3];
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    int32_t ir0 = s32(s->reg[PSXGTE_IR0]);
    load_lightset(s, &ls, 1, kind == NC_DEPTH);
    for (unsigned k = 0; k < passes; k++) {
        fnc(s, &ls, k, sh, lo, mac, ir, &d);
        if (kind == NC_COLOUR)
            fcolmul(rgbc, sh, lo, mac, ir, &d);
        else if (kind == NC_DEPTH)
            fcoldepth(ls.fc, rgbc, ir0, sh, lo, mac, ir, &d);
        if (passes == 3)
            fpush_at(s, k, mac, &d, mode);
    }
    fstore_mac_ir(s, mac, ir);
    if (passes == 1)
        fpush(s, mac, &d, mode);
    fstore_flag(s, &d, 0, mode);
}
#define NC_SCALAR_BODY(name, kind, passes)                                    \
    PSXGTE_INLINE void name##_scalar_body(psxgte_state *s, uint32_t cmd, unsigned mode) \
    {                                                                         \
        nc_family_scalar(s, cmd, mode, kind, passes, name##_full);            \
    }
NC_FAMILY_ALL(NC_SCALAR_BODY)

PSXGTE_INLINE void cc_scalar_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    FAST_ARGS;
    NEED_FULL(cc, tr_fits(s, PSXGTE_RBK));
    lightset ls;
    int32_t mac[3], ir[3];
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    load_lightset(s, &ls, 0, 0);
    fload_ir(s, ir);
    flight2(ls.lcm, ls.bk, ir, sh, lo, mac, &d);
    fcolmul(rgbc, sh, lo, mac, ir, &d);
    fstore_mac_ir(s, mac, ir);
    fpush(s, mac, &d, mode);
    fstore_flag(s, &d, 0, mode);
}

PSXGTE_INLINE void cdp_scalar_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    FAST_ARGS;
    NEED_FULL(cdp, tr_fits(s, PSXGTE_RBK) & tr_fits(s, PSXGTE_RFC));
    lightset ls;
    int32_t mac[3], ir[3];
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    int32_t ir0 = s32(s->reg[PSXGTE_IR0]);
    load_lightset(s, &ls, 0, 1);
    fload_ir(s, ir);
    flight2(ls.lcm, ls.bk, ir, sh, lo, mac, &d);
    fcoldepth(ls.fc, rgbc, ir0, sh, lo, mac, ir, &d);
    fstore_mac_ir(s, mac, ir);
    fpush(s, mac, &d, mode);
    fstore_flag(s, &d, 0, mode);
}

PSXGTE_INLINE void dcpl_scalar_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    FAST_ARGS;
    NEED_FULL(dcpl, tr_fits(s, PSXGTE_RFC));
    int32_t mac[3], ir[3];
    int64_t fc[3];
    load_translation(s, PSXGTE_RFC, fc);
    fload_ir(s, ir);
    fcoldepth(fc, s->reg[PSXGTE_RGBC], s32(s->reg[PSXGTE_IR0]), sh, lo, mac, ir, &d);
    fstore_mac_ir(s, mac, ir);
    fpush(s, mac, &d, mode);
    fstore_flag(s, &d, 0, mode);
}

/* base = colour bytes << 16 (IR fixed at 1.0). */
PSXGTE_INLINE void fcolour_base(uint32_t colour, int64_t base[3])
{
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)colour_byte(colour, r) * 65536;
}

PSXGTE_INLINE void dpcs_scalar_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    FAST_ARGS;
    NEED_FULL(dpcs, tr_fits(s, PSXGTE_RFC));
    int32_t mac[3], ir[3];
    int64_t fc[3], base[3];
    load_translation(s, PSXGTE_RFC, fc);
    fcolour_base(s->reg[PSXGTE_RGBC], base);
    fdepthcue(fc, base, s32(s->reg[PSXGTE_IR0]), sh, lo, mac, ir, &d);
    fstore_mac_ir(s, mac, ir);
    fpush(s, mac, &d, mode);
    fstore_flag(s, &d, 0, mode);
}

/* Pass k reads RGBk, which the hardware sees as RGB0 after k pushes. */
PSXGTE_INLINE void dpct_scalar_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    FAST_ARGS;
    NEED_FULL(dpct, tr_fits(s, PSXGTE_RFC));
    int32_t mac[3], ir[3];
    int64_t fc[3], base[3];
    int32_t ir0 = s32(s->reg[PSXGTE_IR0]);
    load_translation(s, PSXGTE_RFC, fc);
    for (unsigned k = 0; k < 3; k++) {
        fcolour_base(s->reg[PSXGTE_RGB0 + k], base);
        fdepthcue(fc, base, ir0, sh, lo, mac, ir, &d);
        fpush_at(s, k, mac, &d, mode);
    }
    fstore_mac_ir(s, mac, ir);
    fstore_flag(s, &d, 0, mode);
}

PSXGTE_INLINE void intpl_scalar_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    FAST_ARGS;
    NEED_FULL(intpl, tr_fits(s, PSXGTE_RFC));
    int32_t mac[3], ir[3];
    int64_t fc[3], base[3];
    load_translation(s, PSXGTE_RFC, fc);
    fload_ir(s, ir);
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)ir[r] * 4096;
    fdepthcue(fc, base, s32(s->reg[PSXGTE_IR0]), sh, lo, mac, ir, &d);
    fstore_mac_ir(s, mac, ir);
    fpush(s, mac, &d, mode);
    fstore_flag(s, &d, 0, mode);
}

#endif

#if PSXGTE_I_VEC3
/* Lane bodies (simd_vec3.h: SSE2 or NEON): the same order of operations in
 * channel lanes. Results are stored only once the command is known to be
 * exact on this path; otherwise it is redone on its full path. */

/* NC in lanes: IR = limB(LLM * Vk), MAC = BK + LCM * IR. */
PSXGTE_INLINE vreg vnc(const psxgte_state *s, const vmat *llm, const vmat *lcm, vreg bk,
                       unsigned k, vctx *c, vreg *ir, vpack *packed)
{
    vpack xy, z, p;
    vload_vector(s, k, &xy, &z);
    (void)vlimit_c(vsra_sh(vmatvec(llm, xy, z, c), c), c, &p);
    vpairs(p, &xy, &z);
    vreg mac = vshift_tr(bk, vmatvec(lcm, xy, z, c), c);
    *ir = vlimit_c(mac, c, packed);
    return mac;
}

/* BK + LCM * IR from the IR registers (CC, CDP). */
PSXGTE_INLINE vreg vlight_colour(const psxgte_state *s, const vmat *lcm, vreg bk, vctx *c,
                                 vreg *ir, vpack *packed)
{
    vpack xy, z;
    vpairs(vload_ir_packed(s), &xy, &z);
    vreg mac = vshift_tr(bk, vmatvec(lcm, xy, z, c), c);
    *ir = vlimit_c(mac, c, packed);
    return mac;
}

/* MAC = (C * IR) << 4 >> sh, IR = limB(MAC). */
PSXGTE_INLINE vreg vcolmul(uint32_t rgbc, vctx *c, vreg *ir, vpack *packed)
{
    vreg mac = vsra_sh(vcolour_times(rgbc, *ir), c);
    *ir = vlimit_c(mac, c, packed);
    return mac;
}

#define VEC_START                                                             \
    vctx c;                                                                   \
    vctx_init(&c, cmd);                                                       \
    vreg mac, ir;                                                             \
    vpack p;                                                                  \
    (void)p

#define VEC_FULL_IF_NEEDED(name)                                              \
    do {                                                                      \
        if (vneed_full(&c)) {                                                 \
            name##_full(s, cmd, mode);                                        \
            return;                                                           \
        }                                                                     \
    } while (0)

#define VEC_FINISH_SINGLE(name, colour)                                       \
    VEC_FULL_IF_NEEDED(name);                                                 \
    vstore_mac_ir(s, mac, ir);                                                \
    vpush(s, mac, colour, mode);                                              \
    vstore_flag(s, &c, mode)

#define VEC_FINISH_TRIPLE(name)                                               \
    VEC_FULL_IF_NEEDED(name);                                                 \
    for (unsigned k = 0; k < 3; k++)                                          \
        vpush_at(s, k, macs[k], cols[k], mode);                               \
    vstore_mac_ir(s, mac, ir);                                                \
    vstore_flag(s, &c, mode)

/* The NC family in lanes (kind and passes constants of each caller); the
 * three colours of a triple go straight into RGB0..2. */
PSXGTE_INLINE void nc_family_vec(psxgte_state *s, uint32_t cmd, unsigned mode, int kind,
                                 unsigned passes,
                                 void (*full)(psxgte_state *, uint32_t, unsigned))
{
    VEC_START;
    vreg macs[3];
    uint32_t cols[3];
    vmat llm = vload_matrix(s, MAT_LLM), lcm = vload_matrix(s, MAT_LCM);
    vreg bk = vload_tr(s, PSXGTE_RBK, &c, mode);
    vreg fc = kind == NC_DEPTH ? vload_tr(s, PSXGTE_RFC, &c, mode) : vzero();
    vpack ir0 = vir0(s); /* unused (and not loaded) unless kind is NC_DEPTH */
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    for (unsigned k = 0; k < passes; k++) {
        mac = vnc(s, &llm, &lcm, bk, k, &c, &ir, &p);
        if (kind == NC_COLOUR)
            mac = vcolmul(rgbc, &c, &ir, &p);
        else if (kind == NC_DEPTH)
            mac = vdepthcue(fc, vcolour_times(rgbc, ir), ir0, &c, &ir, &p);
        macs[k] = mac;
        cols[k] = vcolour(mac, rgbc, &c);
    }
    if (vneed_full(&c)) {
        full(s, cmd, mode);
        return;
    }
    if (passes == 3)
        for (unsigned k = 0; k < 3; k++)
            vpush_at(s, k, macs[k], cols[k], mode);
    vstore_mac_ir(s, mac, ir);
    if (passes == 1)
        vpush(s, mac, cols[0], mode);
    vstore_flag(s, &c, mode);
}
#define NC_VEC_BODY(name, kind, passes)                                       \
    PSXGTE_INLINE void name##_vec_body(psxgte_state *s, uint32_t cmd, unsigned mode) \
    {                                                                         \
        nc_family_vec(s, cmd, mode, kind, passes, name##_full);               \
    }
NC_FAMILY_ALL(NC_VEC_BODY)

PSXGTE_INLINE void cc_vec_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    VEC_START;
    vmat lcm = vload_matrix_z(s, MAT_LCM, 1);
    vreg bk = vload_tr(s, PSXGTE_RBK, &c, mode);
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    (void)vlight_colour(s, &lcm, bk, &c, &ir, &p);
    mac = vcolmul(rgbc, &c, &ir, &p);
    uint32_t col = vcolour(mac, rgbc, &c);
    VEC_FINISH_SINGLE(cc, col);
}

PSXGTE_INLINE void cdp_vec_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    VEC_START;
    vmat lcm = vload_matrix_z(s, MAT_LCM, 1);
    vreg bk = vload_tr(s, PSXGTE_RBK, &c, mode);
    vreg fc = vload_tr(s, PSXGTE_RFC, &c, mode);
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    (void)vlight_colour(s, &lcm, bk, &c, &ir, &p);
    mac = vdepthcue(fc, vcolour_times(rgbc, ir), vir0(s), &c, &ir, &p);
    uint32_t col = vcolour(mac, rgbc, &c);
    VEC_FINISH_SINGLE(cdp, col);
}

PSXGTE_INLINE void dcpl_vec_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    VEC_START;
    vreg fc = vload_tr(s, PSXGTE_RFC, &c, mode);
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    ir = vload_ir(s, &p);
    mac = vdepthcue(fc, vcolour_times(rgbc, ir), vir0(s), &c, &ir, &p);
    uint32_t col = vcolour(mac, rgbc, &c);
    VEC_FINISH_SINGLE(dcpl, col);
}

PSXGTE_INLINE void dpcs_vec_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    VEC_START;
    vreg fc = vload_fc_bytes(s, &c, mode);
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    mac = vdepthcue_a(fc, vbytes16(rgbc), 1, vir0(s), &c, &ir, &p);
    uint32_t col = vcolour_code(mac, rgbc, &c);
    VEC_FINISH_SINGLE(dpcs, col);
}

/* Pass k reads RGBk, which the hardware sees as RGB0 after k pushes. */
PSXGTE_INLINE void dpct_vec_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    VEC_START;
    vreg macs[3];
    uint32_t cols[3];
    vreg fc = vload_fc_bytes(s, &c, mode);
    vpack ir0 = vir0(s);
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    for (unsigned k = 0; k < 3; k++) {
        vreg base = vbytes16(s->reg[PSXGTE_RGB0 + k]);
        macs[k] = mac = vdepthcue_a(fc, base, 1, ir0, &c, &ir, &p);
        cols[k] = vcolour(mac, rgbc, &c);
    }
    VEC_FINISH_TRIPLE(dpct);
}

PSXGTE_INLINE void intpl_vec_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    VEC_START;
    vreg fc = vload_tr(s, PSXGTE_RFC, &c, mode);
    ir = vload_ir(s, &p);
    mac = vdepthcue(fc, vshl12(ir), vir0(s), &c, &ir, &p);
    uint32_t col = vcolour(mac, s->reg[PSXGTE_RGBC], &c);
    VEC_FINISH_SINGLE(intpl, col);
}

#define BODY(name) name##_vec_body
#else
#define BODY(name) name##_scalar_body
#endif

PSXGTE_INLINE void ncs_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(ncs)(s, cmd, mode);
}
PSXGTE_INLINE void nct_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(nct)(s, cmd, mode);
}
PSXGTE_INLINE void nccs_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(nccs)(s, cmd, mode);
}
PSXGTE_INLINE void ncct_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(ncct)(s, cmd, mode);
}
PSXGTE_INLINE void ncds_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(ncds)(s, cmd, mode);
}
PSXGTE_INLINE void ncdt_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(ncdt)(s, cmd, mode);
}
PSXGTE_INLINE void cc_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(cc)(s, cmd, mode);
}
PSXGTE_INLINE void cdp_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(cdp)(s, cmd, mode);
}
PSXGTE_INLINE void dcpl_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(dcpl)(s, cmd, mode);
}
PSXGTE_INLINE void dpcs_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(dpcs)(s, cmd, mode);
}
PSXGTE_INLINE void dpct_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(dpct)(s, cmd, mode);
}
PSXGTE_INLINE void intpl_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    BODY(intpl)(s, cmd, mode);
}

PSXGTE_DEFINE_CMD_SPEC(ncs, 0x1E)
PSXGTE_DEFINE_CMD_SPEC(nct, 0x20)
PSXGTE_DEFINE_CMD_SPEC(nccs, 0x1B)
PSXGTE_DEFINE_CMD_SPEC(ncct, 0x3F)
PSXGTE_DEFINE_CMD_SPEC(ncds, 0x13)
PSXGTE_DEFINE_CMD_SPEC(ncdt, 0x16)
PSXGTE_DEFINE_CMD_SPEC(cc, 0x1C)
PSXGTE_DEFINE_CMD_SPEC(cdp, 0x14)
PSXGTE_DEFINE_CMD_SPEC(dcpl, 0x29)
PSXGTE_DEFINE_CMD_SPEC(dpcs, 0x10)
PSXGTE_DEFINE_CMD_SPEC(dpct, 0x2A)
PSXGTE_DEFINE_CMD_SPEC(intpl, 0x11)
PSXGTE_DEFINE_CMD_SPEC(gpf, 0x3D)
PSXGTE_DEFINE_CMD_SPEC(gpl, 0x3E)

