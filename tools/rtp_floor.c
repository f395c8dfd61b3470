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
#include <string.h>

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
             ((lo(r[PSXGTE_RT11RT12]) * x + hi(r[PSXGTE_RT11RT12]) * y + lo(r[PSXGTE_RT13RT21]) * z) >> 12);
    mac[1] = (int32_t)r[PSXGTE_TRY] +
             ((hi(r[PSXGTE_RT13RT21]) * x + lo(r[PSXGTE_RT22RT23]) * y + hi(r[PSXGTE_RT22RT23]) * z) >> 12);
    mac[2] = (int32_t)r[PSXGTE_TRZ] +
             ((lo(r[PSXGTE_RT31RT32]) * x + hi(r[PSXGTE_RT31RT32]) * y + lo(r[PSXGTE_RT33]) * z) >> 12);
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

/* The table from the UNR rule of docs/gte-spec.md 4 E, so that the floor
 * computes the real quotient (its count does not depend on the values). */
static uint64_t seed(uint64_t i) /* UNR[i] + 0x101 */
{
    uint64_t v = (0x40000 / (i + 0x100) + 1) / 2;
    return v > 0x101 ? v : 0x101;
}

static void fill_table(void)
{
#ifdef FLOOR_RECIPROCAL
    for (uint64_t d = 0x8000; d <= 0xFFFF; d++) {
        uint64_t u = seed((d - 0x7FC0) >> 7);
        uint64_t r = (0x2000080 - d * u) >> 8;
        floor_table[d - 0x8000] = (uint32_t)((0x80 + r * u) >> 8);
    }
#else
    for (uint64_t j = 0; j < 512; j++)
        floor_table[j] = (uint16_t)seed((j + 1) >> 1);
#endif
}

/* usage: rtp_floor rtps|rtpt ITERATIONS. The input is a plain in-range
 * vertex set (the divide runs), refreshed before each call. */
int main(int argc, char **argv)
{
    char *end = NULL;
    long n = argc == 3 ? strtol(argv[2], &end, 10) : 0;
    int t = argc == 3 && strcmp(argv[1], "rtpt") == 0;
    if (argc != 3 || (!t && strcmp(argv[1], "rtps") != 0) || *end != '\0' || n < 1) {
        fprintf(stderr, "usage: rtp_floor rtps|rtpt ITERATIONS (1 or more)\n");
        return 2;
    }
    void (*fn)(psxgte_state *) = t ? floor_rtpt : floor_rtps;
    static psxgte_state s;
    fill_table();
    s.reg[PSXGTE_RT11RT12] = 0x1000; /* RT = identity, TR = (0, 0, 0x400), H = 0x200 */
    s.reg[PSXGTE_RT22RT23] = 0x1000;
    s.reg[PSXGTE_RT33] = 0x1000;
    s.reg[PSXGTE_TRZ] = 0x400;
    s.reg[PSXGTE_H] = 0x200;
    for (long i = 0; i < n; i++) {
        for (unsigned k = 0; k < 3; k++) {
            s.reg[PSXGTE_VXY0 + 2 * k] = 0x00400040u + k;
            s.reg[PSXGTE_VZ0 + 2 * k] = 0x100;
        }
        fn(&s);
    }
    printf("%08x\n", (unsigned)s.reg[PSXGTE_SXY2]); /* keeps the results live */
    return 0;
}
