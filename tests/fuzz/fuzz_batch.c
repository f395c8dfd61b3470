/*
 * libFuzzer target for the batch paths: a state, a lighting command (or
 * RTPT + a colour triple) and element inputs come from the bytes; every
 * implementation this CPU has must give exactly the outputs and final
 * state of the same sequence of single calls. Any difference aborts.
 * Layout: byte 0 picks the path, command, tier and sf/lm bits; byte 1
 * tames the state (matrix entries shifted down, so the lanes' range checks
 * pass and the lanes run); then 64 register words, then element words.
 * SPDX-License-Identifier: MIT
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "psxgte.h"

enum { MAXN = 70 };

static const unsigned light_ops[] = {PSXGTE_OP_NCS, PSXGTE_OP_NCT, PSXGTE_OP_NCCS,
                                     PSXGTE_OP_NCCT, PSXGTE_OP_NCDS, PSXGTE_OP_NCDT,
                                     PSXGTE_OP_CC, PSXGTE_OP_CDP};
static const unsigned triples[] = {PSXGTE_OP_NCT, PSXGTE_OP_NCCT, PSXGTE_OP_NCDT};

static uint32_t word_at(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* Both halves of w arithmetically shifted right by k (0..7). */
static uint32_t tame_pair(uint32_t w, unsigned k)
{
    int32_t lo = (int32_t)((w & 0xFFFFu) ^ 0x8000u) - 0x8000;
    int32_t hi = (int32_t)((w >> 16) ^ 0x8000u) - 0x8000;
    lo = lo < 0 ? -((-lo) >> k) : lo >> k;
    hi = hi < 0 ? -((-hi) >> k) : hi >> k;
    return ((uint32_t)lo & 0xFFFFu) | ((uint32_t)hi & 0xFFFFu) << 16;
}

static int same(const psxgte_state *a, const psxgte_state *b)
{
    return memcmp(a->reg, b->reg, sizeof a->reg) == 0 &&
           memcmp(a->precise_rgb, b->precise_rgb, sizeof a->precise_rgb) == 0;
}

static void write_vectors(psxgte_state *s, const uint32_t *w, unsigned count)
{
    for (unsigned v = 0; v < count; v++) {
        psxgte_write(s, PSXGTE_VXY0 + 2 * v, w[2 * v]);
        psxgte_write(s, PSXGTE_VZ0 + 2 * v, w[2 * v + 1]);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size < 2 + 256)
        return 0;
    unsigned mode = data[0], tame = data[1];
    psxgte_state base;
    psxgte_reset(&base);
    for (unsigned i = 0; i < 64; i++) {
        uint32_t w = word_at(data + 2 + 4 * i);
        if ((tame & 1) && i >= PSXGTE_RT11RT12 && i <= PSXGTE_RT33)
            w = tame_pair(w, 1 + ((tame >> 1) & 3));
        if ((tame & 8) && i >= PSXGTE_L11L12 && i <= PSXGTE_LB3 && (i < PSXGTE_RBK || i > PSXGTE_BBK))
            w = tame_pair(w, 1 + ((tame >> 4) & 3));
        if ((tame & 64) && i >= PSXGTE_RBK && i <= PSXGTE_BBK)
            w &= 0xFFFFFu;
        psxgte_set_raw(&base, i, w);
    }
    psxgte_set_tier(&base, (psxgte_tier)((mode >> 4) % 3));
    const uint8_t *p = data + 2 + 256;
    size_t words = (size - 2 - 256) / 4;
    uint32_t in[MAXN * 12];
    int tri = mode & 1;
    unsigned op = tri ? triples[(mode >> 1) % 3] : light_ops[(mode >> 1) & 7];
    uint32_t cmd = PSXGTE_CMD(op, (mode >> 6) & 1, 0, 0, 0, mode >> 7);
    uint32_t rtpt = PSXGTE_CMD(PSXGTE_OP_RTPT, (tame >> 7) & 1, 0, 0, 0, (tame >> 6) & 1);
    unsigned per = tri ? 12u : (op == PSXGTE_OP_CC || op == PSXGTE_OP_CDP) ? 3u
                   : (op == PSXGTE_OP_NCT || op == PSXGTE_OP_NCCT || op == PSXGTE_OP_NCDT) ? 6u
                                                                                          : 2u;
    size_t n = words / per;
    if (n > MAXN)
        n = MAXN;
    for (size_t i = 0; i < n * per; i++)
        in[i] = word_at(p + 4 * i);
    unsigned outs = tri || per == 6 ? 3u : 1u;

    /* the sequence of single calls */
    psxgte_state a = base;
    uint32_t want_g[MAXN * 7], want_rgb[MAXN * 3], want_flag[MAXN];
    for (size_t e = 0; e < n; e++) {
        const uint32_t *w = in + e * per;
        if (tri) {
            write_vectors(&a, w, 3);
            psxgte_execute(&a, rtpt);
            for (unsigned i = 0; i < 3; i++) {
                want_g[7 * e + i] = psxgte_read(&a, PSXGTE_SXY0 + i);
                want_g[7 * e + 3 + i] = psxgte_read(&a, PSXGTE_SZ1 + i);
            }
            want_g[7 * e + 6] = psxgte_read(&a, PSXGTE_FLAG);
            write_vectors(&a, w + 6, 3);
        } else if (per == 3) {
            for (unsigned c = 0; c < 3; c++)
                psxgte_write(&a, PSXGTE_IR1 + c, w[c]);
        } else {
            write_vectors(&a, w, per / 2);
        }
        psxgte_execute(&a, cmd);
        for (unsigned k = 0; k < outs; k++)
            want_rgb[e * outs + k] = psxgte_read(&a, outs == 3 ? PSXGTE_RGB0 + k : PSXGTE_RGB2);
        want_flag[e] = psxgte_read(&a, PSXGTE_FLAG);
    }

    for (unsigned impl = 0; impl <= PSXGTE_BATCH_NEON; impl++) {
        if (!psxgte_batch_impl_available((psxgte_batch_impl)impl))
            continue;
        psxgte_state b = base;
        uint32_t g[MAXN * 7], rgb[MAXN * 3], flag[MAXN];
        int rc = tri ? psxgte_triangle_batch(&b, rtpt, cmd, n, in, g, rgb, flag,
                                             (psxgte_batch_impl)impl)
                     : psxgte_light_batch(&b, cmd, n, in, rgb, flag, (psxgte_batch_impl)impl);
        if (rc != 0 || !same(&a, &b) || memcmp(rgb, want_rgb, n * outs * sizeof rgb[0]) != 0 ||
            memcmp(flag, want_flag, n * sizeof flag[0]) != 0 ||
            (tri && memcmp(g, want_g, n * 7 * sizeof g[0]) != 0))
            abort();
    }
    return 0;
}
