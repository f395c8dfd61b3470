/*
 * The FLOAT tier: the formulas of every command evaluated in double
 * precision, as a straightforward floating-point GTE would. Matrices are
 * 1.3.12 real numbers, sums never wrap at 44 bits, nothing is truncated
 * between steps (the next step gets the real value, limited by the step's
 * limiter but not rounded), the divide is a real division. Values are
 * rounded to nearest and clamped only when stored into a register or a
 * colour byte; MAC registers saturate instead of wrapping. FLAG comes from
 * the same limiter checks applied to the real values (MAC1..3 overflow on
 * each step's final sum), so it only approximates the hardware's.
 *
 * Every input is a bounded integer, every product and sum fits a double
 * exactly or nearly (below 2^50), and the one division is guarded, so no
 * NaN or infinity can arise; the store helpers still map any non-finite
 * value to the lower bound. See docs/tiers.md.
 * SPDX-License-Identifier: MIT
 */
#include "internal.h"

#define FL_MAC44 8796093022208.0 /* 2^43 */

/* Helpers of commands that may be left out of the build must not warn. */
#if defined(__GNUC__)
#  define FL_FN static __attribute__((unused))
#else
#  define FL_FN static inline
#endif

/* A value inside 32 bits (fl_limit has bounded every register value but
 * MAC's to its register's range) rounded to nearest, halves up. */
FL_FN int32_t fl_nearest(double x)
{
    double y = x + 0.5;
    int32_t i = (int32_t)y; /* truncates towards zero: one less below zero */
    return (double)i > y ? i - 1 : i;
}

/* A MAC value as its register word: clamped to 32 bits (a NaN to the
 * lowest), then nearest; the conversion sees only in-range values. */
FL_FN uint32_t fl_s32(double x)
{
    if (!(x >= (double)INT32_MIN))
        return (uint32_t)INT32_MIN;
    if (x >= (double)INT32_MAX)
        return (uint32_t)INT32_MAX;
    return (uint32_t)fl_nearest(x);
}

/* Limit to lo..hi, setting bit when the real value is outside. */
FL_FN double fl_limit(double x, double lo, double hi, uint32_t bit, uint32_t *fl)
{
    if (!(x >= lo)) {
        *fl |= bit;
        return lo;
    }
    if (x > hi) {
        *fl |= bit;
        return hi;
    }
    return x;
}

/* MAC1..3 overflow check on a whole sum (i = 1..3). */
FL_FN double fl_a44(double x, int i, uint32_t *fl)
{
    if (x >= FL_MAC44)
        *fl |= 1u << (31 - i);
    else if (x < -FL_MAC44)
        *fl |= 1u << (28 - i);
    return x;
}

FL_FN double fl_mac0(double x, uint32_t *fl)
{
    if (x > 2147483647.0)
        *fl |= PSXGTE_FLAG_MAC0_POS;
    else if (x < -2147483648.0)
        *fl |= PSXGTE_FLAG_MAC0_NEG;
    return x;
}

FL_FN double fl_ir(double x, int lm, int i, uint32_t *fl)
{
    return fl_limit(x, lm ? 0.0 : -32768.0, 32767.0, 1u << (25 - i), fl);
}

FL_FN double fl_scale(uint32_t cmd)
{
    return PSXGTE_CMD_SF(cmd) ? 1.0 / 4096.0 : 1.0;
}

FL_FN void fl_matrix(const psxgte_state *s, unsigned base, double m[9])
{
    for (unsigned k = 0; k < 8; k++) {
        uint32_t w = s->reg[base + k / 2];
        m[k] = (k & 1) ? hi16(w) : lo16(w);
    }
    m[8] = lo16(s->reg[base + 4]);
}

FL_FN void fl_vector(const psxgte_state *s, unsigned k, double v[3])
{
    uint32_t xy = s->reg[PSXGTE_VXY0 + 2 * k];
    v[0] = lo16(xy);
    v[1] = hi16(xy);
    v[2] = lo16(s->reg[PSXGTE_VZ0 + 2 * k]);
}

FL_FN void fl_ir_regs(const psxgte_state *s, double v[3])
{
    for (unsigned r = 0; r < 3; r++)
        v[r] = lo16(s->reg[PSXGTE_IR1 + r]);
}

/* 32-bit translation registers scaled by 4096 (the T << 12 of MATVEC). */
FL_FN void fl_translation(const psxgte_state *s, unsigned base, double t[3])
{
    for (unsigned r = 0; r < 3; r++)
        t[r] = (double)s32(s->reg[base + r]) * 4096.0;
}

/* Store MAC1..3 and IR1..3 of real results mac, limited into ir. */
FL_FN void fl_store(psxgte_state *s, const double mac[3], double ir[3], int lm, uint32_t *fl)
{
    for (unsigned r = 0; r < 3; r++) {
        ir[r] = fl_ir(mac[r], lm, (int)r + 1, fl);
        s->reg[PSXGTE_MAC1 + r] = fl_s32(mac[r]);
        s->reg[PSXGTE_IR1 + r] = (uint32_t)fl_nearest(ir[r]);
    }
}

/* MATVEC: mac = (T + M * V) * scale, IR limited. */
FL_FN void fl_matvec(psxgte_state *s, const double m[9], const double v[3], const double t[3],
                      double scale, int lm, double mac[3], double ir[3], uint32_t *fl)
{
    for (unsigned r = 0; r < 3; r++) {
        double sum = (t ? t[r] : 0.0) + m[3 * r] * v[0] + m[3 * r + 1] * v[1] +
                     m[3 * r + 2] * v[2];
        mac[r] = fl_a44(sum, (int)r + 1, fl) * scale;
    }
    fl_store(s, mac, ir, lm, fl);
}

/* Colour push of real MAC values (colour = MAC / 16). */
FL_FN void fl_push(psxgte_state *s, const double mac[3], uint32_t *fl)
{
    uint32_t c = s->reg[PSXGTE_RGBC] & 0xFF000000u;
    for (unsigned r = 0; r < 3; r++) {
        double v = fl_limit(mac[r] / 16.0, 0.0, 255.0, 1u << (21 - r), fl);
        c |= (uint32_t)fl_nearest(v) << (8 * r);
    }
    s->reg[PSXGTE_RGB0] = s->reg[PSXGTE_RGB1];
    s->reg[PSXGTE_RGB1] = s->reg[PSXGTE_RGB2];
    s->reg[PSXGTE_RGB2] = c;
}

FL_FN void fl_flag(psxgte_state *s, uint32_t fl)
{
    s->reg[PSXGTE_FLAG] = flag_final(fl);
}

FL_FN double fl_byte(uint32_t w, unsigned r)
{
    return (double)((w >> (8 * r)) & 0xFFu);
}

/* LIGHT: ir = lim(LLM * V), then mac = BK + LCM * ir. */
FL_FN void fl_light(psxgte_state *s, unsigned k, double scale, int lm, double mac[3],
                     double ir[3], uint32_t *fl)
{
    double m[9], v[3], bk[3];
    fl_matrix(s, 40, m);
    fl_vector(s, k, v);
    fl_matvec(s, m, v, NULL, scale, lm, mac, ir, fl);
    fl_matrix(s, 48, m);
    fl_translation(s, PSXGTE_RBK, bk);
    for (unsigned r = 0; r < 3; r++)
        v[r] = ir[r];
    fl_matvec(s, m, v, bk, scale, lm, mac, ir, fl);
}

/* BK + LCM * IR (registers), the front of CC and CDP. */
FL_FN void fl_light_colour(psxgte_state *s, double scale, int lm, double mac[3], double ir[3],
                            uint32_t *fl)
{
    double m[9], v[3], bk[3];
    fl_matrix(s, 48, m);
    fl_ir_regs(s, v);
    fl_translation(s, PSXGTE_RBK, bk);
    fl_matvec(s, m, v, bk, scale, lm, mac, ir, fl);
}

/* COLMUL: mac = C * ir * 16 * scale. */
FL_FN void fl_colmul(psxgte_state *s, double scale, int lm, double mac[3], double ir[3],
                      uint32_t *fl)
{
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    for (unsigned r = 0; r < 3; r++)
        mac[r] = fl_a44(fl_byte(rgbc, r) * ir[r] * 16.0, (int)r + 1, fl) * scale;
    fl_store(s, mac, ir, lm, fl);
}

/* DEPTHCUE: t = lim((FC - base) * scale) with lm = 0, mac = (t * IR0 + base) * scale. */
FL_FN void fl_depthcue(psxgte_state *s, const double base[3], double scale, int lm,
                        double mac[3], double ir[3], uint32_t *fl)
{
    double ir0 = lo16(s->reg[PSXGTE_IR0]);
    for (unsigned r = 0; r < 3; r++) {
        int i = (int)r + 1;
        double t = fl_a44((double)s32(s->reg[PSXGTE_RFC + r]) * 4096.0 - base[r], i, fl);
        double it = fl_ir(t * scale, 0, i, fl);
        mac[r] = fl_a44(it * ir0 + base[r], i, fl) * scale;
    }
    fl_store(s, mac, ir, lm, fl);
}

/* ------------------------------------------------------------ geometry */

FL_FN void fl_rtp_vertex(psxgte_state *s, unsigned k, uint32_t cmd, int last, uint32_t *fl)
{
    double rt[9], tr[3], v[3], sum[3], mac[3];
    double scale = fl_scale(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    fl_matrix(s, 32, rt);
    fl_translation(s, PSXGTE_TRX, tr);
    fl_vector(s, k, v);
    for (unsigned r = 0; r < 3; r++) {
        sum[r] = fl_a44(tr[r] + rt[3 * r] * v[0] + rt[3 * r + 1] * v[1] + rt[3 * r + 2] * v[2],
                        (int)r + 1, fl);
        mac[r] = sum[r] * scale;
        s->reg[PSXGTE_MAC1 + r] = fl_s32(mac[r]);
    }
    double ir1 = fl_ir(mac[0], lm, 1, fl);
    double ir2 = fl_ir(mac[1], lm, 2, fl);
    s->reg[PSXGTE_IR1] = (uint32_t)fl_nearest(ir1);
    s->reg[PSXGTE_IR2] = (uint32_t)fl_nearest(ir2);
    /* As documented: IR3's flag from the depth with the lm = 0 range, its
     * value from MAC3 with the command's lm. */
    double z = sum[2] / 4096.0;
    if (z < -32768.0 || z > 32767.0)
        *fl |= PSXGTE_FLAG_IR3_SAT;
    uint32_t ignore = 0;
    double ir3 = fl_ir(mac[2], lm, 3, &ignore);
    s->reg[PSXGTE_IR3] = (uint32_t)fl_nearest(ir3);

    double sz = fl_limit(z, 0.0, 65535.0, PSXGTE_FLAG_SZ3_OTZ_SAT, fl);
    s->reg[PSXGTE_SZ0] = s->reg[PSXGTE_SZ1];
    s->reg[PSXGTE_SZ1] = s->reg[PSXGTE_SZ2];
    s->reg[PSXGTE_SZ2] = s->reg[PSXGTE_SZ3];
    s->reg[PSXGTE_SZ3] = (uint32_t)fl_nearest(sz);

    /* q = H / SZ3 with 16 fraction bits; h < 2 * sz implies sz > 0. */
    double h = (double)(s->reg[PSXGTE_H] & 0xFFFFu);
    double q;
    if (h >= 2.0 * sz) {
        *fl |= PSXGTE_FLAG_DIV_OVF;
        q = 131071.0;
    } else {
        q = h * 65536.0 / sz;
        if (q > 131071.0)
            q = 131071.0;
    }
    double px = q * ir1;
    if (s->aspect[0]) /* the widescreen correction, unrounded */
        px = px * 4.0 * (double)s->aspect[1] / (3.0 * (double)s->aspect[0]);
    double x = fl_mac0(px + (double)s32(s->reg[PSXGTE_OFX]), fl);
    double y = fl_mac0(q * ir2 + (double)s32(s->reg[PSXGTE_OFY]), fl);
    double sx = fl_limit(x / 65536.0, -1024.0, 1023.0, PSXGTE_FLAG_SX2_SAT, fl);
    double sy = fl_limit(y / 65536.0, -1024.0, 1023.0, PSXGTE_FLAG_SY2_SAT, fl);
    uint32_t ux = (uint32_t)fl_nearest(sx) & 0xFFFFu;
    uint32_t uy = (uint32_t)fl_nearest(sy) & 0xFFFFu;
    s->reg[PSXGTE_SXY0] = s->reg[PSXGTE_SXY1];
    s->reg[PSXGTE_SXY1] = s->reg[PSXGTE_SXY2];
    s->reg[PSXGTE_SXY2] = ux | uy << 16;
    if (last) {
        double d = fl_mac0(q * lo16(s->reg[PSXGTE_DQA]) + (double)s32(s->reg[PSXGTE_DQB]), fl);
        s->reg[PSXGTE_MAC0] = fl_s32(d);
        double ir0 = fl_limit(d / 4096.0, 0.0, 4096.0, PSXGTE_FLAG_IR0_SAT, fl);
        s->reg[PSXGTE_IR0] = (uint32_t)fl_nearest(ir0);
    }
}

FL_FN void fl_rtps(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    fl_rtp_vertex(s, 0, cmd, 1, &fl);
    fl_flag(s, fl);
}

FL_FN void fl_rtpt(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    for (unsigned k = 0; k < 3; k++)
        fl_rtp_vertex(s, k, cmd, k == 2, &fl);
    fl_flag(s, fl);
}

FL_FN void fl_nclip(psxgte_state *s, uint32_t cmd)
{
    (void)cmd;
    uint32_t fl = 0;
    double x0 = lo16(s->reg[PSXGTE_SXY0]), y0 = hi16(s->reg[PSXGTE_SXY0]);
    double x1 = lo16(s->reg[PSXGTE_SXY1]), y1 = hi16(s->reg[PSXGTE_SXY1]);
    double x2 = lo16(s->reg[PSXGTE_SXY2]), y2 = hi16(s->reg[PSXGTE_SXY2]);
    double m = fl_mac0(x0 * y1 + x1 * y2 + x2 * y0 - x0 * y2 - x1 * y0 - x2 * y1, &fl);
    s->reg[PSXGTE_MAC0] = fl_s32(m);
    fl_flag(s, fl);
}

FL_FN void fl_avsz(psxgte_state *s, double zsf, double sum)
{
    uint32_t fl = 0;
    double m = fl_mac0(zsf * sum, &fl);
    s->reg[PSXGTE_MAC0] = fl_s32(m);
    double otz = fl_limit(m / 4096.0, 0.0, 65535.0, PSXGTE_FLAG_SZ3_OTZ_SAT, &fl);
    s->reg[PSXGTE_OTZ] = (uint32_t)fl_nearest(otz);
    fl_flag(s, fl);
}

FL_FN void fl_avsz3(psxgte_state *s, uint32_t cmd)
{
    (void)cmd;
    fl_avsz(s, lo16(s->reg[PSXGTE_ZSF3]),
            (double)s->reg[PSXGTE_SZ1] + s->reg[PSXGTE_SZ2] + s->reg[PSXGTE_SZ3]);
}

FL_FN void fl_avsz4(psxgte_state *s, uint32_t cmd)
{
    (void)cmd;
    fl_avsz(s, lo16(s->reg[PSXGTE_ZSF4]), (double)s->reg[PSXGTE_SZ0] + s->reg[PSXGTE_SZ1] +
                                              s->reg[PSXGTE_SZ2] + s->reg[PSXGTE_SZ3]);
}

FL_FN void fl_mvmva(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    double scale = fl_scale(cmd);
    int lm = (int)PSXGTE_CMD_LM(cmd);
    unsigned mx = PSXGTE_CMD_MX(cmd), vs = PSXGTE_CMD_V(cmd), cv = PSXGTE_CMD_CV(cmd);
    double m[9], v[3], t[3] = {0.0, 0.0, 0.0}, mac[3], ir[3];
    if (mx == PSXGTE_MX_BAD) {
        /* The documented mixture the hardware reads for mx = 3. */
        double r4 = fl_byte(s->reg[PSXGTE_RGBC], 0) * 16.0;
        double rt13 = lo16(s->reg[PSXGTE_RT13RT21]);
        double rt22 = lo16(s->reg[PSXGTE_RT22RT23]);
        m[0] = -r4;
        m[1] = r4;
        m[2] = lo16(s->reg[PSXGTE_IR0]);
        m[3] = m[4] = m[5] = rt13;
        m[6] = m[7] = m[8] = rt22;
    } else {
        fl_matrix(s, 32 + 8 * mx, m);
    }
    if (vs == PSXGTE_V_IR)
        fl_ir_regs(s, v);
    else
        fl_vector(s, vs, v);
    if (cv != PSXGTE_CV_FC) {
        if (cv != PSXGTE_CV_NONE)
            fl_translation(s, cv == PSXGTE_CV_TR ? PSXGTE_TRX : PSXGTE_RBK, t);
        fl_matvec(s, m, v, t, scale, lm, mac, ir, &fl);
    } else {
        /* The documented cv = 2 behaviour: FC and column 1 reach FLAG only. */
        fl_translation(s, PSXGTE_RFC, t);
        for (unsigned r = 0; r < 3; r++) {
            int i = (int)r + 1;
            double a = fl_a44(t[r] + m[3 * r] * v[0], i, &fl);
            (void)fl_ir(a * scale, 0, i, &fl);
            mac[r] = fl_a44(m[3 * r + 1] * v[1] + m[3 * r + 2] * v[2], i, &fl) * scale;
        }
        fl_store(s, mac, ir, lm, &fl);
    }
    fl_flag(s, fl);
}

FL_FN void fl_sqr(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    double v[3], mac[3], ir[3];
    fl_ir_regs(s, v);
    for (unsigned r = 0; r < 3; r++)
        mac[r] = fl_a44(v[r] * v[r], (int)r + 1, &fl) * fl_scale(cmd);
    fl_store(s, mac, ir, (int)PSXGTE_CMD_LM(cmd), &fl);
    fl_flag(s, fl);
}

FL_FN void fl_op(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    double v[3], mac[3], ir[3], scale = fl_scale(cmd);
    fl_ir_regs(s, v);
    double d1 = lo16(s->reg[PSXGTE_RT11RT12]);
    double d2 = lo16(s->reg[PSXGTE_RT22RT23]);
    double d3 = lo16(s->reg[PSXGTE_RT33]);
    mac[0] = fl_a44(v[2] * d2 - v[1] * d3, 1, &fl) * scale;
    mac[1] = fl_a44(v[0] * d3 - v[2] * d1, 2, &fl) * scale;
    mac[2] = fl_a44(v[1] * d1 - v[0] * d2, 3, &fl) * scale;
    fl_store(s, mac, ir, (int)PSXGTE_CMD_LM(cmd), &fl);
    fl_flag(s, fl);
}

/* ------------------------------------------------------------ lighting */

/* Which colour stage follows LIGHT in a normal-colour pass. */
enum { FL_NC, FL_NCC, FL_NCD };

FL_FN void fl_normal_colour(psxgte_state *s, uint32_t cmd, unsigned first, unsigned count,
                             int kind)
{
    uint32_t fl = 0;
    double scale = fl_scale(cmd), mac[3], ir[3], base[3];
    int lm = (int)PSXGTE_CMD_LM(cmd);
    for (unsigned k = first; k < first + count; k++) {
        fl_light(s, k, scale, lm, mac, ir, &fl);
        if (kind == FL_NCC) {
            fl_colmul(s, scale, lm, mac, ir, &fl);
        } else if (kind == FL_NCD) {
            for (unsigned r = 0; r < 3; r++)
                base[r] = fl_byte(s->reg[PSXGTE_RGBC], r) * ir[r] * 16.0;
            fl_depthcue(s, base, scale, lm, mac, ir, &fl);
        }
        fl_push(s, mac, &fl);
    }
    fl_flag(s, fl);
}

FL_FN void fl_ncs(psxgte_state *s, uint32_t cmd) { fl_normal_colour(s, cmd, 0, 1, FL_NC); }
FL_FN void fl_nct(psxgte_state *s, uint32_t cmd) { fl_normal_colour(s, cmd, 0, 3, FL_NC); }
FL_FN void fl_nccs(psxgte_state *s, uint32_t cmd) { fl_normal_colour(s, cmd, 0, 1, FL_NCC); }
FL_FN void fl_ncct(psxgte_state *s, uint32_t cmd) { fl_normal_colour(s, cmd, 0, 3, FL_NCC); }
FL_FN void fl_ncds(psxgte_state *s, uint32_t cmd) { fl_normal_colour(s, cmd, 0, 1, FL_NCD); }
FL_FN void fl_ncdt(psxgte_state *s, uint32_t cmd) { fl_normal_colour(s, cmd, 0, 3, FL_NCD); }

FL_FN void fl_cc(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    double scale = fl_scale(cmd), mac[3], ir[3];
    int lm = (int)PSXGTE_CMD_LM(cmd);
    fl_light_colour(s, scale, lm, mac, ir, &fl);
    fl_colmul(s, scale, lm, mac, ir, &fl);
    fl_push(s, mac, &fl);
    fl_flag(s, fl);
}

FL_FN void fl_cdp(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    double scale = fl_scale(cmd), mac[3], ir[3], base[3];
    int lm = (int)PSXGTE_CMD_LM(cmd);
    fl_light_colour(s, scale, lm, mac, ir, &fl);
    for (unsigned r = 0; r < 3; r++)
        base[r] = fl_byte(s->reg[PSXGTE_RGBC], r) * ir[r] * 16.0;
    fl_depthcue(s, base, scale, lm, mac, ir, &fl);
    fl_push(s, mac, &fl);
    fl_flag(s, fl);
}

/* DEPTHCUE of base = (IR1..3 or a colour) * mul, then push; the base is
 * read before anything is written. */
FL_FN void fl_cue(psxgte_state *s, uint32_t cmd, const double base[3], uint32_t *fl)
{
    double mac[3], ir[3];
    fl_depthcue(s, base, fl_scale(cmd), (int)PSXGTE_CMD_LM(cmd), mac, ir, fl);
    fl_push(s, mac, fl);
}

FL_FN void fl_dcpl(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    double base[3];
    for (unsigned r = 0; r < 3; r++)
        base[r] = fl_byte(s->reg[PSXGTE_RGBC], r) * lo16(s->reg[PSXGTE_IR1 + r]) * 16.0;
    fl_cue(s, cmd, base, &fl);
    fl_flag(s, fl);
}

FL_FN void fl_dpcs(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    double base[3];
    for (unsigned r = 0; r < 3; r++)
        base[r] = fl_byte(s->reg[PSXGTE_RGBC], r) * 65536.0;
    fl_cue(s, cmd, base, &fl);
    fl_flag(s, fl);
}

FL_FN void fl_dpct(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    double base[3];
    for (unsigned k = 0; k < 3; k++) {
        for (unsigned r = 0; r < 3; r++)
            base[r] = fl_byte(s->reg[PSXGTE_RGB0], r) * 65536.0;
        fl_cue(s, cmd, base, &fl);
    }
    fl_flag(s, fl);
}

FL_FN void fl_intpl(psxgte_state *s, uint32_t cmd)
{
    uint32_t fl = 0;
    double base[3];
    for (unsigned r = 0; r < 3; r++)
        base[r] = (double)lo16(s->reg[PSXGTE_IR1 + r]) * 4096.0;
    fl_cue(s, cmd, base, &fl);
    fl_flag(s, fl);
}

/* GPF (gpl = 0): mac = IR * IR0 * scale; GPL adds the MAC registers. */
FL_FN void fl_gp(psxgte_state *s, uint32_t cmd, int gpl)
{
    uint32_t fl = 0;
    double mac[3], ir[3], scale = fl_scale(cmd);
    double ir0 = lo16(s->reg[PSXGTE_IR0]);
    for (unsigned r = 0; r < 3; r++) {
        double m = gpl ? (double)s32(s->reg[PSXGTE_MAC1 + r]) / scale : 0.0;
        mac[r] = fl_a44(m + lo16(s->reg[PSXGTE_IR1 + r]) * ir0, (int)r + 1, &fl) * scale;
    }
    fl_store(s, mac, ir, (int)PSXGTE_CMD_LM(cmd), &fl);
    fl_push(s, mac, &fl);
    fl_flag(s, fl);
}

FL_FN void fl_gpf(psxgte_state *s, uint32_t cmd) { fl_gp(s, cmd, 0); }
FL_FN void fl_gpl(psxgte_state *s, uint32_t cmd) { fl_gp(s, cmd, 1); }

/* Entry points (commands_gen.c), only for the commands built
 * (PSXGTE_COMMANDS), and none when the tier is left out
 * (PSXGTE_NO_FLOAT_TIER): the static bodies of the others are unused and
 * dropped by the compiler. */
#if !defined(PSXGTE_NO_FLOAT_TIER)
#if PSXGTE_HAVE_RTPS
PSXGTE_INTERNAL void psxgte_i_float_rtps(psxgte_state *s, uint32_t cmd)
{
    fl_rtps(s, cmd);
}
#endif
#if PSXGTE_HAVE_RTPT
PSXGTE_INTERNAL void psxgte_i_float_rtpt(psxgte_state *s, uint32_t cmd)
{
    fl_rtpt(s, cmd);
}
#endif
#if PSXGTE_HAVE_NCLIP
PSXGTE_INTERNAL void psxgte_i_float_nclip(psxgte_state *s, uint32_t cmd)
{
    fl_nclip(s, cmd);
}
#endif
#if PSXGTE_HAVE_AVSZ3
PSXGTE_INTERNAL void psxgte_i_float_avsz3(psxgte_state *s, uint32_t cmd)
{
    fl_avsz3(s, cmd);
}
#endif
#if PSXGTE_HAVE_AVSZ4
PSXGTE_INTERNAL void psxgte_i_float_avsz4(psxgte_state *s, uint32_t cmd)
{
    fl_avsz4(s, cmd);
}
#endif
#if PSXGTE_HAVE_MVMVA
PSXGTE_INTERNAL void psxgte_i_float_mvmva(psxgte_state *s, uint32_t cmd)
{
    fl_mvmva(s, cmd);
}
#endif
#if PSXGTE_HAVE_SQR
PSXGTE_INTERNAL void psxgte_i_float_sqr(psxgte_state *s, uint32_t cmd)
{
    fl_sqr(s, cmd);
}
#endif
#if PSXGTE_HAVE_OP
PSXGTE_INTERNAL void psxgte_i_float_op(psxgte_state *s, uint32_t cmd)
{
    fl_op(s, cmd);
}
#endif
#if PSXGTE_HAVE_NCS
PSXGTE_INTERNAL void psxgte_i_float_ncs(psxgte_state *s, uint32_t cmd)
{
    fl_ncs(s, cmd);
}
#endif
#if PSXGTE_HAVE_NCT
PSXGTE_INTERNAL void psxgte_i_float_nct(psxgte_state *s, uint32_t cmd)
{
    fl_nct(s, cmd);
}
#endif
#if PSXGTE_HAVE_NCCS
PSXGTE_INTERNAL void psxgte_i_float_nccs(psxgte_state *s, uint32_t cmd)
{
    fl_nccs(s, cmd);
}
#endif
#if PSXGTE_HAVE_NCCT
PSXGTE_INTERNAL void psxgte_i_float_ncct(psxgte_state *s, uint32_t cmd)
{
    fl_ncct(s, cmd);
}
#endif
#if PSXGTE_HAVE_NCDS
PSXGTE_INTERNAL void psxgte_i_float_ncds(psxgte_state *s, uint32_t cmd)
{
    fl_ncds(s, cmd);
}
#endif
#if PSXGTE_HAVE_NCDT
PSXGTE_INTERNAL void psxgte_i_float_ncdt(psxgte_state *s, uint32_t cmd)
{
    fl_ncdt(s, cmd);
}
#endif
#if PSXGTE_HAVE_CC
PSXGTE_INTERNAL void psxgte_i_float_cc(psxgte_state *s, uint32_t cmd)
{
    fl_cc(s, cmd);
}
#endif
#if PSXGTE_HAVE_CDP
PSXGTE_INTERNAL void psxgte_i_float_cdp(psxgte_state *s, uint32_t cmd)
{
    fl_cdp(s, cmd);
}
#endif
#if PSXGTE_HAVE_DCPL
PSXGTE_INTERNAL void psxgte_i_float_dcpl(psxgte_state *s, uint32_t cmd)
{
    fl_dcpl(s, cmd);
}
#endif
#if PSXGTE_HAVE_DPCS
PSXGTE_INTERNAL void psxgte_i_float_dpcs(psxgte_state *s, uint32_t cmd)
{
    fl_dpcs(s, cmd);
}
#endif
#if PSXGTE_HAVE_DPCT
PSXGTE_INTERNAL void psxgte_i_float_dpct(psxgte_state *s, uint32_t cmd)
{
    fl_dpct(s, cmd);
}
#endif
#if PSXGTE_HAVE_INTPL
PSXGTE_INTERNAL void psxgte_i_float_intpl(psxgte_state *s, uint32_t cmd)
{
    fl_intpl(s, cmd);
}
#endif
#if PSXGTE_HAVE_GPF
PSXGTE_INTERNAL void psxgte_i_float_gpf(psxgte_state *s, uint32_t cmd)
{
    fl_gpf(s, cmd);
}
#endif
#if PSXGTE_HAVE_GPL
PSXGTE_INTERNAL void psxgte_i_float_gpl(psxgte_state *s, uint32_t cmd)
{
    fl_gpl(s, cmd);
}
#endif
#endif
