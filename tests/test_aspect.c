/*
 * The widescreen correction (psxgte_set_aspect_ratio):
 *  - off (0/0) and 4:3 are the hardware: every vector passes with the ratio
 *    set to 4:3, and 4:3 is stored as off;
 *  - at 16:9, 21:9 and a custom ratio, in the exact and the no-flags
 *    tier, SX of RTPS and RTPT is the scaled formula computed here: SX = limG((OFX + trunc(q*IR1 * 4*den / (3*num)))
 *    >> 16), with q read back through the depth cue (DQA = 1, DQB = 0 makes
 *    MAC0 = q); SY, SZ, IR and MAC1..3 are those of the unscaled run;
 *  - the MAC0 overflow and SX2 saturation flags follow the scaled value;
 *  - the setting survives a savestate round trip; bad ratios are refused.
 * usage: test_aspect VEC...
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

/* One case of every vector at 4:3 (stored as the hardware's). */
static void vectors_at_4_3(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        vec_file f;
        char err[256];
        if (vec_load(argv[i], &f, err, sizeof err) != 0) {
            CHECK(0, "%s", err);
            continue;
        }
        for (size_t c = 0; c < f.ncases; c++) {
            const vec_case *vc = &f.cases[c];
            psxgte_state s;
            psxgte_reset(&s);
            CHECK(psxgte_set_aspect_ratio(&s, 4, 3) == 0, "4:3 accepted");
            vec_apply_writes(vc, &s);
            if (vc->has_command)
                psxgte_execute(&s, vc->command);
            int ok = 1;
            for (size_t r = 0; r < vc->nreads; r++)
                ok &= psxgte_read(&s, vc->reads[r].reg) == vc->reads[r].value;
            CHECK(ok, "%s: case %s at 4:3", argv[i], vc->name);
        }
        vec_free(&f);
    }
}

static int32_t s16(uint32_t v)
{
    return (int32_t)(v & 0xFFFFu) - (int32_t)((v & 0x8000u) << 1);
}

/* floor(a / 65536) for any sign, without shifting a negative value. */
static int64_t floor_div16(int64_t a)
{
    return a >= 0 ? a / 65536 : -((-a + 65535) / 65536);
}

/* A projection state: small RT, a translation in front of the eye, DQA = 1
 * and DQB = 0 so that MAC0 after the last vertex is q. */
static void projection_state(test_rng *r, psxgte_state *s)
{
    psxgte_reset(s);
    for (unsigned v = 0; v < 3; v++) {
        uint32_t x = test_rng_below(r, 0x2000), y = test_rng_below(r, 0x2000);
        psxgte_write(s, PSXGTE_VXY0 + 2 * v, test_pack16((int32_t)x - 0x1000, (int32_t)y - 0x1000));
        psxgte_write(s, PSXGTE_VZ0 + 2 * v, test_rng_below(r, 0x1000));
    }
    /* rotation = identity times a random scale, so IR1 covers both signs */
    int32_t k = 0x800 + (int32_t)test_rng_below(r, 0x1000);
    psxgte_write(s, PSXGTE_RT11RT12, test_pack16(k, 0));
    psxgte_write(s, PSXGTE_RT13RT21, 0);
    psxgte_write(s, PSXGTE_RT22RT23, test_pack16(k, 0));
    psxgte_write(s, PSXGTE_RT31RT32, 0);
    psxgte_write(s, PSXGTE_RT33, (uint32_t)k);
    psxgte_write(s, PSXGTE_TRX, test_rng_below(r, 0x400) - 0x200);
    psxgte_write(s, PSXGTE_TRY, test_rng_below(r, 0x400) - 0x200);
    psxgte_write(s, PSXGTE_TRZ, 0x100 + test_rng_below(r, 0x4000));
    psxgte_write(s, PSXGTE_OFX, (test_rng_below(r, 640) - 320) << 16 | test_rng_below(r, 0x10000));
    psxgte_write(s, PSXGTE_OFY, 120u << 16);
    psxgte_write(s, PSXGTE_H, 0x80 + test_rng_below(r, 0x300));
    psxgte_write(s, PSXGTE_DQA, 1);
    psxgte_write(s, PSXGTE_DQB, 0);
}

/* SX the correction must give for q, IR1 and OFX (saturated to -0x400..0x3FF). */
static int32_t scaled_sx(int64_t q, int32_t ir1, int32_t ofx, unsigned num, unsigned den)
{
    int64_t p = q * ir1 * 4 * (int64_t)den;
    int64_t t = p >= 0 ? p / (3 * (int64_t)num) : -(-p / (3 * (int64_t)num));
    int64_t sx = floor_div16(t + ofx);
    return sx < -0x400 ? -0x400 : sx > 0x3FF ? 0x3FF : (int32_t)sx;
}

static void check_ratio(unsigned num, unsigned den)
{
    test_rng r = {0x41535045ull + num * 131u + den};
    unsigned changed = 0;
    for (unsigned i = 0; i < 2000; i++) {
        psxgte_state base, wide;
        projection_state(&r, &base);
        /* half of the cases (i & 4) in the no-flags tier, whose widescreen
         * path is a handler of its own */
        int flags = !(i & 4);
        psxgte_set_tier(&base, flags ? PSXGTE_TIER_EXACT : PSXGTE_TIER_NOFLAGS);
        wide = base;
        CHECK(psxgte_set_aspect_ratio(&wide, num, den) == 0, "%u:%u accepted", num, den);
        uint32_t cmd = i & 1 ? PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0)
                             : PSXGTE_CMD(PSXGTE_OP_RTPS, 1, 0, 0, 0, i & 2 ? 1 : 0);
        psxgte_execute(&base, cmd);
        psxgte_execute(&wide, cmd);
        int64_t q = (int64_t)psxgte_read(&base, PSXGTE_MAC0);
        int32_t ir1 = s16(psxgte_read(&base, PSXGTE_IR1));
        int32_t ofx = (int32_t)psxgte_read(&base, PSXGTE_OFX);
        int32_t want = scaled_sx(q, ir1, ofx, num, den);
        uint32_t sxy = psxgte_read(&wide, PSXGTE_SXY2);
        CHECK(s16(sxy) == want, "%u:%u case %u: SX %d, formula %d (q %lld IR1 %d)", num, den, i,
              s16(sxy), want, (long long)q, ir1);
        CHECK((sxy >> 16) == (psxgte_read(&base, PSXGTE_SXY2) >> 16), "%u:%u case %u: SY", num,
              den, i);
        changed += s16(sxy) != s16(psxgte_read(&base, PSXGTE_SXY2));
        /* everything but the X of the FIFO and the flags it feeds is the hardware's */
        for (unsigned reg = 0; reg < PSXGTE_NUM_REGS; reg++) {
            if (reg == PSXGTE_SXY0 || reg == PSXGTE_SXY1 || reg == PSXGTE_SXY2 ||
                reg == PSXGTE_SXYP || reg == PSXGTE_FLAG)
                continue;
            CHECK_EQ(psxgte_read(&wide, reg), psxgte_read(&base, reg));
        }
        /* the flags: only SX2 saturation and the MAC0 overflow may differ */
        uint32_t diff = psxgte_read(&wide, PSXGTE_FLAG) ^ psxgte_read(&base, PSXGTE_FLAG);
        CHECK((diff & ~(PSXGTE_FLAG_SX2_SAT | PSXGTE_FLAG_MAC0_POS | PSXGTE_FLAG_MAC0_NEG |
                        PSXGTE_FLAG_ERROR)) == 0,
              "%u:%u case %u: FLAG differs in %08x", num, den, i, (unsigned)diff);
        if (!(i & 1) && flags) {
            /* RTPS projects one vertex: its SX2 flag is that of the scaled x */
            int64_t p = q * ir1 * 4 * (int64_t)den;
            int64_t t = p >= 0 ? p / (3 * (int64_t)num) : -(-p / (3 * (int64_t)num));
            int64_t sx = floor_div16(t + ofx);
            int flagged = !!(psxgte_read(&wide, PSXGTE_FLAG) & PSXGTE_FLAG_SX2_SAT);
            CHECK(flagged == (sx < -0x400 || sx > 0x3FF), "%u:%u case %u: SX2 flag %d for x %lld",
                  num, den, i, flagged, (long long)sx);
        }
    }
    CHECK(changed > 100, "%u:%u moved SX in %u of 2000 cases", num, den, changed);
}

/* RTPT's first two vertices: the same scaled formula, each vertex run alone
 * as RTPS on V0 (the same matrices, the vertex moved into V0). */
static void check_rtpt_vertices(unsigned num, unsigned den)
{
    test_rng r = {0x52545054ull + num + den};
    for (unsigned i = 0; i < 500; i++) {
        psxgte_state tri;
        projection_state(&r, &tri);
        psxgte_set_aspect_ratio(&tri, num, den);
        psxgte_state start = tri;
        psxgte_execute(&tri, PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0));
        for (unsigned v = 0; v < 3; v++) {
            psxgte_state one = start;
            psxgte_write(&one, PSXGTE_VXY0, psxgte_read(&start, PSXGTE_VXY0 + 2 * v));
            psxgte_write(&one, PSXGTE_VZ0, psxgte_read(&start, PSXGTE_VZ0 + 2 * v));
            psxgte_execute(&one, PSXGTE_CMD(PSXGTE_OP_RTPS, 1, 0, 0, 0, 0));
            CHECK_EQ(psxgte_read(&tri, PSXGTE_SXY0 + v), psxgte_read(&one, PSXGTE_SXY2));
        }
    }
}

/* A saturating x: the flag is that of the scaled value. */
static void check_flags(void)
{
    psxgte_state s;
    psxgte_reset(&s);
    psxgte_write(&s, PSXGTE_RT11RT12, 0x1000);
    psxgte_write(&s, PSXGTE_RT22RT23, 0x1000);
    psxgte_write(&s, PSXGTE_RT33, 0x1000);
    psxgte_write(&s, PSXGTE_TRZ, 0x1000);
    psxgte_write(&s, PSXGTE_H, 0x800);
    /* IR1 = 0x500, q = 0x800 * 0x10000 / 0x1000 = 0x8000: SX = 0x500 * 0x8000 >> 16
     * = 0x280 at 4:3 */
    psxgte_write(&s, PSXGTE_VXY0, 0x500);
    psxgte_state wide = s, narrow = s;
    psxgte_execute(&s, PSXGTE_CMD(PSXGTE_OP_RTPS, 1, 0, 0, 0, 0));
    CHECK(!(psxgte_read(&s, PSXGTE_FLAG) & PSXGTE_FLAG_SX2_SAT), "0x280 does not saturate");
    CHECK_EQ(psxgte_read(&s, PSXGTE_SXY2) & 0xFFFFu, 0x280);
    /* 1:1 widens x by 4/3: 0x280 * 4/3 = 0x355 */
    psxgte_set_aspect_ratio(&wide, 1, 1);
    psxgte_execute(&wide, PSXGTE_CMD(PSXGTE_OP_RTPS, 1, 0, 0, 0, 0));
    CHECK_EQ(psxgte_read(&wide, PSXGTE_SXY2) & 0xFFFFu, 0x355);
    CHECK(!(psxgte_read(&wide, PSXGTE_FLAG) & PSXGTE_FLAG_SX2_SAT), "0x355 does not saturate");
    /* 1:2 widens by 8/3: 0x6AA saturates to 0x3FF with the flag */
    psxgte_set_aspect_ratio(&narrow, 1, 2);
    psxgte_execute(&narrow, PSXGTE_CMD(PSXGTE_OP_RTPS, 1, 0, 0, 0, 0));
    CHECK_EQ(psxgte_read(&narrow, PSXGTE_SXY2) & 0xFFFFu, 0x3FF);
    CHECK(psxgte_read(&narrow, PSXGTE_FLAG) & PSXGTE_FLAG_SX2_SAT, "0x6AA saturates");
}

static void check_setting(void)
{
    psxgte_state s;
    unsigned n, d;
    psxgte_reset(&s);
    psxgte_get_aspect_ratio(&s, &n, &d);
    CHECK(n == 0 && d == 0, "reset: %u:%u", n, d);
    CHECK(psxgte_set_aspect_ratio(&s, 32, 18) == 0, "32:18 accepted");
    psxgte_get_aspect_ratio(&s, &n, &d);
    CHECK(n == 16 && d == 9, "32:18 reduced to %u:%u", n, d);
    CHECK(psxgte_set_aspect_ratio(&s, 8, 6) == 0, "8:6 accepted");
    psxgte_get_aspect_ratio(&s, &n, &d);
    CHECK(n == 0 && d == 0, "8:6 is the hardware: %u:%u", n, d);
    psxgte_set_aspect_ratio(&s, 21, 9);
    CHECK(psxgte_set_aspect_ratio(&s, 0, 9) == -1, "0:9 refused");
    CHECK(psxgte_set_aspect_ratio(&s, 9, 0) == -1, "9:0 refused");
    CHECK(psxgte_set_aspect_ratio(&s, 0x10001, 2) == -1, "0x10001:2 refused");
    psxgte_get_aspect_ratio(&s, &n, &d);
    CHECK(n == 7 && d == 3, "a refused ratio changes nothing: %u:%u", n, d);
    /* the savestate keeps it */
    uint8_t blob[PSXGTE_SAVESTATE_SIZE];
    CHECK(psxgte_save(&s, blob, sizeof blob) == sizeof blob, "saved");
    psxgte_state t;
    psxgte_reset(&t);
    CHECK(psxgte_load(&t, blob, sizeof blob) == PSXGTE_LOAD_OK, "loaded");
    psxgte_get_aspect_ratio(&t, &n, &d);
    CHECK(n == 7 && d == 3, "loaded %u:%u", n, d);
    CHECK(psxgte_set_aspect_ratio(&s, 0, 0) == 0, "0:0 accepted");
    psxgte_get_aspect_ratio(&s, &n, &d);
    CHECK(n == 0 && d == 0, "0:0 restores the hardware");
    psxgte_reset(&t);
    psxgte_set_aspect_ratio(&t, 16, 9);
    psxgte_reset(&t);
    psxgte_get_aspect_ratio(&t, &n, &d);
    CHECK(n == 0 && d == 0, "psxgte_reset clears it");
}

int main(int argc, char **argv)
{
    vectors_at_4_3(argc, argv);
    check_setting();
    check_flags();
    check_ratio(16, 9);
    check_ratio(21, 9);
    check_ratio(5, 4);
    check_rtpt_vertices(16, 9);
    check_rtpt_vertices(21, 9);
    check_rtpt_vertices(5, 4);
    return test_summary();
}
