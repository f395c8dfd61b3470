/*
 * psxgte_batch_impl_available against what the CPU itself reports
 * (docs/api.md: SSE4.1, AVX2, AVX-512 F+BW+DQ when the CPU and the build
 * have them; scalar and auto always; NEON only in ARM builds), and a
 * lighting batch through every available implementation equal to single
 * calls, so a kernel the CPU lacks would fault here. ctest runs it on this
 * CPU and, where qemu-x86_64 exists, on emulated CPUs with fewer features.
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(PSXGTE_NO_SIMD)
#  define X86_KERNELS 1
#else
#  define X86_KERNELS 0
#endif

static int cpu_has(psxgte_batch_impl impl)
{
#if X86_KERNELS
    switch (impl) {
    case PSXGTE_BATCH_SSE41:
        return __builtin_cpu_supports("sse4.1") != 0;
    case PSXGTE_BATCH_AVX2:
        return __builtin_cpu_supports("avx2") != 0;
    case PSXGTE_BATCH_AVX512:
        return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
               __builtin_cpu_supports("avx512dq");
    default:
        return 0;
    }
#else
    (void)impl;
    return 0;
#endif
}

int main(void)
{
    static const char *const names[] = {"auto", "scalar", "sse4.1", "avx2", "avx512", "neon"};
    CHECK(psxgte_batch_impl_available(PSXGTE_BATCH_AUTO) == 1, "auto is always available (1)");
    CHECK(psxgte_batch_impl_available(PSXGTE_BATCH_SCALAR) == 1, "scalar is always available (1)");
    for (unsigned i = PSXGTE_BATCH_SSE41; i <= PSXGTE_BATCH_AVX512; i++)
        CHECK(psxgte_batch_impl_available((psxgte_batch_impl)i) == cpu_has((psxgte_batch_impl)i),
              "%s available %d, the CPU says %d", names[i],
              psxgte_batch_impl_available((psxgte_batch_impl)i), cpu_has((psxgte_batch_impl)i));
#if X86_KERNELS
    CHECK(!psxgte_batch_impl_available(PSXGTE_BATCH_NEON), "no NEON in an x86 build");
#endif
    CHECK(!psxgte_batch_impl_available((psxgte_batch_impl)6), "no implementation 6");

    /* every available implementation runs here and gives the single calls' colours */
    test_rng r = {0x494D504C43505531ull};
    enum { N = 37 };
    uint32_t in[N * 2], want[N], got[N];
    for (int round = 0; round < 20; round++) {
        psxgte_state base;
        test_lighting_state(&r, &base);
        test_normal_inputs(&r, in, N);
        uint32_t cmd = PSXGTE_CMD(PSXGTE_OP_NCDS, round & 1, 0, 0, 0, (round >> 1) & 1);
        psxgte_state a = base;
        for (size_t e = 0; e < N; e++) {
            psxgte_write(&a, PSXGTE_VXY0, in[2 * e]);
            psxgte_write(&a, PSXGTE_VZ0, in[2 * e + 1]);
            psxgte_execute(&a, cmd);
            want[e] = psxgte_read(&a, PSXGTE_RGB2);
        }
        for (unsigned i = 0; i <= PSXGTE_BATCH_NEON; i++) {
            if (!psxgte_batch_impl_available((psxgte_batch_impl)i))
                continue;
            psxgte_state b = base;
            int rc = psxgte_light_batch(&b, cmd, N, in, got, NULL, (psxgte_batch_impl)i);
            CHECK(rc == 0 && test_same_state(&a, &b) && !memcmp(got, want, sizeof got),
                  "NCDS batch through %s, round %d", names[i], round);
        }
    }
    return test_summary();
}
