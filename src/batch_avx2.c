/*
 * AVX2 lighting block kernel (8 lanes). Compiled with a target attribute,
 * not a global flag: the library still runs on any x86-64, and batch.c calls
 * this only when the CPU reports AVX2.
 * SPDX-License-Identifier: MIT
 */
#include "batch_impl.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(PSXGTE_NO_SIMD)
#include <immintrin.h>

#define KTARGET __attribute__((target("avx2")))
#define KFN static inline __attribute__((always_inline, target("avx2")))
#define KNAME(x) x##_avx2_k
#define psxgte_i_batch_block_avx2_k psxgte_i_batch_block_avx2
typedef __m256i VT;
#define VW 8
#define VLOAD(p) _mm256_loadu_si256((const __m256i *)(const void *)(p))
#define VSTORE(p, v) _mm256_storeu_si256((__m256i *)(void *)(p), (v))
#define VSET1(x) _mm256_set1_epi32(x)
#define VZERO _mm256_setzero_si256()
#define VADD _mm256_add_epi32
#define VSUB _mm256_sub_epi32
#define VSLLI _mm256_slli_epi32
#define VSRAI(v, n) _mm256_sra_epi32((v), _mm_cvtsi32_si128(n))
#define VMADD _mm256_madd_epi16
#define VMAX _mm256_max_epi32
#define VMIN _mm256_min_epi32
#define VAND _mm256_and_si256
#define VANDN _mm256_andnot_si256
#define VOR _mm256_or_si256
#define VXOR _mm256_xor_si256
#define VCMPEQ _mm256_cmpeq_epi32
#define VANY(v) (_mm256_movemask_ps(_mm256_castsi256_ps(v)) != 0)

#include "batch_kernel.h"

#else
int psxgte_i_batch_block_avx2(const psxgte_i_bconst *k, psxgte_i_block *b)
{
    (void)k;
    (void)b;
    return 1;
}
#endif
