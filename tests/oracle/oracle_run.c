/*
 * Generator and runner of the differential test: makes random and boundary
 * states for one command family, runs them through the library (public API
 * only) in the EXACT, NOFLAGS and PRECISE tiers and prints one text line per
 * case for gte_oracle.py to recompute and check (tests/oracle/README.md).
 *
 * usage: oracle_run --family F --seed S --count N
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "psxgte.h"

/* splitmix64: small, seedable, the same sequence on every platform */
static uint64_t rng_state;

static uint64_t next64(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15u);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9u;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBu;
    return z ^ (z >> 31);
}

static uint32_t below(uint32_t n)
{
    return (uint32_t)(next64() % n);
}

/* Edges where a limiter, an overflow check or a sign flips. */
static const uint32_t edges16[] = {0x0000, 0x0001, 0xFFFF, 0x7FFF, 0x8000, 0x8001, 0x7FFE,
                                   0x1000, 0x0FFF, 0x1001, 0xF000, 0xEFFF, 0x03FF, 0x0400,
                                   0xFC00, 0x0080, 0x0F80, 0x00FF, 0x0100, 0x4000, 0xC000};
static const uint32_t edges32[] = {0x00000000, 0x00000001, 0xFFFFFFFF, 0x7FFFFFFF, 0x80000000,
                                   0x80000001, 0x7FFFFFFE, 0x00001000, 0x00000FFF, 0xFFFFF000,
                                   0x00007FFF, 0xFFFF8000, 0x00008000, 0x00100000, 0x00FFFFFF,
                                   0x01000000, 0xFF000000, 0x0007FFFF, 0xFFF80000, 0x000FFFFF,
                                   0x04000000, 0xFC000000, 0x03FFFFFF, 0x55555555, 0xAAAAAAAA};

/* A value of `bits` significant bits: an edge, a full-range value, or a
 * value of random magnitude (so small, medium and large all occur). */
static uint32_t pick(unsigned bits, unsigned extreme)
{
    uint32_t r = below(16);
    if (r < 3 + extreme) {
        if (bits <= 16)
            return edges16[below(sizeof edges16 / sizeof edges16[0])];
        return edges32[below(sizeof edges32 / sizeof edges32[0])];
    }
    uint64_t x = next64();
    if (r < 7 + extreme)
        return (uint32_t)x;
    unsigned width = 1 + below(bits);
    uint32_t mag = (uint32_t)(x & ((width >= 32) ? 0xFFFFFFFFu : ((1u << width) - 1u)));
    return (x >> 63) ? (uint32_t)(0u - mag) : mag;
}

static uint32_t pair(unsigned extreme)
{
    return (pick(16, extreme) & 0xFFFFu) | (pick(16, extreme) << 16);
}

typedef struct {
    unsigned n;
    uint8_t reg[96];
    uint32_t val[96];
} writes;

static void add(writes *w, unsigned reg, uint32_t v)
{
    w->reg[w->n] = (uint8_t)reg;
    w->val[w->n] = v;
    w->n++;
}

/* One value for register reg, in the shape that register is used. */
static uint32_t value_for(unsigned reg, unsigned extreme, unsigned scene)
{
    switch (reg) {
    case PSXGTE_VZ0: case PSXGTE_VZ1: case PSXGTE_VZ2: case PSXGTE_OTZ: case PSXGTE_IR0:
    case PSXGTE_IR1: case PSXGTE_IR2: case PSXGTE_IR3: case PSXGTE_SZ0: case PSXGTE_SZ1:
    case PSXGTE_SZ2: case PSXGTE_SZ3: case PSXGTE_RT33: case PSXGTE_L33: case PSXGTE_LB3:
    case PSXGTE_DQA: case PSXGTE_ZSF3: case PSXGTE_ZSF4:
        /* 16-bit registers: random upper halves show the masking */
        return (below(4) == 0 ? (uint32_t)next64() & 0xFFFF0000u : 0) | (pick(16, extreme) & 0xFFFFu);
    case PSXGTE_H:
        if (scene)
            return 0x80 + below(0x400);
        return (below(4) == 0 ? (uint32_t)next64() & 0xFFFF0000u : 0) | (pick(16, extreme) & 0xFFFFu);
    case PSXGTE_TRZ:
        if (scene)
            return below(0x8000);
        return pick(32, extreme);
    case PSXGTE_RGBC: case PSXGTE_RGB0: case PSXGTE_RGB1: case PSXGTE_RGB2:
        return below(3) ? (uint32_t)next64() : pick(32, extreme);
    case PSXGTE_VXY0: case PSXGTE_VXY1: case PSXGTE_VXY2: case PSXGTE_SXY0: case PSXGTE_SXY1:
    case PSXGTE_SXY2: case PSXGTE_RT11RT12: case PSXGTE_RT13RT21: case PSXGTE_RT22RT23:
    case PSXGTE_RT31RT32: case PSXGTE_L11L12: case PSXGTE_L13L21: case PSXGTE_L22L23:
    case PSXGTE_L31L32: case PSXGTE_LR1LR2: case PSXGTE_LR3LG1: case PSXGTE_LG2LG3:
    case PSXGTE_LB1LB2:
        if (scene && reg >= PSXGTE_RT11RT12)
            return ((below(0x2000) - 0x1000) & 0xFFFFu) | (below(0x2000) - 0x1000) << 16;
        return pair(extreme);
    default:
        return pick(32, extreme);
    }
}

/* The state before the command(s): every writable register, in order,
 * with the side-effect registers mixed in now and then. */
static void gen_state(writes *w)
{
    unsigned extreme = below(4) == 0 ? 6 : 0; /* some states mostly edges */
    unsigned scene = below(6) == 0;           /* some close to a real scene */
    w->n = 0;
    for (unsigned reg = 0; reg < 64; reg++) {
        if (reg == PSXGTE_SXYP || reg == PSXGTE_IRGB || reg == PSXGTE_ORGB ||
            reg == PSXGTE_LZCR)
            continue;
        if (reg == PSXGTE_FLAG) {
            add(w, reg, below(2) ? 0 : (uint32_t)next64());
            continue;
        }
        add(w, reg, value_for(reg, extreme, scene));
        if (reg == PSXGTE_IR3 && below(8) == 0)
            add(w, PSXGTE_IRGB, (uint32_t)next64());
        if (reg == PSXGTE_SXY2 && below(8) == 0)
            add(w, PSXGTE_SXYP, pair(extreme));
    }
    if (below(8) == 0) {
        /* The divider near its overflow condition: with RT row 3 zero,
         * SZ3 = TRZ, and H = 2*SZ3 + 1 - d puts the quotient close to
         * 0x20000 (d = 2: the clamp without flag for some SZ3) or on the
         * H >= 2*SZ3 boundary (d = 0, 1). */
        uint32_t z = 1 + below(0x7FFF);
        uint32_t h = 2 * z + 1 - (below(2) ? below(4) : below(0x400));
        add(w, PSXGTE_RT31RT32, 0);
        add(w, PSXGTE_RT33, 0);
        add(w, PSXGTE_TRZ, z);
        add(w, PSXGTE_H, h);
    }
    if (below(16) == 0) {
        /* A matrix on the edge of the fast paths' no-overflow test (every
         * entry +-0x5555 or +-0x5556) and vectors at the s16 ends: three
         * products of 0x5556 and 0x8000 leave 32 bits, of 0x5555 not. */
        static const uint32_t entry[] = {0x5555, 0x5556, 0xAAAA, 0xAAAB};
        static const unsigned base[] = {PSXGTE_RT11RT12, PSXGTE_L11L12, PSXGTE_LR1LR2};
        uint32_t e = entry[below(4)];
        unsigned b = base[below(3)];
        for (unsigned k = 0; k < 5; k++)
            add(w, b + k, k == 4 ? e : e | e << 16);
        for (unsigned v = 0; v < 3; v++) {
            uint32_t x = below(4) ? 0x8000u : 0x7FFFu, y = below(4) ? 0x8000u : 0x7FFFu;
            add(w, PSXGTE_VXY0 + 2 * v, x | y << 16);
            add(w, PSXGTE_VZ0 + 2 * v, below(4) ? 0xFFFF8000u : 0x7FFFu);
        }
    }
}

/* Register moves only: random registers in random order, each possibly
 * several times (SXYP pushes, IRGB expands, read-only ones ignore it). */
static void gen_moves(writes *w)
{
    w->n = 0;
    unsigned n = 1 + below(90);
    for (unsigned k = 0; k < n; k++) {
        unsigned reg = below(64);
        add(w, reg, below(2) ? (uint32_t)next64() : pick(32, 4));
    }
}

static const uint8_t fam_rtp[] = {0x01, 0x30, 0x00};
static const uint8_t fam_depth[] = {0x06, 0x2D, 0x2E};
static const uint8_t fam_mvmva[] = {0x12};
static const uint8_t fam_ir[] = {0x28, 0x0C};
static const uint8_t fam_gp[] = {0x3D, 0x3E};
static const uint8_t fam_nc[] = {0x1E, 0x20};
static const uint8_t fam_ncc[] = {0x1B, 0x3F, 0x1C};
static const uint8_t fam_ncd[] = {0x13, 0x16, 0x14};
static const uint8_t fam_dpc[] = {0x29, 0x1A, 0x10, 0x2A, 0x11};
static const uint8_t fam_all[] = {0x01, 0x30, 0x06, 0x2D, 0x2E, 0x12, 0x28, 0x0C, 0x3D, 0x3E, 0x1E,
                                  0x20, 0x1B, 0x3F, 0x1C, 0x13, 0x16, 0x14, 0x29, 0x10, 0x2A, 0x11};

typedef struct {
    const char *name;
    const uint8_t *ops; /* NULL: computed (unknown opcodes) or none (moves) */
    unsigned n_ops;
    unsigned chain;     /* commands per case: 1, or 2..4 at random */
} family;

static const family families[] = {
    {"moves", NULL, 0, 0},
    {"rtp", fam_rtp, sizeof fam_rtp, 1},
    {"depth", fam_depth, sizeof fam_depth, 1},
    {"mvmva", fam_mvmva, sizeof fam_mvmva, 1},
    {"sqr_op", fam_ir, sizeof fam_ir, 1},
    {"gp", fam_gp, sizeof fam_gp, 1},
    {"nc", fam_nc, sizeof fam_nc, 1},
    {"ncc", fam_ncc, sizeof fam_ncc, 1},
    {"ncd", fam_ncd, sizeof fam_ncd, 1},
    {"dpc", fam_dpc, sizeof fam_dpc, 1},
    {"unknown", NULL, 0, 1},
    {"chain", fam_all, sizeof fam_all, 4},
};

static int documented(unsigned op)
{
    if (op == 0x00 || op == 0x1A)
        return 1;
    for (unsigned k = 0; k < sizeof fam_all; k++)
        if (fam_all[k] == op)
            return 1;
    return 0;
}

/* A command word: the fields cycle through all 128 sf/mx/v/cv/lm
 * combinations; now and then the ignored bits are set too. */
static uint32_t gen_command(const family *f, unsigned long k)
{
    unsigned op;
    if (f->ops == NULL) {
        do
            op = below(64);
        while (documented(op));
    } else {
        op = f->ops[below(f->n_ops)];
    }
    unsigned fields = (unsigned)(k % 128);
    if (f->chain > 1)
        fields = below(128);
    uint32_t cmd = PSXGTE_CMD(op, fields & 1, fields >> 1, fields >> 3, fields >> 5, fields >> 7);
    if (below(4) == 0)
        cmd |= (uint32_t)next64() & 0x01F01BC0u; /* bits 6-9, 11-12, 20-24 */
    return cmd;
}

static char *hex8(char *p, uint32_t v)
{
    static const char digits[] = "0123456789abcdef";
    for (int s = 28; s >= 0; s -= 4)
        *p++ = digits[(v >> s) & 0xF];
    return p;
}

static char *dump(char *p, const char *tag, const psxgte_state *s)
{
    *p++ = ' ';
    while (*tag)
        *p++ = *tag++;
    for (unsigned reg = 0; reg < 64; reg++)
        p = hex8(p, psxgte_read(s, reg));
    return p;
}

static int usage(void)
{
    fprintf(stderr, "usage: oracle_run --family F --seed S --count N\nfamilies:");
    for (unsigned k = 0; k < sizeof families / sizeof families[0]; k++)
        fprintf(stderr, " %s", families[k].name);
    fputc('\n', stderr);
    return 2;
}

int main(int argc, char **argv)
{
    const family *fam = NULL;
    unsigned long long seed = 1;
    unsigned long count = 1000;
    for (int i = 1; i + 1 < argc; i += 2) {
        char *end;
        if (strcmp(argv[i], "--family") == 0) {
            for (unsigned k = 0; k < sizeof families / sizeof families[0]; k++)
                if (strcmp(argv[i + 1], families[k].name) == 0)
                    fam = &families[k];
            if (fam == NULL)
                return usage();
        } else if (strcmp(argv[i], "--seed") == 0) {
            seed = strtoull(argv[i + 1], &end, 0);
            if (*end)
                return usage();
        } else if (strcmp(argv[i], "--count") == 0) {
            count = strtoul(argv[i + 1], &end, 0);
            if (*end)
                return usage();
        } else {
            return usage();
        }
    }
    if (fam == NULL || argc % 2 == 0)
        return usage();
    /* one stream per family and seed */
    rng_state = seed * 0x100000001B3u ^ (uint64_t)(fam - families) << 56;

    static char line[8192];
    for (unsigned long k = 0; k < count; k++) {
        writes w;
        uint32_t cmds[4];
        unsigned n_cmds = fam->chain;
        if (n_cmds == 0)
            gen_moves(&w);
        else
            gen_state(&w);
        if (n_cmds > 1)
            n_cmds = 2 + below(3);
        for (unsigned c = 0; c < n_cmds; c++)
            cmds[c] = gen_command(fam, k);

        psxgte_state base;
        psxgte_reset(&base);
        for (unsigned j = 0; j < w.n; j++)
            psxgte_write(&base, w.reg[j], w.val[j]);

        char *p = line + sprintf(line, "%lu w=", k);
        for (unsigned j = 0; j < w.n; j++) {
            p += sprintf(p, "%02x:", (unsigned)w.reg[j]);
            p = hex8(p, w.val[j]);
            *p++ = j + 1 < w.n ? ',' : ' ';
        }
        if (w.n == 0)
            *p++ = ' ';
        *p++ = 'c';
        *p++ = '=';
        if (n_cmds == 0)
            *p++ = '-';
        for (unsigned c = 0; c < n_cmds; c++) {
            p += sprintf(p, "%07x", (unsigned)cmds[c]);
            if (c + 1 < n_cmds)
                *p++ = ',';
        }
        if (n_cmds == 0) {
            p = dump(p, "E=", &base);
        } else {
            static const struct {
                const char *tag;
                psxgte_tier tier;
            } tiers[] = {{"E=", PSXGTE_TIER_EXACT},
                         {"N=", PSXGTE_TIER_NOFLAGS},
                         {"P=", PSXGTE_TIER_PRECISE}};
            for (unsigned t = 0; t < 3; t++) {
                psxgte_state s = base;
                for (unsigned c = 0; c < n_cmds; c++)
                    psxgte_execute_tier(&s, cmds[c], tiers[t].tier);
                p = dump(p, tiers[t].tag, &s);
                if (tiers[t].tier == PSXGTE_TIER_PRECISE) {
                    memcpy(p, " pc=", 4);
                    p += 4;
                    for (unsigned fifo = 0; fifo < 3; fifo++) {
                        float out[3];
                        psxgte_precise_colour(&s, fifo, out);
                        for (unsigned c = 0; c < 3; c++) {
                            uint32_t bits;
                            memcpy(&bits, &out[c], sizeof bits);
                            p = hex8(p, bits);
                        }
                    }
                }
            }
        }
        *p++ = '\n';
        fwrite(line, 1, (size_t)(p - line), stdout);
    }
    return fflush(stdout) == 0 ? 0 : 1;
}
