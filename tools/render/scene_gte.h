/*
 * The scene's GTE program: lights and projects a parsed scene through the
 * library while logging a trace (docs/scene-format.md).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_SCENE_GTE_H
#define PSXGTE_TOOLS_SCENE_GTE_H

#include <stddef.h>

#include "common/textbuf.h"
#include "formats/scene.h"
#include "render/raster.h"

/* Run the scene's GTE program through the library, logging every register
 * move and command into trace, and collect the visible triangles for the
 * rasteriser (malloc'd into *tris, count *ntris), with counts in *stats.
 * Returns 0, or -1 when out of memory. */
typedef struct scene_stats {
    size_t triangles, back_faces, behind_eye, drawn, commands, statements;
    size_t not_built; /* commands left out of the build (named on stderr) */
} scene_stats;
int scene_run(const scene *sc, textbuf *trace, raster_tri **tris, size_t *ntris,
              scene_stats *stats);

#endif
