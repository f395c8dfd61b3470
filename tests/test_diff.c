/*
 * Differential test: the library against the frozen reference GTE
 * (tests/ref) on every vector state and on random states, for every opcode
 * and every field combination (sf, lm, mx, v, cv), in every tier:
 *   exact    all 64 registers;
 *   noflags  all registers but FLAG, and FLAG left as it was;
 *   precise  all 64 registers and the precise colour FIFO.
 * usage: test_diff [--states N] [FILE.vec...]   (N random states per opcode)
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "formats/vec.h"
#include "psxgte.h"
#include "ref/ref_gte.h"
#include "ref/ref_states.h"

static unsigned long failures;

static void report(const char *what, uint32_t cmd, const char *tier, unsigned reg,
                   uint32_t want, uint32_t got, const psxgte_state *before)
{
    if (++failures > 20)
        return;
    printf("FAIL %s cmd=0x%07X tier=%s reg %u (%s): want 0x%08X got 0x%08X\n", what,
           (unsigned)cmd, tier, reg, reg < 64 ? psxgte_reg_name(reg) : "precise",
           (unsigned)want, (unsigned)got);
    printf("  state:");
    for (unsigned i = 0; i < 64; i++)
        printf("%s%08X", i % 8 ? " " : "\n    ", (unsigned)before->reg[i]);
    printf("\n");
}

/* Run cmd on a copy of `before` in every tier and compare with the reference. */
static void check_one(const char *what, const psxgte_state *before, uint32_t cmd)
{
    ref_state ref;
    memcpy(ref.reg, before->reg, sizeof ref.reg);
    memcpy(ref.precise, before->precise_rgb, sizeof ref.precise);
    ref_execute(&ref, cmd);

    static const char *const names[] = {"exact", "noflags", "precise"};
    for (unsigned t = 0; t < 3; t++) {
        psxgte_state s = *before;
        psxgte_set_tier(&s, (psxgte_tier)t);
        psxgte_execute(&s, cmd);
        for (unsigned i = 0; i < 64; i++) {
            uint32_t want = ref.reg[i];
            if (t == PSXGTE_TIER_NOFLAGS && i == PSXGTE_FLAG)
                want = before->reg[i];
            if (s.reg[i] != want) {
                report(what, cmd, names[t], i, want, s.reg[i], before);
                break;
            }
        }
        /* Only the precise tier moves the precise FIFO. */
        int32_t want[3][3];
        memcpy(want, t == PSXGTE_TIER_PRECISE ? (const void *)ref.precise
                                              : (const void *)before->precise_rgb,
               sizeof want);
        for (unsigned f = 0; f < 3; f++)
            for (unsigned c = 0; c < 3; c++)
                if (s.precise_rgb[f][c] != want[f][c])
                    report(what, cmd, names[t], 64 + 3 * f + c, (uint32_t)want[f][c],
                           (uint32_t)s.precise_rgb[f][c], before);
    }
}

static int documented(unsigned op)
{
    return op == 0 || op == 0x1A || psxgte_opcode_name(op) != NULL;
}

int main(int argc, char **argv)
{
    unsigned long states = 40000;
    int first_file = 1;
    if (argc > 2 && !strcmp(argv[1], "--states")) {
        states = strtoul(argv[2], NULL, 10);
        first_file = 3;
    }

    /* Vector states: every case's writes from power-on, then its command
     * (and every other documented opcode, field combinations included). */
    unsigned long nvec = 0;
    for (int a = first_file; a < argc; a++) {
        vec_file f;
        char err[256];
        if (vec_load(argv[a], &f, err, sizeof err) != 0) {
            fprintf(stderr, "%s\n", err);
            return 2;
        }
        for (size_t i = 0; i < f.ncases; i++) {
            const vec_case *c = &f.cases[i];
            psxgte_state s;
            psxgte_reset(&s);
            vec_apply_writes(c, &s);
            if (c->has_command)
                check_one(c->name, &s, c->command);
            for (unsigned op = 0; op < 64; op++)
                if (documented(op))
                    check_one(c->name, &s, PSXGTE_CMD(op, i, i >> 1, i >> 3, i >> 5, i >> 7));
            nvec++;
        }
        vec_free(&f);
    }

    /* Random states: each opcode, cycling through all 256 field combinations,
     * with random bits in the unused positions now and then. */
    rng r = {0x5053584754452D31ull};
    unsigned long runs = 0;
    for (unsigned op = 0; op < 64; op++) {
        unsigned long n = documented(op) ? states : states / 50 + 256;
        for (unsigned long k = 0; k < n; k++) {
            psxgte_state s;
            gen_state(&r, &s);
            unsigned f = (unsigned)(k % 256);
            uint32_t cmd = PSXGTE_CMD(op, f & 1, f >> 1, f >> 3, f >> 5, f >> 7);
            if (rng_below(&r, 8) == 0)
                cmd |= rng_u32(&r) & ~0x000FE43Fu;
            check_one("random", &s, cmd);
            runs++;
        }
    }
    printf("%lu vector cases, %lu random states x 3 tiers: %lu failures\n", nvec, runs,
           failures);
    return failures ? 1 : 0;
}
