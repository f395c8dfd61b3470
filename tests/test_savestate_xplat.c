/*
 * Savestates across machines: a blob written on x86-64 and its register
 * dump are committed (tests/data/savestate-x86_64.*); every target loads the
 * blob and checks it against the dump, and writes the same state itself,
 * which must give the x86-64 blob byte for byte.
 * usage: test_savestate_xplat make BLOB DUMP   write the recipe's blob and dump
 *        test_savestate_xplat load BLOB DUMP   load BLOB, compare with DUMP
 *        test_savestate_xplat same BLOB OUT    write the recipe's blob to OUT,
 *                                              compare it with BLOB
 * The committed files come from an x86-64 Linux build:
 *   build/tests/test_savestate_xplat make tests/data/savestate-x86_64.bin \
 *       tests/data/savestate-x86_64.regs
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "psxgte.h"

/* A fixed state with every register, the tier, the PRECISE colours and the
 * aspect ratio set: random register words, then commands of the geometry and
 * lighting groups run in the PRECISE tier at 16:9, then a tier that is not
 * the default. */
static void recipe(psxgte_state *s)
{
    static const uint32_t commands[] = {
        PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0), PSXGTE_CMD(PSXGTE_OP_NCDT, 1, 0, 0, 0, 1),
        PSXGTE_CMD(PSXGTE_OP_MVMVA, 0, 1, 3, 1, 0), PSXGTE_CMD(PSXGTE_OP_NCLIP, 0, 0, 0, 0, 0),
        PSXGTE_CMD(PSXGTE_OP_AVSZ3, 0, 0, 0, 0, 0), PSXGTE_CMD(PSXGTE_OP_GPL, 1, 0, 0, 0, 0),
        PSXGTE_CMD(PSXGTE_OP_NCCS, 1, 0, 0, 0, 1), PSXGTE_CMD(PSXGTE_OP_DPCT, 1, 0, 0, 0, 0)};
    uint32_t x = 0x2545F491u; /* xorshift32 */
    psxgte_reset(s);
    psxgte_set_tier(s, PSXGTE_TIER_PRECISE);
    psxgte_set_aspect_ratio(s, 16, 9);
    for (unsigned r = 0; r < PSXGTE_NUM_REGS; r++) {
        x ^= x << 13;
        x ^= x >> 17;
        x ^= x << 5;
        psxgte_write(s, r, x);
    }
    for (size_t i = 0; i < sizeof commands / sizeof commands[0]; i++)
        psxgte_execute(s, commands[i]);
    psxgte_set_tier(s, PSXGTE_TIER_NOFLAGS);
}

static int write_file(const char *path, const void *data, size_t n)
{
    FILE *f = fopen(path, "wb");
    if (!f || fwrite(data, 1, n, f) != n || fclose(f) != 0) {
        fprintf(stderr, "%s: cannot write\n", path);
        return 0;
    }
    return 1;
}

/* The state as text: "NAME XXXXXXXX" for the 64 registers, "tier N",
 * "precise F R G B" (colour units, exact multiples of 1/16) and "aspect N D"
 * (a dump without it, of a version 1 blob, means 0/0). */
static int write_dump(const char *path, const psxgte_state *s)
{
    FILE *f = fopen(path, "wb");
    if (!f) {
        fprintf(stderr, "%s: cannot write\n", path);
        return 0;
    }
    for (unsigned r = 0; r < PSXGTE_NUM_REGS; r++)
        fprintf(f, "%s %08lX\n", psxgte_reg_name(r), (unsigned long)psxgte_get_raw(s, r));
    fprintf(f, "tier %d\n", (int)psxgte_get_tier(s));
    for (unsigned i = 0; i < 3; i++) {
        float c[3];
        psxgte_precise_colour(s, i, c);
        fprintf(f, "precise %u %.4f %.4f %.4f\n", i, c[0], c[1], c[2]);
    }
    unsigned num, den;
    psxgte_get_aspect_ratio(s, &num, &den);
    fprintf(f, "aspect %u %u\n", num, den);
    return fclose(f) == 0;
}

static long read_file(const char *path, uint8_t *buf, size_t cap)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        fprintf(stderr, "%s: cannot open\n", path);
        return -1;
    }
    size_t n = fread(buf, 1, cap, f);
    fclose(f);
    return (long)n;
}

/* Compare a loaded state with the dump, line by line; returns mismatches. */
static int check_dump(const char *path, const psxgte_state *s)
{
    FILE *f = fopen(path, "r");
    char line[128];
    int bad = 0, lineno = 0, regs = 0, precise = 0, tier = 0;
    unsigned want_num = 0, want_den = 0, num, den;
    if (!f) {
        fprintf(stderr, "%s: cannot open\n", path);
        return 1;
    }
    while (fgets(line, sizeof line, f)) {
        char name[32];
        unsigned long v;
        unsigned i;
        int t;
        float c[3], e[3];
        lineno++;
        if (sscanf(line, "aspect %u %u", &want_num, &want_den) == 2) {
            continue;
        } else if (sscanf(line, "tier %d", &t) == 1) {
            tier++;
            if (t != (int)psxgte_get_tier(s)) {
                printf("%s:%d: tier %d, loaded %d\n", path, lineno, t, (int)psxgte_get_tier(s));
                bad++;
            }
        } else if (sscanf(line, "precise %u %f %f %f", &i, &e[0], &e[1], &e[2]) == 4 && i < 3) {
            precise++;
            psxgte_precise_colour(s, i, c);
            if (c[0] != e[0] || c[1] != e[1] || c[2] != e[2]) {
                printf("%s:%d: precise %u loaded %.4f %.4f %.4f\n", path, lineno, i, c[0], c[1],
                       c[2]);
                bad++;
            }
        } else if (sscanf(line, "%31s %lx", name, &v) == 2 && regs < PSXGTE_NUM_REGS) {
            unsigned r = (unsigned)regs++;
            uint32_t got = psxgte_get_raw(s, r);
            if (strcmp(name, psxgte_reg_name(r)) != 0) {
                printf("%s:%d: expected register %s, found '%s'\n", path, lineno,
                       psxgte_reg_name(r), name);
                bad++;
            } else if (got != (uint32_t)v) {
                printf("%s:%d: %s expected %08lX, loaded %08lX\n", path, lineno, name, v,
                       (unsigned long)got);
                bad++;
            }
        } else {
            printf("%s:%d: unreadable line\n", path, lineno);
            bad++;
        }
    }
    fclose(f);
    psxgte_get_aspect_ratio(s, &num, &den);
    if (num != want_num || den != want_den) {
        printf("%s: aspect %u:%u, loaded %u:%u\n", path, want_num, want_den, num, den);
        bad++;
    }
    if (regs != PSXGTE_NUM_REGS || tier != 1 || precise != 3) {
        printf("%s: %d registers, %d tier and %d precise lines (want 64, 1, 3)\n", path, regs,
               tier, precise);
        bad++;
    }
    if (!bad)
        printf("%s: %d registers, the tier and %d precise colours match\n", path, regs, precise);
    return bad;
}

int main(int argc, char **argv)
{
    psxgte_state s;
    uint8_t blob[PSXGTE_SAVESTATE_SIZE], other[PSXGTE_SAVESTATE_SIZE + 1];
    if (argc != 4) {
        fprintf(stderr, "usage: test_savestate_xplat make|load|same BLOB FILE\n");
        return 2;
    }
    if (!strcmp(argv[1], "make")) {
        recipe(&s);
        if (psxgte_save(&s, blob, sizeof blob) != sizeof blob)
            return 1;
        return write_file(argv[2], blob, sizeof blob) && write_dump(argv[3], &s) ? 0 : 1;
    }
    if (!strcmp(argv[1], "load")) {
        long n = read_file(argv[2], other, sizeof other);
        /* version 1 blobs (8 bytes shorter, no aspect ratio) load too */
        if (n != (long)PSXGTE_SAVESTATE_SIZE && n != (long)PSXGTE_SAVESTATE_SIZE - 8) {
            printf("%s: %ld bytes, expected %u\n", argv[2], n, PSXGTE_SAVESTATE_SIZE);
            return 1;
        }
        /* a state unlike the recipe's, so a load that writes nothing fails;
         * its aspect ratio (5:4) is neither the recipe's 16:9 nor the 0/0 a
         * version 1 blob loads as, so a load must set both terms */
        psxgte_reset(&s);
        psxgte_set_aspect_ratio(&s, 5, 4);
        int rc = psxgte_load(&s, other, (size_t)n);
        if (rc != PSXGTE_LOAD_OK) {
            printf("%s: psxgte_load returned %d\n", argv[2], rc);
            return 1;
        }
        return check_dump(argv[3], &s) ? 1 : 0;
    }
    if (!strcmp(argv[1], "same")) {
        long n = read_file(argv[2], other, sizeof other);
        recipe(&s);
        if (psxgte_save(&s, blob, sizeof blob) != sizeof blob ||
            !write_file(argv[3], blob, sizeof blob))
            return 1;
        if (n != (long)PSXGTE_SAVESTATE_SIZE) {
            printf("%s: %ld bytes, expected %u\n", argv[2], n, PSXGTE_SAVESTATE_SIZE);
            return 1;
        }
        for (size_t i = 0; i < sizeof blob; i++)
            if (blob[i] != other[i]) {
                printf("%s: byte %lu is %02X, %s has %02X\n", argv[3], (unsigned long)i, blob[i],
                       argv[2], other[i]);
                return 1;
            }
        printf("%s: %u bytes, identical to %s\n", argv[3], PSXGTE_SAVESTATE_SIZE, argv[2]);
        return 0;
    }
    fprintf(stderr, "usage: test_savestate_xplat make|load|same BLOB FILE\n");
    return 2;
}
