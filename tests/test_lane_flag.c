/*
 * The FLAG translation table of the SSE2 lane helpers (psxgte_i_lane_flag,
 * indexed by the clean-lane mask of x86/sse2_lanes.h vstore_flag: bit c for
 * IR(c+1) clean, bit 4+c for colour channel c clean, bits 3 and 7 from the
 * unused fourth lane) against the FLAG layout of docs/gte-spec.md 2.3.
 * The unused lane holds whatever the neighbouring registers put there, so
 * bits 3 and 7 take all four values in practice and every one of the 256
 * entries is read: each must be the same function of bits 0-2 and 4-6.
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

/* Internal to the library (src/internal.h); this program links it statically. */
extern const uint32_t psxgte_i_lane_flag[256];

int main(void)
{
    /* docs/gte-spec.md 2.3: IR1/IR2/IR3 limited = bits 24/23/22, colour
     * R/G/B limited = bits 21/20/19; bit 31 = OR of bits 30-23 and 18-13 */
    static const uint32_t ir_bit[3] = {1u << 24, 1u << 23, 1u << 22};
    static const uint32_t colour_bit[3] = {1u << 21, 1u << 20, 1u << 19};
    const uint32_t error_summary = 0x7F87E000u;
    for (unsigned m = 0; m < 256; m++) {
        uint32_t want = 0;
        for (unsigned c = 0; c < 3; c++) {
            if (!(m >> c & 1))
                want |= ir_bit[c];
            if (!(m >> (4 + c) & 1))
                want |= colour_bit[c];
        }
        if (want & error_summary)
            want |= 1u << 31;
        CHECK(psxgte_i_lane_flag[m] == want, "mask 0x%02X: FLAG 0x%08X, expected 0x%08X", m,
              (unsigned)psxgte_i_lane_flag[m], (unsigned)want);
    }
    return test_summary();
}
