/*
 * Triangle block kernel: the three-vertex perspective projection in lanes
 * (one triangle per lane, its three vertices as three passes), then the
 * colour command of batch_kernel.h on the triangle's normals with the IR0
 * the projection left. Included after
 * batch_kernel.h by batch_sse41.c, batch_avx2.c, batch_avx512.c and
 * arm/batch_neon.c, which also define VCMPGT, VSRLI, VMULLO, VSHLV
 * (per-lane left shift), VMINU and the float operations VCVTPS, VCVTTPS,
 * VCASTSI, VDIVPS and VSETPS.
 *
 * Everything stays in 32-bit lanes. batch.c only uses them when TR fits
 * (tr_fits: no 44-bit overflow) and every row of RT has |R1|+|R2|+|R3| <=
 * 0xFFFF, so the three products P of a row fit in 32 bits and
 *   acc >> 12 = TR + (P >> 12),  acc mod 2^32 = (TR << 12) + P.
 * Products wider than 32 bits (divide, MAC0) are taken in 16-bit pieces.
 * SPDX-License-Identifier: MIT
 */

/* Broadcast projection constants. */
typedef struct KNAME(rc) {
    VT rt12[3], rt3[3], tr[3], trs[3];
    VT h, ofxh, ofxl, ofyh, ofyl, dqa, dqbh, dqbl;
} KNAME(rc);

/* The broadcast constants of k. */
KFN void KNAME(rconsts)(const psxgte_i_rconst *k, KNAME(rc) *c)
{
    for (int r = 0; r < 3; r++) {
        c->rt12[r] = VSET1((int)k->rt12[r]);
        c->rt3[r] = VSET1((int)k->rt3[r]);
        c->tr[r] = VSET1((int)k->tr[r]);
        c->trs[r] = VSET1((int)k->trs[r]);
    }
    c->h = VSET1(k->h);
    c->ofxh = VSET1(k->ofxh);
    c->ofxl = VSET1(k->ofxl);
    c->ofyh = VSET1(k->ofyh);
    c->ofyl = VSET1(k->ofyl);
    c->dqa = VSET1(k->dqa);
    c->dqbh = VSET1(k->dqbh);
    c->dqbl = VSET1(k->dqbl);
}

/* Bit 16 of q as a mask, and with x: the q >= 0x10000 part of q * x / 2^16. */
KFN VT KNAME(hi_part)(VT q, VT x)
{
    return VAND(VSRAI(VSLLI(q, 15), 31), x);
}

/* (q * x + (ah << 16 | al)) as hi << 16 | lo for q <= 0x1FFFF, |x| <= 0x8000:
 * returns hi (exact, |hi| < 2^17); *lo gets the low 16 bits. */
KFN VT KNAME(mac0_hi)(VT q, VT x, VT ah, VT al, VT *lo)
{
    VT p = VMULLO(VAND(q, VSET1(0xFFFF)), x); /* |p| < 2^31 */
    VT low = VADD(al, VAND(p, VSET1(0xFFFF)));
    *lo = VAND(low, VSET1(0xFFFF));
    return VADD(VADD(ah, VSRAI(p, 16)), VADD(KNAME(hi_part)(q, x), VSRLI(low, 16)));
}

/* The UNR divide of geometry.c (unr_divide) for lanes with h < 2 * sz (ok);
 * 0x1FFFF for the others. */
KFN VT KNAME(unr)(VT h, VT sz, VT ok)
{
    VT z1 = VMAX(sz, VSET1(1));
    /* leading zeros in 16 bits from the float exponent (exact: z1 < 2^16) */
    VT e = VSRLI(VCASTSI(VCVTPS(z1)), 23);
    VT sh = VSUB(VSET1(127 + 15), e);
    VT d = VSHLV(z1, sh), n = VSHLV(h, sh);
    /* the seed table as its formula: float division is exact enough here,
     * every quotient is at least 1/512 away from the next integer */
    VT i = VADD(VSRLI(VSUB(d, VSET1(0x7FC0)), 7), VSET1(0x100));
    VT t = VCVTTPS(VDIVPS(VSETPS(262144.0f), VCVTPS(i)));
    VT u = VMAX(VSRLI(VADD(t, VSET1(1)), 1), VSET1(0x101));
    d = VSRAI(VSUB(VSET1(0x2000080), VMULLO(d, u)), 8);
    d = VSRAI(VADD(VSET1(0x80), VMULLO(d, u)), 8);
    /* (n * d + 0x8000) >> 16 with n < 2^17, d <= 2^17, in two 8-bit steps */
    VT nh = VSRLI(n, 8), nl = VAND(n, VSET1(0xFF));
    VT q = VADD(VMULLO(nh, d), VSRLI(VADD(VMULLO(nl, d), VSET1(0x8000)), 8));
    q = VMINU(VSRLI(q, 8), VSET1(0x1FFFF));
    return VOR(q, VANDN(ok, VSET1(0x1FFFF)));
}

/* FLAG bits where x is outside [lo, hi]; the clamped value. */
KFN VT KNAME(clampf)(VT x, int lo, int hi, int bits, VT *fl, int flags)
{
    VT c = VMIN(VMAX(x, VSET1(lo)), VSET1(hi));
    if (flags)
        *fl = VOR(*fl, VANDN(VCMPEQ(c, x), VSET1(bits)));
    return c;
}

/* The projection of VW triangles: g[0..6][lane] = SXY0..2, SZ1..3, FLAG; ir0[lane]. */
KFN void KNAME(project_block)(const psxgte_i_rconst *k, const KNAME(rc) *c,
                             const uint32_t *in, VT g[7], VT *ir0, int flags)
{
    const uint32_t E = PSXGTE_FLAG_ERROR;
    VT lo = VSET1(k->lo);
    VSH w = VSHCOUNT(k->lo ? 16 : 15);
    VT tv[6], fl = VZERO;
    KNAME(load3)(in, 12, tv);
    VT q = VZERO;
    KUNROLL3
    for (int p = 0; p < 3; p++) {
        VT xy = tv[2 * p], z = tv[2 * p + 1], mac[3], zz[3];
        for (int i = 0; i < 3; i++) {
            VT prod = KNAME(row)(c->rt12[i], c->rt3[i], xy, z);
            zz[i] = VADD(c->tr[i], VSRAI(prod, 12));
            mac[i] = k->sh ? zz[i] : VADD(c->trs[i], prod);
        }
        VT d1 = VZERO, d2 = VZERO;
        VT ir1 = KNAME(lim)(mac[0], lo, w, &d1, flags);
        VT ir2 = KNAME(lim)(mac[1], lo, w, &d2, flags);
        if (flags) {
            fl = VOR(fl, VOR(KNAME(bit)(d1, VSET1((int)(PSXGTE_FLAG_IR1_SAT | E))),
                             KNAME(bit)(d2, VSET1((int)(PSXGTE_FLAG_IR2_SAT | E)))));
            /* IR3: the flag from acc >> 12 against the lm = 0 range */
            (void)KNAME(clampf)(zz[2], -0x8000, 0x7FFF, (int)PSXGTE_FLAG_IR3_SAT, &fl, flags);
        }
        VT sz = KNAME(clampf)(zz[2], 0, 0xFFFF, (int)(PSXGTE_FLAG_SZ3_OTZ_SAT | E), &fl, flags);
        VT ok = VCMPGT(VADD(sz, sz), c->h);
        if (flags)
            fl = VOR(fl, VANDN(ok, VSET1((int)(PSXGTE_FLAG_DIV_OVF | E))));
        q = KNAME(unr)(c->h, sz, ok);
        /* SX = MAC0 >> 16: the high part is all that is needed */
        VT lx, ly;
        VT x = KNAME(mac0_hi)(q, ir1, c->ofxh, c->ofxl, &lx);
        VT y = KNAME(mac0_hi)(q, ir2, c->ofyh, c->ofyl, &ly);
        if (flags) {
            /* MAC0 = hi << 16 | lo leaves 32 bits exactly when hi does 16 */
            VT pos = VOR(VCMPGT(x, VSET1(0x7FFF)), VCMPGT(y, VSET1(0x7FFF)));
            VT neg = VOR(VCMPGT(VSET1(-0x8000), x), VCMPGT(VSET1(-0x8000), y));
            fl = VOR(fl, VOR(VAND(pos, VSET1((int)(PSXGTE_FLAG_MAC0_POS | E))),
                             VAND(neg, VSET1((int)(PSXGTE_FLAG_MAC0_NEG | E)))));
        }
        VT sx = KNAME(clampf)(x, -0x400, 0x3FF, (int)(PSXGTE_FLAG_SX2_SAT | E), &fl, flags);
        VT sy = KNAME(clampf)(y, -0x400, 0x3FF, (int)(PSXGTE_FLAG_SY2_SAT | E), &fl, flags);
        g[p] = VBLEND16(sx, VSLLI(sy, 16));
        g[3 + p] = sz;
    }
    /* depth cue of the last vertex: MAC0 = q * DQA + DQB, IR0 = MAC0 >> 12 */
    VT ld;
    VT dh = KNAME(mac0_hi)(q, c->dqa, c->dqbh, c->dqbl, &ld);
    if (flags) {
        fl = VOR(fl, VOR(VAND(VCMPGT(dh, VSET1(0x7FFF)), VSET1((int)(PSXGTE_FLAG_MAC0_POS | E))),
                         VAND(VCMPGT(VSET1(-0x8000), dh),
                              VSET1((int)(PSXGTE_FLAG_MAC0_NEG | E)))));
    }
    VT dq = VADD(VSLLI(dh, 4), VSRLI(ld, 12));
    *ir0 = KNAME(clampf)(dq, 0, 0x1000, (int)PSXGTE_FLAG_IR0_SAT, &fl, flags);
    g[6] = flags ? fl : VSET1((int)k->flagval);
}

/* Lane j of g[0..6] to words 7j..7j+6 of p. */
KFN void KNAME(store7)(uint32_t *p, const VT g[7])
{
    uint32_t t[7][VW];
    for (int i = 0; i < 7; i++)
        VSTORE(t[i], g[i]);
    for (int j = 0; j < VW; j++)
        for (int i = 0; i < 7; i++)
            p[7 * j + i] = t[i][j];
}

/* blocks * BATCH_LANES triangles: in 12 words each, geometry 7 (or NULL),
 * rgb 3, flag 1 (or NULL). Geometry is stored after the colour block has
 * read its normals. */
#define KTRI(name, colour, flags)                                             \
    KTARGET static void KNAME(name)(const psxgte_i_bconst *kp, const psxgte_i_rconst *rp, \
                                    const uint32_t *in, uint32_t *geometry, uint32_t *rgb, \
                                    uint32_t *flag, size_t blocks)            \
    {                                                                         \
        const psxgte_i_bconst kl = *kp, *k = &kl;                             \
        const psxgte_i_rconst rl = *rp;                                       \
        KNAME(kc) c;                                                          \
        KNAME(rc) rc;                                                         \
        KNAME(consts)(k, &c);                                                 \
        KNAME(rconsts)(&rl, &rc);                                             \
        for (size_t at = 0; at < blocks * BATCH_LANES; at += VW) {            \
            VT g[7], ir0;                                                     \
            uint32_t ir0w[VW];                                                \
            KNAME(project_block)(&rl, &rc, in + at * 12, g, &ir0, flags);     \
            VSTORE(ir0w, ir0);                                                \
            KNAME(block)(k, &c, in + at * 12 + 6, 12, ir0w, rgb + at * 3,     \
                         flag ? flag + at : NULL, colour, 1, 3, flags);       \
            if (geometry)                                                     \
                KNAME(store7)(geometry + at * 7, g);                          \
        }                                                                     \
    }
/* A triangle kernel for each lighting shape of three normals that is built,
 * when the projection is (batch.c asks for no other). */
#if PSXGTE_I_SHAPE_TRI && PSXGTE_I_SHAPE_NC3
KTRI(tri_nc_f, BATCH_NC, 1)
KTRI(tri_nc_n, BATCH_NC, 0)
#endif
#if PSXGTE_I_SHAPE_TRI && PSXGTE_I_SHAPE_NCC3
KTRI(tri_ncc_f, BATCH_NCC, 1)
KTRI(tri_ncc_n, BATCH_NCC, 0)
#endif
#if PSXGTE_I_SHAPE_TRI && PSXGTE_I_SHAPE_NCD3
KTRI(tri_ncd_f, BATCH_NCD, 1)
KTRI(tri_ncd_n, BATCH_NCD, 0)
#endif

/* Indexed by flags, then BATCH_NC / BATCH_NCC / BATCH_NCD; NULL for the
 * kernels left out (all of them without the projection). */
#if PSXGTE_I_SHAPE_TRI && (PSXGTE_I_SHAPE_NC3 || PSXGTE_I_SHAPE_NCC3 || PSXGTE_I_SHAPE_NCD3)
PSXGTE_INTERNAL const psxgte_i_tri_fn KNAME(psxgte_i_tri_blocks)[2][3] = {
#if PSXGTE_I_SHAPE_NC3
    [0][BATCH_NC] = KNAME(tri_nc_n), [1][BATCH_NC] = KNAME(tri_nc_f),
#endif
#if PSXGTE_I_SHAPE_NCC3
    [0][BATCH_NCC] = KNAME(tri_ncc_n), [1][BATCH_NCC] = KNAME(tri_ncc_f),
#endif
#if PSXGTE_I_SHAPE_NCD3
    [0][BATCH_NCD] = KNAME(tri_ncd_n), [1][BATCH_NCD] = KNAME(tri_ncd_f),
#endif
};
#else
PSXGTE_INTERNAL const psxgte_i_tri_fn KNAME(psxgte_i_tri_blocks)[2][3];
#endif
