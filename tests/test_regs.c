/*
 * Register-file quirks of docs/gte-spec.md section 2, one check per rule.
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

static void test_reset(void)
{
    psxgte_state s;
    memset(&s, 0xAB, sizeof s);
    psxgte_reset(&s);
    for (unsigned r = 0; r < 64; r++)
        CHECK_EQ(psxgte_read(&s, r), r == PSXGTE_LZCR ? 32u : 0u);
    CHECK_EQ(psxgte_get_tier(&s), PSXGTE_TIER_EXACT);
}

static void test_extension(void)
{
    static const unsigned sext[] = {PSXGTE_VZ0, PSXGTE_VZ1, PSXGTE_VZ2, PSXGTE_IR0,
                                    PSXGTE_IR1, PSXGTE_IR2, PSXGTE_IR3, PSXGTE_RT33,
                                    PSXGTE_L33, PSXGTE_LB3, PSXGTE_H, PSXGTE_DQA,
                                    PSXGTE_ZSF3, PSXGTE_ZSF4};
    static const unsigned zext[] = {PSXGTE_OTZ, PSXGTE_SZ0, PSXGTE_SZ1, PSXGTE_SZ2,
                                    PSXGTE_SZ3};
    static const unsigned full[] = {PSXGTE_VXY0, PSXGTE_VXY1, PSXGTE_VXY2, PSXGTE_RGBC,
                                    PSXGTE_SXY0, PSXGTE_SXY1, PSXGTE_SXY2, PSXGTE_RGB0,
                                    PSXGTE_RGB1, PSXGTE_RGB2, PSXGTE_RES1, PSXGTE_MAC0,
                                    PSXGTE_MAC1, PSXGTE_MAC2, PSXGTE_MAC3, PSXGTE_LZCS,
                                    PSXGTE_RT11RT12, PSXGTE_TRX, PSXGTE_TRZ, PSXGTE_L11L12,
                                    PSXGTE_RBK, PSXGTE_LR1LR2, PSXGTE_RFC, PSXGTE_OFX,
                                    PSXGTE_OFY, PSXGTE_DQB};
    psxgte_state s;
    psxgte_reset(&s);
    for (size_t i = 0; i < sizeof sext / sizeof sext[0]; i++) {
        psxgte_write(&s, sext[i], 0x12348000);
        CHECK_EQ(psxgte_read(&s, sext[i]), 0xFFFF8000u);
        psxgte_write(&s, sext[i], 0xFFFF7FFF);
        CHECK_EQ(psxgte_read(&s, sext[i]), 0x00007FFFu);
    }
    for (size_t i = 0; i < sizeof zext / sizeof zext[0]; i++) {
        psxgte_write(&s, zext[i], 0xFFFF8000);
        CHECK_EQ(psxgte_read(&s, zext[i]), 0x00008000u);
    }
    for (size_t i = 0; i < sizeof full / sizeof full[0]; i++) {
        psxgte_write(&s, full[i], 0xDEADBEEF);
        CHECK_EQ(psxgte_read(&s, full[i]), 0xDEADBEEFu);
    }
}

static void test_sxyp(void)
{
    psxgte_state s;
    psxgte_reset(&s);
    psxgte_write(&s, PSXGTE_SXY0, 0x11111111);
    psxgte_write(&s, PSXGTE_SXY1, 0x22222222);
    psxgte_write(&s, PSXGTE_SXY2, 0x33333333);
    CHECK_EQ(psxgte_read(&s, PSXGTE_SXYP), 0x33333333u);
    psxgte_write(&s, PSXGTE_SXYP, 0x44444444);
    CHECK_EQ(psxgte_read(&s, PSXGTE_SXY0), 0x22222222u);
    CHECK_EQ(psxgte_read(&s, PSXGTE_SXY1), 0x33333333u);
    CHECK_EQ(psxgte_read(&s, PSXGTE_SXY2), 0x44444444u);
    CHECK_EQ(psxgte_read(&s, PSXGTE_SXYP), 0x44444444u);
    /* Writing SXY2 itself does not push. */
    psxgte_write(&s, PSXGTE_SXY2, 0x55555555);
    CHECK_EQ(psxgte_read(&s, PSXGTE_SXY1), 0x33333333u);
    /* set_raw of SXYP sets SXY2 without pushing. */
    psxgte_set_raw(&s, PSXGTE_SXYP, 0x66666666);
    CHECK_EQ(psxgte_read(&s, PSXGTE_SXY1), 0x33333333u);
    CHECK_EQ(psxgte_read(&s, PSXGTE_SXY2), 0x66666666u);
}

static void test_irgb_orgb(void)
{
    psxgte_state s;
    psxgte_reset(&s);
    psxgte_write(&s, PSXGTE_IRGB, 0xFFFF7C1F); /* R=31, G=0, B=31, high bits ignored */
    CHECK_EQ(psxgte_read(&s, PSXGTE_IR1), 0xF80u);
    CHECK_EQ(psxgte_read(&s, PSXGTE_IR2), 0u);
    CHECK_EQ(psxgte_read(&s, PSXGTE_IR3), 0xF80u);
    CHECK_EQ(psxgte_read(&s, PSXGTE_IRGB), 0x7C1Fu);
    CHECK_EQ(psxgte_read(&s, PSXGTE_ORGB), 0x7C1Fu);
    /* ORGB ignores writes; IRGB reads what IR1..3 say, not what was written. */
    psxgte_write(&s, PSXGTE_ORGB, 0);
    CHECK_EQ(psxgte_read(&s, PSXGTE_ORGB), 0x7C1Fu);
    psxgte_write(&s, PSXGTE_IR1, 0xFFFF); /* -1 -> 0 */
    psxgte_write(&s, PSXGTE_IR2, 0x0F80); /* -> 0x1F */
    psxgte_write(&s, PSXGTE_IR3, 0x7F);   /* floor(0x7F >> 7) = 0 */
    CHECK_EQ(psxgte_read(&s, PSXGTE_ORGB), 0x1Fu << 5);
    CHECK_EQ(psxgte_read(&s, PSXGTE_IRGB), 0x1Fu << 5);
    psxgte_write(&s, PSXGTE_IR1, 0x1000);  /* >= 0x1000 -> 0x1F */
    psxgte_write(&s, PSXGTE_IR2, 0x0FFF);  /* -> 0x1F */
    psxgte_write(&s, PSXGTE_IR3, 0x8000);  /* negative -> 0 */
    CHECK_EQ(psxgte_read(&s, PSXGTE_ORGB), 0x1Fu | 0x1Fu << 5);
    /* Reading ORGB never touches FLAG. */
    CHECK_EQ(psxgte_read(&s, PSXGTE_FLAG), 0u);
}

static void test_lzc(void)
{
    static const uint32_t in[] = {0, 0xFFFFFFFF, 0x80000000, 0x7FFFFFFF, 1, 0x00010000,
                                  0xFFFF0000, 0xC0000000};
    static const uint32_t out[] = {32, 32, 1, 1, 31, 15, 16, 2};
    psxgte_state s;
    psxgte_reset(&s);
    for (size_t i = 0; i < sizeof in / sizeof in[0]; i++) {
        psxgte_write(&s, PSXGTE_LZCS, in[i]);
        CHECK_EQ(psxgte_read(&s, PSXGTE_LZCS), in[i]);
        CHECK_EQ(psxgte_read(&s, PSXGTE_LZCR), out[i]);
        psxgte_write(&s, PSXGTE_LZCR, 7); /* ignored */
        CHECK_EQ(psxgte_read(&s, PSXGTE_LZCR), out[i]);
    }
}

static void test_flag_write(void)
{
    psxgte_state s;
    psxgte_reset(&s);
    psxgte_write(&s, PSXGTE_FLAG, 0xFFFFFFFF);
    CHECK_EQ(psxgte_read(&s, PSXGTE_FLAG), 0xFFFFF000u);
    psxgte_write(&s, PSXGTE_FLAG, 0x80000000); /* bit 31 is never stored as written */
    CHECK_EQ(psxgte_read(&s, PSXGTE_FLAG), 0u);
    psxgte_write(&s, PSXGTE_FLAG, 0x00400000); /* IR3: not in the summary */
    CHECK_EQ(psxgte_read(&s, PSXGTE_FLAG), 0x00400000u);
    psxgte_write(&s, PSXGTE_FLAG, 0x00380000); /* colour bits: not in the summary */
    CHECK_EQ(psxgte_read(&s, PSXGTE_FLAG), 0x00380000u);
    psxgte_write(&s, PSXGTE_FLAG, 0x00001FFF); /* IR0 kept, bits 11..0 dropped */
    CHECK_EQ(psxgte_read(&s, PSXGTE_FLAG), 0x00001000u);
    psxgte_write(&s, PSXGTE_FLAG, 0x00002000); /* SY2: in the summary */
    CHECK_EQ(psxgte_read(&s, PSXGTE_FLAG), 0x80002000u);
    psxgte_write(&s, PSXGTE_FLAG, 0x01000000); /* IR1: in the summary */
    CHECK_EQ(psxgte_read(&s, PSXGTE_FLAG), 0x81000000u);
}

/* The test's own model of the register file (docs/gte-spec.md section 2):
 * what a store keeps of a value, and what a read returns of the stored
 * words. psxgte_get_raw and psxgte_set_raw are checked against it. */
static int is_sext(unsigned r)
{
    return r == PSXGTE_VZ0 || r == PSXGTE_VZ1 || r == PSXGTE_VZ2 ||
           (r >= PSXGTE_IR0 && r <= PSXGTE_IR3) || r == PSXGTE_RT33 || r == PSXGTE_L33 ||
           r == PSXGTE_LB3 || r == PSXGTE_H || r == PSXGTE_DQA || r == PSXGTE_ZSF3 ||
           r == PSXGTE_ZSF4;
}

static void model_store(uint32_t m[64], unsigned r, uint32_t v)
{
    if (r >= 64 || r == PSXGTE_IRGB || r == PSXGTE_ORGB || r == PSXGTE_LZCR)
        return;
    if (r == PSXGTE_SXYP)
        m[PSXGTE_SXY2] = v;
    else if (is_sext(r))
        m[r] = (v & 0x8000u) ? v | 0xFFFF0000u : v & 0xFFFFu;
    else if (r == PSXGTE_OTZ || (r >= PSXGTE_SZ0 && r <= PSXGTE_SZ3))
        m[r] = v & 0xFFFFu;
    else if (r == PSXGTE_FLAG)
        m[r] = v & 0x7FFFF000u;
    else
        m[r] = v;
}

static uint32_t model_read(const uint32_t m[64], unsigned r)
{
    if (r >= 64)
        return 0;
    if (r == PSXGTE_SXYP)
        return m[PSXGTE_SXY2];
    if (r == PSXGTE_IRGB || r == PSXGTE_ORGB) {
        uint32_t out = 0;
        for (unsigned c = 0; c < 3; c++) {
            int32_t ir = (int32_t)(int16_t)(m[PSXGTE_IR1 + c] & 0xFFFFu);
            int32_t five = ir < 0 ? 0 : ir / 128 > 0x1F ? 0x1F : ir / 128;
            out |= (uint32_t)five << (5 * c);
        }
        return out;
    }
    if (r == PSXGTE_LZCR) {
        uint32_t v = m[PSXGTE_LZCS], top = v >> 31, n = 0;
        while (n < 32 && ((v >> (31 - n)) & 1u) == top)
            n++;
        return n;
    }
    if (r == PSXGTE_FLAG)
        return m[r] | ((m[r] & 0x7F87E000u) ? 0x80000000u : 0);
    return m[r];
}

static void test_raw(void)
{
    psxgte_state s;
    uint32_t m[64] = {0};
    psxgte_reset(&s);
    psxgte_set_raw(&s, PSXGTE_IRGB, 0x7FFF); /* derived: ignored */
    CHECK_EQ(psxgte_read(&s, PSXGTE_IR1), 0u);
    psxgte_set_raw(&s, PSXGTE_VZ0, 0x00018000);
    model_store(m, PSXGTE_VZ0, 0x00018000);
    CHECK_EQ(psxgte_get_raw(&s, PSXGTE_VZ0), 0xFFFF8000u);
    psxgte_set_raw(&s, 64, 1); /* out of range: ignored */
    /* the field after reg[] non-zero, so a read one past the end shows */
    psxgte_set_tier(&s, PSXGTE_TIER_FLOAT);
    CHECK_EQ(psxgte_get_raw(&s, 64), 0u);
    CHECK_EQ(psxgte_read(&s, 64), 0u);
    CHECK_EQ(psxgte_get_tier(&s), PSXGTE_TIER_FLOAT);
    psxgte_set_tier(&s, PSXGTE_TIER_EXACT);
    /* Random stores of every register, each followed by a read of all. */
    for (int i = 0; i < 4000; i++) {
        unsigned r = test_rand() % 65;
        uint32_t v = test_rng_word(&test_default_rng);
        psxgte_set_raw(&s, r, v);
        model_store(m, r, v);
        for (unsigned q = 0; q < 65; q++)
            CHECK(psxgte_get_raw(&s, q) == model_read(m, q),
                  "after set_raw(%s, %08x): get_raw(%s) = %08x, model %08x",
                  r < 64 ? psxgte_reg_name(r) : "64", (unsigned)v,
                  q < 64 ? psxgte_reg_name(q) : "64", (unsigned)psxgte_get_raw(&s, q),
                  (unsigned)model_read(m, q));
    }
}

/* What a write (MTC2/CTC2) does beyond a store: SXYP pushes the FIFO,
 * IRGB sets IR1..3 from its three 5-bit fields. */
static void model_write(uint32_t m[64], unsigned r, uint32_t v)
{
    if (r == PSXGTE_SXYP) {
        m[PSXGTE_SXY0] = m[PSXGTE_SXY1];
        m[PSXGTE_SXY1] = m[PSXGTE_SXY2];
        m[PSXGTE_SXY2] = v;
    } else if (r == PSXGTE_IRGB) {
        for (unsigned c = 0; c < 3; c++)
            m[PSXGTE_IR1 + c] = ((v >> (5 * c)) & 0x1Fu) << 7;
    } else {
        model_store(m, r, v);
    }
}

/* Random writes through every entry point (psxgte_write, MTC2/CTC2 by
 * register number), each followed by reads of all registers through
 * psxgte_read and MFC2/CFC2, against the model. */
static void test_write_read_model(void)
{
    psxgte_state s;
    uint32_t m[64] = {0};
    psxgte_reset(&s);
    for (int i = 0; i < 4000; i++) {
        unsigned r = test_rand() % 64, how = test_rand() % 2;
        uint32_t v = test_rng_word(&test_default_rng);
        if (how == 0)
            psxgte_write(&s, r, v);
        else if (r < 32)
            psxgte_mtc2(&s, r, v);
        else
            psxgte_ctc2(&s, r - 32, v);
        model_write(m, r, v);
        for (unsigned q = 0; q < 64; q++) {
            uint32_t want = model_read(m, q);
            uint32_t got = psxgte_read(&s, q);
            uint32_t moved = q < 32 ? psxgte_mfc2(&s, q) : psxgte_cfc2(&s, q - 32);
            CHECK(got == want && moved == want,
                  "after writing %08x to %s (%s): %s reads %08x, moves %08x, model %08x",
                  (unsigned)v, psxgte_reg_name(r), how ? "move" : "psxgte_write",
                  psxgte_reg_name(q), (unsigned)got, (unsigned)moved, (unsigned)want);
        }
    }
}

static void test_moves(void)
{
    psxgte_state s;
    psxgte_reset(&s);
    psxgte_mtc2(&s, 9 + 32, 0x8000); /* register field is 5 bits: IR1 */
    CHECK_EQ(psxgte_mfc2(&s, 9), 0xFFFF8000u);
    psxgte_ctc2(&s, 26, 0x8000); /* H */
    CHECK_EQ(psxgte_cfc2(&s, 26), 0xFFFF8000u);
    CHECK_EQ(psxgte_read(&s, PSXGTE_H), 0xFFFF8000u);
    psxgte_ctc2(&s, 31, 0xFFFFFFFF);
    CHECK_EQ(psxgte_cfc2(&s, 31), 0xFFFFF000u);
}

/* A state with every register holding something different (set_raw, so
 * in store form), for comparing moves on a non-trivial register file. */
static void busy_state(psxgte_state *s, uint32_t seed)
{
    psxgte_reset(s);
    for (unsigned r = 0; r < 64; r++) {
        seed = seed * 1664525u + 1013904223u;
        psxgte_set_raw(s, r, seed);
    }
}

/* The four moves, out of line and inline, against psxgte_write and
 * psxgte_read of register n or 32 + n: every register number, field bits
 * above the fifth, values at the 16-bit edges; the whole register file
 * must match, so a move touching a neighbour fails too. */
static void test_moves_match_write(void)
{
    static const uint32_t values[] = {0,          0x7FFF,     0x8000,     0xFFFF,
                                      0x00010001, 0x12348000, 0xFFFF7FFF, 0x80000000,
                                      0xFFFFFFFF, 0x7FFFFFFF, 0x0000F0F0, 0xF0F00F0F};
    static const unsigned high[] = {0, 32, 0xFFFFFFE0u};
    for (unsigned n = 0; n < 32; n++) {
        for (size_t h = 0; h < sizeof high / sizeof high[0]; h++) {
            unsigned field = n | high[h];
            for (size_t v = 0; v < sizeof values / sizeof values[0]; v++) {
                psxgte_state want, got;
                for (unsigned ctrl = 0; ctrl < 2; ctrl++) {
                    busy_state(&want, n * 97u + (unsigned)v);
                    psxgte_write(&want, n + 32u * ctrl, values[v]);
                    for (unsigned form = 0; form < 2; form++) {
                        busy_state(&got, n * 97u + (unsigned)v);
                        if (ctrl && form)
                            psxgte_ctc2_inline(&got, field, values[v]);
                        else if (ctrl)
                            psxgte_ctc2(&got, field, values[v]);
                        else if (form)
                            psxgte_mtc2_inline(&got, field, values[v]);
                        else
                            psxgte_mtc2(&got, field, values[v]);
                        CHECK(memcmp(got.reg, want.reg, sizeof want.reg) == 0,
                              "%s%s %u <- %08x", ctrl ? "ctc2" : "mtc2", form ? "_inline" : "",
                              field, (unsigned)values[v]);
                    }
                }
                busy_state(&got, n * 31u + (unsigned)v);
                CHECK_EQ(psxgte_mfc2(&got, field), psxgte_read(&got, n));
                CHECK_EQ(psxgte_mfc2_inline(&got, field), psxgte_read(&got, n));
                CHECK_EQ(psxgte_cfc2(&got, field), psxgte_read(&got, 32u + n));
                CHECK_EQ(psxgte_cfc2_inline(&got, field), psxgte_read(&got, 32u + n));
            }
        }
    }
    /* constant register numbers, as a recompiler emits them */
    psxgte_state s;
    psxgte_reset(&s);
    psxgte_mtc2_inline(&s, PSXGTE_VZ0, 0x12348000);
    psxgte_mtc2_inline(&s, PSXGTE_SZ1, 0xFFFF8001);
    psxgte_mtc2_inline(&s, PSXGTE_VXY0, 0x80017FFF);
    psxgte_mtc2_inline(&s, PSXGTE_SXYP, 0x00050006);
    psxgte_mtc2_inline(&s, PSXGTE_IRGB, 0x7FFF);
    psxgte_ctc2_inline(&s, PSXGTE_H - 32, 0x8000);
    psxgte_ctc2_inline(&s, PSXGTE_FLAG - 32, 0x00002000);
    CHECK_EQ(psxgte_mfc2_inline(&s, PSXGTE_VZ0), 0xFFFF8000u);
    CHECK_EQ(psxgte_mfc2_inline(&s, PSXGTE_SZ1), 0x8001u);
    CHECK_EQ(psxgte_mfc2_inline(&s, PSXGTE_VXY0), 0x80017FFFu);
    CHECK_EQ(psxgte_mfc2_inline(&s, PSXGTE_SXYP), 0x00050006u);
    CHECK_EQ(psxgte_mfc2_inline(&s, PSXGTE_SXY2), 0x00050006u);
    CHECK_EQ(psxgte_mfc2_inline(&s, PSXGTE_IR2), 0xF80u);
    CHECK_EQ(psxgte_mfc2_inline(&s, PSXGTE_ORGB), 0x7FFFu);
    CHECK_EQ(psxgte_mfc2_inline(&s, PSXGTE_LZCR), 32u);
    CHECK_EQ(psxgte_cfc2_inline(&s, PSXGTE_H - 32), 0xFFFF8000u);
    CHECK_EQ(psxgte_cfc2_inline(&s, PSXGTE_FLAG - 32), 0x80002000u);
}

/* MIPS encodings: COP2 = 0x12 << 26; rs 0/2/4/6 = MF/CF/MT/CT; bit 25 = command. */
static void test_cop2_words(void)
{
    psxgte_state s;
    psxgte_reset(&s);
    uint32_t gpr = 0x12345678;
    /* MTC2 $t0 -> cop2r30 (LZCS) */
    CHECK_EQ(psxgte_cop2(&s, 0x48800000u | 8u << 16 | 30u << 11, &gpr), 0);
    CHECK_EQ(psxgte_read(&s, PSXGTE_LZCS), 0x12345678u);
    /* MFC2 $t1 <- cop2r31 (LZCR) */
    gpr = 0;
    CHECK_EQ(psxgte_cop2(&s, 0x48000000u | 9u << 16 | 31u << 11, &gpr), 0);
    CHECK_EQ(gpr, 3u);
    /* CTC2 -> cnt26 (H), CFC2 <- cnt26 */
    gpr = 0xF000;
    CHECK_EQ(psxgte_cop2(&s, 0x48C00000u | 26u << 11, &gpr), 0);
    gpr = 0;
    CHECK_EQ(psxgte_cop2(&s, 0x48400000u | 26u << 11, &gpr), 0);
    CHECK_EQ(gpr, 0xFFFFF000u);
    /* COP2 imm25: NCLIP (8 cycles), gpr untouched */
    gpr = 0xCAFE;
    CHECK_EQ(psxgte_cop2(&s, 0x4A000000u | 0x1400006u, &gpr), 8);
    CHECK_EQ(gpr, 0xCAFEu);
    /* not a move or command: BC2F, LWC2, a non-COP2 word */
    CHECK_EQ(psxgte_cop2(&s, 0x49000000u, &gpr), PSXGTE_NOT_HANDLED);
    CHECK_EQ(psxgte_cop2(&s, 0xC8000000u, &gpr), PSXGTE_NOT_HANDLED);
    CHECK_EQ(psxgte_cop2(&s, 0x00000000u, &gpr), PSXGTE_NOT_HANDLED);
    CHECK_EQ(gpr, 0xCAFEu);
}

static void test_names(void)
{
    CHECK(strcmp(psxgte_reg_name(PSXGTE_L11L12), "L11L12") == 0, "name lookup");
    CHECK(strcmp(psxgte_reg_name(PSXGTE_FLAG), "FLAG") == 0, "name lookup");
    CHECK(psxgte_reg_name(64) == NULL, "name lookup");
    CHECK(strcmp(psxgte_opcode_name(PSXGTE_OP_NCDS), "NCDS") == 0, "name lookup");
    CHECK(psxgte_opcode_name(0x02) == NULL, "name lookup");
    CHECK(psxgte_opcode_name(64) == NULL, "name lookup");
}

int main(void)
{
    test_reset();
    test_extension();
    test_sxyp();
    test_irgb_orgb();
    test_lzc();
    test_flag_write();
    test_raw();
    test_write_read_model();
    test_moves();
    test_moves_match_write();
    test_cop2_words();
    test_names();
    return test_summary();
}
