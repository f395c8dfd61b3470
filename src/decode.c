/*
 * Decode once: a command word becomes a handler specialised for its fields.
 * SPDX-License-Identifier: MIT
 */
#include "internal.h"

psxgte_decoded psxgte_decode(uint32_t command, psxgte_tier tier)
{
    psxgte_decoded d;
    unsigned t = (unsigned)tier < PSXGTE_NUM_TIERS ? (unsigned)tier : PSXGTE_TIER_EXACT;
    command &= 0x1FFFFFFu;
    d.run = psxgte_i_tables[t][command & 0x3Fu];
    d.command = command;
    d.cycles = psxgte_command_cycles(command);
    return d;
}
