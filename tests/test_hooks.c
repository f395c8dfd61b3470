/*
 * Precision hooks never change a result. Built twice: against psxgte_hooks
 * (hooks compiled in and registered on every state) and against psxgte.
 * Both print a digest of every register after every vector case in every
 * tier and after a random command stream; the test hooks.same_results
 * compares the two outputs. With hooks the program also checks that each
 * hook value rounds to the exact SX2/SY2 or colour bytes, that each command
 * calls the hooks as often as it pushes, and that the vectors still pass.
 * usage: test_hooks FILE.vec...
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

#define BIT_EXACT_TIERS (PSXGTE_TIER_PRECISE + 1)

#if defined(PSXGTE_ENABLE_HOOKS) && PSXGTE_ENABLE_HOOKS && !defined(PSXGTE_TEST_HOOKS_UNSET)
#define WITH_HOOKS 1
#else
#define WITH_HOOKS 0
#endif

typedef struct recorder {
    int nsxy, ncolour;
    int64_t sxy[8][2];
    int32_t colour[8][3];
} recorder;

#if WITH_HOOKS
static void on_sxy(void *user, const psxgte_state *s, int64_t x, int64_t y)
{
    recorder *r = user;
    (void)s;
    if (r->nsxy < 8) {
        r->sxy[r->nsxy][0] = x;
        r->sxy[r->nsxy][1] = y;
    }
    r->nsxy++;
}

static void on_colour(void *user, const psxgte_state *s, int32_t red, int32_t green,
                      int32_t blue)
{
    recorder *r = user;
    (void)s;
    if (r->ncolour < 8) {
        r->colour[r->ncolour][0] = red;
        r->colour[r->ncolour][1] = green;
        r->colour[r->ncolour][2] = blue;
    }
    r->ncolour++;
}

static int64_t floor_shift(int64_t x, unsigned n)
{
    return x >= 0 ? x >> n : -((-x + ((int64_t)1 << n) - 1) >> n);
}

static int64_t clamp(int64_t x, int64_t lo, int64_t hi)
{
    return x < lo ? lo : x > hi ? hi : x;
}

/* Pushes of SXY and of colour per opcode. */
static void expected_calls(uint32_t cmd, int *nsxy, int *ncolour)
{
    *nsxy = *ncolour = 0;
    switch (cmd & 0x3Fu) {
    case 0x00: case PSXGTE_OP_RTPS: *nsxy = 1; break;
    case PSXGTE_OP_RTPT: *nsxy = 3; break;
    case PSXGTE_OP_NCT: case PSXGTE_OP_NCCT: case PSXGTE_OP_NCDT: case PSXGTE_OP_DPCT:
        *ncolour = 3;
        break;
    case PSXGTE_OP_NCS: case PSXGTE_OP_NCCS: case PSXGTE_OP_NCDS: case PSXGTE_OP_CC:
    case PSXGTE_OP_CDP: case PSXGTE_OP_DCPL: case 0x1A: case PSXGTE_OP_DPCS:
    case PSXGTE_OP_INTPL: case PSXGTE_OP_GPF: case PSXGTE_OP_GPL:
        *ncolour = 1;
        break;
    default: break;
    }
}

/* The last n pushes are FIFO entries 3-n..2. */
static void check_rounding(const psxgte_state *s, const recorder *r, uint32_t cmd)
{
    int want_sxy, want_colour;
    expected_calls(cmd, &want_sxy, &want_colour);
    CHECK(r->nsxy == want_sxy && r->ncolour == want_colour,
          "command %07x: %d SXY and %d colour calls", (unsigned)cmd, r->nsxy, r->ncolour);
    for (int i = 0; i < r->nsxy && i < 3; i++) {
        uint32_t sxy = psxgte_get_raw(s, PSXGTE_SXY0 + (unsigned)(3 - r->nsxy + i));
        int64_t sx = clamp(floor_shift(r->sxy[i][0], 16), -0x400, 0x3FF);
        int64_t sy = clamp(floor_shift(r->sxy[i][1], 16), -0x400, 0x3FF);
        CHECK((uint32_t)(sx & 0xFFFF) == (sxy & 0xFFFFu) && (uint32_t)(sy & 0xFFFF) == sxy >> 16,
              "command %07x vertex %d: hook %lld,%lld vs SXY %08x", (unsigned)cmd, i,
              (long long)r->sxy[i][0], (long long)r->sxy[i][1], (unsigned)sxy);
    }
    for (int i = 0; i < r->ncolour && i < 3; i++) {
        uint32_t rgb = psxgte_get_raw(s, PSXGTE_RGB0 + (unsigned)(3 - r->ncolour + i));
        for (unsigned c = 0; c < 3; c++) {
            int64_t byte = clamp(floor_shift(r->colour[i][c], 4), 0, 255);
            CHECK((uint32_t)byte == ((rgb >> (8 * c)) & 0xFFu),
                  "command %07x push %d channel %u: hook %ld vs RGB %08x", (unsigned)cmd, i, c,
                  (long)r->colour[i][c], (unsigned)rgb);
        }
    }
}
#endif

static uint32_t digest = 2166136261u;
static void digest_word(uint32_t v)
{
    for (int b = 0; b < 4; b++)
        digest = (digest ^ ((v >> (8 * b)) & 0xFFu)) * 16777619u;
}

static void digest_state(const psxgte_state *s)
{
    for (unsigned r = 0; r < PSXGTE_NUM_REGS; r++)
        digest_word(psxgte_get_raw(s, r));
}

/* Run one command on s (hooks registered when compiled in) and check. */
static void run(psxgte_state *s, uint32_t cmd)
{
#if WITH_HOOKS
    recorder rec;
    memset(&rec, 0, sizeof rec);
    psxgte_state plain = *s;
    psxgte_set_hooks(s, on_sxy, on_colour, &rec);
    psxgte_execute(s, cmd);
    psxgte_set_hooks(s, NULL, NULL, NULL);
    check_rounding(s, &rec, cmd);
    /* The same command with no hook registered: identical registers. */
    psxgte_execute(&plain, cmd);
    for (unsigned r = 0; r < PSXGTE_NUM_REGS; r++)
        CHECK(psxgte_get_raw(&plain, r) == psxgte_get_raw(s, r), "command %07x reg %s",
              (unsigned)cmd, psxgte_reg_name(r));
#else
    psxgte_execute(s, cmd);
#endif
}

/* A lighting batch in a build with hooks: with a colour hook set, each
 * element's push calls it, as the single command does (the lanes compute
 * no hook values, so the batch must not use them then); the colours are
 * the single commands' either way and go into the digest. */
static void batch_hooks(void)
{
    enum { N = 24 };
    test_rng r = {0x484F4F4B42415443ull};
    for (int round = 0; round < 8; round++) {
        uint32_t in[N * 2], rgb[N];
        psxgte_state s;
        test_lighting_state(&r, &s);
        psxgte_set_tier(&s, (round & 1) ? PSXGTE_TIER_NOFLAGS : PSXGTE_TIER_EXACT);
        test_normal_inputs(&r, in, N);
        recorder rec = {0};
#if WITH_HOOKS
        psxgte_set_hooks(&s, on_sxy, on_colour, &rec);
#endif
        uint32_t cmd = PSXGTE_CMD(PSXGTE_OP_NCDS, 1, 0, 0, 0, (round >> 1) & 1);
        int rc = psxgte_light_batch(&s, cmd, N, in, rgb, NULL, PSXGTE_BATCH_AUTO);
        CHECK(rc == 0, "light batch round %d: %d", round, rc);
#if WITH_HOOKS
        psxgte_set_hooks(&s, NULL, NULL, NULL);
        CHECK(rec.ncolour == N, "light batch round %d: %d colour hook calls for %d elements",
              round, rec.ncolour, (int)N);
#else
        (void)rec;
#endif
        for (size_t e = 0; e < N; e++)
            digest_word(rgb[e]);
        digest_state(&s);
    }
}

int main(int argc, char **argv)
{
    test_vectors tv;
    test_load_vectors(&tv, 1, argc, argv);
    unsigned long cases = 0, failed = 0;
    /* The bit-exact tiers; the float tier computes no hook values. */
    for (unsigned tier = 0; tier < BIT_EXACT_TIERS; tier++) {
        for (size_t f = 0; f < tv.nfiles; f++) {
            for (size_t k = 0; k < tv.files[f].ncases; k++) {
                const vec_case *c = &tv.files[f].cases[k];
                psxgte_state s;
                psxgte_reset(&s);
                psxgte_set_tier(&s, (psxgte_tier)tier);
                vec_apply_writes(c, &s);
                if (c->has_command)
                    run(&s, c->command);
                int ok = 1;
                for (size_t i = 0; i < c->nreads; i++)
                    if (psxgte_read(&s, c->reads[i].reg) != c->reads[i].value &&
                        !(tier == PSXGTE_TIER_NOFLAGS && c->reads[i].reg == PSXGTE_FLAG))
                        ok = 0;
                failed += !ok;
                digest_state(&s);
                cases++;
            }
        }
    }
    CHECK(failed == 0, "%lu vector cases failed", failed);
    /* A random command stream over random states, every bit-exact tier. */
    for (int i = 0; i < 3000; i++) {
        psxgte_state s;
        test_random_state(&s);
        psxgte_set_tier(&s, (psxgte_tier)(test_rand() % BIT_EXACT_TIERS));
        for (int j = 0; j < 4; j++) {
            run(&s, test_rand());
            digest_state(&s);
        }
    }
    batch_hooks();
    test_free_vectors(&tv);
    printf("%lu vector cases, digest %08x\n", cases, (unsigned)digest);
    return test_summary();
}
