/*
 * Command dispatch: opcode tables, cycle counts, names, and the whole-
 * instruction COP2 entry point.
 * SPDX-License-Identifier: MIT
 */
#include "internal.h"

/* Opcodes without a documented command clear FLAG and do nothing else. */
PSXGTE_INLINE void unknown_body(psxgte_state *s, uint32_t cmd, unsigned mode)
{
    (void)cmd;
    store_flag(s, 0, mode);
}
PSXGTE_DEFINE_CMD(unknown)
void psxgte_i_unknown_fl(psxgte_state *s, uint32_t cmd)
{
    unknown_body(s, cmd, MODE_FLAGS);
}

/* A command left out by PSXGTE_COMMANDS: nothing changes, FLAG included;
 * psxgte_execute returns PSXGTE_NOT_BUILT from the cycle table. */
PSXGTE_INTERNAL void psxgte_i_not_built(psxgte_state *s, uint32_t cmd);
void psxgte_i_not_built(psxgte_state *s, uint32_t cmd)
{
    (void)s;
    (void)cmd;
}

/* X(opcode, handler, cycles, name) for every opcode with a behaviour of its
 * own; 0x00 and 0x1A are the aliases of RTPS and DCPL. */
#define PSXGTE_COMMANDS(X)                                                    \
    X(0x00, rtps, 15, NULL) X(0x01, rtps, 15, "RTPS")                         \
    X(0x06, nclip, 8, "NCLIP") X(0x0C, op, 6, "OP")                           \
    X(0x10, dpcs, 8, "DPCS") X(0x11, intpl, 8, "INTPL")                       \
    X(0x12, mvmva, 8, "MVMVA") X(0x13, ncds, 19, "NCDS")                      \
    X(0x14, cdp, 13, "CDP") X(0x16, ncdt, 44, "NCDT")                         \
    X(0x1A, dcpl, 8, NULL) X(0x1B, nccs, 17, "NCCS")                          \
    X(0x1C, cc, 11, "CC") X(0x1E, ncs, 14, "NCS") X(0x20, nct, 30, "NCT")     \
    X(0x28, sqr, 5, "SQR") X(0x29, dcpl, 8, "DCPL")                           \
    X(0x2A, dpct, 17, "DPCT") X(0x2D, avsz3, 5, "AVSZ3")                      \
    X(0x2E, avsz4, 6, "AVSZ4") X(0x30, rtpt, 23, "RTPT")                      \
    X(0x3D, gpf, 5, "GPF") X(0x3E, gpl, 5, "GPL") X(0x3F, ncct, 39, "NCCT")

/* Tables of 64 entries, filled by opcode. */
#define FILL_UNKNOWN8(h) h, h, h, h, h, h, h, h
#define FILL_UNKNOWN64(h)                                                     \
    FILL_UNKNOWN8(h), FILL_UNKNOWN8(h), FILL_UNKNOWN8(h), FILL_UNKNOWN8(h),   \
    FILL_UNKNOWN8(h), FILL_UNKNOWN8(h), FILL_UNKNOWN8(h), FILL_UNKNOWN8(h)

/* Designated initialisers override the default fill; gcc/clang warn about
 * that with -Woverride-init, which is the intent here. */
#if defined(__GNUC__)
#  pragma GCC diagnostic push
#  pragma GCC diagnostic ignored "-Woverride-init"
#  if defined(__clang__)
#    pragma GCC diagnostic ignored "-Winitializer-overrides"
#  endif
#endif
#define ENTRY_EXACT(op, h, c, n) [op] = PSXGTE_I_PICK(PSXGTE_I_HAVE_##h, psxgte_i_##h, psxgte_i_not_built),
#define ENTRY_NF(op, h, c, n) [op] = PSXGTE_I_PICK(PSXGTE_I_HAVE_##h, psxgte_i_##h##_nf, psxgte_i_not_built),
#define ENTRY_PR(op, h, c, n) [op] = PSXGTE_I_PICK(PSXGTE_I_HAVE_##h, psxgte_i_##h##_pr, psxgte_i_not_built),
#define ENTRY_FL(op, h, c, n) [op] = PSXGTE_I_PICK(PSXGTE_I_HAVE_##h, psxgte_i_##h##_fl, psxgte_i_not_built),
#define ENTRY_CYC(op, h, c, n) [op] = PSXGTE_I_PICK(PSXGTE_I_HAVE_##h, c, PSXGTE_NOT_BUILT),
#define ENTRY_NAME(op, h, c, n) [op] = n,

/* Indexed by tier, then opcode. */
PSXGTE_INTERNAL const psxgte_handler psxgte_i_tables[PSXGTE_NUM_TIERS][64] = {
    {FILL_UNKNOWN64(psxgte_i_unknown), PSXGTE_COMMANDS(ENTRY_EXACT)},
    {FILL_UNKNOWN64(psxgte_i_unknown_nf), PSXGTE_COMMANDS(ENTRY_NF)},
    {FILL_UNKNOWN64(psxgte_i_unknown_pr), PSXGTE_COMMANDS(ENTRY_PR)},
    {FILL_UNKNOWN64(psxgte_i_unknown_fl), PSXGTE_COMMANDS(ENTRY_FL)},
};
/* Signed: a command not built has PSXGTE_NOT_BUILT here. */
static const int8_t cycle_table[64] = {
    FILL_UNKNOWN64(PSXGTE_UNKNOWN_CYCLES), PSXGTE_COMMANDS(ENTRY_CYC)};
static const char *const name_table[64] = {PSXGTE_COMMANDS(ENTRY_NAME)};

/* The cycle table agrees with the counts the handlers return. */
#define CHECK_CYC(op, h, c, n) typedef char psxgte_i_cycles_##op[(c) == PSXGTE_I_CYCLES_##h ? 1 : -1];
PSXGTE_COMMANDS(CHECK_CYC)

/* psxgte_execute's handlers for a tier handler without a cycle count of
 * its own (precise and float tiers, unknown opcodes, MVMVA's precise tier,
 * every command without sf/lm variants). */
#define EXEC_WRAP1(h, sfx)                                                    \
    static int exec_##h##sfx(psxgte_state *s, uint32_t cmd) PSXGTE_I_UNUSED;  \
    static int exec_##h##sfx(psxgte_state *s, uint32_t cmd)                   \
    {                                                                         \
        psxgte_i_##h##sfx(s, cmd & 0x1FFFFFFu);                               \
        return PSXGTE_I_CYCLES_##h;                                           \
    }
#define EXEC_WRAP(h)                                                          \
    PSXGTE_I_WHEN(PSXGTE_I_HAVE_##h, EXEC_WRAP1(h, ) EXEC_WRAP1(h, _nf)       \
                  EXEC_WRAP1(h, _pr) EXEC_WRAP1(h, _fl))
EXEC_WRAP(rtps) EXEC_WRAP(rtpt) EXEC_WRAP(nclip) EXEC_WRAP(avsz3) EXEC_WRAP(avsz4)
EXEC_WRAP(sqr) EXEC_WRAP(op) EXEC_WRAP(ncs) EXEC_WRAP(nct) EXEC_WRAP(nccs)
EXEC_WRAP(ncct) EXEC_WRAP(ncds) EXEC_WRAP(ncdt) EXEC_WRAP(cc) EXEC_WRAP(cdp)
EXEC_WRAP(dcpl) EXEC_WRAP(dpcs) EXEC_WRAP(dpct) EXEC_WRAP(intpl) EXEC_WRAP(gpf)
EXEC_WRAP(gpl) EXEC_WRAP(unknown)
PSXGTE_I_WHEN(PSXGTE_I_HAVE_mvmva, EXEC_WRAP1(mvmva, _pr) EXEC_WRAP1(mvmva, _fl))
#define exec_mvmva psxgte_i_mvmva_x
#define exec_mvmva_nf psxgte_i_mvmva_x_nf

static int exec_not_built(psxgte_state *s, uint32_t cmd) PSXGTE_I_UNUSED;
static int exec_not_built(psxgte_state *s, uint32_t cmd)
{
    (void)s;
    (void)cmd;
    return PSXGTE_NOT_BUILT;
}

/* Entry for index block b (= sf << 1 | lm, variant suffix k) of a tier:
 * the sf/lm variant in the exact and no-flags tiers where there is one. */
#define XSPEC(h, k, sfx)                                                      \
    PSXGTE_I_PICK(PSXGTE_I_HAVE_##h,                                          \
                  PSXGTE_I_PICK(PSXGTE_I_SPEC_##h, psxgte_i_##h##_s##k##sfx, exec_##h##sfx), \
                  exec_not_built)
#define XPLAIN(h, sfx) PSXGTE_I_PICK(PSXGTE_I_HAVE_##h, exec_##h##sfx, exec_not_built)
#define XE0(op, h, c, n) [op][0] = XSPEC(h, 00, ), [op][1] = XSPEC(h, 00, _nf),
#define XE1(op, h, c, n) [64 + op][0] = XSPEC(h, 01, ), [64 + op][1] = XSPEC(h, 01, _nf),
#define XE2(op, h, c, n) [128 + op][0] = XSPEC(h, 10, ), [128 + op][1] = XSPEC(h, 10, _nf),
#define XE3(op, h, c, n) [192 + op][0] = XSPEC(h, 11, ), [192 + op][1] = XSPEC(h, 11, _nf),
#define XPF1(i, h) [i][2] = XPLAIN(h, _pr), [i][3] = XPLAIN(h, _fl),
#define XPF(op, h, c, n) XPF1(op, h) XPF1(64 + op, h) XPF1(128 + op, h) XPF1(192 + op, h)
#define UNKNOWN_ROW {exec_unknown, exec_unknown_nf, exec_unknown_pr, exec_unknown_fl}
#define ROWS8 UNKNOWN_ROW, UNKNOWN_ROW, UNKNOWN_ROW, UNKNOWN_ROW, UNKNOWN_ROW, UNKNOWN_ROW, \
    UNKNOWN_ROW, UNKNOWN_ROW
#define ROWS64 ROWS8, ROWS8, ROWS8, ROWS8, ROWS8, ROWS8, ROWS8, ROWS8

PSXGTE_INTERNAL const psxgte_i_exec_fn psxgte_i_exec[256][PSXGTE_NUM_TIERS] = {
    ROWS64, ROWS64, ROWS64, ROWS64, PSXGTE_COMMANDS(XE0) PSXGTE_COMMANDS(XE1) PSXGTE_COMMANDS(XE2)
    PSXGTE_COMMANDS(XE3) PSXGTE_COMMANDS(XPF)};
#if defined(__GNUC__)
#  pragma GCC diagnostic pop
#endif

/* One indirect tail jump: the tier (validated when set), the opcode and
 * the sf and lm bits select the handler, which returns the cycle count. */
int psxgte_execute(psxgte_state *s, uint32_t command)
{
    return psxgte_i_exec[PSXGTE_I_EXEC_INDEX(command)][s->tier](s, command);
}

int psxgte_execute_tier(psxgte_state *s, uint32_t command, psxgte_tier tier)
{
    unsigned t = (unsigned)tier < PSXGTE_NUM_TIERS ? (unsigned)tier : PSXGTE_TIER_EXACT;
    return psxgte_i_exec[PSXGTE_I_EXEC_INDEX(command)][t](s, command);
}

void psxgte_set_tier(psxgte_state *s, psxgte_tier tier)
{
    s->tier = (unsigned)tier < PSXGTE_NUM_TIERS ? (uint32_t)tier : PSXGTE_TIER_EXACT;
}

psxgte_tier psxgte_get_tier(const psxgte_state *s)
{
    return (psxgte_tier)s->tier;
}

void psxgte_precise_colour(const psxgte_state *s, unsigned fifo, float out[3])
{
    for (unsigned c = 0; c < 3; c++)
        out[c] = fifo < 3 ? (float)s->precise_rgb[fifo][c] / 16.0f : 0.0f;
}

int psxgte_command_cycles(uint32_t command)
{
    return cycle_table[command & 0x3Fu];
}

int psxgte_opcode_built(unsigned opcode)
{
    return opcode < 64 && cycle_table[opcode] != PSXGTE_NOT_BUILT;
}

const char *psxgte_commands_built(void)
{
    return PSXGTE_COMMANDS_BUILT;
}

const char *psxgte_opcode_name(unsigned opcode)
{
    return opcode < 64 ? name_table[opcode] : NULL;
}

int psxgte_cop2(psxgte_state *s, uint32_t instruction, uint32_t *gpr)
{
    if ((instruction >> 26) != 0x12u)
        return PSXGTE_NOT_HANDLED;
    if (instruction & (1u << 25))
        return psxgte_execute(s, instruction);
    /* the header's inline moves: no second call for a plain register */
    unsigned rd = (instruction >> 11) & 31u;
    switch ((instruction >> 21) & 31u) {
    case 0: /* MFC2 */
        *gpr = psxgte_mfc2_inline(s, rd);
        return 0;
    case 2: /* CFC2 */
        *gpr = psxgte_cfc2_inline(s, rd);
        return 0;
    case 4: /* MTC2 */
        psxgte_mtc2_inline(s, rd, *gpr);
        return 0;
    case 6: /* CTC2 */
        psxgte_ctc2_inline(s, rd, *gpr);
        return 0;
    default:
        return PSXGTE_NOT_HANDLED;
    }
}
