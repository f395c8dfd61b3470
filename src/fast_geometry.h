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
    PSXGTE_UNROLL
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

/* Equals exact_rtps; declines when FLAG is wanted and TR does not fit, and
 * under the widescreen correction. */
PSXGTE_INLINE int fast_rtps(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    if (((mode & MODE_FLAGS) && !tr_fits(s, PSXGTE_TRX)) || s->aspect[0])
        return 0;
    uint32_t fl = 0;
    int32_t rt[9];
    int64_t tr[3];
    rtp_out o;
    load_matrix(s, PSXGTE_RT11RT12, rt);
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
    return 1;
}

/* Equals exact_rtpt; declines when FLAG is wanted and TR does not fit, and
 * under the widescreen correction.
 * The FIFOs end holding SZ3 (old) and the three new SZ, and the three new
 * SXY, so each is stored in its final place. */
PSXGTE_INLINE int fast_rtpt(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    if (((mode & MODE_FLAGS) && !tr_fits(s, PSXGTE_TRX)) || s->aspect[0])
        return 0;
    uint32_t fl = 0;
    int32_t rt[9];
    int64_t tr[3];
    unsigned sh = cmd_sh(cmd);
    int32_t lo = PSXGTE_CMD_LM(cmd) ? 0 : -0x8000;
    rtp_out o;
    load_matrix(s, PSXGTE_RT11RT12, rt);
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
    return 1;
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
    if (vneed_full(&c)) {
        return 0;
    }
    vstore_mac_ir(s, mac, ir);
    vstore_flag(s, &c, mode);
    return 1;
}
#endif

#endif
