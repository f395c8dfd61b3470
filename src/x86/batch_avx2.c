/*
 * AVX2 lighting block kernel (8 lanes). Compiled with a target attribute,
 * not a global flag: the library still runs on any x86-64, and batch.c calls
 * this only when the CPU reports AVX2.
 * SPDX-License-Identifier: MIT
 */
#include "../batch_impl.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(PSXGTE_NO_SIMD) && \
    !defined(PSXGTE_NO_BATCH) && PSXGTE_I_LIGHT_SHAPES
#include <immintrin.h>

#define KTARGET __attribute__((target("avx2")))
#define KFN static inline __attribute__((always_inline, target("avx2")))
#define KNAME(x) x##_avx2_k
#define psxgte_i_batch_blocks_avx2_k psxgte_i_batch_blocks_avx2
#define psxgte_i_tri_blocks_avx2_k psxgte_i_tri_blocks_avx2
typedef __m256i VT;
typedef __m256 VF;
#define VW 8
#define VLOAD(p) _mm256_loadu_si256((const __m256i *)(const void *)(p))
#define VSTORE(p, v) _mm256_storeu_si256((__m256i *)(void *)(p), (v))
#define VZERO _mm256_setzero_si256()
/* Words 0, 2, .., 14 and 1, 3, .., 15 of p. */
#define VDEINT2(p, e, o)                                                      \
    do {                                                                      \
        __m256 a_ = _mm256_castsi256_ps(VLOAD(p)), b_ = _mm256_castsi256_ps(VLOAD((p) + 8)); \
        (e) = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(a_, b_, 0x88)), 0xD8); \
        (o) = _mm256_permute4x64_epi64(_mm256_castps_si256(_mm256_shuffle_ps(a_, b_, 0xDD)), 0xD8); \
    } while (0)
/* Words 0, 3, .., 21 / 1, 4, .., 22 / 2, 5, .., 23 of p: blend, then order. */
#define VDEINT3(p, x, y, z)                                                   \
    do {                                                                      \
        __m256i a_ = VLOAD(p), b_ = VLOAD((p) + 8), c_ = VLOAD((p) + 16);     \
        (x) = _mm256_permutevar8x32_epi32(                                    \
            _mm256_blend_epi32(_mm256_blend_epi32(a_, b_, 0x92), c_, 0x24),   \
            _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));                       \
        (y) = _mm256_permutevar8x32_epi32(                                    \
            _mm256_blend_epi32(_mm256_blend_epi32(a_, b_, 0x24), c_, 0x49),   \
            _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6));                       \
        (z) = _mm256_permutevar8x32_epi32(                                    \
            _mm256_blend_epi32(_mm256_blend_epi32(a_, b_, 0x49), c_, 0x92),   \
            _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7));                       \
    } while (0)
/* the same 16 bytes in both halves */
#define VSET1B(...) _mm256_setr_epi8(__VA_ARGS__, __VA_ARGS__)
/* The inverse of VDEINT3: element-major words 0..23 of p from x, y, z. */
#define VINT3(p, x, y, z)                                                     \
    do {                                                                      \
        __m256i x_ = _mm256_permutevar8x32_epi32((x), _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5)); \
        __m256i y_ = _mm256_permutevar8x32_epi32((y), _mm256_setr_epi32(5, 0, 3, 6, 1, 4, 7, 2)); \
        __m256i z_ = _mm256_permutevar8x32_epi32((z), _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7)); \
        VSTORE(p, _mm256_blend_epi32(_mm256_blend_epi32(x_, y_, 0x92), z_, 0x24)); \
        VSTORE((p) + 8, _mm256_blend_epi32(_mm256_blend_epi32(x_, y_, 0x24), z_, 0x49)); \
        VSTORE((p) + 16, _mm256_blend_epi32(_mm256_blend_epi32(x_, y_, 0x49), z_, 0x92)); \
    } while (0)
/* 128 bits at p (lanes 0..3) and at p + hi (lanes 4..7). */
#define VLOADH(p, hi)                                                         \
    _mm256_inserti128_si256(_mm256_castsi128_si256(_mm_loadu_si128((const __m128i *)(const void *)(p))), \
                            _mm_loadu_si128((const __m128i *)(const void *)((p) + (hi))), 1)
/* Eight word loads rather than vpgatherdd, which is slow on many CPUs. */
#define VGATHER(p, s)                                                         \
    _mm256_setr_epi32((int)(p)[0], (int)(p)[s], (int)(p)[2 * (s)], (int)(p)[3 * (s)],      \
                      (int)(p)[4 * (s)], (int)(p)[5 * (s)], (int)(p)[6 * (s)], (int)(p)[7 * (s)])


/* Lane operations the templates call (functions or macros alike). */
KFN VT VSET1(int x)
{
    return _mm256_set1_epi32(x);
}
KFN VT VADD(VT a, VT b)
{
    return _mm256_add_epi32(a, b);
}
KFN VT VSUB(VT a, VT b)
{
    return _mm256_sub_epi32(a, b);
}
KFN VT VSLLI(VT a, int n)
{
    return _mm256_slli_epi32(a, n);
}
KFN VT VSRAI(VT v, int n)
{
    return _mm256_sra_epi32(v, _mm_cvtsi32_si128(n));
}
/* shift counts of VSRA: one count in the low 64 bits of an XMM register */
typedef __m128i VSH;
#define VSHCOUNT(n) _mm_cvtsi32_si128(n)
KFN VT VSRA(VT a, VSH n)
{
    return _mm256_sra_epi32(a, n);
}
KFN VT VBLEND16(VT a, VT b)
{
    return _mm256_blend_epi16(a, b, 0xAA);
}
KFN VT VPACKS32(VT a, VT b)
{
    return _mm256_packs_epi32(a, b);
}
KFN VT VPACKUS16(VT a, VT b)
{
    return _mm256_packus_epi16(a, b);
}
KFN VT VSHUFB(VT a, VT b)
{
    return _mm256_shuffle_epi8(a, b);
}
KFN VT VUNPLO32(VT a, VT b)
{
    return _mm256_unpacklo_epi32(a, b);
}
KFN VT VUNPHI32(VT a, VT b)
{
    return _mm256_unpackhi_epi32(a, b);
}
KFN VT VUNPLO64(VT a, VT b)
{
    return _mm256_unpacklo_epi64(a, b);
}
KFN VT VUNPHI64(VT a, VT b)
{
    return _mm256_unpackhi_epi64(a, b);
}
KFN VT VMADD(VT a, VT b)
{
    return _mm256_madd_epi16(a, b);
}
KFN VT VMAX(VT a, VT b)
{
    return _mm256_max_epi32(a, b);
}
KFN VT VMINU(VT a, VT b)
{
    return _mm256_min_epu32(a, b);
}
KFN VT VMIN(VT a, VT b)
{
    return _mm256_min_epi32(a, b);
}
KFN VT VAND(VT a, VT b)
{
    return _mm256_and_si256(a, b);
}
KFN VT VANDN(VT a, VT b)
{
    return _mm256_andnot_si256(a, b);
}
KFN VT VOR(VT a, VT b)
{
    return _mm256_or_si256(a, b);
}
KFN VT VXOR(VT a, VT b)
{
    return _mm256_xor_si256(a, b);
}
KFN VT VCMPEQ(VT a, VT b)
{
    return _mm256_cmpeq_epi32(a, b);
}
KFN VT VCMPGT(VT a, VT b)
{
    return _mm256_cmpgt_epi32(a, b);
}
KFN VT VSRLI(VT a, int n)
{
    return _mm256_srli_epi32(a, n);
}
KFN VT VMULLO(VT a, VT b)
{
    return _mm256_mullo_epi32(a, b);
}
KFN VT VSHLV(VT a, VT b)
{
    return _mm256_sllv_epi32(a, b);
}
KFN VF VCVTPS(VT a)
{
    return _mm256_cvtepi32_ps(a);
}
KFN VT VCVTTPS(VF a)
{
    return _mm256_cvttps_epi32(a);
}
KFN VT VCASTSI(VF a)
{
    return _mm256_castps_si256(a);
}
KFN VF VDIVPS(VF a, VF b)
{
    return _mm256_div_ps(a, b);
}
KFN VF VSETPS(float x)
{
    return _mm256_set1_ps(x);
}

#include "../batch_kernel.h"
#include "../batch_kernel_triangle.h"

#else
/* No kernels (no SIMD, batches left out, or no lighting command built):
 * empty tables, which psxgte_i_cpu_features never lets batch.c select. */
PSXGTE_INTERNAL const psxgte_i_block_fn psxgte_i_batch_blocks_avx2[2][BATCH_SHAPES];
PSXGTE_INTERNAL const psxgte_i_tri_fn psxgte_i_tri_blocks_avx2[2][3];
#endif
