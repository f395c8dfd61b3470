/*
 * Fast bodies of the geometry commands, beside their exact functions in
 * exact_geometry.h. Each returns 1 when it has run the command, with every
 * register and FLAG as the exact function leaves them, or 0 having changed
 * nothing (the handler then runs the exact function): only in the tiers
 * with FLAG and only when a translation is too large to rule out a 44-bit
 * overflow (the reasoning is at the top of fast_blocks.h).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_FAST_GEOMETRY_H
#define PSXGTE_FAST_GEOMETRY_H

#include "exact_geometry.h"
#include "fast_blocks.h"
#include "lanes.h"

/* ------------------------------------------------------------------------
 * RTPS / RTPT. All three rows are summed in 64 bits with no 44-bit checks:
 * MAC = bits sh..sh+31 of the sum, which a 44-bit wrap never changes, so
 * with sf = 1 MAC = TR + (M*V >> 12) and with sf = 0 MAC = (TR << 12) + M*V
 * modulo 2^32; z = TRZ + (row 3 >> 12). Only FLAG can tell a 44-bit
 * overflow, and with sf = 1 none can happen unless a row saturates:
 * |M*V >> 12| <= 3 * 2^18, so TR + (M*V >> 12) of row 1 or 2 within 16
 * bits, or z within 0..0xFFFF, puts |TR| of that row below 2^20 and every
 * partial sum below 2^33. A vertex that saturates IR1, IR2 or SZ3 (the
 * limiters' slow branch) makes an exact tier check tr_fits before anything
 * is stored; with sf = 0 it is checked first.
 * FLAG: every bit of PSXGTE_FLAG_ERROR_MASK is set together with bit 31
 * (the common path sets only bit 22, and IR0's bit 12, outside the mask).
 * ---------------------------------------------------------------------- */

/* Results of one fast RTP vertex, kept in locals until the command stores. */
typedef struct rtp_out {
    uint32_t mac[3];
    int32_t ir[3];
    uint32_t sz, sxy;
    int64_t x, y; /* the sums behind SX2 / SY2 (the precision hook) */
    int64_t q;    /* the divide result, for the depth cue */
} rtp_out;

/* The MAC words of a vertex and z = TRZ + (row 3 >> 12), modulo 2^32 as
 * the registers and limiters see them: MAC = TR + (row >> 12) with sf = 1,
 * (TR << 12) + row with sf = 0 (row r = RTr1 * VXk + RTr2 * VYk + RTr3 * VZk). */
typedef struct rtp_mac {
    uint32_t mac[3];
    uint32_t z;
    int64_t w[2]; /* frtp1_macs only: s32(mac[0]) and s32(mac[1]), or (sf = 1)
                   * any values equal to them when they are in range */
} rtp_mac;

/* RT, loaded once per command. frtp1_: nine 64-bit elements (RTPS, and
 * RTPT without lanes). frtp3_: with lanes (lanes.h), for RTPT, the matrix
 * and TR in vector registers and a row two pmaddwd-style products, exact
 * while a row sum stays within 32 bits: always when vmat_fits, else
 * vmatvec checks it (the command then declines). For one vertex the
 * vector set-up costs more than it saves. */
typedef struct rtp_mat1 {
    int64_t m[9];
} rtp_mat1;

PSXGTE_INLINE void frtp1_load(const psxgte_state *s, rtp_mat1 *rt)
{
    const uint32_t *w = &s->reg[PSXGTE_RT11RT12];
    PSXGTE_UNROLL
    for (unsigned i = 0; i < 4; i++) {
        rt->m[2 * i] = lo16_at(&w[i]);
        rt->m[2 * i + 1] = hi16_at(&w[i]);
    }
    rt->m[8] = lo16_at(&w[4]);
}

/* Always 1: 64-bit rows cannot overflow. */
PSXGTE_INLINE int frtp1_macs(const psxgte_state *s, const rtp_mat1 *rt, unsigned k, unsigned sh,
                             rtp_mac *o)
{
    const uint32_t *xy = &s->reg[PSXGTE_VXY0 + 2 * k];
    int64_t vx = lo16_at(xy), vy = hi16_at(xy), vz = lo16(s->reg[PSXGTE_VZ0 + 2 * k]);
    const int64_t *m = rt->m;
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++) {
        int64_t dot = m[3 * r] * vx + m[3 * r + 1] * vy + m[3 * r + 2] * vz;
        int64_t w = s32(s->reg[PSXGTE_TRX + r]) + asr64(dot, 12); /* exact */
        o->mac[r] = sh ? (uint32_t)w : (s->reg[PSXGTE_TRX + r] << 12) + (uint32_t)dot;
        if (r < 2)
            o->w[r] = sh ? w : s32(o->mac[r]);
        else
            o->z = (uint32_t)w;
    }
    return 1;
}

#if PSXGTE_I_LANES
typedef struct rtp_mat3 {
    vmat m;
    vreg tr;
    vctx c; /* c.fits: vmat_fits, no row can leave 32 bits, nothing to check */
} rtp_mat3;

PSXGTE_INLINE void frtp3_load(const psxgte_state *s, uint32_t cmd, rtp_mat3 *rt)
{
    vctx_init(&rt->c, cmd);
    rt->m = vload_matrix(s, PSXGTE_RT11RT12);
    rt->tr = vload_tr(s, PSXGTE_TRX, &rt->c, 0); /* no check: frtp_ir's */
    rt->c.fits = vmat_fits(&rt->m);
}

/* 0 when a row left 32 bits (o is then not set). The MAC lanes are
 * vshift_tr's; with sf = 0, z is added apart. */
PSXGTE_INLINE int frtp3_macs(const psxgte_state *s, rtp_mat3 *rt, unsigned k, unsigned sh,
                             rtp_mac *o)
{
    vpack xy, z;
    vreg sum;
    vload_vector(s, k, &xy, &z);
    sum = vmatvec(&rt->m, xy, z, &rt->c);
    if (!rt->c.fits && vov_set(&rt->c))
        return 0;
    vreg mac = vshift_tr(rt->tr, sum, &rt->c);
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        o->mac[r] = (uint32_t)vlane(mac, (int)r);
    o->z = sh ? o->mac[2] : s->reg[PSXGTE_TRZ] + (uint32_t)asr64(vlane(sum, 2), 12);
    return 1;
}

/* frtp_ir's wide output for RTPT: none, the lane words are 32-bit. */
PSXGTE_INLINE int64_t *frtp3_wide(int64_t *buf)
{
    (void)buf;
    return NULL;
}
#else
typedef rtp_mat1 rtp_mat3;

PSXGTE_INLINE void frtp3_load(const psxgte_state *s, uint32_t cmd, rtp_mat3 *rt)
{
    (void)cmd;
    frtp1_load(s, rt);
}

PSXGTE_INLINE int frtp3_macs(const psxgte_state *s, rtp_mat3 *rt, unsigned k, unsigned sh,
                             rtp_mac *o)
{
    return frtp1_macs(s, rt, k, sh, o);
}

/* frtp_ir's wide output for RTPT: frtp1_macs' 64-bit IR, as for RTPS. */
PSXGTE_INLINE int64_t *frtp3_wide(int64_t *buf)
{
    return buf;
}
#endif

/* MAC and IR of a vertex into o, nothing stored; returns 0 (decline) when
 * a limiter of IR1, IR2 or SZ3 took its slow branch in an exact tier with
 * sf = 1 and TR does not fit (the 44-bit argument above does not hold).
 * A word in range modulo 2^32 is the true sum: |TR| < 2^31 and
 * |row >> 12| < 2^20 keep the sum within 2^32 of every in-range value.
 * wide (rows from frtp1_macs, whose w it copies) receives IR1 and IR2 as
 * 64-bit values for the projection; RTPT with lanes passes NULL, so that
 * both branches end in 32-bit IR (its lane words): one sign extension after
 * them instead of one in each. */
PSXGTE_INLINE int frtp_ir(const psxgte_state *s, const rtp_mac *m, unsigned sh, int32_t lo,
                          unsigned mode, rtp_out *o, int64_t *wide, uint32_t *fl)
{
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++)
        o->mac[r] = m->mac[r];
    /* in range: MAC1, MAC2 (and MAC3 with sf = 0) in lo..0x7FFF, z in
     * 0..0xFFFF; IR = MAC then, IR3 (sf = 1) is min(z, 0x7FFF) and only
     * FLAG[22] can be set (z >= 0x8000) */
    uint32_t span = 0x7FFFu - (uint32_t)lo;
    uint32_t t = (m->mac[0] - (uint32_t)lo) | (m->mac[1] - (uint32_t)lo);
    if (!sh)
        t |= m->mac[2] - (uint32_t)lo;
    int32_t ir3 = sh ? (m->z > 0x7FFFu ? 0x7FFF : (int32_t)m->z) : s32(m->mac[2]);
    if (usually(t <= span && m->z <= 0xFFFFu)) {
        o->ir[0] = s32(m->mac[0]);
        o->ir[1] = s32(m->mac[1]);
        o->ir[2] = ir3;
        if (wide) {
            wide[0] = m->w[0];
            wide[1] = m->w[1];
        }
        *fl |= (m->z >> 15) * PSXGTE_FLAG_IR3_SAT;
        o->sz = m->z;
        return 1;
    }
    uint32_t d1 = 0, d2 = 0, d3 = 0, f;
    int32_t z = s32(m->z);
    o->ir[0] = fclamp(s32(m->mac[0]), lo, &d1);
    o->ir[1] = fclamp(s32(m->mac[1]), lo, &d2);
    o->ir[2] = fclamp(s32(m->mac[2]), lo, &d3);
    if (wide) {
        wide[0] = o->ir[0];
        wide[1] = o->ir[1];
    }
    f = (d1 ? PSXGTE_FLAG_IR1_SAT : 0u) | (d2 ? PSXGTE_FLAG_IR2_SAT : 0u) |
        (z < -0x8000 || z > 0x7FFF ? PSXGTE_FLAG_IR3_SAT : 0u) |
        (z < 0 || z > 0xFFFF ? PSXGTE_FLAG_SZ3_OTZ_SAT : 0u);
    *fl |= flag_final(f);
    o->sz = z < 0 ? 0u : z > 0xFFFF ? 0xFFFFu : (uint32_t)z;
    return !((mode & MODE_FLAGS) && sh && !tr_fits(s, PSXGTE_TRX));
}

/* The divide and SXY of the vertex in o (after frtp_ir; wide as there). */
PSXGTE_INLINE void frtp_project(const psxgte_state *s, rtp_out *o, const int64_t *wide,
                                uint32_t *fl)
{
    uint32_t h = s->reg[PSXGTE_H] & 0xFFFFu;
    int64_t q = 0x1FFFF;
    if (h < 2 * o->sz)
        q = unr_quotient(h, o->sz);
    else
        *fl |= PSXGTE_FLAG_DIV_OVF | PSXGTE_FLAG_ERROR;
    int64_t x = q * (wide ? wide[0] : o->ir[0]) + s32(s->reg[PSXGTE_OFX]);
    int64_t y = q * (wide ? wide[1] : o->ir[1]) + s32(s->reg[PSXGTE_OFY]);
    o->x = x;
    o->y = y;
    /* SX2 and SY2 in range (x and y in -2^26..2^26 - 1): no MAC0 overflow */
    if (((uint64_t)(x + 0x4000000) | (uint64_t)(y + 0x4000000)) >> 27) {
        uint32_t f = 0;
        (void)chk_mac0(x, &f);
        (void)chk_mac0(y, &f);
        x = lim_sxy(asr64(x, 16), PSXGTE_FLAG_SX2_SAT, &f) * 65536;
        y = lim_sxy(asr64(y, 16), PSXGTE_FLAG_SY2_SAT, &f) * 65536;
        *fl |= flag_final(f);
    }
    o->sxy = ((uint32_t)asr64(x, 16) & 0xFFFFu) | ((uint32_t)y & 0xFFFF0000u);
    o->q = q;
}

/* Depth cue of the last vertex: MAC0 = q * DQA + DQB, IR0 = limH(MAC0 >> 12). */
PSXGTE_INLINE void frtp_depth(psxgte_state *s, int64_t q, uint32_t *fl)
{
    int64_t d = q * lo16(s->reg[PSXGTE_DQA]) + s32(s->reg[PSXGTE_DQB]);
    if ((int64_t)s32(d) != d)
        *fl |= (d > 0 ? PSXGTE_FLAG_MAC0_POS : PSXGTE_FLAG_MAC0_NEG) | PSXGTE_FLAG_ERROR;
    int64_t e = asr64(d, 12);
    s->reg[PSXGTE_MAC0] = (uint32_t)s32(d);
    s->reg[PSXGTE_IR0] = (uint32_t)(e < 0 ? 0 : e > 0x1000 ? 0x1000 : e);
    *fl |= (uint64_t)e > 0x1000u ? PSXGTE_FLAG_IR0_SAT : 0u;
}

PSXGTE_INLINE void frtp_store(psxgte_state *s, const rtp_out *o)
{
    PSXGTE_UNROLL
    for (unsigned r = 0; r < 3; r++) {
        s->reg[PSXGTE_MAC1 + r] = o->mac[r];
        s->reg[PSXGTE_IR1 + r] = (uint32_t)o->ir[r];
    }
}

/* The fast RTP path runs: not under the widescreen correction, and with
 * sf = 0 in an exact tier only when TR fits (see above). */
PSXGTE_INLINE int frtp_ok(const psxgte_state *s, unsigned sh, unsigned mode)
{
    return !s->aspect[0] && (sh || !(mode & MODE_FLAGS) || tr_fits(s, PSXGTE_TRX));
}

/* Equals exact_rtps; declines as frtp_ok and frtp_ir say. */
PSXGTE_INLINE int fast_rtps(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    if (!frtp_ok(s, sh, mode))
        return 0;
    uint32_t fl = 0;
    rtp_mat1 rt;
    rtp_mac m;
    rtp_out o;
    frtp1_load(s, &rt);
    (void)frtp1_macs(s, &rt, 0, sh, &m);
    int64_t wide[2];
    if (!frtp_ir(s, &m, sh, PSXGTE_CMD_LM(cmd) ? 0 : -0x8000, mode, &o, wide, &fl))
        return 0;
    frtp_store(s, &o);
    fshift2(&s->reg[PSXGTE_SZ0]);
    s->reg[PSXGTE_SZ2] = s->reg[PSXGTE_SZ3];
    s->reg[PSXGTE_SZ3] = o.sz;
    frtp_project(s, &o, wide, &fl);
    PSXGTE_HOOK_SXY(s, o.x, o.y);
    fshift2(&s->reg[PSXGTE_SXY0]);
    s->reg[PSXGTE_SXY2] = o.sxy;
    frtp_depth(s, o.q, &fl);
    fstore_flag_word(s, fl, mode); /* bit 31 already in place */
    return 1;
}

/* Equals exact_rtpt; declines as fast_rtps does. The FIFOs end holding SZ3
 * (old) and the three new SZ, and the three new SXY, so each is stored in
 * its final place, as soon as it is known: a decline after that is still
 * exact, since exact_rtpt reads none of them but SZ3, stored last. */
PSXGTE_INLINE int fast_rtpt(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    unsigned sh = cmd_sh(cmd);
    if (!frtp_ok(s, sh, mode))
        return 0;
    uint32_t fl = 0;
    int32_t lo = PSXGTE_CMD_LM(cmd) ? 0 : -0x8000;
    rtp_mat3 rt;
    rtp_mac m;
    rtp_out o0, o1, o2;
    int64_t buf[2], *wide = frtp3_wide(buf); /* each vertex's, until its projection */
    frtp3_load(s, cmd, &rt);
    /* written out: a loop would keep the outputs in memory */
    if (!frtp3_macs(s, &rt, 0, sh, &m) || !frtp_ir(s, &m, sh, lo, mode, &o0, wide, &fl))
        return 0;
    frtp_project(s, &o0, wide, &fl);
    s->reg[PSXGTE_SXY0] = o0.sxy;
    s->reg[PSXGTE_SZ1] = o0.sz;
    if (!frtp3_macs(s, &rt, 1, sh, &m) || !frtp_ir(s, &m, sh, lo, mode, &o1, wide, &fl))
        return 0;
    frtp_project(s, &o1, wide, &fl);
    s->reg[PSXGTE_SXY1] = o1.sxy;
    s->reg[PSXGTE_SZ2] = o1.sz;
    if (!frtp3_macs(s, &rt, 2, sh, &m) || !frtp_ir(s, &m, sh, lo, mode, &o2, wide, &fl))
        return 0;
    frtp_store(s, &o2);
    s->reg[PSXGTE_SZ0] = s->reg[PSXGTE_SZ3];
    s->reg[PSXGTE_SZ3] = o2.sz;
    PSXGTE_HOOK_SXY(s, o0.x, o0.y);
    PSXGTE_HOOK_SXY(s, o1.x, o1.y);
    frtp_project(s, &o2, wide, &fl);
    PSXGTE_HOOK_SXY(s, o2.x, o2.y);
    s->reg[PSXGTE_SXY2] = o2.sxy;
    frtp_depth(s, o2.q, &fl);
    fstore_flag_word(s, fl, mode); /* bit 31 already in place */
    return 1;
}

/* Equals exact_nclip where MAC0 needs no limit (FLAG 0); declines otherwise. */
PSXGTE_INLINE int fast_nclip(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    const uint32_t *w = &s->reg[PSXGTE_SXY0];
    int64_t y0 = hi16_at(w), y1 = hi16_at(w + 1), y2 = hi16_at(w + 2);
    int64_t m = lo16_at(w) * (y1 - y2) + lo16_at(w + 1) * (y2 - y0) + lo16_at(w + 2) * (y0 - y1);
    if ((int64_t)s32(m) != m)
        return 0;
    s->reg[PSXGTE_MAC0] = (uint32_t)m;
    fstore_flag_word(s, 0, mode);
    return 1;
}

/* AVSZ3/AVSZ4 where ZSF * sum is in 0..0x0FFFFFFF: MAC0 is the product,
 * OTZ = MAC0 >> 12 needs no limit and FLAG is 0; declines otherwise. */
PSXGTE_INLINE int favsz(psxgte_state *s, int64_t zsf, int64_t sum, unsigned mode)
{
    int64_t m = zsf * sum;
    if ((uint64_t)m > 0x0FFFFFFFu)
        return 0;
    s->reg[PSXGTE_MAC0] = (uint32_t)m;
    s->reg[PSXGTE_OTZ] = (uint32_t)m >> 12;
    fstore_flag_word(s, 0, mode);
    return 1;
}

PSXGTE_INLINE int fast_avsz3(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    int64_t sum = (int64_t)s->reg[PSXGTE_SZ1] + s->reg[PSXGTE_SZ2] + s->reg[PSXGTE_SZ3];
    return favsz(s, lo16(s->reg[PSXGTE_ZSF3]), sum, mode);
}

PSXGTE_INLINE int fast_avsz4(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    int64_t sum = (int64_t)s->reg[PSXGTE_SZ0] + s->reg[PSXGTE_SZ1] + s->reg[PSXGTE_SZ2] +
                  s->reg[PSXGTE_SZ3];
    return favsz(s, lo16(s->reg[PSXGTE_ZSF4]), sum, mode);
}

/* Equals exact_mvmva for the mx, v and cv given as constants. Declines
 * for mx = 3 and cv = 2 (the hardware's odd cases), and when FLAG is wanted
 * and the translation does not fit. */
PSXGTE_INLINE int fast_mvmva(psxgte_state *s, uint32_t cmd, unsigned mode, unsigned mx,
                           unsigned vs, unsigned cv)
{
    if (mx == PSXGTE_MX_BAD || cv == PSXGTE_CV_FC)
        return 0;
    unsigned sh = cmd_sh(cmd);
    int32_t lo = PSXGTE_CMD_LM(cmd) ? 0 : -0x8000;
    fdirt d = {{0, 0, 0}, {0, 0, 0}};
    int32_t m[9], v[3], mac[3], ir[3];
    int64_t t[3];
    if ((mode & MODE_FLAGS) && cv != PSXGTE_CV_NONE &&
        !tr_fits(s, cv == PSXGTE_CV_TR ? PSXGTE_TRX : PSXGTE_RBK)) {
        return 0;
    }
    load_matrix(s, PSXGTE_RT11RT12 + 8u * mx, m);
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
    return 1;
}

#if PSXGTE_I_LANES
/* Equals exact_op, in lanes (vcross_diag says why no lane overflows);
 * never declines. */
PSXGTE_INLINE int lanes_op(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    vctx c;
    vctx_init(&c, cmd);
    vpack p;
    vreg ir = vload_ir(s, &p);
    vreg mac = vcross_diag(s, ir, p, &c);
    ir = vlimit_c(mac, &c, &p);
    vstore_mac_ir(s, mac, ir);
    vstore_flag(s, &c, mode);
    return 1;
}

/* The same in three-channel lanes (lanes.h); equals exact_mvmva. Also
 * declines when a sum with sf = 1 leaves 32 bits. */
PSXGTE_INLINE int lanes_mvmva(psxgte_state *s, uint32_t cmd, unsigned mode, unsigned mx,
                            unsigned vs, unsigned cv)
{
    if (mx == PSXGTE_MX_BAD || cv == PSXGTE_CV_FC)
        return 0;
    vctx c;
    vctx_init(&c, cmd);
    vmat m = vload_matrix(s, PSXGTE_RT11RT12 + 8u * mx);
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
    if (vneed_full(s, &c, mode)) {
        return 0;
    }
    vstore_mac_ir(s, mac, ir);
    vstore_flag(s, &c, mode);
    return 1;
}
#endif

#endif
