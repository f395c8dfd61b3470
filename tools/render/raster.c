/*
 * Integer rasteriser. Edge functions in 64-bit so any SX/SY the GTE can
 * produce (-1024..1023) is exact; the result depends on nothing but the
 * inputs.
 * SPDX-License-Identifier: MIT
 */
#include "render/raster.h"

#include <stdlib.h>

void raster_clear(uint8_t *fb, unsigned w, unsigned h, const uint8_t rgb[3])
{
    size_t n = (size_t)w * h;
    for (size_t i = 0; i < n; i++) {
        fb[3 * i] = rgb[0];
        fb[3 * i + 1] = rgb[1];
        fb[3 * i + 2] = rgb[2];
    }
}

static int farther_first(const void *pa, const void *pb)
{
    const raster_tri *a = pa, *b = pb;
    if (a->otz != b->otz)
        return a->otz > b->otz ? -1 : 1;
    return a->order < b->order ? -1 : a->order > b->order;
}

void raster_draw(uint8_t *fb, unsigned w, unsigned h, raster_tri *tris, size_t n)
{
    if (n > 1)
        qsort(tris, n, sizeof *tris, farther_first);
    for (size_t i = 0; i < n; i++)
        raster_triangle(fb, w, h, &tris[i]);
}

/* Twice the signed area of (a, b, p); positive when p is on the inner side
 * of edge a->b for a triangle of positive area. */
static int64_t edge(int64_t ax, int64_t ay, int64_t bx, int64_t by, int64_t px, int64_t py)
{
    return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

/* With y down and positive area, an edge going up is a left edge and a
 * horizontal edge going right is a top edge. */
static int64_t top_left_bias(int64_t ax, int64_t ay, int64_t bx, int64_t by)
{
    int64_t dx = bx - ax, dy = by - ay;
    return (dy < 0 || (dy == 0 && dx > 0)) ? 0 : 1;
}

void raster_triangle(uint8_t *fb, unsigned w, unsigned h, const raster_tri *t)
{
    int i1 = 1, i2 = 2;
    int64_t x0 = t->x[0], y0 = t->y[0];
    int64_t area = edge(x0, y0, t->x[1], t->y[1], t->x[2], t->y[2]);
    if (area == 0)
        return;
    if (area < 0) { /* make the winding positive */
        i1 = 2;
        i2 = 1;
        area = -area;
    }
    int64_t x1 = t->x[i1], y1 = t->y[i1], x2 = t->x[i2], y2 = t->y[i2];
    const uint8_t *c0 = t->rgb[0], *c1 = t->rgb[i1], *c2 = t->rgb[i2];

    int64_t minx = x0, maxx = x0, miny = y0, maxy = y0;
    if (x1 < minx) minx = x1;
    if (x2 < minx) minx = x2;
    if (x1 > maxx) maxx = x1;
    if (x2 > maxx) maxx = x2;
    if (y1 < miny) miny = y1;
    if (y2 < miny) miny = y2;
    if (y1 > maxy) maxy = y1;
    if (y2 > maxy) maxy = y2;
    if (minx < 0) minx = 0;
    if (miny < 0) miny = 0;
    if (maxx > (int64_t)w - 1) maxx = (int64_t)w - 1;
    if (maxy > (int64_t)h - 1) maxy = (int64_t)h - 1;

    int64_t b0 = top_left_bias(x1, y1, x2, y2);
    int64_t b1 = top_left_bias(x2, y2, x0, y0);
    int64_t b2 = top_left_bias(x0, y0, x1, y1);
    for (int64_t y = miny; y <= maxy; y++) {
        for (int64_t x = minx; x <= maxx; x++) {
            int64_t w0 = edge(x1, y1, x2, y2, x, y);
            int64_t w1 = edge(x2, y2, x0, y0, x, y);
            int64_t w2 = edge(x0, y0, x1, y1, x, y);
            if (w0 - b0 < 0 || w1 - b1 < 0 || w2 - b2 < 0)
                continue;
            uint8_t *px = fb + 3 * ((size_t)y * w + (size_t)x);
            for (int c = 0; c < 3; c++) {
                int64_t v = w0 * c0[c] + w1 * c1[c] + w2 * c2[c];
                px[c] = (uint8_t)((v + area / 2) / area);
            }
        }
    }
}
