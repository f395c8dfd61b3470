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
#define psxgte_i_batch_blocks_avx2_k psxgte_i_batch_blocks_avx2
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
#define VSRA _mm256_sra_epi32
#define VMADD _mm256_madd_epi16
#define VMAX _mm256_max_epi32
#define VMIN _mm256_min_epi32
#define VAND _mm256_and_si256
#define VANDN _mm256_andnot_si256
#define VOR _mm256_or_si256
#define VXOR _mm256_xor_si256
#define VCMPEQ _mm256_cmpeq_epi32
#define VGATHER(p, s) _mm256_i32gather_epi32((const int *)(const void *)(p), _mm256_mullo_epi32(_mm256_set1_epi32((int)(s)), _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7)), 4)

#include "batch_kernel.h"

#else
/* Never selected without the CPU check; present so the tables link. */
PSXGTE_INTERNAL const psxgte_i_block_fn psxgte_i_batch_blocks_avx2[2][BATCH_SHAPES];
#endif
