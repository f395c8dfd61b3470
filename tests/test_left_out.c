/*
 * A library built with -DPSXGTE_FLOAT_TIER=OFF -DPSXGTE_BATCH=OFF and a few
 * commands (PSXGTE_EXPECTED_COMMANDS): what is left out says so and changes
 * nothing, what is in still runs.
 *  - the float tier: every opcode, by every entry point (psxgte_execute on
 *    a state set to it, psxgte_execute_tier, psxgte_cop2, psxgte_decode),
 *    returns PSXGTE_NOT_BUILT and leaves the whole state as it was;
 *    psxgte_tier_built says which tiers are there;
 *  - the batches: psxgte_light_batch and psxgte_triangle_batch return
 *    PSXGTE_BATCH_NOT_BUILT for every word and change nothing, no SIMD
 *    implementation is available, psxgte_run_batch still runs;
 *  - the other tiers run the built commands (their cycle counts), and the
 *    left-out commands are not built in them either.
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

/* A state with every register drawn at random. */
static void random_state(test_rng *r, psxgte_state *s)
{
    psxgte_reset(s);
    for (unsigned i = 0; i < 64; i++)
        psxgte_set_raw(s, i, test_rng_word(r));
}

int main(void)
{
    test_rng r = {0x4C4546544F555431ull};
    CHECK(!strcmp(psxgte_commands_built(), PSXGTE_EXPECTED_COMMANDS),
          "commands built: '%s', expected '%s'", psxgte_commands_built(),
          PSXGTE_EXPECTED_COMMANDS);
    for (int t = -1; t <= PSXGTE_NUM_TIERS; t++)
        CHECK(psxgte_tier_built((psxgte_tier)t) ==
                  (t >= PSXGTE_TIER_EXACT && t <= PSXGTE_TIER_PRECISE),
              "psxgte_tier_built(%d)", t);

    unsigned built = 0;
    for (unsigned k = 0; k < 4096; k++) {
        uint32_t cmd = test_rng_u32(&r) & 0x1FFFFFFu;
        unsigned op = cmd & 0x3Fu;
        if (k < 64) /* every opcode at least once */
            cmd = (cmd & ~0x3Fu) | (op = k);
        psxgte_state s, a;
        random_state(&r, &s);

        /* the float tier, four ways in */
        a = s;
        CHECK(psxgte_execute_tier(&a, cmd, PSXGTE_TIER_FLOAT) == PSXGTE_NOT_BUILT &&
                  test_same_state(&a, &s),
              "execute_tier float 0x%07X", (unsigned)cmd);
        a = s;
        psxgte_set_tier(&a, PSXGTE_TIER_FLOAT);
        psxgte_state f = a;
        CHECK(psxgte_execute(&a, cmd) == PSXGTE_NOT_BUILT && test_same_state(&a, &f),
              "execute on a float state 0x%07X", (unsigned)cmd);
        uint32_t gpr = 0x12345678u;
        CHECK(psxgte_cop2(&a, 0x4A000000u | cmd, &gpr) == PSXGTE_NOT_BUILT &&
                  test_same_state(&a, &f) && gpr == 0x12345678u,
              "cop2 on a float state 0x%07X", (unsigned)cmd);
        psxgte_decoded d = psxgte_decode(cmd, PSXGTE_TIER_FLOAT);
        a = s;
        CHECK(psxgte_run_decoded(&a, &d) == PSXGTE_NOT_BUILT && test_same_state(&a, &s),
              "decoded float 0x%07X", (unsigned)cmd);

        /* the exact tier: what psxgte_command_cycles says, the left-out
         * commands included (PSXGTE_NOT_BUILT, nothing changed) */
        a = s;
        int cycles = psxgte_execute_tier(&a, cmd, PSXGTE_TIER_EXACT);
        CHECK(cycles == psxgte_command_cycles(cmd), "exact 0x%07X: %d cycles", (unsigned)cmd,
              cycles);
        if (!psxgte_opcode_built(op))
            CHECK(test_same_state(&a, &s), "left-out 0x%07X changed the state", (unsigned)cmd);
        else if (psxgte_opcode_name(op))
            built++;

        /* the batches */
        uint32_t in[12 * 4] = {0}, rgb[3 * 4], g[7 * 4], fl[4];
        for (unsigned i = 0; i < 12 * 4; i++)
            in[i] = test_rng_word(&r);
        for (unsigned impl = PSXGTE_BATCH_AUTO; impl <= PSXGTE_BATCH_NEON; impl++) {
            a = s;
            CHECK(psxgte_light_batch(&a, cmd, 4, in, rgb, fl, (psxgte_batch_impl)impl) ==
                          PSXGTE_BATCH_NOT_BUILT &&
                      test_same_state(&a, &s),
                  "light batch 0x%07X impl %u", (unsigned)cmd, impl);
            CHECK(psxgte_triangle_batch(&a, PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0), cmd, 4, in, g, rgb, fl,
                                        (psxgte_batch_impl)impl) == PSXGTE_BATCH_NOT_BUILT &&
                      test_same_state(&a, &s),
                  "triangle batch 0x%07X impl %u", (unsigned)cmd, impl);
        }
    }
    CHECK(built > 0, "no built command was run");
    for (unsigned impl = PSXGTE_BATCH_AUTO; impl <= PSXGTE_BATCH_NEON; impl++)
        CHECK(psxgte_batch_impl_available((psxgte_batch_impl)impl) ==
                  (impl == PSXGTE_BATCH_AUTO || impl == PSXGTE_BATCH_SCALAR),
              "psxgte_batch_impl_available(%u)", impl);

    /* psxgte_run_batch is not one of the batches left out */
    static const uint8_t regs_in[2] = {PSXGTE_IR1, PSXGTE_IR2}, regs_out[1] = {PSXGTE_MAC1};
    psxgte_batch b = {PSXGTE_CMD(PSXGTE_OP_SQR, 1, 0, 0, 0, 0), 0, 0, 2, regs_in, 1, regs_out};
    uint32_t rin[2] = {0x40, 0x20}, rout[1] = {0};
    psxgte_state s;
    psxgte_reset(&s);
    psxgte_run_batch(&s, &b, 1, rin, rout);
    CHECK(rout[0] == (psxgte_opcode_built(PSXGTE_OP_SQR) ? 1u : 0u),
          "run_batch SQR: MAC1 %08x", (unsigned)rout[0]);
    return test_summary();
}
