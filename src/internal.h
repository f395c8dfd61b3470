/*
 * Declarations shared between the library's source files (not installed).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_INTERNAL_H
#define PSXGTE_INTERNAL_H

#include "arith.h"
#include "psxgte_config.h" /* PSXGTE_HAVE_<NAME>: generated from PSXGTE_COMMANDS */

#define PSXGTE_INTERNAL __attribute__((visibility("hidden")))

typedef void (*psxgte_handler)(psxgte_state *s, uint32_t cmd);

/* Modes a command body is compiled for (compile-time constants, so each
 * instantiation keeps only the work its tier needs). */
#define MODE_FLAGS 1u   /* compute and store FLAG */
#define MODE_PRECISE 2u /* record the unrounded colour of every push */

/* One handler per command and tier: exact, no flags (_nf), precise (_pr),
 * float (_fl, float_tier.c). */
#define PSXGTE_DECLARE_CMD(name)                                              \
    PSXGTE_INTERNAL void psxgte_i_##name(psxgte_state *s, uint32_t cmd);      \
    PSXGTE_INTERNAL void psxgte_i_##name##_nf(psxgte_state *s, uint32_t cmd); \
    PSXGTE_INTERNAL void psxgte_i_##name##_pr(psxgte_state *s, uint32_t cmd); \
    PSXGTE_INTERNAL void psxgte_i_##name##_fl(psxgte_state *s, uint32_t cmd);

/* Compile-time selection on a 0/1 macro (the PSXGTE_I_HAVE_<name> of
 * psxgte_config.h): PSXGTE_I_WHEN keeps its tokens only for 1, PSXGTE_I_UNLESS
 * only for 0, PSXGTE_I_PICK chooses one of two (comma-free) alternatives. Commands left out of PSXGTE_COMMANDS so leave no code. */
#define PSXGTE_I_WHEN(c, ...) PSXGTE_I_WHEN_(c, __VA_ARGS__)
#define PSXGTE_I_WHEN_(c, ...) PSXGTE_I_WHEN_##c(__VA_ARGS__)
#define PSXGTE_I_WHEN_1(...) __VA_ARGS__
#define PSXGTE_I_WHEN_0(...)
#define PSXGTE_I_UNLESS(c, ...) PSXGTE_I_UNLESS_(c, __VA_ARGS__)
#define PSXGTE_I_UNLESS_(c, ...) PSXGTE_I_UNLESS_##c(__VA_ARGS__)
#define PSXGTE_I_UNLESS_1(...)
#define PSXGTE_I_UNLESS_0(...) __VA_ARGS__
#define PSXGTE_I_PICK(c, a, b) PSXGTE_I_PICK_(c, a, b)
#define PSXGTE_I_PICK_(c, a, b) PSXGTE_I_PICK_##c(a, b)
#define PSXGTE_I_PICK_1(a, b) a
#define PSXGTE_I_PICK_0(a, b) b
#define PSXGTE_I_HAVE_unknown 1

/* Cycle counts, returned by the handlers of psxgte_execute (dispatch.c
 * checks its cycle table against them). */
#define PSXGTE_I_CYCLES_rtps 15
#define PSXGTE_I_CYCLES_rtpt 23
#define PSXGTE_I_CYCLES_nclip 8
#define PSXGTE_I_CYCLES_avsz3 5
#define PSXGTE_I_CYCLES_avsz4 6
#define PSXGTE_I_CYCLES_mvmva 8
#define PSXGTE_I_CYCLES_sqr 5
#define PSXGTE_I_CYCLES_op 6
#define PSXGTE_I_CYCLES_ncs 14
#define PSXGTE_I_CYCLES_nct 30
#define PSXGTE_I_CYCLES_nccs 17
#define PSXGTE_I_CYCLES_ncct 39
#define PSXGTE_I_CYCLES_ncds 19
#define PSXGTE_I_CYCLES_ncdt 44
#define PSXGTE_I_CYCLES_cc 11
#define PSXGTE_I_CYCLES_cdp 13
#define PSXGTE_I_CYCLES_dcpl 8
#define PSXGTE_I_CYCLES_dpcs 8
#define PSXGTE_I_CYCLES_dpct 17
#define PSXGTE_I_CYCLES_intpl 8
#define PSXGTE_I_CYCLES_gpf 5
#define PSXGTE_I_CYCLES_gpl 5
#define PSXGTE_I_CYCLES_unknown PSXGTE_UNKNOWN_CYCLES

/* A handler of psxgte_execute: runs the command and returns its cycle
 * count, so the entry is one indirect tail jump. */
typedef int (*psxgte_i_exec_fn)(psxgte_state *s, uint32_t cmd);

/* dispatch.c: psxgte_execute's handlers, indexed by PSXGTE_I_EXEC_INDEX
 * of the command and then by tier. The index is the opcode with lm in bit
 * 6 and sf in bit 7: one multiply moves bits 10 and 19 to 30 and 31 (the
 * cross products land in bits 22 and 39, below the shift or beyond 32
 * bits). */
#define PSXGTE_I_EXEC_INDEX(cmd)                                              \
    ((uint32_t)(((uint32_t)(cmd) & 0x80400u) * 0x101000u) >> 24 | ((uint32_t)(cmd) & 0x3Fu))
PSXGTE_INTERNAL extern const psxgte_i_exec_fn psxgte_i_exec[256][PSXGTE_NUM_TIERS];

#if defined(__GNUC__)
#  define PSXGTE_I_NOINLINE __attribute__((noinline))
#else
#  define PSXGTE_I_NOINLINE
#endif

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
/* geometry.c: MVMVA's psxgte_execute handlers (exact, no flags): a tail
 * jump to the handler of its mx, v and cv. */
PSXGTE_INTERNAL int psxgte_i_mvmva_x(psxgte_state *s, uint32_t cmd);
PSXGTE_INTERNAL int psxgte_i_mvmva_x_nf(psxgte_state *s, uint32_t cmd);

/* Emit the per-tier entry points of an always-inline body
 * `name##_body(s, cmd, mode)`, or nothing for a command not built. */
#define PSXGTE_DEFINE_CMD(name)                                               \
    PSXGTE_I_WHEN(PSXGTE_I_HAVE_##name, PSXGTE_DEFINE_CMD_(name))               \
    PSXGTE_I_UNLESS(PSXGTE_I_HAVE_##name, PSXGTE_SKIP_CMD_(name))
/* A left-out body is referenced only from an unused, never emitted stub:
 * no code and no unused-function warning. */
#if defined(__GNUC__)
#  define PSXGTE_I_UNUSED __attribute__((unused))
#else
#  define PSXGTE_I_UNUSED
#endif
#define PSXGTE_SKIP_CMD_(name)                                                \
    static void psxgte_i_skip_##name(void) PSXGTE_I_UNUSED;                   \
    static void psxgte_i_skip_##name(void) { (void)&name##_body; }
#define PSXGTE_DEFINE_CMD_(name)                                              \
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

/* Decode-once handlers with sf and lm fixed at compile time, for the exact
 * and no-flags tiers: psxgte_i_spec_NAME[flag-less][sf << 1 | lm]. The
 * handler ignores its command argument (the fields are built in). */
#if !defined(PSXGTE_NO_DECODE_SPECIALISED)
/* psxgte_i_NAME_sSL[_nf] is psxgte_execute's handler (it returns the cycle
 * count), NAME_spec_SL[_nf] the decoded one: a tail jump to it. */
#define PSXGTE_SPEC_VARIANT(name, op, sf, lm, sfx, mode)                      \
    PSXGTE_I_NOINLINE int psxgte_i_##name##_s##sf##lm##sfx(psxgte_state *s, uint32_t cmd) \
    {                                                                         \
        (void)cmd;                                                            \
        name##_body(s, PSXGTE_CMD(op, sf, 0, 0, 0, lm), mode);                \
        return PSXGTE_I_CYCLES_##name;                                        \
    }                                                                         \
    static void name##_spec_##sf##lm##sfx(psxgte_state *s, uint32_t cmd)     \
    {                                                                         \
        (void)psxgte_i_##name##_s##sf##lm##sfx(s, cmd);                       \
    }
#define PSXGTE_DEFINE_SPEC(name, op)                                          \
    PSXGTE_SPEC_VARIANT(name, op, 0, 0, , MODE_FLAGS)                         \
    PSXGTE_SPEC_VARIANT(name, op, 0, 1, , MODE_FLAGS)                         \
    PSXGTE_SPEC_VARIANT(name, op, 1, 0, , MODE_FLAGS)                         \
    PSXGTE_SPEC_VARIANT(name, op, 1, 1, , MODE_FLAGS)                         \
    PSXGTE_SPEC_VARIANT(name, op, 0, 0, _nf, 0)                               \
    PSXGTE_SPEC_VARIANT(name, op, 0, 1, _nf, 0)                               \
    PSXGTE_SPEC_VARIANT(name, op, 1, 0, _nf, 0)                               \
    PSXGTE_SPEC_VARIANT(name, op, 1, 1, _nf, 0)                               \
    PSXGTE_INTERNAL const psxgte_handler psxgte_i_spec_##name[2][4] = {       \
        {name##_spec_00, name##_spec_01, name##_spec_10, name##_spec_11},     \
        {name##_spec_00_nf, name##_spec_01_nf, name##_spec_10_nf, name##_spec_11_nf}};
#define PSXGTE_DECLARE_SPEC(name)                                             \
    PSXGTE_INTERNAL extern const psxgte_handler psxgte_i_spec_##name[2][4];   \
    PSXGTE_DECLARE_SPEC_EXEC(name, ) PSXGTE_DECLARE_SPEC_EXEC(name, _nf)
#define PSXGTE_DECLARE_SPEC_EXEC(name, sfx)                                   \
    PSXGTE_INTERNAL int psxgte_i_##name##_s00##sfx(psxgte_state *s, uint32_t cmd); \
    PSXGTE_INTERNAL int psxgte_i_##name##_s01##sfx(psxgte_state *s, uint32_t cmd); \
    PSXGTE_INTERNAL int psxgte_i_##name##_s10##sfx(psxgte_state *s, uint32_t cmd); \
    PSXGTE_INTERNAL int psxgte_i_##name##_s11##sfx(psxgte_state *s, uint32_t cmd);
/* Tier entry points that hand over to the variant of the command's sf and
 * lm: a tail jump, cheaper than the run-time field handling it saves. The
 * precise tier keeps the plain body. */
#define PSXGTE_SPEC_INDEX(cmd) (PSXGTE_CMD_SF(cmd) << 1 | PSXGTE_CMD_LM(cmd))
#define PSXGTE_DEFINE_CMD_SPEC(name, op)                                      \
    PSXGTE_I_WHEN(PSXGTE_I_HAVE_##name, PSXGTE_DEFINE_CMD_SPEC_(name, op))      \
    PSXGTE_I_UNLESS(PSXGTE_I_HAVE_##name, PSXGTE_SKIP_CMD_(name))
#define PSXGTE_DEFINE_CMD_SPEC_(name, op)                                     \
    PSXGTE_DEFINE_SPEC(name, op)                                              \
    void psxgte_i_##name(psxgte_state *s, uint32_t cmd)                       \
    {                                                                         \
        psxgte_i_spec_##name[0][PSXGTE_SPEC_INDEX(cmd)](s, cmd);              \
    }                                                                         \
    void psxgte_i_##name##_nf(psxgte_state *s, uint32_t cmd)                  \
    {                                                                         \
        psxgte_i_spec_##name[1][PSXGTE_SPEC_INDEX(cmd)](s, cmd);              \
    }                                                                         \
    void psxgte_i_##name##_pr(psxgte_state *s, uint32_t cmd)                  \
    {                                                                         \
        name##_body(s, cmd, MODE_FLAGS | MODE_PRECISE);                       \
    }
#define PSXGTE_I_SPECIALISED 1
#else
#define PSXGTE_I_SPECIALISED 0
#define PSXGTE_DEFINE_SPEC(name, op)
#define PSXGTE_DECLARE_SPEC(name)
#define PSXGTE_DEFINE_CMD_SPEC(name, op) PSXGTE_DEFINE_CMD(name)
#endif
PSXGTE_DECLARE_SPEC(rtps) PSXGTE_DECLARE_SPEC(rtpt) PSXGTE_DECLARE_SPEC(nclip)
PSXGTE_DECLARE_SPEC(avsz3) PSXGTE_DECLARE_SPEC(avsz4) PSXGTE_DECLARE_SPEC(sqr)
PSXGTE_DECLARE_SPEC(op) PSXGTE_DECLARE_SPEC(ncs) PSXGTE_DECLARE_SPEC(nct)
PSXGTE_DECLARE_SPEC(nccs) PSXGTE_DECLARE_SPEC(ncct) PSXGTE_DECLARE_SPEC(ncds)
PSXGTE_DECLARE_SPEC(ncdt) PSXGTE_DECLARE_SPEC(cc) PSXGTE_DECLARE_SPEC(cdp)
PSXGTE_DECLARE_SPEC(dcpl) PSXGTE_DECLARE_SPEC(dpcs) PSXGTE_DECLARE_SPEC(dpct)
PSXGTE_DECLARE_SPEC(intpl) PSXGTE_DECLARE_SPEC(gpf) PSXGTE_DECLARE_SPEC(gpl)

/* 1 for a command with sf/lm variants (PSXGTE_DEFINE_CMD_SPEC). */
#define PSXGTE_I_SPEC_rtps PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_rtpt PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_nclip PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_avsz3 PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_avsz4 PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_mvmva 0
#define PSXGTE_I_SPEC_sqr PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_op PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_ncs PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_nct PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_nccs PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_ncct PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_ncds PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_ncdt PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_cc PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_cdp PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_dcpl PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_dpcs PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_dpct PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_intpl PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_gpf PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_gpl PSXGTE_I_SPECIALISED
#define PSXGTE_I_SPEC_unknown 0

/* Store form of each register (regs.c): ((v & mask) ^ sign) - sign, or
 * mask 0 for the registers a write treats specially. */
typedef struct psxgte_i_reg_form {
    uint32_t mask, sign;
} psxgte_i_reg_form;
PSXGTE_INTERNAL extern const psxgte_i_reg_form psxgte_i_reg_forms[64];

/* Store value in its store form if reg is plain storage; 0 otherwise
 * (the special registers, and numbers past 63). */
PSXGTE_INLINE int psxgte_i_store_plain(psxgte_state *s, unsigned reg, uint32_t value)
{
    psxgte_i_reg_form f = psxgte_i_reg_forms[reg & 63u];
    if (reg >= 64 || !f.mask)
        return 0;
    s->reg[reg] = ((value & f.mask) ^ f.sign) - f.sign;
    return 1;
}

/* psxgte_write with the plain registers inline (the batch loops). */
PSXGTE_INLINE void psxgte_i_write(psxgte_state *s, unsigned reg, uint32_t value)
{
    if (!psxgte_i_store_plain(s, reg, value))
        psxgte_write(s, reg, value);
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
