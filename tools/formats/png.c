/*
 * PNG writer. The image data is one zlib stream whose deflate blocks are all
 * stored (BTYPE 00): larger files than a real compressor makes, but a few
 * dozen lines and byte-for-byte reproducible.
 * SPDX-License-Identifier: MIT
 */
#include "formats/png.h"

#include <stdlib.h>
#include <string.h>

uint32_t png_crc32(uint32_t crc, const uint8_t *p, size_t n)
{
    /* Bitwise, reflected polynomial 0xEDB88320: no table to build or store. */
    crc = ~crc;
    for (size_t i = 0; i < n; i++) {
        crc ^= p[i];
        for (int k = 0; k < 8; k++)
            crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

uint32_t png_adler32(uint32_t adler, const uint8_t *p, size_t n)
{
    uint32_t a = adler & 0xFFFFu, b = adler >> 16;
    for (size_t i = 0; i < n; i++) {
        a = (a + p[i]) % 65521u;
        b = (b + a) % 65521u;
    }
    return (b << 16) | a;
}

static uint8_t *put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
    return p + 4;
}

/* Chunk at p: length, type, data (already in place after type), CRC. */
static uint8_t *finish_chunk(uint8_t *p, const char type[4], size_t datalen)
{
    put32(p, (uint32_t)datalen);
    memcpy(p + 4, type, 4);
    uint32_t crc = png_crc32(0, p + 4, 4 + datalen);
    return put32(p + 8 + datalen, crc);
}

enum { STORED_MAX = 65535 };

int png_encode_rgb(const uint8_t *rgb, unsigned width, unsigned height,
                   uint8_t **out, size_t *outlen)
{
    if (width == 0 || height == 0 || width > 16384 || height > 16384)
        return -1;
    size_t row = (size_t)width * 3 + 1; /* filter byte + pixels */
    size_t raw = row * height;
    size_t nblocks = (raw + STORED_MAX - 1) / STORED_MAX;
    size_t zlen = 2 + raw + 5 * nblocks + 4;
    size_t total = 8 + (12 + 13) + (12 + zlen) + 12;
    uint8_t *buf = malloc(total);
    if (!buf)
        return -1;

    static const uint8_t sig[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    uint8_t *p = buf;
    memcpy(p, sig, 8);
    p += 8;

    uint8_t *d = p + 8;
    d = put32(d, width);
    d = put32(d, height);
    d[0] = 8; /* bit depth */
    d[1] = 2; /* colour type: RGB */
    d[2] = 0; /* deflate */
    d[3] = 0; /* filter method 0 */
    d[4] = 0; /* no interlace */
    p = finish_chunk(p, "IHDR", 13);

    /* IDAT: zlib header (CM 8, CINFO 7 -> 0x78; FLEVEL 0, FCHECK -> 0x01). */
    uint8_t *z = p + 8;
    *z++ = 0x78;
    *z++ = 0x01;
    uint32_t adler = 1;
    size_t left = raw, y = 0, x = 0; /* x: byte position within the row */
    while (left > 0) {
        size_t n = left < STORED_MAX ? left : STORED_MAX;
        left -= n;
        *z++ = left == 0 ? 1 : 0; /* BFINAL, BTYPE 00 */
        *z++ = (uint8_t)n;
        *z++ = (uint8_t)(n >> 8);
        *z++ = (uint8_t)~n;
        *z++ = (uint8_t)(~n >> 8);
        uint8_t *blk = z;
        for (size_t i = 0; i < n; i++) {
            *z++ = x == 0 ? 0 : rgb[y * (row - 1) + x - 1];
            if (++x == row) {
                x = 0;
                y++;
            }
        }
        adler = png_adler32(adler, blk, n);
    }
    z = put32(z, adler);
    p = finish_chunk(p, "IDAT", zlen);
    p = finish_chunk(p, "IEND", 0);

    *out = buf;
    *outlen = (size_t)(p - buf);
    return 0;
}
