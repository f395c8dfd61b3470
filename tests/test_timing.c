/*
 * Timing helper: busy-until bookkeeping, stalls of reads and of a command
 * issued while another runs, idle gaps, and the cycle count of every opcode.
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

int main(void)
{
    psxgte_timing t;
    psxgte_timing_reset(&t);
    CHECK(t.busy_until == 0, "reset");
    CHECK(psxgte_timing_stall(&t, 0) == 0 && psxgte_timing_stall(&t, 1000) == 0, "idle");

    /* RTPT (23 cycles) issued at 100: results at 123. */
    uint64_t rtpt = PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0);
    CHECK(psxgte_timing_issue(&t, 100, (uint32_t)rtpt) == 123, "ready cycle");
    CHECK(t.busy_until == 123, "busy_until");
    CHECK(psxgte_timing_stall(&t, 101) == 22, "MFC2 right after: %u",
          (unsigned)psxgte_timing_stall(&t, 101));
    CHECK(psxgte_timing_stall(&t, 122) == 1, "one cycle early");
    CHECK(psxgte_timing_stall(&t, 123) == 0, "on time");
    CHECK(psxgte_timing_stall(&t, 500) == 0, "late");

    /* NCLIP (8) issued at 110 without charging the stall: it still starts
     * when RTPT ends. */
    CHECK(psxgte_timing_issue(&t, 110, PSXGTE_OP_NCLIP) == 131, "back-to-back");
    /* After an idle gap the next command starts when issued. */
    CHECK(psxgte_timing_issue(&t, 1000, PSXGTE_OP_AVSZ3) == 1005, "after a gap");

    /* Every opcode: ready = issue + psxgte_command_cycles; the field bits
     * and bits 25..31 do not matter. */
    for (uint32_t op = 0; op < 64; op++) {
        for (int i = 0; i < 8; i++) {
            uint32_t cmd = op | (test_rand() & ~0x3Fu);
            psxgte_timing_reset(&t);
            uint64_t now = test_rand();
            int cycles = psxgte_command_cycles(cmd);
            CHECK(cycles >= 1, "opcode %02x cycles %d", (unsigned)op, cycles);
            CHECK(psxgte_timing_issue(&t, now, cmd) == now + (uint64_t)cycles, "opcode %02x",
                  (unsigned)op);
            CHECK(psxgte_timing_stall(&t, now) == (uint32_t)cycles, "stall %02x", (unsigned)op);
        }
    }
    /* Every documented command's cycles, from the table of docs/gte-spec.md
     * section 6 (psx-spx's figures), and the two aliases of section 8. */
    static const struct {
        unsigned op;
        int cycles;
    } table[] = {
        {PSXGTE_OP_RTPS, 15}, {PSXGTE_OP_RTPT, 23},  {PSXGTE_OP_NCLIP, 8}, {PSXGTE_OP_AVSZ3, 5},
        {PSXGTE_OP_AVSZ4, 6}, {PSXGTE_OP_MVMVA, 8},  {PSXGTE_OP_SQR, 5},   {PSXGTE_OP_OP, 6},
        {PSXGTE_OP_NCS, 14},  {PSXGTE_OP_NCT, 30},   {PSXGTE_OP_NCCS, 17}, {PSXGTE_OP_NCCT, 39},
        {PSXGTE_OP_NCDS, 19}, {PSXGTE_OP_NCDT, 44},  {PSXGTE_OP_CC, 11},   {PSXGTE_OP_CDP, 13},
        {PSXGTE_OP_DCPL, 8},  {PSXGTE_OP_DPCS, 8},   {PSXGTE_OP_DPCT, 17}, {PSXGTE_OP_INTPL, 8},
        {PSXGTE_OP_GPF, 5},   {PSXGTE_OP_GPL, 5},    {0x00, 15},           {0x1A, 8},
    };
    for (size_t i = 0; i < sizeof table / sizeof table[0]; i++)
        if (psxgte_opcode_built(table[i].op))
            CHECK(psxgte_command_cycles(table[i].op | 0x1FFFFC0u) == table[i].cycles,
                  "opcode %02x: %d cycles, documented %d", table[i].op,
                  psxgte_command_cycles(table[i].op), table[i].cycles);

    /* A stall never wraps, however far apart the cycles are. */
    t.busy_until = UINT64_MAX;
    CHECK(psxgte_timing_stall(&t, 0) == UINT32_MAX, "huge stall saturates");
    return test_summary();
}
