/*
 * SSE4.1 lighting block kernel (4 lanes). Compiled with a target attribute,
 * not a global flag: the library still runs on any x86-64, and batch.c calls
 * this only when the CPU reports SSE4.1.
 * SPDX-License-Identifier: MIT
 */
#include "../batch_impl.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(PSXGTE_NO_SIMD) && \
    !defined(PSXGTE_NO_BATCH) && PSXGTE_I_LIGHT_SHAPES
#include <immintrin.h>

#define KTARGET __attribute__((target("sse4.1")))
#define KFN static inline __attribute__((always_inline, target("sse4.1")))
#define KNAME(x) x##_sse41_k
#define psxgte_i_batch_blocks_sse41_k psxgte_i_batch_blocks_sse41
#define psxgte_i_tri_blocks_sse41_k psxgte_i_tri_blocks_sse41
typedef __m128i VT;
typedef __m128 VF;
#define VW 4
#define KDIRT_SHIFT 1
#define VLOAD(p) _mm_loadu_si128((const __m128i *)(const void *)(p))
#define VSTORE(p, v) _mm_storeu_si128((__m128i *)(void *)(p), (v))
#define VZERO _mm_setzero_si128()
/* Words 0, 2, 4, 6 and 1, 3, 5, 7 of p. */
#define VDEINT2(p, e, o)                                                      \
    do {                                                                      \
        __m128 a_ = _mm_castsi128_ps(VLOAD(p)), b_ = _mm_castsi128_ps(VLOAD((p) + 4)); \
        (e) = _mm_castps_si128(_mm_shuffle_ps(a_, b_, 0x88));                 \
        (o) = _mm_castps_si128(_mm_shuffle_ps(a_, b_, 0xDD));                 \
    } while (0)
/* Words 0, 3, 6, 9 / 1, 4, 7, 10 / 2, 5, 8, 11 of p: blend, then order. */
#define VDEINT3(p, x, y, z)                                                   \
    do {                                                                      \
        __m128i a_ = VLOAD(p), b_ = VLOAD((p) + 4), c_ = VLOAD((p) + 8);      \
        (x) = _mm_shuffle_epi32(_mm_blend_epi16(_mm_blend_epi16(a_, b_, 0x30), c_, 0x0C), 0x6C); \
        (y) = _mm_shuffle_epi32(_mm_blend_epi16(_mm_blend_epi16(a_, b_, 0xC3), c_, 0x30), 0xB1); \
        (z) = _mm_shuffle_epi32(_mm_blend_epi16(_mm_blend_epi16(a_, b_, 0x0C), c_, 0xC3), 0xC6); \
    } while (0)
#define VSET1B(...) _mm_setr_epi8(__VA_ARGS__)
/* The inverse of VDEINT3: element-major words 0..11 of p from x, y, z
 * (each of its dword shuffles is its own inverse). */
#define VINT3(p, x, y, z)                                                     \
    do {                                                                      \
        __m128i x_ = _mm_shuffle_epi32((x), 0x6C), y_ = _mm_shuffle_epi32((y), 0xB1); \
        __m128i z_ = _mm_shuffle_epi32((z), 0xC6);                            \
        VSTORE(p, _mm_blend_epi16(_mm_blend_epi16(x_, y_, 0x0C), z_, 0x30));  \
        VSTORE((p) + 4, _mm_blend_epi16(_mm_blend_epi16(y_, z_, 0x0C), x_, 0x30)); \
        VSTORE((p) + 8, _mm_blend_epi16(_mm_blend_epi16(z_, x_, 0x0C), y_, 0x30)); \
    } while (0)
#define VLOADH(p, hi) ((void)(hi), VLOAD(p))
#define VGATHER(p, s) _mm_set_epi32((int)(p)[3 * (s)], (int)(p)[2 * (s)], (int)(p)[s], (int)(p)[0])

/* x << n per lane (0 <= n < 31) as x * 2^n, 2^n built as a float */
#define VSHLV(x, n)                                                           \
    _mm_mullo_epi32((x), _mm_cvttps_epi32(_mm_castsi128_ps(                    \
                             _mm_slli_epi32(_mm_add_epi32((n), _mm_set1_epi32(127)), 23))))

/* Lane operations the templates call (functions or macros alike). */
KFN VT VSET1(int x)
{
    return _mm_set1_epi32(x);
}
KFN VT VADD(VT a, VT b)
{
    return _mm_add_epi32(a, b);
}
KFN VT VSUB(VT a, VT b)
{
    return _mm_sub_epi32(a, b);
}
KFN VT VSLLI(VT a, int n)
{
    return _mm_slli_epi32(a, n);
}
KFN VT VSRAI(VT v, int n)
{
    return _mm_sra_epi32(v, _mm_cvtsi32_si128(n));
}
/* shift counts of VSRA: one count in the low 64 bits of an XMM register */
typedef __m128i VSH;
#define VSHCOUNT(n) _mm_cvtsi32_si128(n)
KFN VT VSRA(VT a, VSH n)
{
    return _mm_sra_epi32(a, n);
}
KFN VT VBLEND16(VT a, VT b)
{
    return _mm_blend_epi16(a, b, 0xAA);
}
KFN VT VPACKS32(VT a, VT b)
{
    return _mm_packs_epi32(a, b);
}
KFN VT VPACKUS16(VT a, VT b)
{
    return _mm_packus_epi16(a, b);
}
KFN VT VSHUFB(VT a, VT b)
{
    return _mm_shuffle_epi8(a, b);
}
KFN VT VUNPLO32(VT a, VT b)
{
    return _mm_unpacklo_epi32(a, b);
}
KFN VT VUNPHI32(VT a, VT b)
{
    return _mm_unpackhi_epi32(a, b);
}
KFN VT VUNPLO64(VT a, VT b)
{
    return _mm_unpacklo_epi64(a, b);
}
KFN VT VUNPHI64(VT a, VT b)
{
    return _mm_unpackhi_epi64(a, b);
}
KFN VT VMADD(VT a, VT b)
{
    return _mm_madd_epi16(a, b);
}
KFN VT VMAX(VT a, VT b)
{
    return _mm_max_epi32(a, b);
}
KFN VT VMINU(VT a, VT b)
{
    return _mm_min_epu32(a, b);
}
KFN VT VMIN(VT a, VT b)
{
    return _mm_min_epi32(a, b);
}
KFN VT VAND(VT a, VT b)
{
    return _mm_and_si128(a, b);
}
KFN VT VANDN(VT a, VT b)
{
    return _mm_andnot_si128(a, b);
}
KFN VT VOR(VT a, VT b)
{
    return _mm_or_si128(a, b);
}
KFN VT VCMPEQ(VT a, VT b)
{
    return _mm_cmpeq_epi32(a, b);
}
KFN VT VCMPGT(VT a, VT b)
{
    return _mm_cmpgt_epi32(a, b);
}
KFN VT VSRLI(VT a, int n)
{
    return _mm_srli_epi32(a, n);
}
KFN VT VMULLO(VT a, VT b)
{
    return _mm_mullo_epi32(a, b);
}
KFN VF VCVTPS(VT a)
{
    return _mm_cvtepi32_ps(a);
}
KFN VT VCVTTPS(VF a)
{
    return _mm_cvttps_epi32(a);
}
KFN VT VCASTSI(VF a)
{
    return _mm_castps_si128(a);
}
KFN VF VDIVPS(VF a, VF b)
{
    return _mm_div_ps(a, b);
}
KFN VF VSETPS(float x)
{
    return _mm_set1_ps(x);
}

#include "../batch_kernel.h"
#include "../batch_kernel_triangle.h"

#else
/* No kernels (no SIMD, batches left out, or no lighting command built):
 * empty tables, which psxgte_i_cpu_features never lets batch.c select. */
PSXGTE_INTERNAL const psxgte_i_block_fn psxgte_i_batch_blocks_sse41[2][BATCH_SHAPES];
PSXGTE_INTERNAL const psxgte_i_tri_fn psxgte_i_tri_blocks_sse41[2][3];
#endif
