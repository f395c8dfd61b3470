/*
 * The UNR divide of RTPS and RTPT against docs/gte-spec.md 4 E, written out
 * here from the spec: for every SZ3 from 0 to 0xFFFF and, for each, H at
 * the rounding edge (the low 16 bits of n * d at 0x7FFF and 0x8000, where
 * + 0x8000 carries or not), just below and at 2 * SZ3, and a few others.
 * With V = 0, RT = 0, TR = (0, 0, SZ3), DQA = 1 and DQB = 0, MAC0 is the
 * quotient itself. Every tier with the exact divide (exact, noflags,
 * precise), with sf = 1 (the fast bodies) and with sf = 0 and TRX =
 * 0x7FFFFFFF, too large for their 44-bit argument, so that the tiers with
 * FLAG run the step-by-step body (exact_geometry.h) instead. Then the
 * divider's seed table (psxgte_i_unr_seed, indexed by (d >> 6) - 0x200 of
 * the normalised divisor d) against the UNR rule for every d from 0x8000
 * to 0xFFFF.
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

/* Internal to the library (src/internal.h); this program links it statically. */
extern const uint16_t psxgte_i_unr_seed[512];

static uint32_t unr(uint32_t i)
{
    int32_t v = (0x40000 / (int32_t)(i + 0x100) + 1) / 2 - 0x101;
    return v < 0 ? 0u : (uint32_t)v;
}

/* The normalised divisor's reciprocal d of 4 E, and the shift s. */
static uint64_t reciprocal(uint32_t z, unsigned *s)
{
    unsigned shift = 0;
    while (!(z & (0x8000u >> shift)))
        shift++;
    uint64_t d = (uint64_t)z << shift;
    uint64_t u = unr((uint32_t)(d - 0x7FC0) >> 7) + 0x101;
    d = (0x2000080 - d * u) >> 8;
    d = (0x80 + d * u) >> 8;
    *s = shift;
    return d;
}

static uint32_t quotient(uint32_t h, uint32_t z)
{
    if (h >= 2 * z)
        return 0x1FFFF;
    unsigned s;
    uint64_t d = reciprocal(z, &s);
    uint64_t q = (((uint64_t)h << s) * d + 0x8000) >> 16;
    return q > 0x1FFFF ? 0x1FFFFu : (uint32_t)q;
}

/* h with (h * d) mod 2^16 = want, for odd d (d's inverse by Newton). */
static uint32_t h_for_low_bits(uint64_t d, uint32_t want)
{
    uint32_t inv = (uint32_t)d;
    for (int i = 0; i < 4; i++)
        inv *= 2u - (uint32_t)d * inv;
    return (want * inv) & 0xFFFFu;
}

static void check(psxgte_state *s, uint32_t cmd, uint32_t h, uint32_t z, const char *tier)
{
    psxgte_write(s, PSXGTE_TRX, cmd & 0x80000u ? 0u : 0x7FFFFFFFu);
    psxgte_write(s, PSXGTE_H, h);
    psxgte_write(s, PSXGTE_TRZ, z);
    psxgte_execute(s, cmd);
    uint32_t got = psxgte_read(s, PSXGTE_MAC0), want = quotient(h, z);
    CHECK(got == want, "%s 0x%07X: H 0x%04X / SZ3 0x%04X: quotient 0x%05X, expected 0x%05X", tier,
          (unsigned)cmd, (unsigned)h, (unsigned)z, (unsigned)got, (unsigned)want);
}

int main(void)
{
    static const psxgte_tier tiers[] = {PSXGTE_TIER_EXACT, PSXGTE_TIER_NOFLAGS,
                                        PSXGTE_TIER_PRECISE};
    static const char *const names[] = {"exact", "noflags", "precise"};
    /* RTPS and RTPT, sf = 1 and sf = 0 */
    static const uint32_t cmds[] = {0x0180001u, 0x0280030u, 0x0100001u, 0x0200030u};
    test_rng r = {0x554E522D44495631ull};
    for (unsigned t = 0; t < 3; t++) {
        if (!psxgte_tier_built(tiers[t]))
            continue;
        for (unsigned c = 0; c < 4; c++) {
            if (!psxgte_opcode_built(cmds[c] & 0x3Fu))
                continue;
            psxgte_state s;
            psxgte_reset(&s);
            psxgte_set_tier(&s, tiers[t]);
            psxgte_write(&s, PSXGTE_DQA, 1);
            for (uint32_t z = 0; z <= 0xFFFF; z++) {
                uint32_t hs[7], n = 0;
                hs[n++] = test_rng_below(&r, 0x10000);
                hs[n++] = 0;
                if (z) {
                    unsigned sh;
                    uint64_t d = reciprocal(z, &sh);
                    if (2 * z - 1 <= 0xFFFF)
                        hs[n++] = 2 * z - 1;
                    if (2 * z <= 0xFFFF)
                        hs[n++] = 2 * z;
                    if (sh == 0 && (d & 1)) { /* n = h: both sides of the carry */
                        hs[n++] = h_for_low_bits(d, 0x7FFF);
                        hs[n++] = h_for_low_bits(d, 0x8000);
                    }
                }
                for (uint32_t i = 0; i < n; i++)
                    check(&s, cmds[c], hs[i], z, names[t]);
            }
        }
    }
    for (uint32_t d = 0x8000; d <= 0xFFFF; d++) {
        uint32_t want = unr((d - 0x7FC0) >> 7) + 0x101;
        uint32_t got = psxgte_i_unr_seed[(d >> 6) - 0x200];
        CHECK(got == want, "d 0x%04X: seed 0x%03X, expected 0x%03X", (unsigned)d, (unsigned)got,
              (unsigned)want);
    }
    return test_summary();
}
