/*
 * Decode once: a command word becomes the handler for its opcode and tier
 * with the field dispatch already done (MVMVA: the handler of its mx, v
 * and cv; sf and lm are two instructions at run time).
 * SPDX-License-Identifier: MIT
 */
#include "internal.h"

psxgte_decoded psxgte_decode(uint32_t command, psxgte_tier tier)
{
    psxgte_decoded d;
    unsigned t = (unsigned)tier < PSXGTE_NUM_TIERS ? (unsigned)tier : PSXGTE_TIER_EXACT;
    command &= 0x1FFFFFFu;
    unsigned op = command & 0x3Fu;
    d.run = psxgte_i_tables[t][op];
    if (op == PSXGTE_OP_MVMVA && t <= PSXGTE_TIER_PRECISE)
        d.run = psxgte_i_mvmva_variants[t == PSXGTE_TIER_NOFLAGS][(command >> 13) & 63u];
    d.command = command;
    d.cycles = psxgte_command_cycles(command);
    return d;
}
