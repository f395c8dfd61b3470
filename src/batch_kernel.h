/*
 * Lighting block kernel, written once over a vector width: included by
 * batch_sse41.c (4 lanes) and batch_avx2.c (8 lanes) after they define VT,
 * VW, the V* operations, KFN / KTARGET (target attributes) and KNAME.
 * Lanes are elements; each channel has its own vector. The arithmetic is
 * the exact 32-bit lane form of simd_sse2.h (see there), with the limiters
 * as max/min and FLAG bits ORed per lane.
 * SPDX-License-Identifier: MIT
 */

/* Clamp to [lo, 0x7FFF]; FLAG bit where it changed the value. */
KFN VT KNAME(lim)(VT x, VT lo, VT *fl, int flags, uint32_t bit)
{
    VT v = VMIN(VMAX(x, lo), VSET1(0x7FFF));
    if (flags)
        *fl = VOR(*fl, VANDN(VCMPEQ(v, x), VSET1((int)bit)));
    return v;
}

/* One matrix row: (m1, m2) . (x, y) + (m3, 0) . (z, -); ov records a sum
 * that left 32 bits. */
KFN VT KNAME(row)(uint32_t m12, uint32_t m3, VT xy, VT z, VT *ov)
{
    VT q = VMADD(xy, VSET1((int)m12));
    VT p = VMADD(z, VSET1((int)m3));
    VT s = VADD(q, p);
    *ov = VOR(*ov, VOR(VAND(VXOR(q, s), VXOR(p, s)), VCMPEQ(q, VSET1(INT32_MIN))));
    return s;
}

/* One pass over VW lanes starting at lane `at`; returns 0 or 1 (ov). */
KFN int KNAME(pass)(const psxgte_i_bconst *k, psxgte_i_block *b, int pass, int at)
{
    const int flags = k->flags, sh = k->sh;
    VT ov = VZERO, fl = VZERO;
    VT lo = VSET1(k->lo);
    VT ir[3], mac[3];
    if (k->light1) {
        VT xy = VLOAD(&b->xy[pass][at]), z = VLOAD(&b->z[pass][at]);
        for (int r = 0; r < 3; r++)
            ir[r] = KNAME(lim)(VSRAI(KNAME(row)(k->llm12[r], k->llm3[r], xy, z, &ov), sh), lo, &fl,
                               flags, 1u << (24 - r));
    } else {
        for (int r = 0; r < 3; r++)
            ir[r] = VLOAD(&b->z[r][at]);
    }
    /* BK + LCM * IR */
    VT p12 = VOR(VAND(ir[0], VSET1(0xFFFF)), VSLLI(ir[1], 16));
    for (int r = 0; r < 3; r++) {
        VT s = KNAME(row)(k->lcm12[r], k->lcm3[r], p12, ir[2], &ov);
        mac[r] = VADD(VSET1((int)k->bks[r]), VSRAI(s, sh));
    }
    for (int r = 0; r < 3; r++)
        ir[r] = KNAME(lim)(mac[r], lo, &fl, flags, 1u << (24 - r));
    if (k->colour != BATCH_NC) {
        VT ir0 = VLOAD(&b->ir0[at]);
        for (int r = 0; r < 3; r++) {
            /* (C * IR) << 4: C16 has a zero upper half, so pmaddwd is one product */
            VT base = VMADD(ir[r], VSET1((int)k->c16[r]));
            if (k->colour == BATCH_NCC) {
                mac[r] = VSRAI(base, sh);
            } else {
                VT t = VADD(VSET1((int)k->fcs[r]), VSRAI(VSUB(VZERO, base), sh));
                t = KNAME(lim)(t, VSET1(-0x8000), &fl, flags, 1u << (24 - r));
                mac[r] = VSRAI(VADD(VMADD(t, ir0), base), sh);
            }
            ir[r] = KNAME(lim)(mac[r], lo, &fl, flags, 1u << (24 - r));
        }
    }
    /* colour push */
    VT word = VSET1((int)k->code);
    for (int r = 0; r < 3; r++) {
        VT c = VSRAI(mac[r], 4);
        VT v = VMIN(VMAX(c, VZERO), VSET1(0xFF));
        if (flags)
            fl = VOR(fl, VANDN(VCMPEQ(v, c), VSET1((int)(1u << (21 - r)))));
        word = VOR(word, VSLLI(v, 8 * r));
    }
    VSTORE(&b->rgb[pass][at], word);
    if (flags) {
        VT prev = pass ? VLOAD(&b->flag[at]) : VZERO;
        VSTORE(&b->flag[at], VOR(prev, fl));
    }
    return sh && VANY(ov);
}

KTARGET int KNAME(psxgte_i_batch_block)(const psxgte_i_bconst *k, psxgte_i_block *b)
{
    int bad = 0;
    for (int at = 0; at < BATCH_LANES; at += VW)
        for (int pass = 0; pass < k->passes; pass++)
            bad |= KNAME(pass)(k, b, pass, at);
    if (k->flags) {
        /* bit 31: any of bits 30..23, 18..13 */
        for (int at = 0; at < BATCH_LANES; at += VW) {
            VT f = VLOAD(&b->flag[at]);
            VT err = VANDN(VCMPEQ(VAND(f, VSET1((int)PSXGTE_FLAG_ERROR_MASK)), VZERO),
                           VSET1((int)PSXGTE_FLAG_ERROR));
            VSTORE(&b->flag[at], VOR(f, err));
        }
    }
    return bad;
}
