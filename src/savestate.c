/*
 * Savestates: one routine walks the state's fields for both directions, so
 * the saved layout and the restore checks cannot drift apart. Adding a
 * field is one line in walk_fields (plus PSXGTE_SAVESTATE_SIZE and
 * PSXGTE_SAVESTATE_VERSION in the header).
 *
 * Blob (all words little-endian, whatever the host):
 *   0  magic "PGTE"        4  format version     8  total size
 *   12 fields of walk_fields, 4 bytes each        last 4: CRC-32 of the rest
 * Version 2 added the aspect ratio (two words); version 1 blobs still load.
 * SPDX-License-Identifier: MIT
 */
#include <string.h>

#include "internal.h"

enum {
    MAGIC0 = 0x50, /* 'P' 'G' 'T' 'E' */
    MAGIC1 = 0x47,
    MAGIC2 = 0x54,
    MAGIC3 = 0x45,
    HEADER_SIZE = 12,
    /* Version 1 (psxgte 0.1.0) had no aspect ratio: 8 bytes fewer. It
     * still loads, with the hardware's 4:3 projection. */
    V1_SIZE = PSXGTE_SAVESTATE_SIZE - 8u
};

typedef struct stream {
    uint8_t *out;      /* saving: destination; NULL when loading */
    const uint8_t *in; /* loading: source */
    size_t pos;
    size_t end;        /* where the fields stop and the CRC starts */
    uint32_t version;  /* format version of the blob */
    int bad; /* a field failed its invariant, or the fields overran */
} stream;

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)v;
    p[1] = (uint8_t)(v >> 8);
    p[2] = (uint8_t)(v >> 16);
    p[3] = (uint8_t)(v >> 24);
}

static uint32_t get32(const uint8_t *p)
{
    return (uint32_t)p[0] | (uint32_t)p[1] << 8 | (uint32_t)p[2] << 16 | (uint32_t)p[3] << 24;
}

/* One plain 32-bit word; on load it must be below limit (0: any value). */
static void io_word(stream *io, uint32_t *field, uint32_t limit)
{
    /* A field list longer than PSXGTE_SAVESTATE_SIZE says fails every
     * save and load instead of overrunning the buffer. */
    if (io->pos + 4 > io->end) {
        io->bad = 1;
        return;
    }
    if (io->out) {
        put32(io->out + io->pos, *field);
    } else {
        uint32_t v = get32(io->in + io->pos);
        if (limit && v >= limit)
            io->bad = 1;
        *field = v;
    }
    io->pos += 4;
}

static void io_sword(stream *io, int32_t *field)
{
    uint32_t u = (uint32_t)*field;
    io_word(io, &u, 0);
    if (!io->out)
        *field = s32(u);
}

/* A register as a read returns it. On load it goes in through set_raw and
 * must read back unchanged: that rejects non-canonical forms (a VZ0 not
 * sign-extended, FLAG bits 0..11 set or bit 31 wrong) and derived
 * registers (SXYP, IRGB, ORGB, LZCR) that disagree with their sources,
 * which are earlier in the walk. */
static void io_reg(stream *io, psxgte_state *s, unsigned reg)
{
    uint32_t v = psxgte_get_raw(s, reg);
    io_word(io, &v, 0);
    if (io->out)
        return;
    int derived = reg == PSXGTE_SXYP || reg == PSXGTE_IRGB || reg == PSXGTE_ORGB ||
                  reg == PSXGTE_LZCR;
    if (!derived)
        psxgte_set_raw(s, reg, v);
    if (psxgte_get_raw(s, reg) != v)
        io->bad = 1;
}

static void walk_fields(stream *io, psxgte_state *s)
{
    for (unsigned reg = 0; reg < PSXGTE_NUM_REGS; reg++)
        io_reg(io, s, reg);
    uint32_t tier = s->tier_bits >> 8; /* saved as the psxgte_tier value */
    io_word(io, &tier, PSXGTE_NUM_TIERS);
    s->tier_bits = tier << 8; /* out of range: io->bad, the copy is dropped */
    for (unsigned fifo = 0; fifo < 3; fifo++)
        for (unsigned c = 0; c < 3; c++)
            io_sword(io, &s->precise_rgb[fifo][c]);
    if (io->version < 2) {
        s->aspect[0] = 0;
        s->aspect[1] = 0;
        return;
    }
    io_word(io, &s->aspect[0], 0x10000u);
    io_word(io, &s->aspect[1], 0x10000u);
    /* Only what psxgte_set_aspect_ratio stores: 0/0, or both non-zero. */
    if (!io->out && (s->aspect[0] == 0) != (s->aspect[1] == 0))
        io->bad = 1;
}

/* CRC-32 (IEEE 802.3, reflected): detects every error of up to 32
 * consecutive bits, so every single-bit flip. Four bits per step with a
 * 16-entry table: small, and rewind-every-frame cheap. */
static const uint32_t crc_nibble[16] = {
    0x00000000u, 0x1DB71064u, 0x3B6E20C8u, 0x26D930ACu,
    0x76DC4190u, 0x6B6B51F4u, 0x4DB26158u, 0x5005713Cu,
    0xEDB88320u, 0xF00F9344u, 0xD6D6A3E8u, 0xCB61B38Cu,
    0x9B64C2B0u, 0x86D3D2D4u, 0xA00AE278u, 0xBDBDF21Cu};

static uint32_t crc32(const uint8_t *p, size_t n)
{
    uint32_t crc = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; i++) {
        crc ^= p[i];
        crc = (crc >> 4) ^ crc_nibble[crc & 15u];
        crc = (crc >> 4) ^ crc_nibble[crc & 15u];
    }
    return ~crc;
}

size_t psxgte_savestate_size(void)
{
    return PSXGTE_SAVESTATE_SIZE;
}

size_t psxgte_save(const psxgte_state *s, uint8_t *buf, size_t len)
{
    if (!buf || len < PSXGTE_SAVESTATE_SIZE)
        return 0;
    psxgte_state copy = *s; /* the walk takes a mutable state for loading */
    buf[0] = MAGIC0;
    buf[1] = MAGIC1;
    buf[2] = MAGIC2;
    buf[3] = MAGIC3;
    put32(buf + 4, PSXGTE_SAVESTATE_VERSION);
    put32(buf + 8, PSXGTE_SAVESTATE_SIZE);
    stream io = {buf, NULL, HEADER_SIZE, PSXGTE_SAVESTATE_SIZE - 4u, PSXGTE_SAVESTATE_VERSION, 0};
    walk_fields(&io, &copy);
    if (io.bad || io.pos != io.end)
        return 0;
    put32(buf + io.end, crc32(buf, io.end));
    return PSXGTE_SAVESTATE_SIZE;
}

int psxgte_load(psxgte_state *s, const uint8_t *buf, size_t len)
{
    if (!buf || len < HEADER_SIZE)
        return PSXGTE_LOAD_BAD_SIZE;
    if (buf[0] != MAGIC0 || buf[1] != MAGIC1 || buf[2] != MAGIC2 || buf[3] != MAGIC3)
        return PSXGTE_LOAD_BAD_MAGIC;
    uint32_t version = get32(buf + 4);
    if (version != 1u && version != PSXGTE_SAVESTATE_VERSION)
        return PSXGTE_LOAD_BAD_VERSION;
    size_t size = version == 1u ? V1_SIZE : PSXGTE_SAVESTATE_SIZE;
    if (get32(buf + 8) != size || len < size)
        return PSXGTE_LOAD_BAD_SIZE;
    if (get32(buf + size - 4u) != crc32(buf, size - 4u))
        return PSXGTE_LOAD_BAD_CHECKSUM;
    /* Decode into a copy (which keeps the hooks and anything not saved)
     * and commit only if every field is valid. */
    psxgte_state next = *s;
    stream io = {NULL, buf, HEADER_SIZE, size - 4u, version, 0};
    walk_fields(&io, &next);
    if (io.bad || io.pos != io.end)
        return PSXGTE_LOAD_BAD_STATE;
    *s = next;
    return PSXGTE_LOAD_OK;
}
