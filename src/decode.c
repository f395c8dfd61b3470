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
    case 0x00: case 0x01: return PSXGTE_I_PICK(PSXGTE_I_HAVE_rtps, psxgte_i_spec_rtps, NULL);
    case 0x06: return PSXGTE_I_PICK(PSXGTE_I_HAVE_nclip, psxgte_i_spec_nclip, NULL);
    case 0x0C: return PSXGTE_I_PICK(PSXGTE_I_HAVE_op, psxgte_i_spec_op, NULL);
    case 0x10: return PSXGTE_I_PICK(PSXGTE_I_HAVE_dpcs, psxgte_i_spec_dpcs, NULL);
    case 0x11: return PSXGTE_I_PICK(PSXGTE_I_HAVE_intpl, psxgte_i_spec_intpl, NULL);
    case 0x13: return PSXGTE_I_PICK(PSXGTE_I_HAVE_ncds, psxgte_i_spec_ncds, NULL);
    case 0x14: return PSXGTE_I_PICK(PSXGTE_I_HAVE_cdp, psxgte_i_spec_cdp, NULL);
    case 0x16: return PSXGTE_I_PICK(PSXGTE_I_HAVE_ncdt, psxgte_i_spec_ncdt, NULL);
    case 0x1A: case 0x29: return PSXGTE_I_PICK(PSXGTE_I_HAVE_dcpl, psxgte_i_spec_dcpl, NULL);
    case 0x1B: return PSXGTE_I_PICK(PSXGTE_I_HAVE_nccs, psxgte_i_spec_nccs, NULL);
    case 0x1C: return PSXGTE_I_PICK(PSXGTE_I_HAVE_cc, psxgte_i_spec_cc, NULL);
    case 0x1E: return PSXGTE_I_PICK(PSXGTE_I_HAVE_ncs, psxgte_i_spec_ncs, NULL);
    case 0x20: return PSXGTE_I_PICK(PSXGTE_I_HAVE_nct, psxgte_i_spec_nct, NULL);
    case 0x28: return PSXGTE_I_PICK(PSXGTE_I_HAVE_sqr, psxgte_i_spec_sqr, NULL);
    case 0x2A: return PSXGTE_I_PICK(PSXGTE_I_HAVE_dpct, psxgte_i_spec_dpct, NULL);
    case 0x2D: return PSXGTE_I_PICK(PSXGTE_I_HAVE_avsz3, psxgte_i_spec_avsz3, NULL);
    case 0x2E: return PSXGTE_I_PICK(PSXGTE_I_HAVE_avsz4, psxgte_i_spec_avsz4, NULL);
    case 0x30: return PSXGTE_I_PICK(PSXGTE_I_HAVE_rtpt, psxgte_i_spec_rtpt, NULL);
    case 0x3D: return PSXGTE_I_PICK(PSXGTE_I_HAVE_gpf, psxgte_i_spec_gpf, NULL);
    case 0x3E: return PSXGTE_I_PICK(PSXGTE_I_HAVE_gpl, psxgte_i_spec_gpl, NULL);
    case 0x3F: return PSXGTE_I_PICK(PSXGTE_I_HAVE_ncct, psxgte_i_spec_ncct, NULL);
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
#if PSXGTE_HAVE_MVMVA
    if (op == PSXGTE_OP_MVMVA && t <= PSXGTE_TIER_PRECISE)
        d.run = psxgte_i_mvmva_variants[t == PSXGTE_TIER_NOFLAGS][(command >> 13) & 63u];
#endif
#if !defined(PSXGTE_NO_DECODE_SPECIALISED)
    const psxgte_handler(*spec)[4] = spec_of(op);
    if (spec && t <= PSXGTE_TIER_NOFLAGS)
        d.run = spec[t][PSXGTE_CMD_SF(command) << 1 | PSXGTE_CMD_LM(command)];
#endif
    d.command = command;
    d.cycles = psxgte_command_cycles(command);
    return d;
}
