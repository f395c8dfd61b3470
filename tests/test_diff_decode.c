/*
 * Decode-once and batch paths against psxgte_execute: every opcode and
 * field combination in all four tiers on random states (decoded), the
 * MVMVA field resolution of the decoder, and batches
 * of lighting commands (and RTPT + NCDT triangles) against the same
 * writes, commands and reads done one by one, outputs and final state.
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

static void check_decoded(test_rng *r, unsigned long states)
{
    for (unsigned op = 0; op < 64; op++) {
        for (unsigned long k = 0; k < states; k++) {
            unsigned f = (unsigned)(k % 256);
            uint32_t cmd = PSXGTE_CMD(op, f & 1, f >> 1, f >> 3, f >> 5, f >> 7);
            if (test_rng_below(r, 8) == 0)
                cmd |= test_rng_u32(r) & ~0x000FE43Fu;
            psxgte_state base;
            test_gen_state(r, &base);
            for (unsigned t = 0; t < PSXGTE_NUM_TIERS; t++) {
                psxgte_state a = base, b = base;
                int ca = psxgte_execute_tier(&a, cmd, (psxgte_tier)t);
                psxgte_decoded d = psxgte_decode(cmd, (psxgte_tier)t);
                int cb = psxgte_run_decoded(&b, &d);
                CHECK(ca == cb && test_same_state(&a, &b), "decoded cmd=0x%07X tier=%u",
                      (unsigned)cmd, t);
            }
        }
    }
}

/* Decoding resolves MVMVA to the handler of its mx, v and cv in every
 * bit-exact tier (docs/api.md): as many distinct handlers over the 64
 * field combinations in each of them, more than one. Results alone cannot
 * show this (the generic handler computes the same registers). */
static unsigned mvmva_handlers(psxgte_tier t)
{
    psxgte_decoded d[64];
    unsigned distinct = 0;
    for (unsigned f = 0; f < 64; f++) {
        d[f] = psxgte_decode(PSXGTE_OP_MVMVA | f << 13 | 1u << 19, t);
        unsigned g = 0;
        while (g < f && d[g].run != d[f].run)
            g++;
        distinct += g == f;
    }
    return distinct;
}

/* sf and lm built into the handler in the exact and no-flags tiers: over
 * every opcode's four sf/lm combinations, as many distinct handlers in
 * both, and more than one per opcode somewhere. */
static unsigned sf_lm_handlers(psxgte_tier t)
{
    unsigned distinct = 0;
    for (unsigned op = 0; op < 64; op++) {
        if (op == PSXGTE_OP_MVMVA)
            continue;
        psxgte_decoded d[4];
        for (unsigned f = 0; f < 4; f++) {
            d[f] = psxgte_decode(PSXGTE_CMD(op, f >> 1, 0, 0, 0, f & 1), t);
            unsigned g = 0;
            while (g < f && d[g].run != d[f].run)
                g++;
            distinct += g == f;
        }
    }
    return distinct;
}

static void check_mvmva_resolved(void)
{
    /* Without the specialised handlers (PSXGTE_DECODE_SPECIALISED=OFF)
     * sf and lm are decoded at run time. */
    unsigned exact_sf = sf_lm_handlers(PSXGTE_TIER_EXACT);
    if (PSXGTE_TEST_SPECIALISED)
        CHECK(exact_sf > 63, "sf/lm: %u handlers for 63 opcodes", exact_sf);
    CHECK_EQ(sf_lm_handlers(PSXGTE_TIER_NOFLAGS), exact_sf);
    if (!psxgte_opcode_built(PSXGTE_OP_MVMVA))
        return;
    unsigned exact = mvmva_handlers(PSXGTE_TIER_EXACT);
    CHECK(exact > 1, "MVMVA decodes to %u handler(s) in the exact tier", exact);
    CHECK_EQ(mvmva_handlers(PSXGTE_TIER_NOFLAGS), exact);
    CHECK_EQ(mvmva_handlers(PSXGTE_TIER_PRECISE), exact);
}

typedef struct batch_case {
    const char *name;
    uint32_t c1, c2;
    int two;
    unsigned n_in;
    uint8_t in[12];
    unsigned n_out;
    uint8_t out[8];
} batch_case;

static const batch_case cases[] = {
    {"NCDS", 0x0E80413, 0, 0, 2, {PSXGTE_VXY0, PSXGTE_VZ0}, 2, {PSXGTE_RGB2, PSXGTE_FLAG}},
    {"NCCS", 0x108041B, 0, 0, 2, {PSXGTE_VXY0, PSXGTE_VZ0}, 2, {PSXGTE_RGB2, PSXGTE_FLAG}},
    {"NCS", 0x0C8041E, 0, 0, 2, {PSXGTE_VXY0, PSXGTE_VZ0}, 1, {PSXGTE_RGB2}},
    {"NCDT", 0x0F80416, 0, 0, 6,
     {PSXGTE_VXY0, PSXGTE_VZ0, PSXGTE_VXY1, PSXGTE_VZ1, PSXGTE_VXY2, PSXGTE_VZ2}, 4,
     {PSXGTE_RGB0, PSXGTE_RGB1, PSXGTE_RGB2, PSXGTE_FLAG}},
    {"CC", 0x138041C, 0, 0, 3, {PSXGTE_IR1, PSXGTE_IR2, PSXGTE_IR3}, 2, {PSXGTE_RGB2, PSXGTE_FLAG}},
    {"CDP", 0x1280414, 0, 0, 3, {PSXGTE_IR1, PSXGTE_IR2, PSXGTE_IR3}, 2,
     {PSXGTE_RGB2, PSXGTE_FLAG}},
    {"RTPT+NCDT", 0x0280030, 0x0F80416, 1, 12,
     {PSXGTE_VXY0, PSXGTE_VZ0, PSXGTE_VXY1, PSXGTE_VZ1, PSXGTE_VXY2, PSXGTE_VZ2, PSXGTE_RT11RT12,
      PSXGTE_RT22RT23, PSXGTE_L11L12, PSXGTE_L22L23, PSXGTE_IR0, PSXGTE_RGBC},
     8,
     {PSXGTE_SXY0, PSXGTE_SXY1, PSXGTE_SXY2, PSXGTE_SZ3, PSXGTE_RGB0, PSXGTE_RGB1, PSXGTE_RGB2,
      PSXGTE_FLAG}},
};

static void check_batches(test_rng *r, unsigned rounds)
{
    enum { MAXN = 64 };
    static uint32_t in[MAXN * 12], out[MAXN * 8], want[MAXN * 8];
    for (unsigned round = 0; round < rounds; round++) {
        for (size_t c = 0; c < sizeof cases / sizeof cases[0]; c++) {
            const batch_case *bc = &cases[c];
            psxgte_state base;
            test_gen_state(r, &base);
            size_t n = test_rng_below(r, MAXN + 1);
            uint32_t w[64];
            for (size_t e = 0; e < n; e++) {
                test_gen_words(r, w);
                for (unsigned i = 0; i < bc->n_in; i++)
                    in[e * bc->n_in + i] = w[bc->in[i]];
            }
            for (unsigned t = 0; t < PSXGTE_NUM_TIERS; t++) {
                psxgte_state a = base, b = base;
                psxgte_set_tier(&a, (psxgte_tier)t);
                psxgte_set_tier(&b, (psxgte_tier)t);
                for (size_t e = 0; e < n; e++) {
                    for (unsigned i = 0; i < bc->n_in; i++)
                        psxgte_write(&a, bc->in[i], in[e * bc->n_in + i]);
                    psxgte_execute(&a, bc->c1);
                    if (bc->two)
                        psxgte_execute(&a, bc->c2);
                    for (unsigned i = 0; i < bc->n_out; i++)
                        want[e * bc->n_out + i] = psxgte_read(&a, bc->out[i]);
                }
                psxgte_batch batch = {bc->c1, bc->c2, bc->two, bc->n_in, bc->in,
                                      bc->n_out, bc->out};
                psxgte_run_batch(&b, &batch, n, in, out);
                CHECK(test_same_state(&a, &b) &&
                          memcmp(out, want, n * bc->n_out * sizeof out[0]) == 0,
                      "batch %s n=%zu tier=%u", bc->name, n, t);
            }
        }
    }
}

int main(int argc, char **argv)
{
    unsigned long states = argc > 1 ? strtoul(argv[1], NULL, 10) : 4000;
    test_rng r = {0x4445434F44452D31ull};
    check_mvmva_resolved();
    check_decoded(&r, states);
    check_batches(&r, (unsigned)(states / 10 + 1));
    return test_summary();
}
