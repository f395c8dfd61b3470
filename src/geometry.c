/*
 * Geometry commands: perspective transform (RTPS/RTPT), NCLIP, AVSZ3/4,
 * MVMVA, SQR and OP.
 * SPDX-License-Identifier: MIT
 */
#include "blocks.h"
#include "unr_table.h"
#include "simd_vec3.h"

/* E: the UNR reciprocal divide H / SZ3 (17-bit result, 16 fraction bits). */
PSXGTE_INLINE uint32_t unr_divide(uint32_t h, uint32_t z, uint32_t *fl)
{
    if (h >= 2 * z) {
        *fl |= PSXGTE_FLAG_DIV_OVF;
        return 0x1FFFF;
    }
    /* z >= 1 here (h >= 2z when z is 0); shift = leading zeros in 16 bits */
#if defined(__GNUC__)
    unsigned shift = (unsigned)__builtin_clz(z) - 16u;
#else
    unsigned shift = 0;
    while (!(z & (0x8000u >> shift)))
        shift++;
#endif
    uint64_t n = (uint64_t)h << shift;
    int64_t d = (int64_t)(z << shift);
    int64_t u = (int64_t)psxgte_unr_table[(d - 0x7FC0) >> 7] + 0x101;
    d = asr64(0x2000080 - d * u, 8);
    d = asr64(0x0000080 + d * u, 8);
    uint64_t q = (n * (uint64_t)d + 0x8000u) >> 16;
    return q > 0x1FFFF ? 0x1FFFFu : (uint32_t)q;
}

/* One vertex of RTPS/RTPT: transform, push SZ and SXY, depth cue on the last. */
PSXGTE_INLINE void rtp_vertex(psxgte_state *s, const int32_t rt[9], const int64_t tr[3],
                              unsigned k, unsigned sh, int lm, int last, uint32_t *fl)
{
    int32_t v[3];
    int64_t acc[3];
    load_vector(s, k, v);
    for (unsigned r = 0; r < 3; r++) {
        int i = (int)r + 1;
        int64_t a = a44(tr[r] + (int64_t)rt[3 * r] * v[0], i, fl);
        a = a44(a + (int64_t)rt[3 * r + 1] * v[1], i, fl);
        acc[r] = a44(a + (int64_t)rt[3 * r + 2] * v[2], i, fl);
    }
    int32_t mac1 = s32(asr64(acc[0], sh));
    int32_t mac2 = s32(asr64(acc[1], sh));
    int32_t mac3 = s32(asr64(acc[2], sh));
    s->reg[PSXGTE_MAC1] = (uint32_t)mac1;
    s->reg[PSXGTE_MAC2] = (uint32_t)mac2;
    s->reg[PSXGTE_MAC3] = (uint32_t)mac3;
    int32_t ir1 = lim_ir(mac1, lm, 1, fl);
    int32_t ir2 = lim_ir(mac2, lm, 2, fl);
    s->reg[PSXGTE_IR1] = (uint32_t)ir1;
    s->reg[PSXGTE_IR2] = (uint32_t)ir2;

    /* IR3: the flag comes from acc >> 12 with lm = 0 range, the value from
     * MAC3 with the real lm and no flag. */
    int32_t z = s32(asr64(acc[2], 12));
    if (z < -0x8000 || z > 0x7FFF)
        *fl |= PSXGTE_FLAG_IR3_SAT;
    int32_t lo = lm ? 0 : -0x8000;
    s->reg[PSXGTE_IR3] = (uint32_t)(mac3 < lo ? lo : mac3 > 0x7FFF ? 0x7FFF : mac3);

    s->reg[PSXGTE_SZ0] = s->reg[PSXGTE_SZ1];
    s->reg[PSXGTE_SZ1] = s->reg[PSXGTE_SZ2];
    s->reg[PSXGTE_SZ2] = s->reg[PSXGTE_SZ3];
    uint32_t sz3 = lim_sz(z, fl);
    s->reg[PSXGTE_SZ3] = sz3;

    int64_t q = unr_divide(s->reg[PSXGTE_H] & 0xFFFFu, sz3, fl);
    int64_t x = chk_mac0(q * ir1 + s32(s->reg[PSXGTE_OFX]), fl);
    int64_t y = chk_mac0(q * ir2 + s32(s->reg[PSXGTE_OFY]), fl);
    PSXGTE_HOOK_SXY(s, x, y);
    uint32_t sx = (uint32_t)lim_sxy(asr64(x, 16), PSXGTE_FLAG_SX2_SAT, fl);
    uint32_t sy = (uint32_t)lim_sxy(asr64(y, 16), PSXGTE_FLAG_SY2_SAT, fl);
    s->reg[PSXGTE_SXY0] = s->reg[PSXGTE_SXY1];
    s->reg[PSXGTE_SXY1] = s->reg[PSXGTE_SXY2];
    s->reg[PSXGTE_SXY2] = (sx & 0xFFFFu) | (sy << 16);

    if (last) {
        int64_t d = chk_mac0(q * lo16(s->reg[PSXGTE_DQA]) + s32(s->reg[PSXGTE_DQB]), fl);
        s->reg[PSXGTE_MAC0] = (uint32_t)s32(d);
        s->reg[PSXGTE_IR0] = (uint32_t)lim_ir0(asr64(d, 12), fl);
    }
}

PSXGTE_INLINE void rtps_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    int32_t rt[9];
    int64_t tr[3];
    load_matrix(s, MAT_RT, rt);
    load_translation(s, PSXGTE_TRX, tr);
    rtp_vertex(s, rt, tr, 0, cmd_sh(cmd), (int)PSXGTE_CMD_LM(cmd), 1, &fl);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void rtpt_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    int32_t rt[9];
    int64_t tr[3];
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    load_matrix(s, MAT_RT, rt);
    load_translation(s, PSXGTE_TRX, tr);
    rtp_vertex(s, rt, tr, 0, sh, lm, 0, &fl);
    rtp_vertex(s, rt, tr, 1, sh, lm, 0, &fl);
    rtp_vertex(s, rt, tr, 2, sh, lm, 1, &fl);
    store_flag(s, fl, mode);
}

PSXGTE_NOINLINE void rtps_full(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    rtps_full_body(s, cmd, mode);
}

PSXGTE_NOINLINE void rtpt_full(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    rtpt_full_body(s, cmd, mode);
}

/* Results of one fast RTP vertex. */
typedef struct rtp_out {
    int32_t mac[3], ir[3];
    uint32_t sz, sxy;
    int64_t q; /* the divide result, for the depth cue */
} rtp_out;

/* One vertex without 44-bit checks (TR fits, see the fast-path blocks):
 * every limiter sets its FLAG bit from a comparison, no branches. */
PSXGTE_INLINE void frtp_vertex(psxgte_state *s, const int32_t rt[9], const int64_t tr[3],
                               unsigned k, unsigned sh, int32_t lo, rtp_out *o, uint32_t *fl)
{
    int32_t v[3];
    int64_t acc[3];
    load_vector(s, k, v);
    for (unsigned r = 0; r < 3; r++) {
        acc[r] = tr[r] + (int64_t)(rt[3 * r] * v[0]) + (int64_t)(rt[3 * r + 1] * v[1]) +
                 (int64_t)(rt[3 * r + 2] * v[2]);
        o->mac[r] = s32(asr64(acc[r], sh));
    }
    uint32_t d = 0;
    o->ir[0] = fclamp(o->mac[0], lo, &d);
    *fl |= d ? PSXGTE_FLAG_IR1_SAT : 0u;
    d = 0;
    o->ir[1] = fclamp(o->mac[1], lo, &d);
    *fl |= d ? PSXGTE_FLAG_IR2_SAT : 0u;
    /* IR3: the flag from acc >> 12 against the lm = 0 range, the value from
     * MAC3 with the real lm and no flag */
    int32_t z = s32(asr64(acc[2], 12));
    *fl |= (z < -0x8000 || z > 0x7FFF) ? PSXGTE_FLAG_IR3_SAT : 0u;
    d = 0;
    o->ir[2] = fclamp(o->mac[2], lo, &d);
    int32_t sz = z < 0 ? 0 : z > 0xFFFF ? 0xFFFF : z;
    *fl |= sz != z ? PSXGTE_FLAG_SZ3_OTZ_SAT : 0u;
    o->sz = (uint32_t)sz;
    int64_t q = unr_divide(s->reg[PSXGTE_H] & 0xFFFFu, (uint32_t)sz, fl);
    int64_t x = chk_mac0(q * o->ir[0] + s32(s->reg[PSXGTE_OFX]), fl);
    int64_t y = chk_mac0(q * o->ir[1] + s32(s->reg[PSXGTE_OFY]), fl);
    PSXGTE_HOOK_SXY(s, x, y);
    int64_t sx = asr64(x, 16), sy = asr64(y, 16);
    int64_t csx = sx < -0x400 ? -0x400 : sx > 0x3FF ? 0x3FF : sx;
    int64_t csy = sy < -0x400 ? -0x400 : sy > 0x3FF ? 0x3FF : sy;
    *fl |= (csx != sx ? PSXGTE_FLAG_SX2_SAT : 0u) | (csy != sy ? PSXGTE_FLAG_SY2_SAT : 0u);
    o->sxy = ((uint32_t)csx & 0xFFFFu) | ((uint32_t)csy << 16);
    o->q = q;
}

/* Depth cue of the last vertex: MAC0 = q * DQA + DQB, IR0 = limH(MAC0 >> 12). */
PSXGTE_INLINE void frtp_depth(psxgte_state *s, int64_t q, uint32_t *fl)
{
    int64_t d = chk_mac0(q * lo16(s->reg[PSXGTE_DQA]) + s32(s->reg[PSXGTE_DQB]), fl);
    s->reg[PSXGTE_MAC0] = (uint32_t)s32(d);
    s->reg[PSXGTE_IR0] = (uint32_t)lim_ir0(asr64(d, 12), fl);
}

PSXGTE_INLINE void frtp_store(psxgte_state *s, const rtp_out *o)
{
    fstore_mac_ir(s, o->mac, o->ir);
}

PSXGTE_INLINE void rtps_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    if ((mode & MODE_FLAGS) && !tr_fits(s, PSXGTE_TRX)) {
        rtps_full(s, cmd, mode);
        return;
    }
    uint32_t fl = 0;
    int32_t rt[9];
    int64_t tr[3];
    rtp_out o;
    load_matrix(s, MAT_RT, rt);
    load_translation(s, PSXGTE_TRX, tr);
    frtp_vertex(s, rt, tr, 0, cmd_sh(cmd), PSXGTE_CMD_LM(cmd) ? 0 : -0x8000, &o, &fl);
    frtp_store(s, &o);
    s->reg[PSXGTE_SZ0] = s->reg[PSXGTE_SZ1];
    s->reg[PSXGTE_SZ1] = s->reg[PSXGTE_SZ2];
    s->reg[PSXGTE_SZ2] = s->reg[PSXGTE_SZ3];
    s->reg[PSXGTE_SZ3] = o.sz;
    s->reg[PSXGTE_SXY0] = s->reg[PSXGTE_SXY1];
    s->reg[PSXGTE_SXY1] = s->reg[PSXGTE_SXY2];
    s->reg[PSXGTE_SXY2] = o.sxy;
    frtp_depth(s, o.q, &fl);
    store_flag(s, fl, mode);
}

/* Three vertices: the FIFOs end holding SZ3 (old) and the three new SZ,
 * and the three new SXY, so each is stored in its final place. */
PSXGTE_INLINE void rtpt_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    if ((mode & MODE_FLAGS) && !tr_fits(s, PSXGTE_TRX)) {
        rtpt_full(s, cmd, mode);
        return;
    }
    uint32_t fl = 0;
    int32_t rt[9];
    int64_t tr[3];
    unsigned sh = cmd_sh(cmd);
    int32_t lo = PSXGTE_CMD_LM(cmd) ? 0 : -0x8000;
    rtp_out o;
    load_matrix(s, MAT_RT, rt);
    load_translation(s, PSXGTE_TRX, tr);
    s->reg[PSXGTE_SZ0] = s->reg[PSXGTE_SZ3];
    /* written out: the loop would keep o in memory */
    frtp_vertex(s, rt, tr, 0, sh, lo, &o, &fl);
    s->reg[PSXGTE_SZ1] = o.sz;
    s->reg[PSXGTE_SXY0] = o.sxy;
    frtp_vertex(s, rt, tr, 1, sh, lo, &o, &fl);
    s->reg[PSXGTE_SZ2] = o.sz;
    s->reg[PSXGTE_SXY1] = o.sxy;
    frtp_vertex(s, rt, tr, 2, sh, lo, &o, &fl);
    s->reg[PSXGTE_SZ3] = o.sz;
    s->reg[PSXGTE_SXY2] = o.sxy;
    frtp_store(s, &o);
    frtp_depth(s, o.q, &fl);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void nclip_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd; /* sf and lm are ignored */
    uint32_t fl = 0;
    int64_t x0 = lo16(s->reg[PSXGTE_SXY0]), y0 = hi16(s->reg[PSXGTE_SXY0]);
    int64_t x1 = lo16(s->reg[PSXGTE_SXY1]), y1 = hi16(s->reg[PSXGTE_SXY1]);
    int64_t x2 = lo16(s->reg[PSXGTE_SXY2]), y2 = hi16(s->reg[PSXGTE_SXY2]);
    int64_t m = chk_mac0(x0 * y1 + x1 * y2 + x2 * y0 - x0 * y2 - x1 * y0 - x2 * y1, &fl);
    s->reg[PSXGTE_MAC0] = (uint32_t)s32(m);
    store_flag(s, fl, mode);
}

/* AVSZ3/AVSZ4: MAC0 = ZSF * sum(SZ), OTZ = limD(MAC0 >> 12) from the full sum. */
PSXGTE_INLINE void avsz(psxgte_state *s, int64_t zsf, int64_t sum, unsigned mode)
{
    uint32_t fl = 0;
    int64_t m = chk_mac0(zsf * sum, &fl);
    s->reg[PSXGTE_MAC0] = (uint32_t)s32(m);
    s->reg[PSXGTE_OTZ] = lim_sz(asr64(m, 12), &fl);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void avsz3_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    int64_t sum = (int64_t)s->reg[PSXGTE_SZ1] + s->reg[PSXGTE_SZ2] + s->reg[PSXGTE_SZ3];
    avsz(s, lo16(s->reg[PSXGTE_ZSF3]), sum, mode);
}

PSXGTE_INLINE void avsz4_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    int64_t sum = (int64_t)s->reg[PSXGTE_SZ0] + s->reg[PSXGTE_SZ1] + s->reg[PSXGTE_SZ2] +
                  s->reg[PSXGTE_SZ3];
    avsz(s, lo16(s->reg[PSXGTE_ZSF4]), sum, mode);
}

#if PSXGTE_HAVE_MVMVA
PSXGTE_INLINE void mvmva_full_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    unsigned sh = cmd_sh(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    unsigned mx = PSXGTE_CMD_MX(cmd), vs = PSXGTE_CMD_V(cmd), cv = PSXGTE_CMD_CV(cmd);
    int32_t m[9], v[3];
    int64_t t[3] = {0, 0, 0};

    if (mx == PSXGTE_MX_BAD) {
        /* No matrix behind mx = 3: the hardware reads this mixture. */
        int32_t r4 = colour_byte(s->reg[PSXGTE_RGBC], 0) * 16;
        int32_t rt13 = lo16(s->reg[PSXGTE_RT13RT21]);
        int32_t rt22 = lo16(s->reg[PSXGTE_RT22RT23]);
        m[0] = -r4; m[1] = r4; m[2] = lo16(s->reg[PSXGTE_IR0]);
        m[3] = m[4] = m[5] = rt13;
        m[6] = m[7] = m[8] = rt22;
    } else {
        load_matrix(s, MAT_RT + 8u * mx, m);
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
        /* cv = 2: FC and the first column only reach the flags; the result
         * is the sum of the other two columns. */
        int32_t mac[3];
        load_translation(s, PSXGTE_RFC, t);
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

PSXGTE_NOINLINE void mvmva_full(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    mvmva_full_body(s, cmd, mode);
}

/* MVMVA with its matrix, vector and translation known at compile time.
 * mx = 3 and cv = 2 (the hardware's odd cases) always take the full path. */
PSXGTE_INLINE void mvmva_fields(psxgte_state *s, uint32_t cmd, unsigned mode, unsigned mx,
                                unsigned vs, unsigned cv)
{
    if (mx == PSXGTE_MX_BAD || cv == PSXGTE_CV_FC) {
        mvmva_full(s, cmd, mode);
        return;
    }
#if PSXGTE_I_VEC3
    vctx c;
    vctx_init(&c, cmd);
    vmat m = vload_matrix(s, MAT_RT + 8u * mx);
    vpack xy, z, p;
    vreg mac;
    if (vs == PSXGTE_V_IR) {
        (void)vload_ir(s, &p);
        vpairs(p, &xy, &z);
    } else {
        vload_vector(s, vs, &xy, &z);
    }
    vreg sum = vmatvec(&m, xy, z, &c);
    if (cv == PSXGTE_CV_NONE)
        mac = vsra_sh(sum, &c);
    else
        mac = vshift_tr(vload_tr(s, cv == PSXGTE_CV_TR ? PSXGTE_TRX : PSXGTE_RBK, &c, mode), sum, &c);
    vreg ir = vlimit_c(mac, &c, &p);
    if (vneed_full(&c)) {
        mvmva_full(s, cmd, mode);
        return;
    }
    vstore_mac_ir(s, mac, ir);
    vstore_flag(s, &c, mode);
#else
    unsigned sh = cmd_sh(cmd);
    int32_t lo = PSXGTE_CMD_LM(cmd) ? 0 : -0x8000;
    fdirt d = FDIRT_INIT;
    int32_t m[9], v[3], mac[3], ir[3];
    int64_t t[3];
    if ((mode & MODE_FLAGS) && cv != PSXGTE_CV_NONE &&
        !tr_fits(s, cv == PSXGTE_CV_TR ? PSXGTE_TRX : PSXGTE_RBK)) {
        mvmva_full(s, cmd, mode);
        return;
    }
    load_matrix(s, MAT_RT + 8u * mx, m);
    if (vs == PSXGTE_V_IR)
        fload_ir(s, v);
    else
        load_vector(s, vs, v);
    if (cv != PSXGTE_CV_NONE)
        load_translation(s, cv == PSXGTE_CV_TR ? PSXGTE_TRX : PSXGTE_RBK, t);
    fmatvec(m, v, cv != PSXGTE_CV_NONE ? t : NULL, sh, mac);
    fclamp3(mac, lo, ir, &d);
    fstore_mac_ir(s, mac, ir);
    fstore_flag(s, &d, 0, mode);
#endif
}

/* One handler per (mx, v, cv) and tier; index = command bits 13..18. The
 * precise tier has no colour to record, so it shares the exact handlers. */
#define MVMVA_VARIANT(mx, vs, cv)                                             \
    MVMVA_VARIANT_(mx, vs, cv, , MODE_FLAGS) MVMVA_VARIANT_(mx, vs, cv, _nf, 0)
/* mvmva_x* returns the cycle count (psxgte_execute), mvmva_* is the
 * decoded handler: a tail jump to it. */
#define MVMVA_VARIANT_(mx, vs, cv, sfx, mode)                                 \
    PSXGTE_I_NOINLINE static int mvmva_x##mx##vs##cv##sfx(psxgte_state *s, uint32_t cmd) \
    {                                                                         \
        mvmva_fields(s, cmd, mode, mx, vs, cv);                               \
        return PSXGTE_I_CYCLES_mvmva;                                         \
    }                                                                         \
    static void mvmva_##mx##vs##cv##sfx(psxgte_state *s, uint32_t cmd)        \
    {                                                                         \
        (void)mvmva_x##mx##vs##cv##sfx(s, cmd);                               \
    }
#define MVMVA_V(mx, vs) MVMVA_VARIANT(mx, vs, 0) MVMVA_VARIANT(mx, vs, 1) MVMVA_VARIANT(mx, vs, 3)
#define MVMVA_MX(mx) MVMVA_V(mx, 0) MVMVA_V(mx, 1) MVMVA_V(mx, 2) MVMVA_V(mx, 3)
MVMVA_MX(0)
MVMVA_MX(1)
MVMVA_MX(2)

static void mvmva_other(psxgte_state *s, uint32_t cmd)
{
    mvmva_full(s, cmd, MODE_FLAGS);
}
static void mvmva_other_nf(psxgte_state *s, uint32_t cmd)
{
    mvmva_full(s, cmd, 0);
}
static int mvmva_xother(psxgte_state *s, uint32_t cmd)
{
    mvmva_full(s, cmd, MODE_FLAGS);
    return PSXGTE_I_CYCLES_mvmva;
}
static int mvmva_xother_nf(psxgte_state *s, uint32_t cmd)
{
    mvmva_full(s, cmd, 0);
    return PSXGTE_I_CYCLES_mvmva;
}

/* index = mx << 4 | v << 2 | cv */
#define MV_ROW(mx, vs, sfx) \
    mvmva_##mx##vs##0##sfx, mvmva_##mx##vs##1##sfx, mvmva_other##sfx, mvmva_##mx##vs##3##sfx
#define MV_MX(mx, sfx) MV_ROW(mx, 0, sfx), MV_ROW(mx, 1, sfx), MV_ROW(mx, 2, sfx), MV_ROW(mx, 3, sfx)
#define MV_OTHER4(sfx) mvmva_other##sfx, mvmva_other##sfx, mvmva_other##sfx, mvmva_other##sfx
#define MV_TABLE(sfx)                                                         \
    {MV_MX(0, sfx), MV_MX(1, sfx), MV_MX(2, sfx), MV_OTHER4(sfx), MV_OTHER4(sfx), \
     MV_OTHER4(sfx), MV_OTHER4(sfx)}
PSXGTE_INTERNAL const psxgte_handler psxgte_i_mvmva_variants[2][64] = {MV_TABLE(), MV_TABLE(_nf)};
#undef MV_ROW
#undef MV_OTHER4
#define MV_ROW(mx, vs, sfx)                                                   \
    mvmva_x##mx##vs##0##sfx, mvmva_x##mx##vs##1##sfx, mvmva_xother##sfx, mvmva_x##mx##vs##3##sfx
#define MV_OTHER4(sfx) mvmva_xother##sfx, mvmva_xother##sfx, mvmva_xother##sfx, mvmva_xother##sfx
static const psxgte_i_exec_fn mvmva_exec_variants[2][64] = {MV_TABLE(), MV_TABLE(_nf)};

int psxgte_i_mvmva_x(psxgte_state *s, uint32_t cmd)
{
    return mvmva_exec_variants[0][(cmd >> 13) & 63u](s, cmd);
}
int psxgte_i_mvmva_x_nf(psxgte_state *s, uint32_t cmd)
{
    return mvmva_exec_variants[1][(cmd >> 13) & 63u](s, cmd);
}

PSXGTE_INLINE void mvmva_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    psxgte_i_mvmva_variants[(mode & MODE_FLAGS) ? 0 : 1][(cmd >> 13) & 63u](s, cmd);
}
#else
/* MVMVA left out of the build: nothing of it is compiled. */
PSXGTE_INLINE void mvmva_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)s;
    (void)cmd;
    (void)mode;
}
#endif

PSXGTE_INLINE void sqr_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    unsigned sh = cmd_sh(cmd);
    int32_t v[3], mac[3];
    load_ir(s, v);
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64(a44((int64_t)v[r] * v[r], (int)r + 1, &fl), sh));
    store_mac_ir(s, mac, (int)PSXGTE_CMD_LM(cmd), &fl);
    store_flag(s, fl, mode);
}

PSXGTE_INLINE void op_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    unsigned sh = cmd_sh(cmd);
    int32_t ir[3], mac[3];
    load_ir(s, ir);
    int64_t d1 = lo16(s->reg[PSXGTE_RT11RT12]);
    int64_t d2 = lo16(s->reg[PSXGTE_RT22RT23]);
    int64_t d3 = lo16(s->reg[PSXGTE_RT33]);
    mac[0] = s32(asr64(a44(a44(ir[2] * d2, 1, &fl) - ir[1] * d3, 1, &fl), sh));
    mac[1] = s32(asr64(a44(a44(ir[0] * d3, 2, &fl) - ir[2] * d1, 2, &fl), sh));
    mac[2] = s32(asr64(a44(a44(ir[1] * d1, 3, &fl) - ir[0] * d2, 3, &fl), sh));
    store_mac_ir(s, mac, (int)PSXGTE_CMD_LM(cmd), &fl);
    store_flag(s, fl, mode);
}

PSXGTE_DEFINE_CMD_SPEC(rtps, 0x01)
PSXGTE_DEFINE_CMD_SPEC(rtpt, 0x30)
PSXGTE_DEFINE_CMD_SPEC(nclip, 0x06)
PSXGTE_DEFINE_CMD_SPEC(avsz3, 0x2D)
PSXGTE_DEFINE_CMD_SPEC(avsz4, 0x2E)
PSXGTE_DEFINE_CMD(mvmva)
PSXGTE_DEFINE_CMD_SPEC(sqr, 0x28)
PSXGTE_DEFINE_CMD_SPEC(op, 0x0C)

