/*
 * Run-time CPU feature detection for the x86 batch kernels: the one place
 * that asks the CPU what it has. Other architectures report no features
 * (their kernels, if any, are chosen at compile time), nor do builds without
 * x86 kernels (PSXGTE_NO_SIMD, PSXGTE_NO_BATCH, no lighting command built),
 * so psxgte_batch_impl_available names no instruction set there.
 * SPDX-License-Identifier: MIT
 */
#include "../batch_impl.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(PSXGTE_NO_SIMD) && \
    !defined(PSXGTE_NO_BATCH) && PSXGTE_I_LIGHT_SHAPES
unsigned psxgte_i_cpu_features(void)
{
    unsigned f = 0;
    if (__builtin_cpu_supports("sse4.1"))
        f |= PSXGTE_I_CPU_SSE41;
    if (__builtin_cpu_supports("avx2"))
        f |= PSXGTE_I_CPU_AVX2;
    /* the AVX-512 kernels use F, BW and DQ instructions */
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
        __builtin_cpu_supports("avx512dq"))
        f |= PSXGTE_I_CPU_AVX512;
    return f;
}
#else
unsigned psxgte_i_cpu_features(void)
{
    return 0;
}
#endif
