/*
 * Minimal PNG writer: 8-bit RGB, no filtering, zlib stream of stored
 * (uncompressed) deflate blocks. No third-party code.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_PNG_H
#define PSXGTE_TOOLS_PNG_H

#include <stddef.h>
#include <stdint.h>

/* CRC-32 (ISO 3309, as PNG chunks use), continuing from crc (start 0). */
uint32_t png_crc32(uint32_t crc, const uint8_t *p, size_t n);
/* Adler-32 (RFC 1950), continuing from adler (start 1). */
uint32_t png_adler32(uint32_t adler, const uint8_t *p, size_t n);

/* Encode width x height pixels (rgb: 3 bytes a pixel, rows top to bottom)
 * into a malloc'd PNG file image. Returns 0, or -1 when out of memory or
 * the size is unusable (0 or above 16384 either way). */
int png_encode_rgb(const uint8_t *rgb, unsigned width, unsigned height,
                   uint8_t **out, size_t *outlen);

#endif
