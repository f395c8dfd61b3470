/*
 * Batch paths.
 *  - psxgte_run_batch: any command (or pair) with per-element register
 *    writes and reads, decoded once.
 *  - psxgte_light_batch / psxgte_triangle_batch: lighting commands over
 *    many elements sharing the matrices, in SIMD lanes (one element per
 *    lane, batch_kernel.h). Every element's colours and FLAG depend only on
 *    its own inputs and the shared registers, so all elements but the last
 *    are computed in lanes and the last one runs as a single command on the
 *    state, after the colour FIFO has been given the contents the earlier
 *    pushes would have left: the final state is that of N single calls.
 *    Lanes that could be inexact (a sum of products leaving 32 bits with
 *    sf = 1) are redone one by one on a scratch copy of the state.
 * SPDX-License-Identifier: MIT
 */
#include <string.h>

#include "batch_impl.h"
#include "blocks.h"

void psxgte_run_batch(psxgte_state *s, const psxgte_batch *b, size_t n, const uint32_t *in,
                      uint32_t *out)
{
    psxgte_tier tier = psxgte_get_tier(s);
    psxgte_decoded d1 = psxgte_decode(b->command, tier);
    psxgte_decoded d2 = psxgte_decode(b->command2, tier);
    for (size_t e = 0; e < n; e++) {
        for (unsigned i = 0; i < b->n_in; i++)
            psxgte_write(s, b->in_regs[i], *in++);
        psxgte_run_decoded(s, &d1);
        if (b->has_command2)
            psxgte_run_decoded(s, &d2);
        for (unsigned i = 0; i < b->n_out; i++)
            *out++ = psxgte_read(s, b->out_regs[i]);
    }
}

typedef int (*block_fn)(const psxgte_i_bconst *k, psxgte_i_block *b);

int psxgte_batch_impl_available(psxgte_batch_impl impl)
{
    switch (impl) {
    case PSXGTE_BATCH_AUTO:
    case PSXGTE_BATCH_SCALAR:
        return 1;
#if defined(__GNUC__) && (defined(__x86_64__) || defined(__i386__)) && !defined(PSXGTE_NO_SIMD)
    case PSXGTE_BATCH_SSE41:
        return __builtin_cpu_supports("sse4.1") != 0;
    case PSXGTE_BATCH_AVX2:
        return __builtin_cpu_supports("avx2") != 0;
#endif
    default:
        return 0;
    }
}

/* The block kernel of an implementation; NULL for the scalar path. */
static block_fn pick(psxgte_batch_impl impl)
{
    if (impl == PSXGTE_BATCH_AUTO) {
        if (psxgte_batch_impl_available(PSXGTE_BATCH_AVX2))
            return psxgte_i_batch_block_avx2;
        if (psxgte_batch_impl_available(PSXGTE_BATCH_SSE41))
            return psxgte_i_batch_block_sse41;
        return NULL;
    }
    if (impl == PSXGTE_BATCH_AVX2)
        return psxgte_i_batch_block_avx2;
    if (impl == PSXGTE_BATCH_SSE41)
        return psxgte_i_batch_block_sse41;
    return NULL;
}

static uint32_t pair(uint32_t lo, uint32_t hi)
{
    return (lo & 0xFFFFu) | (hi << 16);
}

/* Shape of a supported command; 0 for the others. */
static int shape(uint32_t cmd, psxgte_i_bconst *k)
{
    switch (cmd & 0x3Fu) {
    case PSXGTE_OP_NCS: k->colour = BATCH_NC; k->light1 = 1; k->passes = 1; return 1;
    case PSXGTE_OP_NCT: k->colour = BATCH_NC; k->light1 = 1; k->passes = 3; return 1;
    case PSXGTE_OP_NCCS: k->colour = BATCH_NCC; k->light1 = 1; k->passes = 1; return 1;
    case PSXGTE_OP_NCCT: k->colour = BATCH_NCC; k->light1 = 1; k->passes = 3; return 1;
    case PSXGTE_OP_NCDS: k->colour = BATCH_NCD; k->light1 = 1; k->passes = 1; return 1;
    case PSXGTE_OP_NCDT: k->colour = BATCH_NCD; k->light1 = 1; k->passes = 3; return 1;
    case PSXGTE_OP_CC: k->colour = BATCH_NCC; k->light1 = 0; k->passes = 1; return 1;
    case PSXGTE_OP_CDP: k->colour = BATCH_NCD; k->light1 = 0; k->passes = 1; return 1;
    default: return 0;
    }
}

/* Shared constants from the state; 0 when lanes cannot give FLAG exactly
 * (a translation near 2^31 in the exact tiers) or the tier is not
 * EXACT / NOFLAGS. */
static int prepare(const psxgte_state *s, uint32_t cmd, psxgte_i_bconst *k)
{
    const uint32_t *r = s->reg;
    k->flags = s->tier == PSXGTE_TIER_EXACT;
    k->sh = (int)PSXGTE_CMD_SF(cmd) * 12;
    k->lo = PSXGTE_CMD_LM(cmd) ? 0 : -0x8000;
    unsigned tsh = 12u - (unsigned)k->sh;
    k->llm12[0] = r[PSXGTE_L11L12];
    k->llm12[1] = pair(r[PSXGTE_L13L21] >> 16, r[PSXGTE_L22L23]);
    k->llm12[2] = r[PSXGTE_L31L32];
    k->llm3[0] = r[PSXGTE_L13L21] & 0xFFFFu;
    k->llm3[1] = r[PSXGTE_L22L23] >> 16;
    k->llm3[2] = r[PSXGTE_L33] & 0xFFFFu;
    k->lcm12[0] = r[PSXGTE_LR1LR2];
    k->lcm12[1] = pair(r[PSXGTE_LR3LG1] >> 16, r[PSXGTE_LG2LG3]);
    k->lcm12[2] = r[PSXGTE_LB1LB2];
    k->lcm3[0] = r[PSXGTE_LR3LG1] & 0xFFFFu;
    k->lcm3[1] = r[PSXGTE_LG2LG3] >> 16;
    k->lcm3[2] = r[PSXGTE_LB3] & 0xFFFFu;
    for (unsigned c = 0; c < 3; c++) {
        k->bks[c] = r[PSXGTE_RBK + c] << tsh;
        k->fcs[c] = r[PSXGTE_RFC + c] << tsh;
        k->c16[c] = ((r[PSXGTE_RGBC] >> (8 * c)) & 0xFFu) * 16u;
    }
    int fits = tr_fits(s, PSXGTE_RBK) && (k->colour != BATCH_NCD || tr_fits(s, PSXGTE_RFC));
    k->code = r[PSXGTE_RGBC] & 0xFF000000u;
    if (s->tier == PSXGTE_TIER_NOFLAGS)
        return 1;
    return s->tier == PSXGTE_TIER_EXACT && fits;
}

/* Element inputs into the registers a single call reads. */
static void write_inputs(psxgte_state *s, const psxgte_i_bconst *k, const uint32_t *in)
{
    if (k->light1) {
        for (int p = 0; p < k->passes; p++) {
            psxgte_write(s, PSXGTE_VXY0 + 2u * (unsigned)p, in[2 * p]);
            psxgte_write(s, PSXGTE_VZ0 + 2u * (unsigned)p, in[2 * p + 1]);
        }
    } else {
        for (unsigned c = 0; c < 3; c++)
            psxgte_write(s, PSXGTE_IR1 + c, in[c]);
    }
}

static void read_outputs(const psxgte_state *s, const psxgte_i_bconst *k, uint32_t *rgb,
                         uint32_t *flag)
{
    if (rgb) {
        if (k->passes == 3)
            for (unsigned p = 0; p < 3; p++)
                rgb[p] = s->reg[PSXGTE_RGB0 + p];
        else
            rgb[0] = s->reg[PSXGTE_RGB2];
    }
    if (flag)
        *flag = s->reg[PSXGTE_FLAG];
}

static size_t in_words(const psxgte_i_bconst *k)
{
    return k->light1 ? 2u * (size_t)k->passes : 3u;
}

/* Gather up to BATCH_LANES elements into lanes (unused lanes repeat the
 * first element). ir0 NULL: the state's IR0 in every lane. */
static void gather(const psxgte_state *s, const psxgte_i_bconst *k, const uint32_t *in,
                   size_t stride, const uint32_t *ir0, size_t cnt, psxgte_i_block *b)
{
    for (size_t l = 0; l < BATCH_LANES; l++) {
        size_t e = l < cnt ? l : 0;
        const uint32_t *w = in + e * stride;
        if (k->light1) {
            for (int p = 0; p < k->passes; p++) {
                b->xy[p][l] = w[2 * p];
                b->z[p][l] = sext16(w[2 * p + 1]);
            }
        } else {
            for (unsigned c = 0; c < 3; c++)
                b->z[c][l] = sext16(w[c]);
        }
        b->ir0[l] = (ir0 ? ir0[e] : s->reg[PSXGTE_IR0]) & 0xFFFFu;
        b->flag[l] = 0;
    }
}

static void scatter(const psxgte_state *s, const psxgte_i_bconst *k, const psxgte_i_block *b,
                    size_t cnt, uint32_t *rgb, uint32_t *flag)
{
    for (size_t l = 0; l < cnt; l++) {
        if (rgb)
            for (int p = 0; p < k->passes; p++)
                rgb[l * (size_t)k->passes + (size_t)p] = b->rgb[p][l];
        if (flag)
            flag[l] = k->flags ? b->flag[l] : s->reg[PSXGTE_FLAG];
    }
}

/* Elements [0, m) of a lighting batch in lanes (or one by one on a scratch
 * state when lanes are unavailable or inexact). ir0 per element or NULL. */
static void lanes(const psxgte_state *s, const psxgte_i_bconst *k, block_fn fn,
                  const psxgte_decoded *d, size_t m, const uint32_t *in, size_t stride,
                  const uint32_t *ir0, uint32_t *rgb, uint32_t *flag)
{
    psxgte_state tmp = *s;
    psxgte_i_block b;
    for (size_t e = 0; e < m; e += BATCH_LANES) {
        size_t cnt = m - e < BATCH_LANES ? m - e : BATCH_LANES;
        uint32_t *rgb_e = rgb ? rgb + e * (size_t)k->passes : NULL;
        uint32_t *flag_e = flag ? flag + e : NULL;
        if (fn) {
            gather(s, k, in + e * stride, stride, ir0 ? ir0 + e : NULL, cnt, &b);
            if (!fn(k, &b)) {
                scatter(s, k, &b, cnt, rgb_e, flag_e);
                continue;
            }
        }
        for (size_t l = 0; l < cnt; l++) {
            if (ir0)
                psxgte_write(&tmp, PSXGTE_IR0, ir0[e + l]);
            write_inputs(&tmp, k, in + (e + l) * stride);
            psxgte_run_decoded(&tmp, d);
            read_outputs(&tmp, k, rgb_e ? rgb_e + l * (size_t)k->passes : NULL,
                         flag_e ? flag_e + l : NULL);
        }
    }
}

int psxgte_light_batch(psxgte_state *s, uint32_t command, size_t n, const uint32_t *in,
                       uint32_t *rgb, uint32_t *flag, psxgte_batch_impl impl)
{
    psxgte_i_bconst k;
    if (!shape(command, &k) || !rgb)
        return PSXGTE_BATCH_UNSUPPORTED;
    if (!psxgte_batch_impl_available(impl))
        return PSXGTE_BATCH_UNAVAILABLE;
    psxgte_decoded d = psxgte_decode(command, psxgte_get_tier(s));
    size_t stride = in_words(&k);
    block_fn fn = prepare(s, command, &k) ? pick(impl) : NULL;
    if (!fn || n < 2) {
        /* the plain sequence of single calls */
        for (size_t e = 0; e < n; e++) {
            write_inputs(s, &k, in + e * stride);
            psxgte_run_decoded(s, &d);
            read_outputs(s, &k, rgb ? rgb + e * (size_t)k.passes : NULL, flag ? flag + e : NULL);
        }
        return 0;
    }
    size_t m = n - 1;
    lanes(s, &k, fn, &d, m, in, stride, NULL, rgb, flag);
    if (k.passes == 1) {
        /* the FIFO after m pushes: the last three of RGB0..2, c[0..m-1] */
        uint32_t f[3];
        for (unsigned i = 0; i < 3; i++) {
            size_t back = 3 - i; /* position from the end */
            f[i] = back <= m ? rgb[m - back] : s->reg[PSXGTE_RGB0 + (unsigned)(m + i)];
        }
        memcpy(&s->reg[PSXGTE_RGB0], f, sizeof f);
    }
    write_inputs(s, &k, in + m * stride);
    psxgte_run_decoded(s, &d);
    read_outputs(s, &k, rgb ? rgb + m * (size_t)k.passes : NULL, flag ? flag + m : NULL);
    return 0;
}

/* Geometry outputs of RTPT: SXY0..2, SZ1..3, FLAG. */
static void read_geometry(const psxgte_state *s, uint32_t *g)
{
    if (!g)
        return;
    for (unsigned i = 0; i < 3; i++) {
        g[i] = s->reg[PSXGTE_SXY0 + i];
        g[3 + i] = s->reg[PSXGTE_SZ1 + i];
    }
    g[6] = s->reg[PSXGTE_FLAG];
}

static void write_vertices(psxgte_state *s, const uint32_t *w)
{
    for (unsigned v = 0; v < 3; v++) {
        psxgte_write(s, PSXGTE_VXY0 + 2 * v, w[2 * v]);
        psxgte_write(s, PSXGTE_VZ0 + 2 * v, w[2 * v + 1]);
    }
}

int psxgte_triangle_batch(psxgte_state *s, uint32_t rtpt, uint32_t colour, size_t n,
                          const uint32_t *in, uint32_t *geometry, uint32_t *rgb, uint32_t *flag,
                          psxgte_batch_impl impl)
{
    psxgte_i_bconst k;
    if (!shape(colour, &k) || k.passes != 3 || !k.light1 || (rtpt & 0x3Fu) != PSXGTE_OP_RTPT ||
        !rgb)
        return PSXGTE_BATCH_UNSUPPORTED;
    if (!psxgte_batch_impl_available(impl))
        return PSXGTE_BATCH_UNAVAILABLE;
    psxgte_tier tier = psxgte_get_tier(s);
    psxgte_decoded dr = psxgte_decode(rtpt, tier), dc = psxgte_decode(colour, tier);
    block_fn fn = prepare(s, colour, &k) ? pick(impl) : NULL;
    uint32_t ir0[BATCH_LANES];
    size_t first = 0; /* first triangle whose colour is still to do */
    for (size_t e = 0; e < n; e++) {
        const uint32_t *w = in + 12 * e;
        write_vertices(s, w);
        psxgte_run_decoded(s, &dr);
        read_geometry(s, geometry ? geometry + 7 * e : NULL);
        if (!fn || e == n - 1) {
            /* RTPT leaves the colour command nothing but IR0, so the
             * pending colours can be done now, then this one in place */
            if (e > first)
                lanes(s, &k, fn, &dc, e - first, in + 12 * first + 6, 12, ir0, rgb + 3 * first,
                      flag ? flag + first : NULL);
            write_vertices(s, w + 6);
            psxgte_run_decoded(s, &dc);
            read_outputs(s, &k, rgb + 3 * e, flag ? flag + e : NULL);
            first = e + 1;
            continue;
        }
        ir0[e - first] = s->reg[PSXGTE_IR0];
        if (e + 1 - first == BATCH_LANES) {
            lanes(s, &k, fn, &dc, BATCH_LANES, in + 12 * first + 6, 12, ir0, rgb + 3 * first,
                  flag ? flag + first : NULL);
            first = e + 1;
        }
    }
    return 0;
}
