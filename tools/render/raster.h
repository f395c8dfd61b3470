/*
 * Small integer software rasteriser for scene pictures: painter's order by
 * OTZ, flat or Gouraud triangles, no texture, no dithering.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_RASTER_H
#define PSXGTE_TOOLS_RASTER_H

#include <stddef.h>
#include <stdint.h>

typedef struct raster_tri {
    int32_t x[3], y[3];    /* screen pixels: SX, SY as the GTE gave them */
    uint8_t rgb[3][3];     /* colour at each vertex (equal for flat) */
    uint32_t otz;          /* ordering key: larger is farther */
    uint32_t order;        /* submission index: breaks OTZ ties */
} raster_tri;

/* Fill the w x h RGB frame with one colour. */
void raster_clear(uint8_t *fb, unsigned w, unsigned h, const uint8_t rgb[3]);

/* Sort tris farthest first (OTZ descending, then submission order) and draw
 * them over the frame; a nearer triangle paints over a farther one. */
void raster_draw(uint8_t *fb, unsigned w, unsigned h, raster_tri *tris, size_t n);

/* One triangle: pixel (x, y) is covered when the point (x, y) is inside or
 * on a top or left edge; colours interpolate barycentrically, rounded. */
void raster_triangle(uint8_t *fb, unsigned w, unsigned h, const raster_tri *t);

#endif
