/*
 * AVX-512 lighting and triangle block kernels (16 lanes; F, BW and DQ).
 * Compiled with a target attribute, not a global flag: the library still
 * runs on any x86-64, and batch.c calls this only when the CPU reports all
 * three extensions. Comparisons give masks here; the kernels want lanes of
 * all ones, so VCMPEQ / VCMPGT expand the mask.
 * SPDX-License-Identifier: MIT
 */
#include "../batch_impl.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(PSXGTE_NO_SIMD) && \
    !defined(PSXGTE_NO_BATCH) && PSXGTE_I_LIGHT_SHAPES
#include <immintrin.h>

#define KTARGET __attribute__((target("avx512f,avx512bw,avx512dq")))
#define KFN static inline __attribute__((always_inline, target("avx512f,avx512bw,avx512dq")))
#define KNAME(x) x##_avx512_k
#define psxgte_i_batch_blocks_avx512_k psxgte_i_batch_blocks_avx512
#define psxgte_i_tri_blocks_avx512_k psxgte_i_tri_blocks_avx512
typedef __m512i VT;
typedef __m512 VF;
#define VW 16
#define VLOAD(p) _mm512_loadu_si512((const void *)(p))
#define VSTORE(p, v) _mm512_storeu_si512((void *)(p), (v))
#define VZERO _mm512_setzero_si512()
/* Words 0, 2, .., 30 and 1, 3, .., 31 of p. */
#define VDEINT2(p, e, o)                                                      \
    do {                                                                      \
        __m512i a_ = VLOAD(p), b_ = VLOAD((p) + 16);                          \
        (e) = _mm512_permutex2var_epi32(                                      \
            a_, _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30), b_); \
        (o) = _mm512_permutex2var_epi32(                                      \
            a_, _mm512_setr_epi32(1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23, 25, 27, 29, 31), b_); \
    } while (0)
/* Lanes j of words 3j + c of a 48-word block (a_, b_, c_): from a_ and b_,
 * then the last lanes from c_. */
#define VDEINT3_ONE(a_, b_, c_, i1, i2)                                       \
    _mm512_permutex2var_epi32(_mm512_permutex2var_epi32((a_), (i1), (b_)), (i2), (c_))
#define VDEINT3(p, x, y, z)                                                   \
    do {                                                                      \
        __m512i a_ = VLOAD(p), b_ = VLOAD((p) + 16), c_ = VLOAD((p) + 32);    \
        (x) = VDEINT3_ONE(a_, b_, c_,                                         \
            _mm512_setr_epi32(0, 3, 6, 9, 12, 15, 18, 21, 24, 27, 30, 0, 0, 0, 0, 0), \
            _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 17, 20, 23, 26, 29)); \
        (y) = VDEINT3_ONE(a_, b_, c_,                                         \
            _mm512_setr_epi32(1, 4, 7, 10, 13, 16, 19, 22, 25, 28, 31, 0, 0, 0, 0, 0), \
            _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 18, 21, 24, 27, 30)); \
        (z) = VDEINT3_ONE(a_, b_, c_,                                         \
            _mm512_setr_epi32(2, 5, 8, 11, 14, 17, 20, 23, 26, 29, 0, 0, 0, 0, 0, 0), \
            _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 16, 19, 22, 25, 28, 31)); \
    } while (0)
/* The inverse of VDEINT3: element-major words 0..47 of p from x, y, z. */
#define VINT3(p, x, y, z)                                                     \
    do {                                                                      \
        VSTORE(p, VDEINT3_ONE((x), (y), (z),                                  \
            _mm512_setr_epi32(0, 16, 0, 1, 17, 0, 2, 18, 0, 3, 19, 0, 4, 20, 0, 5), \
            _mm512_setr_epi32(0, 1, 16, 3, 4, 17, 6, 7, 18, 9, 10, 19, 12, 13, 20, 15))); \
        VSTORE((p) + 16, VDEINT3_ONE((x), (y), (z),                           \
            _mm512_setr_epi32(21, 0, 6, 22, 0, 7, 23, 0, 8, 24, 0, 9, 25, 0, 10, 26), \
            _mm512_setr_epi32(0, 21, 2, 3, 22, 5, 6, 23, 8, 9, 24, 11, 12, 25, 14, 15))); \
        VSTORE((p) + 32, VDEINT3_ONE((x), (y), (z),                           \
            _mm512_setr_epi32(0, 11, 27, 0, 12, 28, 0, 13, 29, 0, 14, 30, 0, 15, 31, 0), \
            _mm512_setr_epi32(26, 1, 2, 27, 4, 5, 28, 7, 8, 29, 10, 11, 30, 13, 14, 31))); \
    } while (0)
/* the same 16 bytes in every 128-bit quarter */
#define VSET1B(...) _mm512_broadcast_i32x4(_mm_setr_epi8(__VA_ARGS__))
/* 128 bits at p, p + hi, p + 2 hi, p + 3 hi (lanes 0..3, 4..7, ...). */
#define VQ(p) _mm_loadu_si128((const __m128i *)(const void *)(p))
#define VLOADH(p, hi)                                                         \
    _mm512_inserti32x4(                                                       \
        _mm512_inserti32x4(_mm512_inserti32x4(_mm512_castsi128_si512(VQ(p)), VQ((p) + (hi)), 1), \
                           VQ((p) + 2 * (hi)), 2),                            \
        VQ((p) + 3 * (hi)), 3)
#define VGATHER(p, s)                                                         \
    _mm512_setr_epi32((int)(p)[0], (int)(p)[s], (int)(p)[2 * (s)], (int)(p)[3 * (s)],      \
                      (int)(p)[4 * (s)], (int)(p)[5 * (s)], (int)(p)[6 * (s)], (int)(p)[7 * (s)], \
                      (int)(p)[8 * (s)], (int)(p)[9 * (s)], (int)(p)[10 * (s)], (int)(p)[11 * (s)], \
                      (int)(p)[12 * (s)], (int)(p)[13 * (s)], (int)(p)[14 * (s)], (int)(p)[15 * (s)])

/* Lane operations the templates call (functions or macros alike). */
KFN VT VSET1(int x)
{
    return _mm512_set1_epi32(x);
}
KFN VT VADD(VT a, VT b)
{
    return _mm512_add_epi32(a, b);
}
KFN VT VSUB(VT a, VT b)
{
    return _mm512_sub_epi32(a, b);
}
KFN VT VSLLI(VT a, int n)
{
    return _mm512_slli_epi32(a, n);
}
KFN VT VSRAI(VT v, int n)
{
    return _mm512_sra_epi32(v, _mm_cvtsi32_si128(n));
}
/* shift counts of VSRA: one count in the low 64 bits of an XMM register */
typedef __m128i VSH;
#define VSHCOUNT(n) _mm_cvtsi32_si128(n)
KFN VT VSRA(VT a, VSH n)
{
    return _mm512_sra_epi32(a, n);
}
KFN VT VSRLI(VT a, int n)
{
    return _mm512_srli_epi32(a, n);
}
KFN VT VBLEND16(VT a, VT b)
{
    return _mm512_mask_blend_epi16(0xAAAAAAAAu, a, b);
}
KFN VT VPACKS32(VT a, VT b)
{
    return _mm512_packs_epi32(a, b);
}
KFN VT VPACKUS16(VT a, VT b)
{
    return _mm512_packus_epi16(a, b);
}
KFN VT VSHUFB(VT a, VT b)
{
    return _mm512_shuffle_epi8(a, b);
}
KFN VT VUNPLO32(VT a, VT b)
{
    return _mm512_unpacklo_epi32(a, b);
}
KFN VT VUNPHI32(VT a, VT b)
{
    return _mm512_unpackhi_epi32(a, b);
}
KFN VT VUNPLO64(VT a, VT b)
{
    return _mm512_unpacklo_epi64(a, b);
}
KFN VT VUNPHI64(VT a, VT b)
{
    return _mm512_unpackhi_epi64(a, b);
}
KFN VT VMADD(VT a, VT b)
{
    return _mm512_madd_epi16(a, b);
}
KFN VT VMAX(VT a, VT b)
{
    return _mm512_max_epi32(a, b);
}
KFN VT VMINU(VT a, VT b)
{
    return _mm512_min_epu32(a, b);
}
KFN VT VMIN(VT a, VT b)
{
    return _mm512_min_epi32(a, b);
}
KFN VT VAND(VT a, VT b)
{
    return _mm512_and_si512(a, b);
}
KFN VT VANDN(VT a, VT b)
{
    return _mm512_andnot_si512(a, b);
}
KFN VT VOR(VT a, VT b)
{
    return _mm512_or_si512(a, b);
}
KFN VT VXOR(VT a, VT b)
{
    return _mm512_xor_si512(a, b);
}
KFN VT VCMPEQ(VT a, VT b)
{
    return _mm512_movm_epi32(_mm512_cmpeq_epi32_mask(a, b));
}
KFN VT VCMPGT(VT a, VT b)
{
    return _mm512_movm_epi32(_mm512_cmpgt_epi32_mask(a, b));
}
KFN VT VMULLO(VT a, VT b)
{
    return _mm512_mullo_epi32(a, b);
}
KFN VT VSHLV(VT a, VT b)
{
    return _mm512_sllv_epi32(a, b);
}
KFN VF VCVTPS(VT a)
{
    return _mm512_cvtepi32_ps(a);
}
KFN VT VCVTTPS(VF a)
{
    return _mm512_cvttps_epi32(a);
}
KFN VT VCASTSI(VF a)
{
    return _mm512_castps_si512(a);
}
KFN VF VDIVPS(VF a, VF b)
{
    return _mm512_div_ps(a, b);
}
KFN VF VSETPS(float x)
{
    return _mm512_set1_ps(x);
}

#include "../batch_kernel.h"
#include "../batch_kernel_triangle.h"

#else
/* No kernels (no SIMD, batches left out, or no lighting command built):
 * empty tables, which psxgte_i_cpu_features never lets batch.c select. */
PSXGTE_INTERNAL const psxgte_i_block_fn psxgte_i_batch_blocks_avx512[2][BATCH_SHAPES];
PSXGTE_INTERNAL const psxgte_i_tri_fn psxgte_i_tri_blocks_avx512[2][3];
#endif
