/*
 * Register use of each command. A FIFO shift counts as a read of the
 * entries that move (RTPS reads SZ1..3 and SXY1..2, a single colour push
 * reads RGB1..2): their old values stay observable afterwards.
 * SPDX-License-Identifier: MIT
 */
#include "cmdregs.h"

#include "psxgte.h"

#define B(r) (1ull << (r))
#define RANGE(a, b) (((b) == 63 ? ~0ull : (B((b) + 1) - 1)) & ~(B(a) - 1))

#define V0 (B(PSXGTE_VXY0) | B(PSXGTE_VZ0))
#define V1 (B(PSXGTE_VXY1) | B(PSXGTE_VZ1))
#define V2 (B(PSXGTE_VXY2) | B(PSXGTE_VZ2))
#define RT RANGE(PSXGTE_RT11RT12, PSXGTE_RT33)
#define TR RANGE(PSXGTE_TRX, PSXGTE_TRZ)
#define LLM RANGE(PSXGTE_L11L12, PSXGTE_L33)
#define BK RANGE(PSXGTE_RBK, PSXGTE_BBK)
#define LCM RANGE(PSXGTE_LR1LR2, PSXGTE_LB3)
#define FC RANGE(PSXGTE_RFC, PSXGTE_BFC)
#define IR13 RANGE(PSXGTE_IR1, PSXGTE_IR3)
#define IR0 B(PSXGTE_IR0)
#define MAC13 RANGE(PSXGTE_MAC1, PSXGTE_MAC3)
#define RGBC B(PSXGTE_RGBC)
#define RGB_ALL RANGE(PSXGTE_RGB0, PSXGTE_RGB2)
#define RGB_SHIFT (B(PSXGTE_RGB1) | B(PSXGTE_RGB2)) /* read by one push */
#define SXY_ALL RANGE(PSXGTE_SXY0, PSXGTE_SXY2)
#define SZ_ALL RANGE(PSXGTE_SZ0, PSXGTE_SZ3)
#define PROJ (RT | TR | B(PSXGTE_OFX) | B(PSXGTE_OFY) | B(PSXGTE_H) | B(PSXGTE_DQA) | B(PSXGTE_DQB))
#define GEOM_OUT (B(PSXGTE_MAC0) | MAC13 | IR0 | IR13 | SXY_ALL | SZ_ALL)
#define COLOUR_OUT (MAC13 | IR13 | RGB_ALL)
#define FLAGB B(PSXGTE_FLAG)

uint64_t cmdregs_reads(uint32_t c)
{
    switch (PSXGTE_CMD_OPCODE(c)) {
    case 0x00: case PSXGTE_OP_RTPS:
        return V0 | PROJ | RANGE(PSXGTE_SZ1, PSXGTE_SZ3) | B(PSXGTE_SXY1) | B(PSXGTE_SXY2);
    case PSXGTE_OP_RTPT:
        return V0 | V1 | V2 | PROJ | B(PSXGTE_SZ3);
    case PSXGTE_OP_NCLIP:
        return SXY_ALL;
    case PSXGTE_OP_AVSZ3:
        return RANGE(PSXGTE_SZ1, PSXGTE_SZ3) | B(PSXGTE_ZSF3);
    case PSXGTE_OP_AVSZ4:
        return SZ_ALL | B(PSXGTE_ZSF4);
    case PSXGTE_OP_MVMVA: {
        static const uint64_t mx[4] = {
            RT, LLM, LCM, RGBC | IR0 | B(PSXGTE_RT13RT21) | B(PSXGTE_RT22RT23)};
        static const uint64_t v[4] = {V0, V1, V2, IR13};
        static const uint64_t cv[4] = {TR, BK, FC, 0};
        return mx[PSXGTE_CMD_MX(c)] | v[PSXGTE_CMD_V(c)] | cv[PSXGTE_CMD_CV(c)];
    }
    case PSXGTE_OP_SQR:
        return IR13;
    case PSXGTE_OP_OP:
        return IR13 | B(PSXGTE_RT11RT12) | B(PSXGTE_RT22RT23) | B(PSXGTE_RT33);
    case PSXGTE_OP_NCS: case PSXGTE_OP_NCCS:
        return V0 | LLM | LCM | BK | RGBC | RGB_SHIFT;
    case PSXGTE_OP_NCT: case PSXGTE_OP_NCCT:
        return V0 | V1 | V2 | LLM | LCM | BK | RGBC;
    case PSXGTE_OP_NCDS:
        return V0 | LLM | LCM | BK | RGBC | FC | IR0 | RGB_SHIFT;
    case PSXGTE_OP_NCDT:
        return V0 | V1 | V2 | LLM | LCM | BK | RGBC | FC | IR0;
    case PSXGTE_OP_CC:
        return IR13 | LCM | BK | RGBC | RGB_SHIFT;
    case PSXGTE_OP_CDP:
        return IR13 | LCM | BK | RGBC | FC | IR0 | RGB_SHIFT;
    case 0x1A: case PSXGTE_OP_DCPL:
    case PSXGTE_OP_INTPL:
        return IR13 | RGBC | FC | IR0 | RGB_SHIFT;
    case PSXGTE_OP_DPCS:
        return RGBC | FC | IR0 | RGB_SHIFT;
    case PSXGTE_OP_DPCT:
        return RGB_ALL | RGBC | FC | IR0;
    case PSXGTE_OP_GPF:
        return IR0 | IR13 | RGBC | RGB_SHIFT;
    case PSXGTE_OP_GPL:
        return IR0 | IR13 | MAC13 | RGBC | RGB_SHIFT;
    default:
        return 0;
    }
}

uint64_t cmdregs_writes(uint32_t c)
{
    switch (PSXGTE_CMD_OPCODE(c)) {
    case 0x00: case PSXGTE_OP_RTPS: case PSXGTE_OP_RTPT:
        return GEOM_OUT | FLAGB;
    case PSXGTE_OP_NCLIP:
        return B(PSXGTE_MAC0) | FLAGB;
    case PSXGTE_OP_AVSZ3: case PSXGTE_OP_AVSZ4:
        return B(PSXGTE_MAC0) | B(PSXGTE_OTZ) | FLAGB;
    case PSXGTE_OP_MVMVA: case PSXGTE_OP_SQR: case PSXGTE_OP_OP:
        return MAC13 | IR13 | FLAGB;
    case PSXGTE_OP_NCS: case PSXGTE_OP_NCCS: case PSXGTE_OP_NCT: case PSXGTE_OP_NCCT:
    case PSXGTE_OP_NCDS: case PSXGTE_OP_NCDT: case PSXGTE_OP_CC: case PSXGTE_OP_CDP:
    case 0x1A: case PSXGTE_OP_DCPL: case PSXGTE_OP_DPCS: case PSXGTE_OP_DPCT:
    case PSXGTE_OP_INTPL: case PSXGTE_OP_GPF: case PSXGTE_OP_GPL:
        return COLOUR_OUT | FLAGB;
    default:
        return FLAGB; /* every other opcode clears FLAG */
    }
}

int cmdregs_uses_sf_lm(uint32_t c)
{
    unsigned op = PSXGTE_CMD_OPCODE(c);
    if (op == PSXGTE_OP_NCLIP || op == PSXGTE_OP_AVSZ3 || op == PSXGTE_OP_AVSZ4)
        return 0;
    return op == 0x00 || op == 0x1A || psxgte_opcode_name(op) != NULL;
}
