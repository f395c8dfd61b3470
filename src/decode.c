/*
 * Decode once: a command word becomes the handler for its opcode and tier
 * with the field decoding already done: sf and lm built into the handler
 * (exact and no-flags tiers), MVMVA resolved to the handler of its mx, v
 * and cv. The precise tier (and any later tier) uses the tier table.
 * SPDX-License-Identifier: MIT
 */
#include "internal.h"

#if !defined(PSXGTE_NO_DECODE_SPECIALISED)
/* The sf/lm variants of an opcode, or NULL. */
static const psxgte_handler (*spec_of(unsigned op))[4]
{
    switch (op) {
    case 0x00: case 0x01: return psxgte_i_spec_rtps;
    case 0x06: return psxgte_i_spec_nclip;
    case 0x0C: return psxgte_i_spec_op;
    case 0x10: return psxgte_i_spec_dpcs;
    case 0x11: return psxgte_i_spec_intpl;
    case 0x13: return psxgte_i_spec_ncds;
    case 0x14: return psxgte_i_spec_cdp;
    case 0x16: return psxgte_i_spec_ncdt;
    case 0x1A: case 0x29: return psxgte_i_spec_dcpl;
    case 0x1B: return psxgte_i_spec_nccs;
    case 0x1C: return psxgte_i_spec_cc;
    case 0x1E: return psxgte_i_spec_ncs;
    case 0x20: return psxgte_i_spec_nct;
    case 0x28: return psxgte_i_spec_sqr;
    case 0x2A: return psxgte_i_spec_dpct;
    case 0x2D: return psxgte_i_spec_avsz3;
    case 0x2E: return psxgte_i_spec_avsz4;
    case 0x30: return psxgte_i_spec_rtpt;
    case 0x3D: return psxgte_i_spec_gpf;
    case 0x3E: return psxgte_i_spec_gpl;
    case 0x3F: return psxgte_i_spec_ncct;
    default: return NULL;
    }
}
#endif

psxgte_decoded psxgte_decode(uint32_t command, psxgte_tier tier)
{
    psxgte_decoded d;
    unsigned t = (unsigned)tier < PSXGTE_NUM_TIERS ? (unsigned)tier : PSXGTE_TIER_EXACT;
    command &= 0x1FFFFFFu;
    unsigned op = command & 0x3Fu;
    d.run = psxgte_i_tables[t][op];
    if (op == PSXGTE_OP_MVMVA && t <= PSXGTE_TIER_PRECISE)
        d.run = psxgte_i_mvmva_variants[t == PSXGTE_TIER_NOFLAGS][(command >> 13) & 63u];
#if !defined(PSXGTE_NO_DECODE_SPECIALISED)
    const psxgte_handler(*spec)[4] = spec_of(op);
    if (spec && t <= PSXGTE_TIER_NOFLAGS)
        d.run = spec[t][PSXGTE_CMD_SF(command) << 1 | PSXGTE_CMD_LM(command)];
#endif
    d.command = command;
    d.cycles = psxgte_command_cycles(command);
    return d;
}
