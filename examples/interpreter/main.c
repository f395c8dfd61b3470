/*
 * A MIPS interpreter loop with psxgte as its coprocessor 2: the shape of
 * the integration in an emulator's CPU core.
 *
 * The CPU decodes COP2 moves and commands (psxgte_cop2 does both), LWC2 and
 * SWC2 (memory <-> psxgte_write/psxgte_read), and charges GTE stalls with
 * psxgte_timing: MFC2, CFC2, SWC2 and a command wait for a running command,
 * MTC2, CTC2 and LWC2 do not. Every instruction is one cycle; load delay
 * slots are not modelled (the program never uses a result too early).
 *
 * The program sets up an identity camera, loads a triangle with LWC2,
 * projects it (RTPT), takes its winding (NCLIP) and depth (AVSZ3), and
 * stores the results; the host checks them and the stall count.
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <string.h>

#include <psxgte.h>

/* ---- assembler macros for the handful of instructions used ---- */
enum { ZERO = 0, T0 = 8, T1 = 9, T2 = 10, A0 = 4 };
#define I_TYPE(op, rs, rt, imm) \
    (((uint32_t)(op) << 26) | ((uint32_t)(rs) << 21) | ((uint32_t)(rt) << 16) | ((uint32_t)(imm) & 0xFFFFu))
#define ORI(rt, rs, imm) I_TYPE(0x0D, rs, rt, imm)
#define LUI(rt, imm) I_TYPE(0x0F, 0, rt, imm)
#define SW(rt, off, base) I_TYPE(0x2B, base, rt, off)
#define LWC2(rt, off, base) I_TYPE(0x32, base, rt, off)
#define SWC2(rt, off, base) I_TYPE(0x3A, base, rt, off)
#define COP2_MOVE(sub, rt, rd) \
    (((uint32_t)0x12 << 26) | ((uint32_t)(sub) << 21) | ((uint32_t)(rt) << 16) | ((uint32_t)(rd) << 11))
#define MFC2(rt, rd) COP2_MOVE(0, rt, rd)
#define CFC2(rt, rd) COP2_MOVE(2, rt, rd)
#define MTC2(rt, rd) COP2_MOVE(4, rt, rd)
#define CTC2(rt, rd) COP2_MOVE(6, rt, rd)
#define COP2(cmd) (((uint32_t)0x12 << 26) | (1u << 25) | (uint32_t)(cmd))
#define BREAK 0x0000000Du

#define DATA 0x100u /* triangle: VXY0 VZ0 VXY1 VZ1 VXY2 VZ2; results at +0x40 */

static const uint32_t program[] = {
    ORI(T0, ZERO, 0x1000), CTC2(T0, 0), CTC2(T0, 2), CTC2(T0, 4), /* RT = identity */
    ORI(T0, ZERO, 1000), CTC2(T0, 7),                             /* TRZ = 1000 */
    LUI(T0, 160), CTC2(T0, 24),                                   /* OFX = 160.0 */
    LUI(T0, 120), CTC2(T0, 25),                                   /* OFY = 120.0 */
    ORI(T0, ZERO, 500), CTC2(T0, 26),                             /* H = 500 */
    ORI(T0, ZERO, 0x555), CTC2(T0, 29),                           /* ZSF3 = 1/3 */
    ORI(A0, ZERO, DATA),
    LWC2(0, 0, A0), LWC2(1, 4, A0), LWC2(2, 8, A0),
    LWC2(3, 12, A0), LWC2(4, 16, A0), LWC2(5, 20, A0),
    COP2(PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0)),
    COP2(PSXGTE_CMD(PSXGTE_OP_NCLIP, 0, 0, 0, 0, 0)), /* waits for RTPT */
    MFC2(T1, 24),                                     /* MAC0: waits for NCLIP */
    COP2(PSXGTE_CMD(PSXGTE_OP_AVSZ3, 0, 0, 0, 0, 0)),
    MFC2(T2, 7),                                      /* OTZ: waits for AVSZ3 */
    SWC2(12, 0x40, A0), SWC2(13, 0x44, A0), SWC2(14, 0x48, A0),
    SW(T1, 0x4C, A0), SW(T2, 0x50, A0),
    CFC2(T0, 31), SW(T0, 0x54, A0),                   /* FLAG */
    BREAK,
};

typedef struct cpu {
    uint32_t r[32];
    uint32_t pc;
    uint64_t cycle, stalls;
    uint8_t mem[4096];
    psxgte_state gte;
    psxgte_timing gte_timing;
} cpu;

static uint32_t load32(const cpu *c, uint32_t a)
{
    a &= sizeof c->mem - 4;
    return (uint32_t)c->mem[a] | (uint32_t)c->mem[a + 1] << 8 | (uint32_t)c->mem[a + 2] << 16 |
           (uint32_t)c->mem[a + 3] << 24;
}

static void store32(cpu *c, uint32_t a, uint32_t v)
{
    a &= sizeof c->mem - 4;
    for (int i = 0; i < 4; i++)
        c->mem[a + i] = (uint8_t)(v >> (8 * i));
}

/* Wait for a running GTE command before an instruction that needs it. */
static void gte_wait(cpu *c)
{
    uint32_t stall = psxgte_timing_stall(&c->gte_timing, c->cycle);
    c->cycle += stall;
    c->stalls += stall;
}

/* One COP2-space instruction (primary opcode 0x12, 0x32 LWC2, 0x3A SWC2). */
static int gte_instruction(cpu *c, uint32_t insn)
{
    unsigned op = insn >> 26, rt = (insn >> 16) & 31u;
    uint32_t addr = c->r[(insn >> 21) & 31u] + (uint32_t)(int16_t)(insn & 0xFFFFu);
    if (op == 0x32) { /* LWC2: no stall */
        psxgte_write(&c->gte, rt, load32(c, addr));
        return 1;
    }
    if (op == 0x3A) { /* SWC2: waits */
        gte_wait(c);
        store32(c, addr, psxgte_read(&c->gte, rt));
        return 1;
    }
    unsigned sub = (insn >> 21) & 31u;
    int is_command = (insn >> 25) & 1u;
    if (is_command || sub == 0 || sub == 2) /* command, MFC2, CFC2 */
        gte_wait(c);
    uint32_t value = c->r[rt];
    int cycles = psxgte_cop2(&c->gte, insn, &value);
    if (cycles == PSXGTE_NOT_HANDLED)
        return 0;
    if (is_command)
        psxgte_timing_issue(&c->gte_timing, c->cycle, insn);
    else if ((sub == 0 || sub == 2) && rt != 0)
        c->r[rt] = value;
    return 1;
}

/* Run until BREAK; 0 on success, -1 on an instruction this CPU lacks. */
static int run(cpu *c, const uint32_t *code, size_t n)
{
    for (c->pc = 0; c->pc / 4 < n; c->pc += 4) {
        uint32_t insn = code[c->pc / 4];
        unsigned op = insn >> 26, rs = (insn >> 21) & 31u, rt = (insn >> 16) & 31u;
        uint32_t imm = insn & 0xFFFFu;
        switch (op) {
        case 0x00:
            if ((insn & 0x3Fu) == 0x0Du)
                return 0; /* BREAK */
            if (insn != 0)
                return -1; /* only NOP among SPECIAL */
            break;
        case 0x0D: if (rt) c->r[rt] = c->r[rs] | imm; break;
        case 0x0F: if (rt) c->r[rt] = imm << 16; break;
        case 0x2B: store32(c, c->r[rs] + (uint32_t)(int16_t)imm, c->r[rt]); break;
        case 0x12: case 0x32: case 0x3A:
            if (!gte_instruction(c, insn))
                return -1;
            break;
        default:
            return -1;
        }
        c->cycle++;
    }
    return -1;
}

static cpu machine;

int main(void)
{
    cpu *c = &machine;
    memset(c, 0, sizeof *c);
    psxgte_reset(&c->gte);
    psxgte_timing_reset(&c->gte_timing);
    /* The triangle (x, y, z): (0,-100,0), (100,100,0), (-100,100,0). */
    static const int16_t tri[3][3] = {{0, -100, 0}, {100, 100, 0}, {-100, 100, 0}};
    for (unsigned k = 0; k < 3; k++) {
        store32(c, DATA + 8 * k, (uint32_t)(uint16_t)tri[k][0] | (uint32_t)(uint16_t)tri[k][1] << 16);
        store32(c, DATA + 8 * k + 4, (uint32_t)(uint16_t)tri[k][2]);
    }
    if (run(c, program, sizeof program / sizeof program[0]) != 0) {
        fprintf(stderr, "unsupported instruction at pc %#x\n", (unsigned)c->pc);
        return 1;
    }

    /* Depth 1000 and H 500 halve x and y around (160, 120). */
    static const int expect_xy[3][2] = {{160, 70}, {210, 170}, {110, 170}};
    int ok = 1;
    for (unsigned k = 0; k < 3; k++) {
        uint32_t sxy = load32(c, DATA + 0x40 + 4 * k);
        int sx = (int16_t)(sxy & 0xFFFFu), sy = (int16_t)(sxy >> 16);
        printf("SXY%u = (%d, %d)\n", k, sx, sy);
        ok &= sx == expect_xy[k][0] && sy == expect_xy[k][1];
    }
    int32_t nclip = (int32_t)load32(c, DATA + 0x4C);
    uint32_t otz = load32(c, DATA + 0x50), flag = load32(c, DATA + 0x54);
    printf("NCLIP MAC0 = %ld, AVSZ3 OTZ = %u, FLAG = %08x\n", (long)nclip, (unsigned)otz,
           (unsigned)flag);
    /* (x1-x0)(y2-y0) - (x2-x0)(y1-y0) = 50*100 + 50*100; 0x555 * 3000 >> 12 = 999. */
    ok &= nclip == 10000 && otz == 999 && flag == 0;
    /* Stalls: NCLIP waits 22 of RTPT's 23 cycles, MFC2 7 of NCLIP's 8, the
     * MFC2 of OTZ 4 of AVSZ3's 5. */
    printf("%llu cycles, %llu of them GTE stalls\n", (unsigned long long)c->cycle,
           (unsigned long long)c->stalls);
    ok &= c->stalls == 22 + 7 + 4;
    ok &= c->cycle == sizeof program / sizeof program[0] - 1 + c->stalls;
    puts(ok ? "interpreter example: ok" : "interpreter example: WRONG RESULT");
    return ok ? 0 : 1;
}
