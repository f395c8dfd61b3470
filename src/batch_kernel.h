/*
 * Lighting block kernel, written once over a vector width: included by
 * batch_sse41.c (4 lanes) and batch_avx2.c (8 lanes) after they define VT,
 * VW, the V* operations, KFN / KTARGET (target attributes) and KNAME.
 * Lanes are elements; each channel has its own vector. The arithmetic is
 * the exact 32-bit lane form of simd_sse2.h (see there), with the limiters
 * as max/min and FLAG bits ORed per lane. batch.c only uses lanes when no
 * sum of three products can leave 32 bits (sf = 0, or every matrix entry
 * within +-0x5555), so no lane ever needs its full path.
 * SPDX-License-Identifier: MIT
 */

/* Clamp to [lo, 0x7FFF]; dirt non-zero where it saturated: (x - lo) >> w
 * is zero exactly inside the range (w = 15 for lo = 0, 16 for -0x8000). */
KFN VT KNAME(lim)(VT x, VT lo, __m128i w, VT *dirt, int flags)
{
    if (flags)
        *dirt = VOR(*dirt, VSRA(VSUB(x, lo), w));
    return VMIN(VMAX(x, lo), VSET1(0x7FFF));
}

/* FLAG bit `pos` where dirt is non-zero: min(dirt, 1) as unsigned. */
KFN VT KNAME(bit)(VT dirt, int pos)
{
    return VSLLI(VMINU(dirt, VSET1(1)), pos);
}

/* One matrix row: (m1, m2) . (x, y) + (m3, 0) . (z, -). */
KFN VT KNAME(row)(uint32_t m12, uint32_t m3, VT xy, VT z)
{
    return VADD(VMADD(xy, VSET1((int)m12)), VMADD(z, VSET1((int)m3)));
}

/* VW words p[0], p[stride], ... */
KFN VT KNAME(gather)(const uint32_t *p, size_t stride)
{
    return VGATHER(p, stride);
}

/* One block of VW elements of one shape. */
KFN void KNAME(block)(const psxgte_i_bconst *k, const uint32_t *in, size_t stride,
                     const uint32_t *ir0p, uint32_t *rgb, uint32_t *flag, int colour, int light1,
                     int passes, int flags)
{
    const int sh = k->sh;
    VT fl = VZERO;
    VT lo = VSET1(k->lo), lo0 = VSET1(-0x8000);
    __m128i w = _mm_cvtsi32_si128(k->lo ? 16 : 15), w16 = _mm_cvtsi32_si128(16);
    VT ir0 = ir0p ? VAND(VLOAD(ir0p), VSET1(0xFFFF)) : VSET1((int)k->ir0);
    VT words[3];
    for (int pass = 0; pass < passes; pass++) {
        VT ir[3], dirt[3] = {VZERO, VZERO, VZERO};
        if (light1) {
            VT xy, z;
            if (passes == 1 && stride == 2) {
                VDEINT2(in, xy, z);
            } else {
                xy = KNAME(gather)(in + 2 * pass, stride);
                z = KNAME(gather)(in + 2 * pass + 1, stride);
            }
            z = VSRAI(VSLLI(z, 16), 16);
            for (int r = 0; r < 3; r++)
                ir[r] = KNAME(lim)(VSRAI(KNAME(row)(k->llm12[r], k->llm3[r], xy, z), sh), lo, w,
                                   &dirt[r], flags);
        } else {
            if (stride == 3) {
                VDEINT3(in, ir[0], ir[1], ir[2]);
            } else {
                for (int r = 0; r < 3; r++)
                    ir[r] = KNAME(gather)(in + r, stride);
            }
            for (int r = 0; r < 3; r++)
                ir[r] = VSRAI(VSLLI(ir[r], 16), 16);
        }
        /* from here on each channel is on its own */
        VT p12 = VOR(VAND(ir[0], VSET1(0xFFFF)), VSLLI(ir[1], 16)), ir3 = ir[2];
        VT word = VSET1((int)k->code);
        for (int r = 0; r < 3; r++) {
            /* BK + LCM * IR */
            VT s = KNAME(row)(k->lcm12[r], k->lcm3[r], p12, ir3);
            VT mac = VADD(VSET1((int)k->bks[r]), VSRAI(s, sh));
            VT i = KNAME(lim)(mac, lo, w, &dirt[r], flags);
            if (colour != BATCH_NC) {
                /* (C * IR) << 4: C16 has a zero upper half: one product */
                VT base = VMADD(i, VSET1((int)k->c16[r]));
                if (colour == BATCH_NCC) {
                    mac = VSRAI(base, sh);
                } else {
                    VT t = VADD(VSET1((int)k->fcs[r]), VSRAI(VSUB(VZERO, base), sh));
                    t = KNAME(lim)(t, lo0, w16, &dirt[r], flags);
                    mac = VSRAI(VADD(VMADD(t, ir0), base), sh);
                }
                if (flags)
                    (void)KNAME(lim)(mac, lo, w, &dirt[r], flags);
            }
            /* colour push: outside 0..255 exactly when c >> 8 is not zero */
            VT c = VSRAI(mac, 4);
            word = VOR(word, VSLLI(VMIN(VMAX(c, VZERO), VSET1(0xFF)), 8 * r));
            if (flags)
                fl = VOR(fl, VOR(KNAME(bit)(dirt[r], 24 - r), KNAME(bit)(VSRAI(c, 8), 21 - r)));
        }
        words[pass] = word;
    }
    if (passes == 1) {
        VSTORE(rgb, words[0]);
    } else {
        uint32_t tmp[3][VW];
        for (int pass = 0; pass < 3; pass++)
            VSTORE(tmp[pass], words[pass]);
        for (int l = 0; l < VW; l++)
            for (int pass = 0; pass < 3; pass++)
                rgb[3 * l + pass] = tmp[pass][l];
    }
    if (flag) {
        if (flags) {
            /* bit 31: any of bits 30..23, 18..13 */
            VT err = VANDN(VCMPEQ(VAND(fl, VSET1((int)PSXGTE_FLAG_ERROR_MASK)), VZERO),
                           VSET1((int)PSXGTE_FLAG_ERROR));
            VSTORE(flag, VOR(fl, err));
        } else {
            VSTORE(flag, VSET1((int)k->flagval));
        }
    }
}

/* BATCH_LANES elements = BATCH_LANES / VW blocks. */
#define KSHAPE(name, colour, light1, passes, flags)                           \
    KTARGET static void KNAME(name)(const psxgte_i_bconst *k, const uint32_t *in, size_t stride, \
                                    const uint32_t *ir0, uint32_t *rgb, uint32_t *flag) \
    {                                                                         \
        for (int at = 0; at < BATCH_LANES; at += VW)                          \
            KNAME(block)(k, in + (size_t)at * stride, stride, ir0 ? ir0 + at : NULL, \
                         rgb + at * (passes), flag ? flag + at : NULL, colour, light1, passes, \
                         flags);                                              \
    }
#define KSHAPES(flags, sfx)                                                   \
    KSHAPE(nc1##sfx, BATCH_NC, 1, 1, flags)                                   \
    KSHAPE(nc3##sfx, BATCH_NC, 1, 3, flags)                                   \
    KSHAPE(ncc1##sfx, BATCH_NCC, 1, 1, flags)                                 \
    KSHAPE(ncc3##sfx, BATCH_NCC, 1, 3, flags)                                 \
    KSHAPE(ncd1##sfx, BATCH_NCD, 1, 1, flags)                                 \
    KSHAPE(ncd3##sfx, BATCH_NCD, 1, 3, flags)                                 \
    KSHAPE(cc##sfx, BATCH_NCC, 0, 1, flags)                                   \
    KSHAPE(cdp##sfx, BATCH_NCD, 0, 1, flags)
KSHAPES(1, _f)
KSHAPES(0, _n)

/* Indexed by flags, then BATCH_SHAPE_*. */
PSXGTE_INTERNAL const psxgte_i_block_fn KNAME(psxgte_i_batch_blocks)[2][BATCH_SHAPES] = {
    {KNAME(nc1_n), KNAME(nc3_n), KNAME(ncc1_n), KNAME(ncc3_n), KNAME(ncd1_n), KNAME(ncd3_n),
     KNAME(cc_n), KNAME(cdp_n)},
    {KNAME(nc1_f), KNAME(nc3_f), KNAME(ncc1_f), KNAME(ncc3_f), KNAME(ncd1_f), KNAME(ncd3_f),
     KNAME(cc_f), KNAME(cdp_f)},
};
