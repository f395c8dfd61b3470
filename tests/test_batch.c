/*
 * Lighting and triangle batches against the same sequence of single calls
 * (writes, psxgte_execute, reads): every output word and the whole final
 * state, for every implementation this CPU has (scalar, SSE4.1, AVX2, auto),
 * every tier, every supported command with all sf / lm combinations, on
 * random states and on every vector state.
 * usage: test_batch [--rounds N] [FILE.vec...]
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "psxgte.h"
#include "ref/ref_states.h"
#include "vec.h"

enum { MAXN = 41 };
static unsigned long failures, batches;
static const unsigned ops[] = {PSXGTE_OP_NCS, PSXGTE_OP_NCT, PSXGTE_OP_NCCS, PSXGTE_OP_NCCT,
                               PSXGTE_OP_NCDS, PSXGTE_OP_NCDT, PSXGTE_OP_CC, PSXGTE_OP_CDP};
static const char *const impl_names[] = {"auto", "scalar", "sse4.1", "avx2"};

static int is_triple(unsigned op)
{
    return op == PSXGTE_OP_NCT || op == PSXGTE_OP_NCCT || op == PSXGTE_OP_NCDT;
}

static int same_state(const psxgte_state *a, const psxgte_state *b)
{
    return memcmp(a->reg, b->reg, sizeof a->reg) == 0 &&
           memcmp(a->precise_rgb, b->precise_rgb, sizeof a->precise_rgb) == 0;
}

/* Element input words: realistic unit normals, small IR, or edge words. */
static void gen_inputs(rng *r, unsigned words, size_t n, uint32_t *in)
{
    for (size_t e = 0; e < n * words; e++) {
        uint32_t w[64];
        gen_words(r, w);
        in[e] = w[rng_below(r, 24)];
    }
}

static void fail(const char *what, uint32_t cmd, size_t n, unsigned tier, unsigned impl)
{
    if (++failures <= 10)
        printf("FAIL %s cmd=0x%07X n=%zu tier=%u impl=%s\n", what, (unsigned)cmd, n, tier,
               impl_names[impl]);
}

static void check_light(const psxgte_state *base, uint32_t cmd, size_t n, const uint32_t *in)
{
    unsigned op = cmd & 0x3F;
    unsigned words = op == PSXGTE_OP_CC || op == PSXGTE_OP_CDP ? 3 : is_triple(op) ? 6 : 2;
    unsigned outs = is_triple(op) ? 3 : 1;
    uint32_t want_rgb[MAXN * 3], want_flag[MAXN], rgb[MAXN * 3], flag[MAXN];
    for (unsigned t = 0; t < 3; t++) {
        psxgte_state a = *base;
        psxgte_set_tier(&a, (psxgte_tier)t);
        for (size_t e = 0; e < n; e++) {
            const uint32_t *w = in + e * words;
            if (words == 3) {
                for (unsigned c = 0; c < 3; c++)
                    psxgte_write(&a, PSXGTE_IR1 + c, w[c]);
            } else {
                for (unsigned v = 0; v < words / 2; v++) {
                    psxgte_write(&a, PSXGTE_VXY0 + 2 * v, w[2 * v]);
                    psxgte_write(&a, PSXGTE_VZ0 + 2 * v, w[2 * v + 1]);
                }
            }
            psxgte_execute(&a, cmd);
            for (unsigned k = 0; k < outs; k++)
                want_rgb[e * outs + k] = psxgte_read(&a, outs == 3 ? PSXGTE_RGB0 + k : PSXGTE_RGB2);
            want_flag[e] = psxgte_read(&a, PSXGTE_FLAG);
        }
        for (unsigned impl = 0; impl < 4; impl++) {
            if (!psxgte_batch_impl_available((psxgte_batch_impl)impl))
                continue;
            psxgte_state b = *base;
            psxgte_set_tier(&b, (psxgte_tier)t);
            memset(rgb, 0xAB, sizeof rgb);
            memset(flag, 0xAB, sizeof flag);
            int rc = psxgte_light_batch(&b, cmd, n, in, rgb, (n & 1) ? NULL : flag,
                                        (psxgte_batch_impl)impl);
            batches++;
            if (rc != 0 || !same_state(&a, &b) ||
                memcmp(rgb, want_rgb, n * outs * sizeof rgb[0]) != 0 ||
                (!(n & 1) && memcmp(flag, want_flag, n * sizeof flag[0]) != 0))
                fail("light", cmd, n, t, impl);
            /* in place: the colours written over the inputs they came from */
            uint32_t buf[MAXN * 6];
            psxgte_state c = *base;
            psxgte_set_tier(&c, (psxgte_tier)t);
            memcpy(buf, in, n * words * sizeof buf[0]);
            rc = psxgte_light_batch(&c, cmd, n, buf, buf, NULL, (psxgte_batch_impl)impl);
            batches++;
            if (rc != 0 || !same_state(&a, &c) ||
                memcmp(buf, want_rgb, n * outs * sizeof buf[0]) != 0)
                fail("light in place", cmd, n, t, impl);
        }
    }
}

static void check_triangles(const psxgte_state *base, uint32_t rtpt, uint32_t colour, size_t n,
                            const uint32_t *in)
{
    uint32_t want_g[MAXN * 7], want_rgb[MAXN * 3], want_flag[MAXN];
    uint32_t g[MAXN * 7], rgb[MAXN * 3], flag[MAXN];
    for (unsigned t = 0; t < 3; t++) {
        psxgte_state a = *base;
        psxgte_set_tier(&a, (psxgte_tier)t);
        for (size_t e = 0; e < n; e++) {
            const uint32_t *w = in + 12 * e;
            for (unsigned v = 0; v < 3; v++) {
                psxgte_write(&a, PSXGTE_VXY0 + 2 * v, w[2 * v]);
                psxgte_write(&a, PSXGTE_VZ0 + 2 * v, w[2 * v + 1]);
            }
            psxgte_execute(&a, rtpt);
            for (unsigned i = 0; i < 3; i++) {
                want_g[7 * e + i] = psxgte_read(&a, PSXGTE_SXY0 + i);
                want_g[7 * e + 3 + i] = psxgte_read(&a, PSXGTE_SZ1 + i);
            }
            want_g[7 * e + 6] = psxgte_read(&a, PSXGTE_FLAG);
            for (unsigned v = 0; v < 3; v++) {
                psxgte_write(&a, PSXGTE_VXY0 + 2 * v, w[6 + 2 * v]);
                psxgte_write(&a, PSXGTE_VZ0 + 2 * v, w[6 + 2 * v + 1]);
            }
            psxgte_execute(&a, colour);
            for (unsigned k = 0; k < 3; k++)
                want_rgb[3 * e + k] = psxgte_read(&a, PSXGTE_RGB0 + k);
            want_flag[e] = psxgte_read(&a, PSXGTE_FLAG);
        }
        for (unsigned impl = 0; impl < 4; impl++) {
            if (!psxgte_batch_impl_available((psxgte_batch_impl)impl))
                continue;
            psxgte_state b = *base;
            psxgte_set_tier(&b, (psxgte_tier)t);
            int rc = psxgte_triangle_batch(&b, rtpt, colour, n, in, g, rgb, flag,
                                           (psxgte_batch_impl)impl);
            batches++;
            if (rc != 0 || !same_state(&a, &b) || memcmp(g, want_g, n * 7 * sizeof g[0]) ||
                memcmp(rgb, want_rgb, n * 3 * sizeof rgb[0]) ||
                memcmp(flag, want_flag, n * sizeof flag[0]))
                fail("triangle", colour, n, t, impl);
        }
    }
}

static void check_state(rng *r, const psxgte_state *base, int small)
{
    uint32_t in[MAXN * 12];
    for (size_t i = 0; i < sizeof ops / sizeof ops[0]; i++) {
        unsigned f = rng_below(r, 4);
        uint32_t cmd = PSXGTE_CMD(ops[i], f & 1, 0, 0, 0, f >> 1);
        size_t n = small ? 1 + rng_below(r, 10) : rng_below(r, MAXN + 1);
        gen_inputs(r, 6, n, in);
        check_light(base, cmd, n, in);
    }
    unsigned f = rng_below(r, 16);
    size_t n = small ? 1 + rng_below(r, 10) : rng_below(r, MAXN + 1);
    gen_inputs(r, 12, n, in);
    static const unsigned triples[] = {PSXGTE_OP_NCT, PSXGTE_OP_NCCT, PSXGTE_OP_NCDT};
    check_triangles(base, PSXGTE_CMD(PSXGTE_OP_RTPT, f & 1, 0, 0, 0, (f >> 1) & 1),
                    PSXGTE_CMD(triples[rng_below(r, 3)], (f >> 2) & 1, 0, 0, 0, f >> 3), n, in);
}

int main(int argc, char **argv)
{
    unsigned long rounds = 300;
    int first = 1;
    if (argc > 2 && !strcmp(argv[1], "--rounds")) {
        rounds = strtoul(argv[2], NULL, 10);
        first = 3;
    }
    rng r = {0x4241544348455331ull};
    /* unsupported commands do nothing */
    psxgte_state z, z2;
    psxgte_reset(&z);
    z2 = z;
    uint32_t dummy[4] = {0};
    if (psxgte_light_batch(&z, 0x0180001, 1, dummy, dummy, NULL, PSXGTE_BATCH_AUTO) !=
            PSXGTE_BATCH_UNSUPPORTED || !same_state(&z, &z2))
        fail("unsupported", 0x0180001, 1, 0, 0);
    for (int a = first; a < argc; a++) {
        vec_file f;
        char err[256];
        if (vec_load(argv[a], &f, err, sizeof err) != 0) {
            fprintf(stderr, "%s\n", err);
            return 2;
        }
        for (size_t i = 0; i < f.ncases; i++) {
            psxgte_state s;
            psxgte_reset(&s);
            for (size_t k = 0; k < f.cases[i].nwrites; k++)
                psxgte_write(&s, f.cases[i].writes[k].reg, f.cases[i].writes[k].value);
            check_state(&r, &s, 1);
        }
        vec_free(&f);
    }
    for (unsigned long k = 0; k < rounds; k++) {
        psxgte_state s;
        gen_state(&r, &s);
        check_state(&r, &s, 0);
    }
    printf("%lu batches (", batches);
    for (unsigned impl = 1; impl < 4; impl++)
        printf("%s%s: %s", impl > 1 ? ", " : "", impl_names[impl],
               psxgte_batch_impl_available((psxgte_batch_impl)impl) ? "yes" : "not on this CPU");
    printf("): %lu failures\n", failures);
    return failures ? 1 : 0;
}
