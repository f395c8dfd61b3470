/*
 * Workload for tools/qemu_count.py: runs one command K times through
 * psxgte_execute, or one batch of K elements (psxgte_light_batch /
 * psxgte_triangle_batch, PSXGTE_BATCH_AUTO), on a fixed scene-like state
 * (small rotation, light and colour matrices; every lane path applies).
 * The script counts guest instructions for K and for 0 and divides the
 * difference by K, so set-up and process start cancel out.
 * usage: qemu_count_driver WHAT K   WHAT: ncs nct nccs ncct ncds ncdt cc cdp
 *        dcpl dpcs dpct intpl mvmva rtps rtpt, or batch-<ncs|nct|..|cdp>,
 *        or tri-<nct|ncct|ncdt> (RTPT + the colour triple)
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "psxgte.h"

static const struct {
    const char *name;
    unsigned op;
} ops[] = {
    {"ncs", PSXGTE_OP_NCS},   {"nct", PSXGTE_OP_NCT},     {"nccs", PSXGTE_OP_NCCS},
    {"ncct", PSXGTE_OP_NCCT}, {"ncds", PSXGTE_OP_NCDS},   {"ncdt", PSXGTE_OP_NCDT},
    {"cc", PSXGTE_OP_CC},     {"cdp", PSXGTE_OP_CDP},     {"dcpl", PSXGTE_OP_DCPL},
    {"dpcs", PSXGTE_OP_DPCS}, {"dpct", PSXGTE_OP_DPCT},   {"intpl", PSXGTE_OP_INTPL},
    {"mvmva", PSXGTE_OP_MVMVA}, {"rtps", PSXGTE_OP_RTPS}, {"rtpt", PSXGTE_OP_RTPT},
};

static uint32_t pair(int lo, int hi)
{
    return ((uint32_t)lo & 0xFFFFu) | ((uint32_t)hi & 0xFFFFu) << 16;
}

static void scene(psxgte_state *s)
{
    psxgte_reset(s);
    /* rotation about two axes, TR in front of the camera */
    psxgte_write(s, PSXGTE_RT11RT12, pair(3900, -600));
    psxgte_write(s, PSXGTE_RT13RT21, pair(900, 700));
    psxgte_write(s, PSXGTE_RT22RT23, pair(4000, -300));
    psxgte_write(s, PSXGTE_RT31RT32, pair(-800, 400));
    psxgte_write(s, PSXGTE_RT33, 3950);
    psxgte_write(s, PSXGTE_TRX, 50);
    psxgte_write(s, PSXGTE_TRY, -30);
    psxgte_write(s, PSXGTE_TRZ, 2500);
    psxgte_write(s, PSXGTE_OFX, 160u << 16);
    psxgte_write(s, PSXGTE_OFY, 120u << 16);
    psxgte_write(s, PSXGTE_H, 300);
    psxgte_write(s, PSXGTE_DQA, (uint32_t)-200);
    psxgte_write(s, PSXGTE_DQB, 0x1400000);
    /* one light from above-left, white and slightly warm colour matrix */
    psxgte_write(s, PSXGTE_L11L12, pair(-2000, -2900));
    psxgte_write(s, PSXGTE_L13L21, pair(1500, 0));
    psxgte_write(s, PSXGTE_L22L23, pair(0, 0));
    psxgte_write(s, PSXGTE_L31L32, pair(0, 0));
    psxgte_write(s, PSXGTE_L33, 0);
    psxgte_write(s, PSXGTE_LR1LR2, pair(4096, 0));
    psxgte_write(s, PSXGTE_LR3LG1, pair(0, 3800));
    psxgte_write(s, PSXGTE_LG2LG3, pair(0, 0));
    psxgte_write(s, PSXGTE_LB1LB2, pair(3500, 0));
    psxgte_write(s, PSXGTE_LB3, 0);
    psxgte_write(s, PSXGTE_RBK, 300);
    psxgte_write(s, PSXGTE_GBK, 300);
    psxgte_write(s, PSXGTE_BBK, 400);
    psxgte_write(s, PSXGTE_RFC, 40);
    psxgte_write(s, PSXGTE_GFC, 60);
    psxgte_write(s, PSXGTE_BFC, 90);
    psxgte_write(s, PSXGTE_RGBC, 0x30C0A080u);
    psxgte_write(s, PSXGTE_IR0, 0x600);
    for (unsigned v = 0; v < 3; v++) {
        psxgte_write(s, PSXGTE_VXY0 + 2 * v, pair(-1200 + 700 * (int)v, 900 - 400 * (int)v));
        psxgte_write(s, PSXGTE_VZ0 + 2 * v, (uint32_t)(2600 + 300 * (int)v));
    }
    psxgte_write(s, PSXGTE_IR1, 1800);
    psxgte_write(s, PSXGTE_IR2, 2400);
    psxgte_write(s, PSXGTE_IR3, 900);
}

/* Every buffer and the state start on a 64-byte boundary: the library's and
 * libc's copies take alignment-dependent paths, and a stack or heap address
 * that moves with the environment's size would move the count with it. */
static void *buffer(size_t bytes)
{
    unsigned char *raw = malloc(bytes + 64);
    if (!raw)
        exit(2);
    return raw + (64 - (uintptr_t)raw % 64);
}

/* Element inputs for the batches: unit normals around one direction and
 * vertices around the origin. */
static uint32_t *inputs(size_t n, size_t words)
{
    uint32_t *in = buffer((n ? n : 1) * words * sizeof *in);
    for (size_t i = 0; i < n * words; i++) {
        int a = (int)(i * 37 % 601) - 300;
        in[i] = (i & 1) ? (uint32_t)(2600 + a) : pair(2000 + a, -1500 + 2 * a);
    }
    return in;
}

int main(int argc, char **argv)
{
    if (argc != 3)
        return 2;
    const char *what = argv[1];
    size_t k = strtoul(argv[2], NULL, 10);
    int batch = !strncmp(what, "batch-", 6), tri = !strncmp(what, "tri-", 4);
    const char *name = batch ? what + 6 : tri ? what + 4 : what;
    unsigned op = 64;
    for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++)
        if (!strcmp(ops[i].name, name))
            op = ops[i].op;
    if (op == 64)
        return 2;
    psxgte_state *s = buffer(sizeof *s);
    scene(s);
    /* sf = 1, lm = 0 (the usual lighting form); MVMVA: RT * V0 + TR */
    uint32_t cmd = PSXGTE_CMD(op, 1, 0, 0, 0, 0);
    uint32_t sum = 0;
    if (tri) {
        uint32_t *in = inputs(k, 12), *g = buffer((k + 1) * 7 * 4), *rgb = buffer((k + 1) * 12);
        if (psxgte_triangle_batch(s, PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0), cmd, k, in, g,
                                  rgb, NULL, PSXGTE_BATCH_AUTO) != 0)
            return 1;
        sum = k ? rgb[0] : 0;
    } else if (batch) {
        size_t words = op == PSXGTE_OP_CC || op == PSXGTE_OP_CDP ? 3
                       : op == PSXGTE_OP_NCT || op == PSXGTE_OP_NCCT || op == PSXGTE_OP_NCDT ? 6
                                                                                          : 2;
        uint32_t *in = inputs(k, words), *rgb = buffer((k + 1) * 12);
        if (words == 3)
            for (size_t i = 0; i < 3 * k; i++)
                in[i] = (uint32_t)(int)(i * 53 % 4001) - 300u;
        if (psxgte_light_batch(s, cmd, k, in, rgb, NULL, PSXGTE_BATCH_AUTO) != 0)
            return 1;
        sum = k ? rgb[0] : 0;
    } else {
        for (size_t i = 0; i < k; i++)
            sum += (uint32_t)psxgte_execute(s, cmd);
    }
    printf("%u\n", (unsigned)sum);
    return 0;
}
