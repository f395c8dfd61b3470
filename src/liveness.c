/*
 * Register liveness of every command word (docs/gte-spec.md sections 6 and 7), for
 * recompilers: which registers can influence a result, which can change.
 * A FIFO push reads the entries it shifts down, so RTPS reads SZ1..3 and
 * SXY1..2 but RTPT (three pushes) only SZ3.
 * SPDX-License-Identifier: MIT
 */
#include "psxgte.h"

#define B(r) PSXGTE_REG_BIT(PSXGTE_##r)
#define RANGE(a, b) ((PSXGTE_REG_BIT(PSXGTE_##b) << 1) - PSXGTE_REG_BIT(PSXGTE_##a))

#define V0 (B(VXY0) | B(VZ0))
#define V1 (B(VXY1) | B(VZ1))
#define V2 (B(VXY2) | B(VZ2))
#define IR13 RANGE(IR1, IR3)
#define RT RANGE(RT11RT12, RT33)
#define TR RANGE(TRX, TRZ)
#define LLM RANGE(L11L12, L33)
#define BK RANGE(RBK, BBK)
#define LCM RANGE(LR1LR2, LB3)
#define FC RANGE(RFC, BFC)
#define DQ (B(DQA) | B(DQB))

/* Outputs shared by many commands. IRGB/ORGB are views of IR1..3. */
#define W_MACIR (RANGE(MAC1, MAC3) | IR13 | B(IRGB) | B(ORGB))
#define W_COLOUR (W_MACIR | RANGE(RGB0, RGB2))
/* A single colour push also reads the two entries it shifts; every push
 * reads CODE from RGBC. */
#define R_PUSH1 (B(RGB1) | B(RGB2) | B(RGBC))
#define R_PUSH3 B(RGBC)
#define R_LIGHT (LLM | LCM | BK)
#define R_DEPTHCUE (FC | B(IR0))

#define W_RTP (B(MAC0) | W_MACIR | B(IR0) | RANGE(SXY0, SXY2) | B(SXYP) | RANGE(SZ0, SZ3))
#define R_RTP (RT | TR | B(H) | B(OFX) | B(OFY) | DQ)

/* reads, writes of each opcode (FLAG is added to every write set). */
typedef struct regs_pair {
    uint64_t reads, writes;
} regs_pair;

static regs_pair mvmva_regs(uint32_t command)
{
    static const uint64_t matrix[4] = {
        RT, LLM, LCM,
        /* mx = 3: -R<<4, R<<4, IR0 / RT13 x3 / RT22 x3 */
        B(RGBC) | B(IR0) | B(RT13RT21) | B(RT22RT23)};
    static const uint64_t vector[4] = {V0, V1, V2, IR13};
    static const uint64_t translation[4] = {TR, BK, FC, 0};
    regs_pair p;
    p.reads = matrix[PSXGTE_CMD_MX(command)] | vector[PSXGTE_CMD_V(command)] |
              translation[PSXGTE_CMD_CV(command)];
    p.writes = W_MACIR;
    return p;
}

static regs_pair opcode_regs(uint32_t command)
{
    regs_pair p = {0, 0};
    switch (command & 0x3Fu) {
    case 0x00:
    case PSXGTE_OP_RTPS:
        p.reads = R_RTP | V0 | RANGE(SZ1, SZ3) | B(SXY1) | B(SXY2);
        p.writes = W_RTP;
        break;
    case PSXGTE_OP_RTPT:
        p.reads = R_RTP | V0 | V1 | V2 | B(SZ3);
        p.writes = W_RTP;
        break;
    case PSXGTE_OP_NCLIP:
        p.reads = RANGE(SXY0, SXY2);
        p.writes = B(MAC0);
        break;
    case PSXGTE_OP_AVSZ3:
        p.reads = RANGE(SZ1, SZ3) | B(ZSF3);
        p.writes = B(MAC0) | B(OTZ);
        break;
    case PSXGTE_OP_AVSZ4:
        p.reads = RANGE(SZ0, SZ3) | B(ZSF4);
        p.writes = B(MAC0) | B(OTZ);
        break;
    case PSXGTE_OP_MVMVA:
        p = mvmva_regs(command);
        break;
    case PSXGTE_OP_SQR:
        p.reads = IR13;
        p.writes = W_MACIR;
        break;
    case PSXGTE_OP_OP:
        p.reads = IR13 | B(RT11RT12) | B(RT22RT23) | B(RT33);
        p.writes = W_MACIR;
        break;
    case PSXGTE_OP_NCS:
    case PSXGTE_OP_NCCS:
        p.reads = V0 | R_LIGHT | R_PUSH1;
        p.writes = W_COLOUR;
        break;
    case PSXGTE_OP_NCT:
    case PSXGTE_OP_NCCT:
        p.reads = V0 | V1 | V2 | R_LIGHT | R_PUSH3;
        p.writes = W_COLOUR;
        break;
    case PSXGTE_OP_NCDS:
        p.reads = V0 | R_LIGHT | R_DEPTHCUE | R_PUSH1;
        p.writes = W_COLOUR;
        break;
    case PSXGTE_OP_NCDT:
        p.reads = V0 | V1 | V2 | R_LIGHT | R_DEPTHCUE | R_PUSH3;
        p.writes = W_COLOUR;
        break;
    case PSXGTE_OP_CC:
        p.reads = IR13 | LCM | BK | R_PUSH1;
        p.writes = W_COLOUR;
        break;
    case PSXGTE_OP_CDP:
        p.reads = IR13 | LCM | BK | R_DEPTHCUE | R_PUSH1;
        p.writes = W_COLOUR;
        break;
    case 0x1A:
    case PSXGTE_OP_DCPL:
    case PSXGTE_OP_INTPL:
        p.reads = IR13 | R_DEPTHCUE | R_PUSH1;
        p.writes = W_COLOUR;
        break;
    case PSXGTE_OP_DPCS:
        p.reads = R_DEPTHCUE | R_PUSH1;
        p.writes = W_COLOUR;
        break;
    case PSXGTE_OP_DPCT:
        p.reads = RANGE(RGB0, RGB2) | R_DEPTHCUE | R_PUSH3;
        p.writes = W_COLOUR;
        break;
    case PSXGTE_OP_GPF:
        p.reads = IR13 | B(IR0) | R_PUSH1;
        p.writes = W_COLOUR;
        break;
    case PSXGTE_OP_GPL:
        p.reads = RANGE(MAC1, MAC3) | IR13 | B(IR0) | R_PUSH1;
        p.writes = W_COLOUR;
        break;
    default: /* clears FLAG, nothing else */
        break;
    }
    return p;
}

void psxgte_command_regs(uint32_t command, uint64_t *reads, uint64_t *writes)
{
    regs_pair p = opcode_regs(command);
    if (reads)
        *reads = p.reads;
    if (writes)
        *writes = p.writes | B(FLAG);
}
