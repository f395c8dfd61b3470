/*
 * libFuzzer target for the scene reader, the OBJ reader and, for scenes
 * that parse, the GTE program and the rasteriser. An input starting with
 * byte 0x01 is OBJ text, anything else scene text.
 * SPDX-License-Identifier: MIT
 */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "render/raster.h"
#include "render/scene_gte.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (size > 1 << 16)
        return 0;
    int obj = size > 0 && data[0] == 1;
    if (obj) {
        data++;
        size--;
    }
    char *text = malloc(size + 1);
    if (!text)
        return 0;
    memcpy(text, data, size);
    text[size] = '\0';
    char err[SCENE_ERR];
    if (obj) {
        mesh m;
        memset(&m, 0, sizeof m);
        mesh_parse_obj(&m, "fuzz.obj", text, size, err, sizeof err);
        mesh_free(&m);
        free(text);
        return 0;
    }
    scene sc;
    if (scene_parse("fuzz.scene", text, size, &sc, err, sizeof err) == 0) {
        textbuf trace = {0};
        raster_tri *tris = NULL;
        size_t n = 0;
        scene_stats st;
        /* keep each run short: big generated meshes are not more interesting */
        if (sc.m.ntri <= 4096 && scene_run(&sc, &trace, &tris, &n, &st) == 0) {
            uint8_t *fb = malloc((size_t)sc.width * sc.height * 3);
            if (fb) {
                raster_clear(fb, sc.width, sc.height, sc.background);
                raster_draw(fb, sc.width, sc.height, tris, n);
                free(fb);
            }
        }
        free(tris);
        textbuf_free(&trace);
        scene_free(&sc);
    }
    free(text);
    return 0;
}
