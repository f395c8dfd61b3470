/*
 * SSE4.1 lighting block kernel (4 lanes). Compiled with a target attribute,
 * not a global flag: the library still runs on any x86-64, and batch.c calls
 * this only when the CPU reports SSE4.1.
 * SPDX-License-Identifier: MIT
 */
#include "batch_impl.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(PSXGTE_NO_SIMD)
#include <immintrin.h>

#define KTARGET __attribute__((target("sse4.1")))
#define KFN static inline __attribute__((always_inline, target("sse4.1")))
#define KNAME(x) x##_sse41_k
#define psxgte_i_batch_blocks_sse41_k psxgte_i_batch_blocks_sse41
#define psxgte_i_tri_blocks_sse41_k psxgte_i_tri_blocks_sse41
typedef __m128i VT;
#define VW 4
#define KDIRT_SHIFT 1
#define VLOAD(p) _mm_loadu_si128((const __m128i *)(const void *)(p))
#define VSTORE(p, v) _mm_storeu_si128((__m128i *)(void *)(p), (v))
#define VSET1(x) _mm_set1_epi32(x)
#define VZERO _mm_setzero_si128()
#define VADD _mm_add_epi32
#define VSUB _mm_sub_epi32
#define VSLLI _mm_slli_epi32
#define VSRAI(v, n) _mm_sra_epi32((v), _mm_cvtsi32_si128(n))
#define VSRA _mm_sra_epi32
/* shift counts of VSRA: one count in the low 64 bits of an XMM register */
typedef __m128i VSH;
#define VSHCOUNT(n) _mm_cvtsi32_si128(n)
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
#define VBLEND16(a, b) _mm_blend_epi16((a), (b), 0xAA)
#define VPACKS32 _mm_packs_epi32
#define VPACKUS16 _mm_packus_epi16
#define VSHUFB _mm_shuffle_epi8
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
#define VUNPLO32 _mm_unpacklo_epi32
#define VUNPHI32 _mm_unpackhi_epi32
#define VUNPLO64 _mm_unpacklo_epi64
#define VUNPHI64 _mm_unpackhi_epi64
#define VMADD _mm_madd_epi16
#define VMAX _mm_max_epi32
#define VMINU _mm_min_epu32
#define VMIN _mm_min_epi32
#define VAND _mm_and_si128
#define VANDN _mm_andnot_si128
#define VOR _mm_or_si128
#define VXOR _mm_xor_si128
#define VCMPEQ _mm_cmpeq_epi32
#define VGATHER(p, s) _mm_set_epi32((int)(p)[3 * (s)], (int)(p)[2 * (s)], (int)(p)[s], (int)(p)[0])

#define VCMPGT _mm_cmpgt_epi32
#define VSRLI _mm_srli_epi32
#define VMULLO _mm_mullo_epi32
/* x << n per lane (0 <= n < 31) as x * 2^n, 2^n built as a float */
#define VSHLV(x, n)                                                           \
    _mm_mullo_epi32((x), _mm_cvttps_epi32(_mm_castsi128_ps(                    \
                             _mm_slli_epi32(_mm_add_epi32((n), _mm_set1_epi32(127)), 23))))
#define VCVTPS _mm_cvtepi32_ps
#define VCVTTPS _mm_cvttps_epi32
#define VCASTSI _mm_castps_si128
#define VDIVPS _mm_div_ps
#define VSETPS _mm_set1_ps

#include "batch_kernel.h"
#include "batch_kernel_rtpt.h"

#else
/* Never selected without the CPU check; present so the tables link. */
PSXGTE_INTERNAL const psxgte_i_block_fn psxgte_i_batch_blocks_sse41[2][BATCH_SHAPES];
PSXGTE_INTERNAL const psxgte_i_tri_fn psxgte_i_tri_blocks_sse41[2][3];
#endif
