/*
 * Declarations shared between the library's source files (not installed).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_INTERNAL_H
#define PSXGTE_INTERNAL_H

#include "arith.h"

#define PSXGTE_INTERNAL __attribute__((visibility("hidden")))

typedef void (*psxgte_handler)(psxgte_state *s, uint32_t cmd);

/* Modes a command body is compiled for (compile-time constants, so each
 * instantiation keeps only the work its tier needs). */
#define MODE_FLAGS 1u   /* compute and store FLAG */
#define MODE_PRECISE 2u /* record the unrounded colour of every push */

/* One handler per command and tier: exact, no flags (_nf), precise (_pr). */
#define PSXGTE_DECLARE_CMD(name)                                              \
    PSXGTE_INTERNAL void psxgte_i_##name(psxgte_state *s, uint32_t cmd);      \
    PSXGTE_INTERNAL void psxgte_i_##name##_nf(psxgte_state *s, uint32_t cmd); \
    PSXGTE_INTERNAL void psxgte_i_##name##_pr(psxgte_state *s, uint32_t cmd);

/* geometry.c */
PSXGTE_DECLARE_CMD(rtps)
PSXGTE_DECLARE_CMD(rtpt)
PSXGTE_DECLARE_CMD(nclip)
PSXGTE_DECLARE_CMD(avsz3)
PSXGTE_DECLARE_CMD(avsz4)
PSXGTE_DECLARE_CMD(mvmva)
PSXGTE_DECLARE_CMD(sqr)
PSXGTE_DECLARE_CMD(op)
/* lighting.c */
PSXGTE_DECLARE_CMD(ncs)
PSXGTE_DECLARE_CMD(nct)
PSXGTE_DECLARE_CMD(nccs)
PSXGTE_DECLARE_CMD(ncct)
PSXGTE_DECLARE_CMD(ncds)
PSXGTE_DECLARE_CMD(ncdt)
PSXGTE_DECLARE_CMD(cc)
PSXGTE_DECLARE_CMD(cdp)
PSXGTE_DECLARE_CMD(dcpl)
PSXGTE_DECLARE_CMD(dpcs)
PSXGTE_DECLARE_CMD(dpct)
PSXGTE_DECLARE_CMD(intpl)
PSXGTE_DECLARE_CMD(gpf)
PSXGTE_DECLARE_CMD(gpl)
/* dispatch.c */
PSXGTE_DECLARE_CMD(unknown)

/* dispatch.c: handlers indexed by tier, then opcode. */
PSXGTE_INTERNAL extern const psxgte_handler psxgte_i_tables[PSXGTE_NUM_TIERS][64];

/* geometry.c: MVMVA handlers by command bits 13..18 (mx, v, cv); row 0
 * computes FLAG (exact and precise tiers), row 1 does not. */
PSXGTE_INTERNAL extern const psxgte_handler psxgte_i_mvmva_variants[2][64];

/* Emit the per-tier entry points of an always-inline body
 * `name##_body(s, cmd, mode)`. */
#define PSXGTE_DEFINE_CMD(name)                                               \
    void psxgte_i_##name(psxgte_state *s, uint32_t cmd)                       \
    {                                                                         \
        name##_body(s, cmd, MODE_FLAGS);                                      \
    }                                                                         \
    void psxgte_i_##name##_nf(psxgte_state *s, uint32_t cmd)                  \
    {                                                                         \
        name##_body(s, cmd, 0);                                               \
    }                                                                         \
    void psxgte_i_##name##_pr(psxgte_state *s, uint32_t cmd)                  \
    {                                                                         \
        name##_body(s, cmd, MODE_FLAGS | MODE_PRECISE);                       \
    }

/* Shift amount selected by sf. */
PSXGTE_INLINE unsigned cmd_sh(uint32_t cmd)
{
    return PSXGTE_CMD_SF(cmd) * 12u;
}

/* Store the accumulated FLAG at the end of a command (exact tier only). */
PSXGTE_INLINE void store_flag(psxgte_state *s, uint32_t fl, unsigned mode)
{
    if (mode & MODE_FLAGS)
        s->reg[PSXGTE_FLAG] = flag_final(fl);
}

#endif
