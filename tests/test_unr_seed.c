/*
 * The fast divide's seed table (psxgte_i_unr_seed, indexed by (d >> 6) -
 * 0x200 of the normalised divisor d) against the UNR rule of
 * docs/gte-spec.md 4 E: u = UNR[(d - 0x7FC0) >> 7] + 0x101 with
 * UNR[i] = max(0, (0x40000 / (i + 0x100) + 1) / 2 - 0x101), for every d
 * from 0x8000 to 0xFFFF (every entry is read by 64 of them).
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

/* Internal to the library (src/internal.h); this program links it statically. */
extern const uint16_t psxgte_i_unr_seed[512];

int main(void)
{
    for (uint32_t d = 0x8000; d <= 0xFFFF; d++) {
        int32_t i = (int32_t)(d - 0x7FC0) >> 7;
        int32_t unr = (0x40000 / (i + 0x100) + 1) / 2 - 0x101;
        uint32_t want = (uint32_t)(unr < 0 ? 0 : unr) + 0x101;
        uint32_t got = psxgte_i_unr_seed[(d >> 6) - 0x200];
        CHECK(got == want, "d 0x%04X: seed 0x%03X, expected 0x%03X", (unsigned)d, (unsigned)got,
              (unsigned)want);
    }
    return test_summary();
}
