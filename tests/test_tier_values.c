/*
 * The FLOAT and PRECISE tiers tested on their values.
 *
 * FLOAT: every register after every command equals this file's own
 * double-precision evaluation of the formulas, written from
 * docs/gte-spec.md (sections 5-7) and docs/tiers.md ("FLOAT") without
 * reference to the library's code: real values between steps, the limiter
 * of each step, round to nearest (halves up) when stored, saturating MAC,
 * FLAG from the same checks. On the scene corpus (the golden scene traces)
 * the float tier must also stay inside its documented error against the
 * exact tier: colour bytes within 1, IR1..3 within 3 (docs/tiers.md).
 *
 * PRECISE: every register equals EXACT; each pushed colour's precise value
 * rounds back to the exact byte (floor, clamp), the exact byte lies inside
 * the value's rounding interval, and the last push equals MAC1..3 / 16.
 *
 * Inputs: every command of the traces named on the command line (run in
 * their state in the trace; the error bound only on traces, not on .vec
 * files of stiff cases), and --states N random states per opcode (all 64
 * opcodes, random fields; a quarter of them with a widescreen correction).
 * usage: test_tier_values [--states N] FILE.trace|FILE.vec...
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"
#include "formats/trace.h"

/* ------------------------------------------------------------ model */

typedef struct model {
    uint32_t w[64]; /* registers as psxgte_get_raw returns them */
    uint32_t flag;
    unsigned aspect_n, aspect_d; /* psxgte_get_aspect_ratio; 0/0: none */
} model;

static double half_lo(uint32_t v)
{
    return (v & 0x8000u) ? (double)(v & 0xFFFFu) - 65536.0 : (double)(v & 0xFFFFu);
}

static double half_hi(uint32_t v)
{
    return half_lo(v >> 16);
}

static double word_s32(uint32_t v)
{
    return (v & 0x80000000u) ? (double)v - 4294967296.0 : (double)v;
}

static double byte_of(uint32_t v, unsigned r)
{
    return (double)((v >> (8 * r)) & 0xFFu);
}

/* Round to nearest, halves up, into lo..hi. */
static int64_t nearest(double x, int64_t lo, int64_t hi)
{
    if (!(x >= (double)lo))
        return lo;
    if (x >= (double)hi)
        return hi;
    return (int64_t)floor(x + 0.5);
}

static uint32_t word_of(int64_t v)
{
    return (uint32_t)((uint64_t)v & 0xFFFFFFFFu);
}

static double limit(model *m, double x, double lo, double hi, unsigned bit)
{
    if (x < lo) {
        m->flag |= 1u << bit;
        return lo;
    }
    if (x > hi) {
        m->flag |= 1u << bit;
        return hi;
    }
    return x;
}

/* MACi 44-bit overflow, checked on a step's whole sum: bits 30..28 (+),
 * 27..25 (-). */
static double over44(model *m, double x, unsigned i)
{
    if (x >= 8796093022208.0)
        m->flag |= 1u << (31 - i);
    else if (x < -8796093022208.0)
        m->flag |= 1u << (28 - i);
    return x;
}

/* MAC0 32-bit overflow: bits 16 (+) and 15 (-). */
static double over32(model *m, double x)
{
    if (x > 2147483647.0)
        m->flag |= 1u << 16;
    else if (x < -2147483648.0)
        m->flag |= 1u << 15;
    return x;
}

/* limB: IRi into -0x8000..0x7FFF (0..0x7FFF with lm), bits 24..22. */
static double lim_ir(model *m, double x, int lm, unsigned i)
{
    return limit(m, x, lm ? 0.0 : -32768.0, 32767.0, 25 - i);
}

static void put_mac(model *m, unsigned i, double x)
{
    m->w[PSXGTE_MAC0 + i] = word_of(nearest(x, INT32_MIN, INT32_MAX));
}

static void put_ir(model *m, unsigned i, double x)
{
    m->w[PSXGTE_IR0 + i] = word_of(nearest(x, -32768, 32767));
}

/* A matrix of five registers from its first one (RT 32, LLM 40, LCM 48). */
static void matrix(const model *m, unsigned first, double a[3][3])
{
    const uint32_t *w = m->w + first;
    a[0][0] = half_lo(w[0]);
    a[0][1] = half_hi(w[0]);
    a[0][2] = half_lo(w[1]);
    a[1][0] = half_hi(w[1]);
    a[1][1] = half_lo(w[2]);
    a[1][2] = half_hi(w[2]);
    a[2][0] = half_lo(w[3]);
    a[2][1] = half_hi(w[3]);
    a[2][2] = half_lo(w[4]);
}

static void vertex(const model *m, unsigned k, double v[3])
{
    v[0] = half_lo(m->w[PSXGTE_VXY0 + 2 * k]);
    v[1] = half_hi(m->w[PSXGTE_VXY0 + 2 * k]);
    v[2] = half_lo(m->w[PSXGTE_VZ0 + 2 * k]);
}

static void ir_vector(const model *m, double v[3])
{
    for (unsigned r = 0; r < 3; r++)
        v[r] = half_lo(m->w[PSXGTE_IR1 + r]);
}

/* A 32-bit translation (TR, BK, FC) as T << 12. */
static void translation(const model *m, unsigned first, double t[3])
{
    for (unsigned r = 0; r < 3; r++)
        t[r] = word_s32(m->w[first + r]) * 4096.0;
}

/* MAC1..3 and IR1..3 from real MAC values; ir gets the limited values. */
static void store_mac_ir(model *m, const double mac[3], double ir[3], int lm)
{
    for (unsigned r = 0; r < 3; r++) {
        ir[r] = lim_ir(m, mac[r], lm, r + 1);
        put_mac(m, r + 1, mac[r]);
        put_ir(m, r + 1, ir[r]);
    }
}

/* MATVEC(M, V, T): MAC = (T + M V) * scale, the overflow on each sum. */
static void matvec(model *m, double a[3][3], const double v[3], const double t[3], double scale,
                   int lm, double mac[3], double ir[3])
{
    for (unsigned r = 0; r < 3; r++)
        mac[r] = over44(m, t[r] + a[r][0] * v[0] + a[r][1] * v[1] + a[r][2] * v[2], r + 1) *
                 scale;
    store_mac_ir(m, mac, ir, lm);
}

/* C: push MAC / 16 as a colour (bits 21..19), CODE from RGBC. */
static void push_colour(model *m, const double mac[3])
{
    uint32_t c = m->w[PSXGTE_RGBC] & 0xFF000000u;
    for (unsigned r = 0; r < 3; r++)
        c |= (uint32_t)nearest(limit(m, mac[r] / 16.0, 0.0, 255.0, 21 - r), 0, 255) << (8 * r);
    m->w[PSXGTE_RGB0] = m->w[PSXGTE_RGB1];
    m->w[PSXGTE_RGB1] = m->w[PSXGTE_RGB2];
    m->w[PSXGTE_RGB2] = c;
}

static const double zero3[3] = {0.0, 0.0, 0.0};

/* LIGHT(Vk): IR = LLM Vk, then MAC = BK + LCM IR. */
static void light(model *m, unsigned k, double scale, int lm, double mac[3], double ir[3])
{
    double a[3][3], v[3], bk[3];
    matrix(m, PSXGTE_L11L12, a);
    vertex(m, k, v);
    matvec(m, a, v, zero3, scale, lm, mac, ir);
    matrix(m, PSXGTE_LR1LR2, a);
    translation(m, PSXGTE_RBK, bk);
    matvec(m, a, ir, bk, scale, lm, mac, ir);
}

/* COLMUL: MAC = C * IR * 16 * scale. */
static void colmul(model *m, double scale, int lm, double mac[3], double ir[3])
{
    for (unsigned r = 0; r < 3; r++)
        mac[r] = over44(m, byte_of(m->w[PSXGTE_RGBC], r) * ir[r] * 16.0, r + 1) * scale;
    store_mac_ir(m, mac, ir, lm);
}

/* DEPTHCUE(base): step 1 limits (FC - base) * scale with lm = 0 (flags
 * only), step 2 MAC = (IR0 * step1 + base) * scale. */
static void depthcue(model *m, const double base[3], double scale, int lm, double mac[3],
                     double ir[3])
{
    double fc[3], ir0 = half_lo(m->w[PSXGTE_IR0]);
    translation(m, PSXGTE_RFC, fc);
    for (unsigned r = 0; r < 3; r++) {
        double t = over44(m, fc[r] - base[r], r + 1);
        double step = lim_ir(m, t * scale, 0, r + 1);
        mac[r] = over44(m, step * ir0 + base[r], r + 1) * scale;
    }
    store_mac_ir(m, mac, ir, lm);
}

/* The base of a depth cue from a colour and IR: C * IR << 4. */
static void colour_base(const model *m, const double ir[3], double base[3])
{
    for (unsigned r = 0; r < 3; r++)
        base[r] = byte_of(m->w[PSXGTE_RGBC], r) * ir[r] * 16.0;
}

static void rtp_vertex(model *m, unsigned k, double scale, int lm, int last)
{
    double rt[3][3], tr[3], v[3], sum[3], mac[3];
    matrix(m, PSXGTE_RT11RT12, rt);
    translation(m, PSXGTE_TRX, tr);
    vertex(m, k, v);
    for (unsigned r = 0; r < 3; r++) {
        sum[r] = over44(m, tr[r] + rt[r][0] * v[0] + rt[r][1] * v[1] + rt[r][2] * v[2], r + 1);
        mac[r] = sum[r] * scale;
        put_mac(m, r + 1, mac[r]);
    }
    double ir1 = lim_ir(m, mac[0], lm, 1), ir2 = lim_ir(m, mac[1], lm, 2);
    put_ir(m, 1, ir1);
    put_ir(m, 2, ir2);
    /* IR3: the flag from the depth (sum >> 12 whatever sf, lm = 0 range),
     * the value from MAC3 with the command's lm and no flag. */
    double z = sum[2] / 4096.0;
    if (z < -32768.0 || z > 32767.0)
        m->flag |= 1u << 22;
    put_ir(m, 3, mac[2] < (lm ? 0.0 : -32768.0) ? (lm ? 0.0 : -32768.0) : mac[2]);
    double sz = limit(m, z, 0.0, 65535.0, 18);
    m->w[PSXGTE_SZ0] = m->w[PSXGTE_SZ1];
    m->w[PSXGTE_SZ1] = m->w[PSXGTE_SZ2];
    m->w[PSXGTE_SZ2] = m->w[PSXGTE_SZ3];
    m->w[PSXGTE_SZ3] = (uint32_t)nearest(sz, 0, 65535);
    /* The real quotient in 16.16, its overflow as the hardware's. */
    double h = (double)(m->w[PSXGTE_H] & 0xFFFFu), q;
    if (h >= 2.0 * sz) {
        m->flag |= 1u << 17;
        q = 131071.0;
    } else {
        q = h * 65536.0 / sz;
        q = q > 131071.0 ? 131071.0 : q;
    }
    /* docs/api.md: the widescreen correction scales q*IR1 by
     * 4*denominator / (3*numerator), in double precision in this tier */
    double px = q * ir1;
    if (m->aspect_n)
        px = px * (4.0 * m->aspect_d) / (3.0 * m->aspect_n);
    double x = over32(m, px + word_s32(m->w[PSXGTE_OFX]));
    double y = over32(m, q * ir2 + word_s32(m->w[PSXGTE_OFY]));
    int64_t sx = nearest(limit(m, x / 65536.0, -1024.0, 1023.0, 14), -1024, 1023);
    int64_t sy = nearest(limit(m, y / 65536.0, -1024.0, 1023.0, 13), -1024, 1023);
    m->w[PSXGTE_SXY0] = m->w[PSXGTE_SXY1];
    m->w[PSXGTE_SXY1] = m->w[PSXGTE_SXY2];
    m->w[PSXGTE_SXY2] = (word_of(sx) & 0xFFFFu) | (word_of(sy) & 0xFFFFu) << 16;
    if (last) {
        double d = over32(m, q * half_lo(m->w[PSXGTE_DQA]) + word_s32(m->w[PSXGTE_DQB]));
        put_mac(m, 0, d);
        m->w[PSXGTE_IR0] = (uint32_t)nearest(limit(m, d / 4096.0, 0.0, 4096.0, 12), 0, 4096);
    }
}

static void avsz(model *m, double zsf, double sum)
{
    double s = over32(m, zsf * sum);
    put_mac(m, 0, s);
    m->w[PSXGTE_OTZ] = (uint32_t)nearest(limit(m, s / 4096.0, 0.0, 65535.0, 18), 0, 65535);
}

static void mvmva(model *m, uint32_t cmd, double scale, int lm)
{
    unsigned mx = PSXGTE_CMD_MX(cmd), vs = PSXGTE_CMD_V(cmd), cv = PSXGTE_CMD_CV(cmd);
    double a[3][3], v[3], t[3] = {0.0, 0.0, 0.0}, mac[3], ir[3];
    if (mx == 3) {
        double red = byte_of(m->w[PSXGTE_RGBC], 0) * 16.0;
        a[0][0] = -red;
        a[0][1] = red;
        a[0][2] = half_lo(m->w[PSXGTE_IR0]);
        for (unsigned c = 0; c < 3; c++) {
            a[1][c] = half_lo(m->w[PSXGTE_RT13RT21]);
            a[2][c] = half_lo(m->w[PSXGTE_RT22RT23]);
        }
    } else {
        matrix(m, PSXGTE_RT11RT12 + 8 * mx, a);
    }
    if (vs == 3)
        ir_vector(m, v);
    else
        vertex(m, vs, v);
    if (cv == 0)
        translation(m, PSXGTE_TRX, t);
    else if (cv == 1)
        translation(m, PSXGTE_RBK, t);
    if (cv != 2) {
        matvec(m, a, v, t, scale, lm, mac, ir);
        return;
    }
    /* cv = 2: FC and the first column reach FLAG only. */
    translation(m, PSXGTE_RFC, t);
    for (unsigned r = 0; r < 3; r++) {
        (void)lim_ir(m, over44(m, t[r] + a[r][0] * v[0], r + 1) * scale, 0, r + 1);
        mac[r] = over44(m, a[r][1] * v[1] + a[r][2] * v[2], r + 1) * scale;
    }
    store_mac_ir(m, mac, ir, lm);
}

/* The IRGB/ORGB reads and the FLAG summary after a command. */
static void finish(model *m)
{
    uint32_t rgb = 0;
    for (unsigned c = 0; c < 3; c++) {
        double ir = half_lo(m->w[PSXGTE_IR1 + c]);
        double five = ir < 0 ? 0 : floor(ir / 128.0) > 31 ? 31 : floor(ir / 128.0);
        rgb |= (uint32_t)five << (5 * c);
    }
    m->w[PSXGTE_IRGB] = m->w[PSXGTE_ORGB] = rgb;
    m->w[PSXGTE_SXYP] = m->w[PSXGTE_SXY2];
    uint32_t f = m->flag & 0x7FFFF000u;
    m->w[PSXGTE_FLAG] = f | ((f & 0x7F87E000u) ? 0x80000000u : 0);
}

/* One command of the FLOAT tier on the model. */
static void model_run(model *m, uint32_t cmd)
{
    unsigned op = cmd & 0x3Fu;
    double scale = PSXGTE_CMD_SF(cmd) ? 1.0 / 4096.0 : 1.0;
    int lm = (int)PSXGTE_CMD_LM(cmd);
    double mac[3], ir[3], base[3], v[3], a[3][3], bk[3];
    m->flag = 0;
    switch (op) {
    case 0x00:
    case PSXGTE_OP_RTPS:
        rtp_vertex(m, 0, scale, lm, 1);
        break;
    case PSXGTE_OP_RTPT:
        for (unsigned k = 0; k < 3; k++)
            rtp_vertex(m, k, scale, lm, k == 2);
        break;
    case PSXGTE_OP_NCLIP: {
        double x0 = half_lo(m->w[PSXGTE_SXY0]), y0 = half_hi(m->w[PSXGTE_SXY0]);
        double x1 = half_lo(m->w[PSXGTE_SXY1]), y1 = half_hi(m->w[PSXGTE_SXY1]);
        double x2 = half_lo(m->w[PSXGTE_SXY2]), y2 = half_hi(m->w[PSXGTE_SXY2]);
        put_mac(m, 0, over32(m, x0 * y1 + x1 * y2 + x2 * y0 - x0 * y2 - x1 * y0 - x2 * y1));
        break;
    }
    case PSXGTE_OP_AVSZ3:
        avsz(m, half_lo(m->w[PSXGTE_ZSF3]),
             (double)m->w[PSXGTE_SZ1] + m->w[PSXGTE_SZ2] + m->w[PSXGTE_SZ3]);
        break;
    case PSXGTE_OP_AVSZ4:
        avsz(m, half_lo(m->w[PSXGTE_ZSF4]), (double)m->w[PSXGTE_SZ0] + m->w[PSXGTE_SZ1] +
                                                m->w[PSXGTE_SZ2] + m->w[PSXGTE_SZ3]);
        break;
    case PSXGTE_OP_MVMVA:
        mvmva(m, cmd, scale, lm);
        break;
    case PSXGTE_OP_SQR:
        ir_vector(m, v);
        for (unsigned r = 0; r < 3; r++)
            mac[r] = over44(m, v[r] * v[r], r + 1) * scale;
        store_mac_ir(m, mac, ir, lm);
        break;
    case PSXGTE_OP_OP: {
        double d1 = half_lo(m->w[PSXGTE_RT11RT12]), d2 = half_lo(m->w[PSXGTE_RT22RT23]);
        double d3 = half_lo(m->w[PSXGTE_RT33]);
        ir_vector(m, v);
        mac[0] = over44(m, v[2] * d2 - v[1] * d3, 1) * scale;
        mac[1] = over44(m, v[0] * d3 - v[2] * d1, 2) * scale;
        mac[2] = over44(m, v[1] * d1 - v[0] * d2, 3) * scale;
        store_mac_ir(m, mac, ir, lm);
        break;
    }
    case PSXGTE_OP_NCS:
    case PSXGTE_OP_NCT:
    case PSXGTE_OP_NCCS:
    case PSXGTE_OP_NCCT:
    case PSXGTE_OP_NCDS:
    case PSXGTE_OP_NCDT: {
        int triple = op == PSXGTE_OP_NCT || op == PSXGTE_OP_NCCT || op == PSXGTE_OP_NCDT;
        for (unsigned k = 0; k < (triple ? 3u : 1u); k++) {
            light(m, k, scale, lm, mac, ir);
            if (op == PSXGTE_OP_NCCS || op == PSXGTE_OP_NCCT) {
                colmul(m, scale, lm, mac, ir);
            } else if (op == PSXGTE_OP_NCDS || op == PSXGTE_OP_NCDT) {
                colour_base(m, ir, base);
                depthcue(m, base, scale, lm, mac, ir);
            }
            push_colour(m, mac);
        }
        break;
    }
    case PSXGTE_OP_CC:
    case PSXGTE_OP_CDP:
        matrix(m, PSXGTE_LR1LR2, a);
        ir_vector(m, v);
        translation(m, PSXGTE_RBK, bk);
        matvec(m, a, v, bk, scale, lm, mac, ir);
        if (op == PSXGTE_OP_CC) {
            colmul(m, scale, lm, mac, ir);
        } else {
            colour_base(m, ir, base);
            depthcue(m, base, scale, lm, mac, ir);
        }
        push_colour(m, mac);
        break;
    case 0x1A:
    case PSXGTE_OP_DCPL:
        ir_vector(m, v);
        colour_base(m, v, base);
        depthcue(m, base, scale, lm, mac, ir);
        push_colour(m, mac);
        break;
    case PSXGTE_OP_DPCS:
        for (unsigned r = 0; r < 3; r++)
            base[r] = byte_of(m->w[PSXGTE_RGBC], r) * 65536.0;
        depthcue(m, base, scale, lm, mac, ir);
        push_colour(m, mac);
        break;
    case PSXGTE_OP_DPCT:
        for (unsigned k = 0; k < 3; k++) {
            for (unsigned r = 0; r < 3; r++)
                base[r] = byte_of(m->w[PSXGTE_RGB0], r) * 65536.0;
            depthcue(m, base, scale, lm, mac, ir);
            push_colour(m, mac);
        }
        break;
    case PSXGTE_OP_INTPL:
        ir_vector(m, v);
        for (unsigned r = 0; r < 3; r++)
            base[r] = v[r] * 4096.0;
        depthcue(m, base, scale, lm, mac, ir);
        push_colour(m, mac);
        break;
    case PSXGTE_OP_GPF:
    case PSXGTE_OP_GPL:
        ir_vector(m, v);
        for (unsigned r = 0; r < 3; r++) {
            double prev = op == PSXGTE_OP_GPL ? word_s32(m->w[PSXGTE_MAC1 + r]) / scale : 0.0;
            mac[r] = over44(m, prev + v[r] * half_lo(m->w[PSXGTE_IR0]), r + 1) * scale;
        }
        store_mac_ir(m, mac, ir, lm);
        push_colour(m, mac);
        break;
    default:
        break; /* the undocumented opcodes: FLAG = 0, nothing else */
    }
    finish(m);
}

/* ------------------------------------------------------------ checks */

/* The largest float-vs-exact differences seen on the scene corpus. */
typedef struct errors {
    unsigned long commands;
    int colour, ir;
} errors;

static unsigned pushes_of(unsigned op)
{
    switch (op) {
    case PSXGTE_OP_NCT: case PSXGTE_OP_NCCT: case PSXGTE_OP_NCDT: case PSXGTE_OP_DPCT:
        return 3;
    case PSXGTE_OP_NCS: case PSXGTE_OP_NCCS: case PSXGTE_OP_NCDS: case PSXGTE_OP_CC:
    case PSXGTE_OP_CDP: case PSXGTE_OP_DCPL: case 0x1A: case PSXGTE_OP_DPCS:
    case PSXGTE_OP_INTPL: case PSXGTE_OP_GPF: case PSXGTE_OP_GPL:
        return 1;
    default:
        return 0;
    }
}

static int absdiff(int a, int b)
{
    return a > b ? a - b : b - a;
}

static void check_command(const psxgte_state *s0, uint32_t cmd, const char *where, errors *err)
{
    unsigned op = cmd & 0x3Fu;
    if (!psxgte_opcode_built(op))
        return;
    psxgte_state e = *s0, p = *s0, f = *s0;
    psxgte_execute_tier(&e, cmd, PSXGTE_TIER_EXACT);
    psxgte_execute_tier(&p, cmd, PSXGTE_TIER_PRECISE);
    psxgte_execute_tier(&f, cmd, PSXGTE_TIER_FLOAT);

    /* FLOAT against the model, every register. */
    model m;
    for (unsigned r = 0; r < 64; r++)
        m.w[r] = psxgte_get_raw(s0, r);
    psxgte_get_aspect_ratio(s0, &m.aspect_n, &m.aspect_d);
    model_run(&m, cmd);
    unsigned bad = 64;
    for (unsigned r = 0; r < 64 && bad == 64; r++)
        if (psxgte_get_raw(&f, r) != m.w[r])
            bad = r;
    CHECK(bad == 64, "%s: float %s command %07x: %s = %08x, model %08x", where,
          psxgte_opcode_name(op) ? psxgte_opcode_name(op) : "?", (unsigned)cmd,
          bad < 64 ? psxgte_reg_name(bad) : "", bad < 64 ? (unsigned)psxgte_get_raw(&f, bad) : 0,
          bad < 64 ? (unsigned)m.w[bad] : 0);

    /* PRECISE: the exact registers, and colours that round both ways. */
    CHECK(memcmp(e.reg, p.reg, sizeof e.reg) == 0, "%s: precise registers of %07x", where,
          (unsigned)cmd);
    unsigned pushes = pushes_of(op);
    for (unsigned k = 3 - pushes; k < 3; k++) {
        float v[3];
        psxgte_precise_colour(&p, k, v);
        uint32_t rgb = psxgte_read(&e, PSXGTE_RGB0 + k);
        for (unsigned c = 0; c < 3; c++) {
            uint32_t byte = (rgb >> (8 * c)) & 0xFFu;
            double x = v[c];
            /* precise -> exact: floor, then clamp */
            double fl = floor(x);
            uint32_t back = fl < 0 ? 0 : fl > 255 ? 255 : (uint32_t)fl;
            CHECK(back == byte, "%s: %07x RGB%u[%u]: precise %.4f rounds to %u, byte %u", where,
                  (unsigned)cmd, k, c, x, (unsigned)back, (unsigned)byte);
            /* exact -> precise: the byte's interval holds the value */
            int inside = byte == 0     ? x < 1.0
                         : byte == 255 ? x >= 255.0
                                       : x >= (double)byte && x < (double)byte + 1.0;
            CHECK(inside, "%s: %07x RGB%u[%u]: byte %u, precise %.4f outside its interval",
                  where, (unsigned)cmd, k, c, (unsigned)byte, x);
            /* the last push is MAC / 16 of the exact command, as the float
             * nearest to it (exact below 2^24) */
            double mac = word_s32(psxgte_read(&e, PSXGTE_MAC1 + c));
            if (k == 2)
                CHECK(x == (double)(float)(mac / 16.0), "%s: %07x precise %.4f, MAC%u %.0f",
                      where, (unsigned)cmd, x, c + 1, mac);
        }
    }

    /* FLOAT against EXACT on the corpus: the documented error. */
    if (err) {
        err->commands++;
        for (unsigned k = 3 - pushes; k < 3; k++) {
            uint32_t a = psxgte_read(&e, PSXGTE_RGB0 + k), b = psxgte_read(&f, PSXGTE_RGB0 + k);
            for (unsigned c = 0; c < 3; c++) {
                int d = absdiff((int)((a >> (8 * c)) & 0xFFu), (int)((b >> (8 * c)) & 0xFFu));
                err->colour = d > err->colour ? d : err->colour;
                CHECK(d <= 1, "%s: %07x colour error %d", where, (unsigned)cmd, d);
            }
        }
        if (op != PSXGTE_OP_NCLIP && op != PSXGTE_OP_AVSZ3 && op != PSXGTE_OP_AVSZ4) {
            for (unsigned r = PSXGTE_IR1; r <= PSXGTE_IR3; r++) {
                int d = absdiff((int)half_lo(psxgte_read(&e, r)), (int)half_lo(psxgte_read(&f, r)));
                err->ir = d > err->ir ? d : err->ir;
                CHECK(d <= 3, "%s: %07x %s error %d", where, (unsigned)cmd, psxgte_reg_name(r), d);
            }
        }
    }
}

/* Every command of a trace, in the state the trace has built when it runs. */
static void check_trace(const char *path, errors *err)
{
    trace_reader tr;
    trace_stmt st;
    char where[512];
    if (trace_open_file(&tr, path) != 0) {
        fprintf(stderr, "%s\n", trace_error(&tr));
        exit(2);
    }
    psxgte_state s;
    psxgte_reset(&s);
    int rc;
    while ((rc = trace_next(&tr, &st)) == 1) {
        if (st.op == TRACE_RESET) {
            psxgte_reset(&s);
        } else if (st.op == TRACE_WRITE) {
            psxgte_write(&s, st.reg, st.value);
        } else if (st.op == TRACE_COMMAND) {
            snprintf(where, sizeof where, "%s:%ld", path, st.line);
            check_command(&s, st.command, where, err);
            psxgte_execute(&s, st.command);
        }
    }
    if (rc < 0) {
        fprintf(stderr, "%s\n", trace_error(&tr));
        exit(2);
    }
    trace_close(&tr);
}

/* The float limits at their bounds, where random states seldom land: RT
 * zero and TRZ = H = 0x1000 make q = 1.0 and IR1 = IR2 = 0, so SX = OFX /
 * 2^16, SY = OFY / 2^16 and (DQA = 0) IR0 = DQB / 2^12 exactly; RT11 =
 * RT22 = 1 with TRX, TRY at an IR limit and VX, VY a fraction of 2^12 put
 * IR1, IR2 a fraction either side of it. Each value below, at and above a
 * bound, by a half and by the smallest step. */
static void boundary_states(void)
{
    static const int64_t deltas[] = {-2, -1, 0, 1, 2}; /* in halves */
    static const int32_t screen[] = {-1024, 1023}, depth[] = {0, 4096};
    static const int32_t irs[] = {-0x8000, 0, 0x7FFF};
    static const uint32_t cmds[] = {PSXGTE_CMD(PSXGTE_OP_RTPS, 1, 0, 0, 0, 0),
                                    PSXGTE_CMD(PSXGTE_OP_RTPS, 1, 0, 0, 0, 1),
                                    PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0)};
    for (size_t c = 0; c < sizeof cmds / sizeof cmds[0]; c++) {
        for (size_t d = 0; d < sizeof deltas / sizeof deltas[0]; d++) {
            for (int tiny = 0; tiny < 2; tiny++) {
                /* a half of the unit, or the smallest step (sign of delta) */
                int64_t step = tiny ? (deltas[d] > 0) - (deltas[d] < 0) : 0;
                psxgte_state s;
                psxgte_reset(&s);
                psxgte_set_raw(&s, PSXGTE_TRZ, 0x1000);
                psxgte_set_raw(&s, PSXGTE_H, 0x1000);
                for (size_t b = 0; b < 2; b++) {
                    int64_t of = (int64_t)screen[b] * 65536 + (tiny ? step : deltas[d] * 32768);
                    psxgte_set_raw(&s, PSXGTE_OFX, word_of(of));
                    psxgte_set_raw(&s, PSXGTE_OFY, word_of(of));
                    int64_t dq = (int64_t)depth[b] * 4096 + (tiny ? step : deltas[d] * 2048);
                    psxgte_set_raw(&s, PSXGTE_DQB, word_of(dq));
                    check_command(&s, cmds[c], "boundary SX/SY/IR0", NULL);
                }
                psxgte_set_raw(&s, PSXGTE_OFX, 0);
                psxgte_set_raw(&s, PSXGTE_OFY, 0);
                psxgte_set_raw(&s, PSXGTE_RT11RT12, 1);
                psxgte_set_raw(&s, PSXGTE_RT22RT23, 1);
                int64_t v = tiny ? step : deltas[d] * 2048;
                psxgte_set_raw(&s, PSXGTE_VXY0, test_pack16((int32_t)v, (int32_t)v));
                for (size_t b = 0; b < sizeof irs / sizeof irs[0]; b++) {
                    psxgte_set_raw(&s, PSXGTE_TRX, word_of(irs[b]));
                    psxgte_set_raw(&s, PSXGTE_TRY, word_of(irs[b]));
                    check_command(&s, cmds[c], "boundary IR1/IR2", NULL);
                }
            }
        }
    }
}

int main(int argc, char **argv)
{
    unsigned long states = 2000;
    int first = 1;
    if (argc > 2 && !strcmp(argv[1], "--states")) {
        states = strtoul(argv[2], NULL, 10);
        first = 3;
    }
    errors err = {0, 0, 0};
    for (int i = first; i < argc; i++) {
        /* .vec files hold stiff and extreme cases: no error bound there */
        size_t n = strlen(argv[i]);
        int vec = n > 4 && !strcmp(argv[i] + n - 4, ".vec");
        check_trace(argv[i], vec ? NULL : &err);
    }
    test_rng r = {0x5449455256414C31ull};
    /* a quarter of the states with a widescreen correction (only RTPS and
     * RTPT may change); its own generator keeps the states' sequence */
    static const unsigned aspects[][2] = {{16, 9}, {21, 9}, {5, 4}, {1, 1}, {3, 4},
                                          {0xFFFF, 1}, {1, 0xFFFF}, {16, 10}};
    test_rng ra = {0x4153504543543131ull};
    for (unsigned op = 0; op < 64; op++) {
        for (unsigned long k = 0; k < states; k++) {
            psxgte_state s;
            test_gen_state(&r, &s);
            if (k % 4 == 3) {
                unsigned pick = test_rng_below(&ra, sizeof aspects / sizeof aspects[0]);
                const unsigned *a = aspects[pick];
                CHECK(psxgte_set_aspect_ratio(&s, a[0], a[1]) == 0, "aspect %u:%u", a[0], a[1]);
            }
            uint32_t cmd = op | (test_rng_u32(&r) & 0x1FFFFC0u);
            check_command(&s, cmd, "random", NULL);
        }
    }
    boundary_states();
    printf("%lu corpus commands: float vs exact at most %d in a colour byte, %d in IR1..3\n",
           err.commands, err.colour, err.ir);
    return test_summary();
}
