/*
 * Reference GTE for the differential tests: the library's first,
 * straightforward implementation, frozen here with its own state type so
 * that optimisations of src/ are always checked against it. It shares
 * nothing with src/ (only the register and FLAG constants of psxgte.h).
 * Deliberately plain: every partial sum is checked, every register stored.
 * SPDX-License-Identifier: MIT
 */
#include <stdint.h>

#include "psxgte.h"
#include "ref_gte.h"

#define MODE_FLAGS 1u
#define MODE_PRECISE 2u

#if defined(__GNUC__)
#  define REF_INLINE static inline __attribute__((always_inline))
#else
#  define REF_INLINE static inline
#endif

#define MAC44_MAX ((int64_t)0x7FFFFFFFFFF)    /* 2^43 - 1 */
#define MAC44_MIN (-(int64_t)0x80000000000)   /* -2^43 */

/* Floor shift (arithmetic shift right), defined for negative values. */
REF_INLINE int64_t asr64(int64_t x, unsigned n)
{
    return x >= 0 ? x >> n : ~(~x >> n);
}

/* Keep the low 32 bits, sign-extended. */
REF_INLINE int32_t s32(int64_t x)
{
    uint32_t u = (uint32_t)(uint64_t)x;
    return u < 0x80000000u ? (int32_t)u : (int32_t)(u - 0x80000000u) + INT32_MIN;
}

/* Low / high half of a word, sign-extended (matrix pairs, VXY, SXY). */
REF_INLINE int32_t lo16(uint32_t w)
{
    return (int32_t)(w & 0xFFFFu) - (int32_t)((w & 0x8000u) << 1);
}
REF_INLINE int32_t hi16(uint32_t w)
{
    return lo16(w >> 16);
}

/* Wrap to 44 bits, sign taken from bit 43. */
REF_INLINE int64_t wrap44(int64_t x)
{
    uint64_t u = ((uint64_t)x & 0xFFFFFFFFFFFull) ^ 0x80000000000ull;
    return (int64_t)u - (int64_t)0x80000000000;
}

/* A: check one partial sum of MACi (i = 1..3) and wrap it. */
REF_INLINE int64_t a44(int64_t x, int i, uint32_t *fl)
{
    if (x > MAC44_MAX)
        *fl |= 1u << (31 - i);
    else if (x < MAC44_MIN)
        *fl |= 1u << (28 - i);
    return wrap44(x);
}

/* B: IR1..3 limiter on the 32-bit MAC value. */
REF_INLINE int32_t lim_ir(int32_t x, int lm, int i, uint32_t *fl)
{
    int32_t lo = lm ? 0 : -0x8000;
    if (x < lo) {
        *fl |= 1u << (25 - i);
        return lo;
    }
    if (x > 0x7FFF) {
        *fl |= 1u << (25 - i);
        return 0x7FFF;
    }
    return x;
}

/* C: one colour channel, MAC >> 4 clamped to a byte. */
REF_INLINE uint32_t lim_col(int32_t mac, int i, uint32_t *fl)
{
    int32_t c = (int32_t)asr64(mac, 4);
    if (c < 0) {
        *fl |= 1u << (22 - i);
        return 0;
    }
    if (c > 0xFF) {
        *fl |= 1u << (22 - i);
        return 0xFF;
    }
    return (uint32_t)c;
}

/* F: MAC0 overflow check on the full value. */
REF_INLINE int64_t chk_mac0(int64_t x, uint32_t *fl)
{
    if (x > INT32_MAX)
        *fl |= PSXGTE_FLAG_MAC0_POS;
    else if (x < INT32_MIN)
        *fl |= PSXGTE_FLAG_MAC0_NEG;
    return x;
}

/* D: SZ3 / OTZ limiter. */
REF_INLINE uint32_t lim_sz(int64_t x, uint32_t *fl)
{
    if (x < 0) {
        *fl |= PSXGTE_FLAG_SZ3_OTZ_SAT;
        return 0;
    }
    if (x > 0xFFFF) {
        *fl |= PSXGTE_FLAG_SZ3_OTZ_SAT;
        return 0xFFFF;
    }
    return (uint32_t)x;
}

/* G: SX2 / SY2 limiter; bit is FLAG_SX2_SAT or FLAG_SY2_SAT. */
REF_INLINE int32_t lim_sxy(int64_t x, uint32_t bit, uint32_t *fl)
{
    if (x < -0x400) {
        *fl |= bit;
        return -0x400;
    }
    if (x > 0x3FF) {
        *fl |= bit;
        return 0x3FF;
    }
    return (int32_t)x;
}

/* H: IR0 limiter. */
REF_INLINE int32_t lim_ir0(int64_t x, uint32_t *fl)
{
    if (x < 0) {
        *fl |= PSXGTE_FLAG_IR0_SAT;
        return 0;
    }
    if (x > 0x1000) {
        *fl |= PSXGTE_FLAG_IR0_SAT;
        return 0x1000;
    }
    return (int32_t)x;
}

/* FLAG with bit 31 recomputed from its summary bits. */
REF_INLINE uint32_t flag_final(uint32_t fl)
{
    return (fl & PSXGTE_FLAG_ERROR_MASK) ? (fl | PSXGTE_FLAG_ERROR) : fl;
}


/* Seed of the UNR divide for index i (0..0x100), from its defining formula
 * rather than the library's table, so the two are checked against each
 * other. */
static int64_t ref_unr_seed(int64_t i)
{
    int64_t u = (0x40000 / (i + 0x100) + 1) / 2 - 0x101;
    return u < 0 ? 0 : u;
}

REF_INLINE unsigned cmd_sh(uint32_t cmd)
{
    return PSXGTE_CMD_SF(cmd) * 12u;
}

REF_INLINE void store_flag(ref_state *s, uint32_t fl, unsigned mode)
{
    if (mode & MODE_FLAGS)
        s->reg[PSXGTE_FLAG] = flag_final(fl);
}

/* Matrix base registers: RT, LLM, LCM. */
#define MAT_RT 32u
#define MAT_LLM 40u
#define MAT_LCM 48u

REF_INLINE void load_matrix(const ref_state *s, unsigned base, int32_t m[9])
{
    for (unsigned k = 0; k < 8; k++) {
        uint32_t w = s->reg[base + k / 2];
        m[k] = (k & 1) ? hi16(w) : lo16(w);
    }
    m[8] = lo16(s->reg[base + 4]);
}

/* Vector k (0..2) from VXYk / VZk. */
REF_INLINE void load_vector(const ref_state *s, unsigned k, int32_t v[3])
{
    uint32_t xy = s->reg[PSXGTE_VXY0 + 2 * k];
    v[0] = lo16(xy);
    v[1] = hi16(xy);
    v[2] = lo16(s->reg[PSXGTE_VZ0 + 2 * k]);
}

REF_INLINE void load_ir(const ref_state *s, int32_t v[3])
{
    v[0] = lo16(s->reg[PSXGTE_IR1]);
    v[1] = lo16(s->reg[PSXGTE_IR2]);
    v[2] = lo16(s->reg[PSXGTE_IR3]);
}

/* Translation vector from three 32-bit registers, pre-shifted by 12. */
REF_INLINE void load_translation(const ref_state *s, unsigned base, int64_t t[3])
{
    for (unsigned r = 0; r < 3; r++)
        t[r] = (int64_t)s32(s->reg[base + r]) * 4096;
}

REF_INLINE void store_mac_ir(ref_state *s, const int32_t mac[3], int lm, uint32_t *fl)
{
    for (unsigned r = 0; r < 3; r++) {
        s->reg[PSXGTE_MAC1 + r] = (uint32_t)mac[r];
        s->reg[PSXGTE_IR1 + r] = (uint32_t)lim_ir(mac[r], lm, (int)r + 1, fl);
    }
}

/* MATVEC: MACi = (T<<12 + M*V) >> sh with the 44-bit check after each
 * addition; IRi = limB(MACi). t may be NULL for no translation. */
REF_INLINE void matvec(ref_state *s, const int32_t m[9], const int32_t v[3],
                          const int64_t *t, unsigned sh, int lm, uint32_t *fl)
{
    int32_t mac[3];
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
REF_INLINE void push_colour(ref_state *s, uint32_t *fl, unsigned mode)
{
    uint32_t c = lim_col(s32(s->reg[PSXGTE_MAC1]), 1, fl) |
                 lim_col(s32(s->reg[PSXGTE_MAC2]), 2, fl) << 8 |
                 lim_col(s32(s->reg[PSXGTE_MAC3]), 3, fl) << 16 |
                 (s->reg[PSXGTE_RGBC] & 0xFF000000u);
    s->reg[PSXGTE_RGB0] = s->reg[PSXGTE_RGB1];
    s->reg[PSXGTE_RGB1] = s->reg[PSXGTE_RGB2];
    s->reg[PSXGTE_RGB2] = c;
        if (mode & MODE_PRECISE) {
        for (unsigned r = 0; r < 3; r++) {
            s->precise[0][r] = s->precise[1][r];
            s->precise[1][r] = s->precise[2][r];
            s->precise[2][r] = s32(s->reg[PSXGTE_MAC1 + r]);
        }
    }
}

/* Colour byte r (0..2) of a colour word. */
REF_INLINE int32_t colour_byte(uint32_t w, unsigned r)
{
    return (int32_t)((w >> (8 * r)) & 0xFFu);
}

/* base = (C * IR) << 4 from RGBC and the current IR1..3. */
REF_INLINE void colour_times_ir(const ref_state *s, int64_t base[3])
{
    uint32_t rgbc = s->reg[PSXGTE_RGBC];
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)colour_byte(rgbc, r) * lo16(s->reg[PSXGTE_IR1 + r]) * 16;
}

/* COLMUL: MACi = (C * IRi) << 4 >> sh, IRi = limB(MACi). */
REF_INLINE void colmul(ref_state *s, unsigned sh, int lm, uint32_t *fl)
{
    int64_t base[3];
    int32_t mac[3];
    colour_times_ir(s, base);
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64(a44(base[r], (int)r + 1, fl), sh));
    store_mac_ir(s, mac, lm, fl);
}

/* DEPTHCUE: MAC = base + (FC - base) * IR0, the interpolation towards the
 * far colour. Step 1 limits with lm = 0 whatever the command says. */
REF_INLINE void depthcue(ref_state *s, const int64_t base[3], unsigned sh, int lm,
                            uint32_t *fl)
{
    int32_t ir[3], mac[3];
    int64_t ir0 = lo16(s->reg[PSXGTE_IR0]);
    for (unsigned r = 0; r < 3; r++) {
        int i = (int)r + 1;
        int64_t t = a44((int64_t)s32(s->reg[PSXGTE_RFC + r]) * 4096 - base[r], i, fl);
        ir[r] = lim_ir(s32(asr64(t, sh)), 0, i, fl);
    }
    for (unsigned r = 0; r < 3; r++)
        mac[r] = s32(asr64(a44(ir[r] * ir0 + base[r], (int)r + 1, fl), sh));
    store_mac_ir(s, mac, lm, fl);
}

/* LIGHT: IR = limB(LLM * V), then MAC/IR = BK + LCM * IR. */
REF_INLINE void light(ref_state *s, unsigned k, unsigned sh, int lm, uint32_t *fl)
{
    int32_t m[9], v[3];
    int64_t bk[3];
    load_matrix(s, MAT_LLM, m);
    load_vector(s, k, v);
    matvec(s, m, v, NULL, sh, lm, fl);
    load_matrix(s, MAT_LCM, m);
    load_ir(s, v);
    load_translation(s, PSXGTE_RBK, bk);
    matvec(s, m, v, bk, sh, lm, fl);
}



/* E: the UNR reciprocal divide H / SZ3 (17-bit result, 16 fraction bits). */
REF_INLINE uint32_t unr_divide(uint32_t h, uint32_t z, uint32_t *fl)
{
    if (h >= 2 * z) {
        *fl |= PSXGTE_FLAG_DIV_OVF;
        return 0x1FFFF;
    }
    unsigned shift = 0;
    while (!(z & (0x8000u >> shift)))
        shift++;
    uint64_t n = (uint64_t)h << shift;
    int64_t d = (int64_t)(z << shift);
    int64_t u = ref_unr_seed((d - 0x7FC0) >> 7) + 0x101;
    d = asr64(0x2000080 - d * u, 8);
    d = asr64(0x0000080 + d * u, 8);
    uint64_t q = (n * (uint64_t)d + 0x8000u) >> 16;
    return q > 0x1FFFF ? 0x1FFFFu : (uint32_t)q;
}

/* One vertex of RTPS/RTPT: transform, push SZ and SXY, depth cue on the last. */
REF_INLINE void rtp_vertex(ref_state *s, const int32_t rt[9], const int64_t tr[3],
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

REF_INLINE void rtps_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    uint32_t fl = 0;
    int32_t rt[9];
    int64_t tr[3];
    load_matrix(s, MAT_RT, rt);
    load_translation(s, PSXGTE_TRX, tr);
    rtp_vertex(s, rt, tr, 0, cmd_sh(cmd), (int)PSXGTE_CMD_LM(cmd), 1, &fl);
    store_flag(s, fl, mode);
}

REF_INLINE void rtpt_body(ref_state *s, uint32_t cmd, unsigned mode)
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

REF_INLINE void nclip_body(ref_state *s, uint32_t cmd, unsigned mode)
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
REF_INLINE void avsz(ref_state *s, int64_t zsf, int64_t sum, unsigned mode)
{
    uint32_t fl = 0;
    int64_t m = chk_mac0(zsf * sum, &fl);
    s->reg[PSXGTE_MAC0] = (uint32_t)s32(m);
    s->reg[PSXGTE_OTZ] = lim_sz(asr64(m, 12), &fl);
    store_flag(s, fl, mode);
}

REF_INLINE void avsz3_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    int64_t sum = (int64_t)s->reg[PSXGTE_SZ1] + s->reg[PSXGTE_SZ2] + s->reg[PSXGTE_SZ3];
    avsz(s, lo16(s->reg[PSXGTE_ZSF3]), sum, mode);
}

REF_INLINE void avsz4_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    int64_t sum = (int64_t)s->reg[PSXGTE_SZ0] + s->reg[PSXGTE_SZ1] + s->reg[PSXGTE_SZ2] +
                  s->reg[PSXGTE_SZ3];
    avsz(s, lo16(s->reg[PSXGTE_ZSF4]), sum, mode);
}

REF_INLINE void mvmva_body(ref_state *s, uint32_t cmd, unsigned mode)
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

REF_INLINE void sqr_body(ref_state *s, uint32_t cmd, unsigned mode)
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

REF_INLINE void op_body(ref_state *s, uint32_t cmd, unsigned mode)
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


/* Every reference command runs with flags and the precise FIFO. */
#define REF_DEFINE_CMD(name)                                                  \
    static void ref_##name(ref_state *s, uint32_t cmd)                        \
    {                                                                         \
        name##_body(s, cmd, MODE_FLAGS | MODE_PRECISE);                       \
    }

REF_DEFINE_CMD(rtps)
REF_DEFINE_CMD(rtpt)
REF_DEFINE_CMD(nclip)
REF_DEFINE_CMD(avsz3)
REF_DEFINE_CMD(avsz4)
REF_DEFINE_CMD(mvmva)
REF_DEFINE_CMD(sqr)
REF_DEFINE_CMD(op)


#define CMD_ARGS unsigned sh = cmd_sh(cmd); int lm = (int)PSXGTE_CMD_LM(cmd); uint32_t fl = 0

/* Normal colour: BK + LCM * (LLM * V). */
REF_INLINE void nc_pass(ref_state *s, unsigned k, unsigned sh, int lm, uint32_t *fl, unsigned mode)
{
    light(s, k, sh, lm, fl);
    push_colour(s, fl, mode);
}

/* Normal colour times the material colour RGBC. */
REF_INLINE void ncc_pass(ref_state *s, unsigned k, unsigned sh, int lm, uint32_t *fl, unsigned mode)
{
    light(s, k, sh, lm, fl);
    colmul(s, sh, lm, fl);
    push_colour(s, fl, mode);
}

/* Normal colour times RGBC, depth-cued towards FC by IR0. */
REF_INLINE void ncd_pass(ref_state *s, unsigned k, unsigned sh, int lm, uint32_t *fl, unsigned mode)
{
    int64_t base[3];
    light(s, k, sh, lm, fl);
    colour_times_ir(s, base);
    depthcue(s, base, sh, lm, fl);
    push_colour(s, fl, mode);
}

REF_INLINE void ncs_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    nc_pass(s, 0, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

REF_INLINE void nct_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    for (unsigned k = 0; k < 3; k++)
        nc_pass(s, k, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

REF_INLINE void nccs_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    ncc_pass(s, 0, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

REF_INLINE void ncct_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    for (unsigned k = 0; k < 3; k++)
        ncc_pass(s, k, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

REF_INLINE void ncds_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    ncd_pass(s, 0, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

REF_INLINE void ncdt_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    for (unsigned k = 0; k < 3; k++)
        ncd_pass(s, k, sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

/* BK + LCM * IR: the light colour stage alone (CC, CDP). */
REF_INLINE void light_colour(ref_state *s, unsigned sh, int lm, uint32_t *fl)
{
    int32_t m[9], v[3];
    int64_t bk[3];
    load_matrix(s, MAT_LCM, m);
    load_ir(s, v);
    load_translation(s, PSXGTE_RBK, bk);
    matvec(s, m, v, bk, sh, lm, fl);
}

REF_INLINE void cc_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    light_colour(s, sh, lm, &fl);
    colmul(s, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

REF_INLINE void cdp_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    int64_t base[3];
    light_colour(s, sh, lm, &fl);
    colour_times_ir(s, base);
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

REF_INLINE void dcpl_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    int64_t base[3];
    colour_times_ir(s, base);
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

/* Depth cue of a colour word's own bytes (IR fixed at 1.0). */
REF_INLINE void dpc_pass(ref_state *s, uint32_t colour, unsigned sh, int lm,
                            uint32_t *fl, unsigned mode)
{
    int64_t base[3];
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)colour_byte(colour, r) * 65536;
    depthcue(s, base, sh, lm, fl);
    push_colour(s, fl, mode);
}

REF_INLINE void dpcs_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    dpc_pass(s, s->reg[PSXGTE_RGBC], sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

/* Each pass reads RGB0, which the previous pass's push has just moved on. */
REF_INLINE void dpct_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    for (unsigned k = 0; k < 3; k++)
        dpc_pass(s, s->reg[PSXGTE_RGB0], sh, lm, &fl, mode);
    store_flag(s, fl, mode);
}

REF_INLINE void intpl_body(ref_state *s, uint32_t cmd, unsigned mode)
{
    CMD_ARGS;
    int64_t base[3];
    for (unsigned r = 0; r < 3; r++)
        base[r] = (int64_t)lo16(s->reg[PSXGTE_IR1 + r]) * 4096;
    depthcue(s, base, sh, lm, &fl);
    push_colour(s, &fl, mode);
    store_flag(s, fl, mode);
}

REF_INLINE void gpf_body(ref_state *s, uint32_t cmd, unsigned mode)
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

REF_INLINE void gpl_body(ref_state *s, uint32_t cmd, unsigned mode)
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

REF_DEFINE_CMD(ncs)
REF_DEFINE_CMD(nct)
REF_DEFINE_CMD(nccs)
REF_DEFINE_CMD(ncct)
REF_DEFINE_CMD(ncds)
REF_DEFINE_CMD(ncdt)
REF_DEFINE_CMD(cc)
REF_DEFINE_CMD(cdp)
REF_DEFINE_CMD(dcpl)
REF_DEFINE_CMD(dpcs)
REF_DEFINE_CMD(dpct)
REF_DEFINE_CMD(intpl)
REF_DEFINE_CMD(gpf)
REF_DEFINE_CMD(gpl)

static void ref_unknown(ref_state *s, uint32_t cmd)
{
    (void)cmd;
    s->reg[PSXGTE_FLAG] = 0;
}

typedef void (*ref_handler)(ref_state *s, uint32_t cmd);

void ref_execute(ref_state *s, uint32_t command)
{
    ref_handler h;
    switch (command & 0x3Fu) {
    case 0x00: case 0x01: h = ref_rtps; break;
    case 0x06: h = ref_nclip; break;
    case 0x0C: h = ref_op; break;
    case 0x10: h = ref_dpcs; break;
    case 0x11: h = ref_intpl; break;
    case 0x12: h = ref_mvmva; break;
    case 0x13: h = ref_ncds; break;
    case 0x14: h = ref_cdp; break;
    case 0x16: h = ref_ncdt; break;
    case 0x1A: case 0x29: h = ref_dcpl; break;
    case 0x1B: h = ref_nccs; break;
    case 0x1C: h = ref_cc; break;
    case 0x1E: h = ref_ncs; break;
    case 0x20: h = ref_nct; break;
    case 0x28: h = ref_sqr; break;
    case 0x2A: h = ref_dpct; break;
    case 0x2D: h = ref_avsz3; break;
    case 0x2E: h = ref_avsz4; break;
    case 0x30: h = ref_rtpt; break;
    case 0x3D: h = ref_gpf; break;
    case 0x3E: h = ref_gpl; break;
    case 0x3F: h = ref_ncct; break;
    default: h = ref_unknown; break;
    }
    h(s, command & 0x1FFFFFFu);
}
