/* The unconditional arithmetic of RTPS and RTPT, as a floor for their speed.
 *
 * Each function does only what every result of the command needs whatever
 * the input: the three row sums plus TR, the MAC/IR/SZ/SXY stores and FIFO
 * moves, the UNR divide (seed table and two Newton steps, docs/gte-spec.md
 * 4 E), the projection and the depth cue. It has no limiter, no saturation
 * and no FLAG, so it is wrong for many inputs: it is not an implementation,
 * only the least work a correct one does on the common path. tools/
 * rtp_floor.py counts its instructions beside psxgte's handlers.
 *
 * With -DFLOOR_RECIPROCAL the Newton steps become one load from a 128 KB
 * table of the finished reciprocal (one entry per normalised divisor). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#include "psxgte.h"

/* Not static: the compiler must not fold loads of a table never written. */
#ifdef FLOOR_RECIPROCAL
uint32_t floor_table[32768];
#else
uint16_t floor_table[512];
#endif

static int64_t lo(uint32_t w)
{
    return (int16_t)(uint16_t)(w & 0xFFFFu);
}

static int64_t hi(uint32_t w)
{
    return (int16_t)(uint16_t)(w >> 16);
}

static inline __attribute__((always_inline)) uint64_t quotient(uint32_t h, uint32_t d)
{
    if (h >= 2 * d)
        return 0x1FFFF;
    int z = __builtin_clz(d) - 16;
    uint64_t n = (uint64_t)h << z, dd = (uint64_t)d << z;
#ifdef FLOOR_RECIPROCAL
    uint64_t r = floor_table[dd - 0x8000];
#else
    uint64_t u = floor_table[(dd >> 6) - 0x200];
    uint64_t r = (0x2000080 - dd * u) >> 8;
    r = (0x80 + r * u) >> 8;
#endif
    uint64_t q = (n * r + 0x8000) >> 16;
    return q > 0x1FFFF ? 0x1FFFF : q;
}

/* One vertex: MAC (returned), SZ and SXY stored at index k of their FIFO. */
static inline __attribute__((always_inline)) uint64_t vertex(psxgte_state *s, unsigned k,
                                                             unsigned sz, unsigned sxy,
                                                             int64_t mac[3])
{
    uint32_t *r = s->reg;
    int64_t x = lo(r[PSXGTE_VXY0 + 2 * k]), y = hi(r[PSXGTE_VXY0 + 2 * k]);
    int64_t z = lo(r[PSXGTE_VZ0 + 2 * k]);
    mac[0] = (int32_t)r[PSXGTE_TRX] +
             ((lo(r[32]) * x + hi(r[32]) * y + lo(r[33]) * z) >> 12);
    mac[1] = (int32_t)r[PSXGTE_TRY] +
             ((hi(r[33]) * x + lo(r[34]) * y + hi(r[34]) * z) >> 12);
    mac[2] = (int32_t)r[PSXGTE_TRZ] +
             ((lo(r[35]) * x + hi(r[35]) * y + lo(r[36]) * z) >> 12);
    r[sz] = (uint32_t)mac[2];
    uint64_t q = quotient(r[PSXGTE_H] & 0xFFFFu, (uint32_t)mac[2] & 0xFFFFu);
    int64_t px = (int64_t)q * mac[0] + (int32_t)r[PSXGTE_OFX];
    int64_t py = (int64_t)q * mac[1] + (int32_t)r[PSXGTE_OFY];
    r[sxy] = ((uint32_t)(px >> 16) & 0xFFFFu) | ((uint32_t)py & 0xFFFF0000u);
    return q;
}

static inline __attribute__((always_inline)) void finish(psxgte_state *s, const int64_t mac[3], uint64_t q)
{
    uint32_t *r = s->reg;
    for (unsigned i = 0; i < 3; i++) {
        r[PSXGTE_MAC1 + i] = (uint32_t)mac[i];
        r[PSXGTE_IR1 + i] = (uint32_t)mac[i];
    }
    int64_t d = (int64_t)q * lo(r[PSXGTE_DQA]) + (int32_t)r[PSXGTE_DQB];
    r[PSXGTE_MAC0] = (uint32_t)d;
    r[PSXGTE_IR0] = (uint32_t)(d >> 12);
    r[PSXGTE_FLAG] = 0;
}

__attribute__((noinline)) void floor_rtps(psxgte_state *s)
{
    uint32_t *r = s->reg;
    int64_t mac[3];
    r[PSXGTE_SZ0] = r[PSXGTE_SZ1];
    r[PSXGTE_SZ1] = r[PSXGTE_SZ2];
    r[PSXGTE_SZ2] = r[PSXGTE_SZ3];
    r[PSXGTE_SXY0] = r[PSXGTE_SXY1];
    r[PSXGTE_SXY1] = r[PSXGTE_SXY2];
    uint64_t q = vertex(s, 0, PSXGTE_SZ3, PSXGTE_SXY2, mac);
    finish(s, mac, q);
}

__attribute__((noinline)) void floor_rtpt(psxgte_state *s)
{
    uint32_t *r = s->reg;
    int64_t mac[3];
    r[PSXGTE_SZ0] = r[PSXGTE_SZ3];
    (void)vertex(s, 0, PSXGTE_SZ1, PSXGTE_SXY0, mac);
    (void)vertex(s, 1, PSXGTE_SZ2, PSXGTE_SXY1, mac);
    uint64_t q = vertex(s, 2, PSXGTE_SZ3, PSXGTE_SXY2, mac);
    finish(s, mac, q);
}

/* usage: rtp_floor rtps|rtpt ITERATIONS. The input is a plain in-range
 * vertex set (the divide runs), refreshed before each call. */
int main(int argc, char **argv)
{
    if (argc != 3 || (argv[1][0] != 'r')) {
        fprintf(stderr, "usage: rtp_floor rtps|rtpt ITERATIONS\n");
        return 2;
    }
    void (*fn)(psxgte_state *) = argv[1][3] == 't' ? floor_rtpt : floor_rtps;
    long n = strtol(argv[2], NULL, 10);
    static psxgte_state s;
    s.reg[32] = 0x1000; /* RT = identity, TR = (0, 0, 0x400), H = 0x200 */
    s.reg[34] = 0x1000;
    s.reg[36] = 0x1000;
    s.reg[PSXGTE_TRZ] = 0x400;
    s.reg[PSXGTE_H] = 0x200;
    for (long i = 0; i < n; i++) {
        for (unsigned k = 0; k < 3; k++) {
            s.reg[PSXGTE_VXY0 + 2 * k] = 0x00400040u + k;
            s.reg[PSXGTE_VZ0 + 2 * k] = 0x100;
        }
        fn(&s);
    }
    return (int)(s.reg[PSXGTE_SXY2] & 1u);
}
