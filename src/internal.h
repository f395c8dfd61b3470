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
