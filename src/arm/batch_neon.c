/*
 * NEON lighting and triangle block kernels (4 lanes of 32 bits): the
 * templates batch_kernel.h and batch_kernel_triangle.h instantiated with NEON
 * operations, giving psxgte_i_batch_blocks_neon and psxgte_i_tri_blocks_neon
 * (batch_impl.h). Each operation below must mean exactly what the SSE4.1
 * form of batch_sse41.c means lane by lane (VMADD is pmaddwd, VPACKS32 /
 * VPACKUS16 the saturating packs, VANDN(a, b) is ~a & b), so every kernel
 * equals the single calls that batch.c's lanes stand for; tests/test_batch.c
 * and tests/fuzz/fuzz_batch.c compare them. Built where PSXGTE_I_NEON
 * (neon_target.h): AArch64, and ARMv7 with -mfpu=neon, where the few
 * AArch64-only instructions (zip1/zip2, tbl of 16 bytes, pairwise add of
 * four lanes, vector division) are written with their ARMv7 equivalents.
 * SPDX-License-Identifier: MIT
 */
#include "../batch_impl.h"

#if PSXGTE_I_NEON && !defined(PSXGTE_NO_BATCH) && PSXGTE_I_LIGHT_SHAPES
#include <arm_neon.h>

/* Baseline on AArch64 (and a build-wide -mfpu=neon on ARMv7): no target
 * attribute. */
#define KTARGET
#define KFN static inline __attribute__((always_inline))
#define KNAME(x) x##_neon_k
#define psxgte_i_batch_blocks_neon_k psxgte_i_batch_blocks_neon
#define psxgte_i_tri_blocks_neon_k psxgte_i_tri_blocks_neon
typedef int32x4_t VT;
#define VW 4

#define VU(v) vreinterpretq_u32_s32(v)
#define VS(v) vreinterpretq_s32_u32(v)
#define V16(v) vreinterpretq_s16_s32(v)

/* pmaddwd: per 32-bit lane, lo(a) * lo(b) + hi(a) * hi(b) in s16 halves,
 * modulo 2^32. */
static inline VT neon_madd(VT a, VT b)
{
    int16x8_t a16 = V16(a), b16 = V16(b);
    int32x4_t lo = vmull_s16(vget_low_s16(a16), vget_low_s16(b16));
    int32x4_t hi = vmull_s16(vget_high_s16(a16), vget_high_s16(b16));
#if defined(__aarch64__)
    return vpaddq_s32(lo, hi);
#else
    return vcombine_s32(vpadd_s32(vget_low_s32(lo), vget_high_s32(lo)),
                        vpadd_s32(vget_low_s32(hi), vget_high_s32(hi)));
#endif
}

/* Words p[0], p[s], p[2s], p[3s]. */
static inline VT neon_gather(const uint32_t *p, size_t s)
{
    uint32x4_t v = vld1q_dup_u32(p);
    v = vld1q_lane_u32(p + s, v, 1);
    v = vld1q_lane_u32(p + 2 * s, v, 2);
    return VS(vld1q_lane_u32(p + 3 * s, v, 3));
}

/* Byte table lookup: byte i of the result is byte idx[i] of v (idx < 16). */
static inline VT neon_shufb(VT v, VT idx)
{
    uint8x16_t t = vreinterpretq_u8_s32(v), i = vreinterpretq_u8_s32(idx);
#if defined(__aarch64__)
    return vreinterpretq_s32_u8(vqtbl1q_u8(t, i));
#else
    uint8x8x2_t tab = {{vget_low_u8(t), vget_high_u8(t)}};
    return vreinterpretq_s32_u8(vcombine_u8(vtbl2_u8(tab, vget_low_u8(i)),
                                            vtbl2_u8(tab, vget_high_u8(i))));
#endif
}

static inline VT neon_bytes(const uint8_t b[16])
{
    return vreinterpretq_s32_u8(vld1q_u8(b));
}

/* a / b per lane, IEEE single precision (ARMv7 NEON has no vector divide;
 * the VFP divide gives the same correctly rounded quotients). */
static inline float32x4_t neon_div(float32x4_t a, float32x4_t b)
{
#if defined(__aarch64__)
    return vdivq_f32(a, b);
#else
    float x[4], y[4];
    vst1q_f32(x, a);
    vst1q_f32(y, b);
    for (int i = 0; i < 4; i++)
        x[i] /= y[i];
    return vld1q_f32(x);
#endif
}

#if defined(__aarch64__)
#define VUNPLO32 vzip1q_s32
#define VUNPHI32 vzip2q_s32
#else
#define VUNPLO32(a, b) (vzipq_s32((a), (b)).val[0])
#define VUNPHI32(a, b) (vzipq_s32((a), (b)).val[1])
#endif

#define VLOAD(p) vld1q_s32((const int32_t *)(const void *)(p))
#define VSTORE(p, v) vst1q_s32((int32_t *)(void *)(p), (v))
#define VSET1(x) vdupq_n_s32(x)
#define VZERO vdupq_n_s32(0)
#define VADD vaddq_s32
#define VSUB vsubq_s32
#define VSLLI vshlq_n_s32
/* sshl by a negative lane count is the arithmetic right shift */
#define VSRAI(v, n) vshlq_s32((v), vdupq_n_s32(-(n)))
typedef int32x4_t VSH;
#define VSHCOUNT(n) vdupq_n_s32(-(n))
#define VSRA vshlq_s32
/* Words 0, 2, 4, 6 and 1, 3, 5, 7 of p: one de-interleaving load. */
#define VDEINT2(p, e, o)                                                      \
    do {                                                                      \
        int32x4x2_t t_ = vld2q_s32((const int32_t *)(const void *)(p));       \
        (e) = t_.val[0];                                                      \
        (o) = t_.val[1];                                                      \
    } while (0)
/* Words 0, 3, 6, 9 / 1, 4, 7, 10 / 2, 5, 8, 11 of p. */
#define VDEINT3(p, x, y, z)                                                   \
    do {                                                                      \
        int32x4x3_t t_ = vld3q_s32((const int32_t *)(const void *)(p));       \
        (x) = t_.val[0];                                                      \
        (y) = t_.val[1];                                                      \
        (z) = t_.val[2];                                                      \
    } while (0)
/* The inverse of VDEINT3: one interleaving store. */
#define VINT3(p, x, y, z)                                                     \
    do {                                                                      \
        int32x4x3_t t_ = {{(x), (y), (z)}};                                   \
        vst3q_s32((int32_t *)(void *)(p), t_);                                \
    } while (0)
/* low 16 bits of each lane from a, high 16 from b */
#define VBLEND16(a, b) vbslq_s32(vdupq_n_u32(0xFFFFu), (a), (b))
#define VPACKS32(a, b) vreinterpretq_s32_s16(vcombine_s16(vqmovn_s32(a), vqmovn_s32(b)))
#define VPACKUS16(a, b)                                                       \
    vreinterpretq_s32_u8(vcombine_u8(vqmovun_s16(V16(a)), vqmovun_s16(V16(b))))
#define VSHUFB neon_shufb
#define VSET1B(...) neon_bytes((const uint8_t[16]){__VA_ARGS__})
#define VLOADH(p, hi) ((void)(hi), VLOAD(p))
#define VUNPLO64(a, b) vcombine_s32(vget_low_s32(a), vget_low_s32(b))
#define VUNPHI64(a, b) vcombine_s32(vget_high_s32(a), vget_high_s32(b))
#define VMADD neon_madd
#define VMAX vmaxq_s32
#define VMINU(a, b) VS(vminq_u32(VU(a), VU(b)))
#define VMIN vminq_s32
#define VAND vandq_s32
#define VANDN(a, b) vbicq_s32((b), (a))
#define VOR vorrq_s32
#define VXOR veorq_s32
#define VCMPEQ(a, b) VS(vceqq_s32((a), (b)))
#define VGATHER neon_gather

#define VCMPGT(a, b) VS(vcgtq_s32((a), (b)))
#define VSRLI(v, n) VS(vshrq_n_u32(VU(v), (n)))
#define VMULLO vmulq_s32
#define VSHLV vshlq_s32
#define VCVTPS vcvtq_f32_s32
#define VCVTTPS vcvtq_s32_f32
#define VCASTSI vreinterpretq_s32_f32
#define VDIVPS neon_div
#define VSETPS vdupq_n_f32

#include "../batch_kernel.h"
#include "../batch_kernel_triangle.h"

#else
/* No kernels (no NEON, batches left out, or no lighting command built):
 * empty tables, which batch.c never selects. */
PSXGTE_INTERNAL const psxgte_i_block_fn psxgte_i_batch_blocks_neon[2][BATCH_SHAPES];
PSXGTE_INTERNAL const psxgte_i_tri_fn psxgte_i_tri_blocks_neon[2][3];
#endif
