/*
 * Liveness masks against what the commands actually do. For every command
 * word (every opcode with each sf/lm, every MVMVA mx/v/cv, plus random
 * ignored bits):
 *   - on every vector state and on random states, every register whose read
 *     value changed is in `writes`;
 *   - perturbing a register outside `reads` never changes a register in
 *     `writes`;
 *   - over all states each register in `writes` changed at least once and
 *     each register in `reads` made a difference at least once (so the
 *     masks are not padded).
 * usage: test_liveness FILE.vec...
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

#define DERIVED                                                               \
    (PSXGTE_REG_BIT(PSXGTE_SXYP) | PSXGTE_REG_BIT(PSXGTE_IRGB) |              \
     PSXGTE_REG_BIT(PSXGTE_ORGB) | PSXGTE_REG_BIT(PSXGTE_LZCR))

static uint32_t commands[1024];
static size_t ncommands;

static void build_commands(void)
{
    for (uint32_t op = 0; op < 64; op++)
        for (uint32_t f = 0; f < 4; f++)
            commands[ncommands++] = PSXGTE_CMD(op, f & 1, 0, 0, 0, f >> 1);
    for (uint32_t f = 0; f < 256; f++)
        commands[ncommands++] = PSXGTE_CMD(PSXGTE_OP_MVMVA, f & 1, (f >> 1) & 3, (f >> 3) & 3,
                                           (f >> 5) & 3, f >> 7);
    /* Ignored bits (6..9, 11..12, 20..31) must not change the masks. */
    for (int i = 0; i < 128; i++)
        commands[ncommands++] = test_rand();
}

/* Registers whose read value differs between two snapshots. */
static uint64_t diff(const uint32_t a[64], const uint32_t b[64])
{
    uint64_t m = 0;
    for (unsigned r = 0; r < 64; r++)
        if (a[r] != b[r])
            m |= PSXGTE_REG_BIT(r);
    return m;
}

static uint64_t seen_writes[1024], seen_reads[1024];

/* Opcode, plus mx/v/cv for MVMVA: what the masks may depend on. */
static unsigned mask_key(uint32_t cmd)
{
    unsigned op = cmd & 0x3Fu;
    return op == PSXGTE_OP_MVMVA ? 64u * ((cmd >> 13) & 0x3Fu) + op : op;
}

static void check_writes(const psxgte_state *start, size_t ci, const char *what)
{
    uint64_t reads, writes;
    uint32_t before[64], after[64];
    psxgte_command_regs(commands[ci], &reads, &writes);
    psxgte_state s = *start;
    test_snapshot(&s, before);
    psxgte_execute(&s, commands[ci]);
    test_snapshot(&s, after);
    uint64_t changed = diff(before, after);
    CHECK(!(changed & ~writes), "%s: command %07x changed %016llx outside writes %016llx",
          what, (unsigned)commands[ci], (unsigned long long)(changed & ~writes),
          (unsigned long long)writes);
    seen_writes[ci] |= changed;
}

/* Perturb every register (as CTC2/MTC2 store it, without FIFO moves) one at
 * a time and compare the command's outputs. */
static void check_reads(const psxgte_state *start, size_t ci)
{
    uint64_t reads, writes;
    uint32_t ref[64], out[64];
    psxgte_command_regs(commands[ci], &reads, &writes);
    psxgte_state s = *start;
    psxgte_execute(&s, commands[ci]);
    test_snapshot(&s, ref);
    for (unsigned r = 0; r < 64; r++) {
        if (DERIVED & PSXGTE_REG_BIT(r))
            continue;
        psxgte_state p = *start;
        uint32_t old = psxgte_get_raw(&p, r);
        /* Replace the value, or change it by a middling amount in one
         * half (saturation and rounding hide small changes). */
        uint32_t v = (test_rand() & 1) ? test_rng_word(&test_default_rng)
                                       : old ^ (1u << (8 + test_rand() % 8 + 16 * (test_rand() % 2)));
        psxgte_set_raw(&p, r, v);
        if (psxgte_get_raw(&p, r) == old)
            continue;
        psxgte_execute(&p, commands[ci]);
        test_snapshot(&p, out);
        uint64_t affected = diff(ref, out) & writes;
        if (affected)
            seen_reads[ci] |= PSXGTE_REG_BIT(r);
        CHECK(!affected || (reads & PSXGTE_REG_BIT(r)),
              "command %07x: register %s (not in reads) changed outputs %016llx",
              (unsigned)commands[ci], psxgte_reg_name(r), (unsigned long long)affected);
    }
}

int main(int argc, char **argv)
{
    test_vectors tv;
    test_load_vectors(&tv, 1, argc, argv);
    build_commands();

    /* Mask shape: FLAG always written, derived registers never read, LZCR
     * never written, same masks whatever the ignored bits. */
    for (size_t ci = 0; ci < ncommands; ci++) {
        uint64_t reads, writes, r2, w2;
        psxgte_command_regs(commands[ci], &reads, &writes);
        CHECK(writes & PSXGTE_REG_BIT(PSXGTE_FLAG), "%07x: FLAG", (unsigned)commands[ci]);
        CHECK(!(reads & DERIVED), "%07x: derived register in reads", (unsigned)commands[ci]);
        CHECK(!(writes & PSXGTE_REG_BIT(PSXGTE_LZCR)), "%07x: LZCR", (unsigned)commands[ci]);
        psxgte_command_regs(commands[ci] & 0xFE43Fu, &r2, &w2);
        CHECK(r2 == reads && w2 == writes, "%07x: ignored bits matter", (unsigned)commands[ci]);
    }
    psxgte_command_regs(0x02, NULL, NULL); /* either pointer may be NULL */

    unsigned long nstates = 0;
    for (size_t f = 0; f < tv.nfiles; f++) {
        for (size_t k = 0; k < tv.files[f].ncases; k++) {
            psxgte_state s;
            test_case_state(&tv.files[f].cases[k], &s);
            for (size_t ci = 0; ci < ncommands; ci++) {
                check_writes(&s, ci, tv.files[f].cases[k].name);
                /* Perturb a sample of the vector states too: they hold the
                 * extremes that reach the flag-only inputs (MVMVA cv = 2). */
                if (nstates % 16 == 0)
                    check_reads(&s, ci);
            }
            nstates++;
        }
    }
    CHECK(nstates > 1000, "only %lu vector states", nstates);
    for (int i = 0; i < 80; i++) {
        psxgte_state s;
        if (i % 2) {
            test_random_state(&s);
        } else {
            /* Moderate values (halves within +-1023) saturate little, so
             * every input shows through somewhere. */
            psxgte_reset(&s);
            for (unsigned r = 0; r < PSXGTE_NUM_REGS; r++) {
                uint32_t v = test_rand() & 0x03FF03FFu;
                v ^= (test_rand() & 1) ? 0xFFFF0000u : 0;
                v ^= (test_rand() & 1) ? 0x0000FFFFu : 0;
                psxgte_write(&s, r, v);
            }
        }
        for (size_t ci = 0; ci < ncommands; ci++) {
            check_writes(&s, ci, "random state");
            check_reads(&s, ci);
        }
    }
    /* Not padded: everything claimed was observed at least once, pooled
     * over the sf/lm variants of an opcode (and MVMVA mx/v/cv), since some
     * inputs show only near a limit (cv = 2 far colour reaches FLAG alone,
     * lm = 1 zeroes negative intermediates). */
    static uint64_t pooled_writes[64 * 64], pooled_reads[64 * 64];
    for (size_t ci = 0; ci < ncommands; ci++) {
        unsigned key = mask_key(commands[ci]);
        pooled_writes[key] |= seen_writes[ci];
        pooled_reads[key] |= seen_reads[ci];
    }
    for (size_t ci = 0; ci < ncommands; ci++) {
        uint64_t reads, writes;
        unsigned key = mask_key(commands[ci]);
        psxgte_command_regs(commands[ci], &reads, &writes);
        CHECK(pooled_writes[key] == writes, "%07x: writes %016llx but only %016llx changed",
              (unsigned)commands[ci], (unsigned long long)writes,
              (unsigned long long)pooled_writes[key]);
        CHECK(pooled_reads[key] == reads, "%07x: reads %016llx but only %016llx mattered",
              (unsigned)commands[ci], (unsigned long long)reads,
              (unsigned long long)pooled_reads[key]);
    }
    test_free_vectors(&tv);
    return test_summary();
}
