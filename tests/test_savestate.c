/*
 * Savestates: round trip of every vector state (registers, tier, precise
 * FIFO and the behaviour of the following commands), the byte layout,
 * refusal of every truncation and single-bit flip, and the invariant checks
 * behind a correct checksum.
 * usage: test_savestate FILE.vec...
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

#define SIZE PSXGTE_SAVESTATE_SIZE

/* Independent CRC-32 (IEEE, reflected) to forge blobs with a valid sum. */
static uint32_t ref_crc32(const uint8_t *p, size_t n)
{
    uint32_t crc = 0xFFFFFFFFu;
    while (n--) {
        crc ^= *p++;
        for (int b = 0; b < 8; b++)
            crc = (crc & 1) ? (crc >> 1) ^ 0xEDB88320u : crc >> 1;
    }
    return ~crc;
}

static uint32_t get_le(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

static void put_le(uint8_t *p, uint32_t v)
{
    for (int i = 0; i < 4; i++)
        p[i] = (uint8_t)(v >> (8 * i));
}

static void fix_crc(uint8_t *blob)
{
    put_le(blob + SIZE - 4, ref_crc32(blob, SIZE - 4));
}

/* Commands run after a restore to compare behaviour, not just registers. */
static const uint32_t followers[] = {
    PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0), PSXGTE_CMD(PSXGTE_OP_NCDT, 1, 0, 0, 0, 1),
    PSXGTE_CMD(PSXGTE_OP_MVMVA, 0, 3, 3, 2, 0), PSXGTE_CMD(PSXGTE_OP_GPL, 1, 0, 0, 0, 0),
    PSXGTE_CMD(PSXGTE_OP_DPCT, 1, 0, 0, 0, 0), PSXGTE_CMD(PSXGTE_OP_AVSZ4, 0, 0, 0, 0, 0)};

static int same_state(const psxgte_state *a, const psxgte_state *b)
{
    for (unsigned r = 0; r < PSXGTE_NUM_REGS; r++)
        if (psxgte_get_raw(a, r) != psxgte_get_raw(b, r))
            return 0;
    if (psxgte_get_tier(a) != psxgte_get_tier(b))
        return 0;
    for (unsigned f = 0; f < 3; f++) {
        float x[3], y[3];
        psxgte_precise_colour(a, f, x);
        psxgte_precise_colour(b, f, y);
        if (memcmp(x, y, sizeof x))
            return 0;
    }
    return 1;
}

static void round_trip(const psxgte_state *s, const char *what)
{
    uint8_t blob[SIZE], again[SIZE];
    CHECK(psxgte_save(s, blob, sizeof blob) == SIZE, "%s: save", what);
    psxgte_state fresh;
    psxgte_reset(&fresh);
    int rc = psxgte_load(&fresh, blob, sizeof blob);
    CHECK(rc == PSXGTE_LOAD_OK, "%s: load returned %d", what, rc);
    CHECK(same_state(s, &fresh), "%s: restored state differs", what);
    CHECK(psxgte_save(&fresh, again, sizeof again) == SIZE && !memcmp(blob, again, SIZE),
          "%s: second save differs", what);
    psxgte_state a = *s, b = fresh;
    for (size_t i = 0; i < sizeof followers / sizeof followers[0]; i++) {
        CHECK(psxgte_execute(&a, followers[i]) == psxgte_execute(&b, followers[i]), "cycles");
        CHECK(same_state(&a, &b), "%s: command %07x after restore differs", what,
              (unsigned)followers[i]);
    }
}

static void test_round_trips(const test_vectors *tv)
{
    unsigned long n = 0;
    char what[160];
    for (size_t f = 0; f < tv->nfiles; f++) {
        for (size_t k = 0; k < tv->files[f].ncases; k++) {
            const vec_case *c = &tv->files[f].cases[k];
            psxgte_state s;
            test_case_state(c, &s);
            snprintf(what, sizeof what, "case %s", c->name);
            round_trip(&s, what);
            /* The same case through the precise tier fills the colour FIFO
             * beside RGB0..2. */
            psxgte_reset(&s);
            psxgte_set_tier(&s, PSXGTE_TIER_PRECISE);
            vec_apply_writes(c, &s);
            if (c->has_command)
                psxgte_execute(&s, c->command);
            round_trip(&s, what);
            n += 2;
        }
    }
    for (int i = 0; i < 500; i++) {
        psxgte_state s;
        test_random_state(&s);
        psxgte_set_tier(&s, (psxgte_tier)(test_rand() % PSXGTE_NUM_TIERS));
        psxgte_execute(&s, PSXGTE_CMD(PSXGTE_OP_NCDT, test_rand() & 1, 0, 0, 0, 0));
        round_trip(&s, "random state");
        n++;
    }
    CHECK(n > 2000, "only %lu round trips: vectors missing?", n);
}

static void test_layout(void)
{
    psxgte_state s;
    uint8_t blob[SIZE + 8];
    psxgte_reset(&s);
    CHECK(psxgte_savestate_size() == SIZE, "size");
    memset(blob, 0xA5, sizeof blob);
    CHECK(psxgte_save(&s, blob, SIZE - 1) == 0, "short buffer accepted");
    CHECK(blob[0] == 0xA5, "short buffer written");
    CHECK(psxgte_save(&s, NULL, 0) == 0, "NULL buffer");

    psxgte_write(&s, PSXGTE_VXY0, 0x11223344u);
    psxgte_write(&s, PSXGTE_FLAG, 0x00400000u);
    psxgte_set_tier(&s, PSXGTE_TIER_NOFLAGS);
    CHECK(psxgte_save(&s, blob, sizeof blob) == SIZE, "save into a larger buffer");
    CHECK(!memcmp(blob, "PGTE", 4), "magic");
    CHECK(get_le(blob + 4) == PSXGTE_SAVESTATE_VERSION, "version field");
    CHECK(get_le(blob + 8) == SIZE, "size field");
    /* Registers are little-endian words from offset 12, in number order. */
    CHECK(blob[12] == 0x44 && blob[13] == 0x33 && blob[14] == 0x22 && blob[15] == 0x11,
          "VXY0 bytes %02x %02x %02x %02x", blob[12], blob[13], blob[14], blob[15]);
    CHECK(get_le(blob + 12 + 4 * PSXGTE_LZCR) == 32, "LZCR saved as read");
    CHECK(get_le(blob + 12 + 4 * PSXGTE_FLAG) == 0x00400000u, "FLAG");
    CHECK(get_le(blob + 12 + 4 * 64) == PSXGTE_TIER_NOFLAGS, "tier after the registers");
    CHECK(get_le(blob + SIZE - 4) == ref_crc32(blob, SIZE - 4), "CRC-32 of the rest");
    CHECK(blob[SIZE] == 0xA5, "wrote past the blob");
    /* A longer buffer is fine: only the blob is read. */
    psxgte_state t;
    psxgte_reset(&t);
    CHECK(psxgte_load(&t, blob, sizeof blob) == PSXGTE_LOAD_OK, "load from a longer buffer");
    CHECK(same_state(&s, &t), "longer buffer");
}

/* A state full of distinct values, and a different target to restore into
 * so that "untouched" is visible. */
static void rich_state(psxgte_state *s)
{
    test_random_state(s);
    psxgte_set_tier(s, PSXGTE_TIER_PRECISE);
    psxgte_execute(s, PSXGTE_CMD(PSXGTE_OP_NCDT, 1, 0, 0, 0, 0));
}

static void expect_refused(const uint8_t *blob, size_t len, int want, const char *what)
{
    psxgte_state target, before;
    test_random_state(&target);
    before = target;
    int rc = psxgte_load(&target, blob, len);
    CHECK(rc != PSXGTE_LOAD_OK, "%s: accepted", what);
    CHECK(want == 0 || rc == want, "%s: returned %d, expected %d", what, rc, want);
    CHECK(!memcmp(&target, &before, sizeof target), "%s: state changed", what);
}

static void test_corruption(void)
{
    psxgte_state s;
    uint8_t blob[SIZE], bad[SIZE];
    char what[64];
    rich_state(&s);
    CHECK(psxgte_save(&s, blob, SIZE) == SIZE, "save");

    expect_refused(NULL, SIZE, PSXGTE_LOAD_BAD_SIZE, "NULL");
    for (size_t len = 0; len < SIZE; len++) {
        snprintf(what, sizeof what, "truncated to %zu", len);
        expect_refused(blob, len, PSXGTE_LOAD_BAD_SIZE, what);
    }
    for (size_t bit = 0; bit < 8 * SIZE; bit++) {
        memcpy(bad, blob, SIZE);
        bad[bit / 8] ^= (uint8_t)(1u << (bit % 8));
        int want = bit < 32 ? PSXGTE_LOAD_BAD_MAGIC
                 : bit < 64 ? PSXGTE_LOAD_BAD_VERSION
                 : bit < 96 ? PSXGTE_LOAD_BAD_SIZE
                            : PSXGTE_LOAD_BAD_CHECKSUM;
        snprintf(what, sizeof what, "bit %zu flipped", bit);
        expect_refused(bad, SIZE, want, what);
    }
}

/* Register reg of the blob set to v, checksum recomputed. */
static void forge(const uint8_t *blob, uint8_t *out, unsigned word, uint32_t v)
{
    memcpy(out, blob, SIZE);
    put_le(out + 12 + 4 * word, v);
    fix_crc(out);
}

static void test_invariants(void)
{
    psxgte_state s;
    uint8_t blob[SIZE], bad[SIZE];
    rich_state(&s);
    psxgte_write(&s, PSXGTE_VZ0, 0x1234u);
    psxgte_write(&s, PSXGTE_LZCS, 0x0000F000u);
    psxgte_set_aspect_ratio(&s, 16, 9);
    psxgte_save(&s, blob, SIZE);
    uint32_t sxy2 = get_le(blob + 12 + 4 * PSXGTE_SXY2);
    uint32_t orgb = get_le(blob + 12 + 4 * PSXGTE_ORGB);
    static const struct {
        unsigned word;
        uint32_t value;
        const char *what;
    } cases[] = {
        {PSXGTE_VZ0, 0x00008000u, "VZ0 not sign-extended"},
        {PSXGTE_IR1, 0x7FFF8000u, "IR1 not sign-extended"},
        {PSXGTE_OTZ, 0xFFFF0000u, "OTZ above 16 bits"},
        {PSXGTE_SZ3, 0x00010000u, "SZ3 above 16 bits"},
        {PSXGTE_H, 0x00008000u, "H not sign-extended"},
        {PSXGTE_RT33, 0x00018000u, "RT33 upper half"},
        {PSXGTE_FLAG, 0x00000001u, "FLAG bit 0"},
        {PSXGTE_FLAG, 0x80000000u, "FLAG bit 31 alone"},
        {PSXGTE_FLAG, 0x01000000u, "FLAG bit 24 without 31"},
        {PSXGTE_LZCR, 5u, "LZCR not from LZCS"},
        {64, PSXGTE_NUM_TIERS, "tier out of range"},
        {64, 0xFFFFFFFFu, "tier -1"},
        /* words 74 and 75 (after the tier and the nine precise colours):
         * the aspect ratio, each term 16 bits, both zero or neither */
        {74, 0x10000u, "aspect numerator above 16 bits"},
        {75, 0x10000u, "aspect denominator above 16 bits"},
        {74, 0, "aspect numerator 0, denominator 9"},
        {75, 0, "aspect denominator 0, numerator 16"},
    };
    for (size_t i = 0; i < sizeof cases / sizeof cases[0]; i++) {
        forge(blob, bad, cases[i].word, cases[i].value);
        expect_refused(bad, SIZE, PSXGTE_LOAD_BAD_STATE, cases[i].what);
    }
    forge(blob, bad, PSXGTE_SXYP, sxy2 ^ 1u);
    expect_refused(bad, SIZE, PSXGTE_LOAD_BAD_STATE, "SXYP differs from SXY2");
    forge(blob, bad, PSXGTE_IRGB, orgb ^ 1u);
    expect_refused(bad, SIZE, PSXGTE_LOAD_BAD_STATE, "IRGB differs from ORGB");
    forge(blob, bad, PSXGTE_ORGB, orgb | 0x8000u);
    expect_refused(bad, SIZE, PSXGTE_LOAD_BAD_STATE, "ORGB bit 15");

    /* The largest terms load as they are. */
    CHECK(get_le(blob + 12 + 4 * 74) == 16 && get_le(blob + 12 + 4 * 75) == 9,
          "aspect words 74, 75: %u:%u", get_le(blob + 12 + 4 * 74), get_le(blob + 12 + 4 * 75));
    forge(blob, bad, 74, 0xFFFFu);
    memcpy(blob, bad, SIZE);
    forge(blob, bad, 75, 0xFFFFu);
    {
        psxgte_state t;
        unsigned num = 0, den = 0;
        psxgte_reset(&t);
        CHECK(psxgte_load(&t, bad, SIZE) == PSXGTE_LOAD_OK, "aspect 0xFFFF:0xFFFF refused");
        psxgte_get_aspect_ratio(&t, &num, &den);
        CHECK(num == 0xFFFFu && den == 0xFFFFu, "aspect 0xFFFF:0xFFFF loaded as %u:%u", num, den);
    }
    psxgte_save(&s, blob, SIZE);

    /* Version and size mismatches with a valid checksum. */
    memcpy(bad, blob, SIZE);
    put_le(bad + 4, PSXGTE_SAVESTATE_VERSION + 1);
    fix_crc(bad);
    expect_refused(bad, SIZE, PSXGTE_LOAD_BAD_VERSION, "newer version");
    memcpy(bad, blob, SIZE);
    put_le(bad + 8, SIZE + 4);
    fix_crc(bad);
    expect_refused(bad, SIZE, PSXGTE_LOAD_BAD_SIZE, "size field");

    /* Any word changed and the checksum fixed: refused as BAD_STATE, or
     * accepted with every invariant holding (saving it again gives the
     * same bytes). */
    unsigned long accepted = 0;
    for (int i = 0; i < 20000; i++) {
        unsigned word = test_rand() % (64 + 1 + 9 + 2);
        forge(blob, bad, word, test_rng_word(&test_default_rng));
        psxgte_state t, before;
        test_random_state(&t);
        before = t;
        int rc = psxgte_load(&t, bad, SIZE);
        if (rc == PSXGTE_LOAD_OK) {
            uint8_t again[SIZE];
            accepted++;
            psxgte_save(&t, again, SIZE);
            CHECK(!memcmp(again, bad, SIZE), "accepted word %u is not canonical", word);
        } else {
            CHECK(rc == PSXGTE_LOAD_BAD_STATE, "word %u: %d", word, rc);
            CHECK(!memcmp(&t, &before, sizeof t), "word %u: refused but changed", word);
        }
    }
    CHECK(accepted > 1000 && accepted < 19000, "%lu of 20000 accepted", accepted);
}

/* Hook pointers belong to the emulator: a load keeps them. */
static void test_keeps_hooks(void)
{
    psxgte_state s, t;
    uint8_t blob[SIZE];
    rich_state(&s);
    psxgte_save(&s, blob, SIZE);
    psxgte_reset(&t);
    int marker = 0;
    t.hooks.user = &marker;
    CHECK(psxgte_load(&t, blob, SIZE) == PSXGTE_LOAD_OK, "load");
    CHECK(t.hooks.user == &marker, "hooks lost");
}

int main(int argc, char **argv)
{
    test_vectors tv;
    test_load_vectors(&tv, 1, argc, argv);
    test_layout();
    test_round_trips(&tv);
    test_corruption();
    test_invariants();
    test_keeps_hooks();
    test_free_vectors(&tv);
    return test_summary();
}
