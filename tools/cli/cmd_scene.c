/*
 * psxgte scene FILE --trace OUT --image OUT.png: run a lit scene's GTE
 * program through the library, write the trace it issued and a picture.
 * SPDX-License-Identifier: MIT
 */
#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli/commands.h"
#include "common/options.h"
#include "common/platform.h"
#include "common/util.h"
#include "formats/png.h"
#include "render/raster.h"
#include "psxgte.h"
#include "render/scene_gte.h"

static void scene_usage(FILE *f)
{
    fprintf(f,
            "usage: psxgte scene FILE [--trace OUT] [--image OUT.png] [--aspect N:D]\n"
            "  Reads a scene (docs/scene-format.md), runs the GTE program a PS1\n"
            "  program would for it through the library, and writes the trace of\n"
            "  every register move and command (docs/trace-format.md) and/or a PNG\n"
            "  of the lit mesh. --aspect 16:9 draws with the widescreen correction\n"
            "  (psxgte_set_aspect_ratio; images only: a trace replays at 4:3).\n"
            "  At least one output. Exit 0 written, 2 bad scene, a command it\n"
            "  needs left out of this build (PSXGTE_COMMANDS) or output not\n"
            "  writable (then no output file is changed).\n");
}

typedef struct pending {
    const char *final;
    char tmp[4096];
    int made;
} pending;

/* Write data to a fresh temporary file next to the destination. */
static int stage(pending *p, const void *data, size_t len)
{
    if (snprintf(p->tmp, sizeof p->tmp, "%s.tmpXXXXXX", p->final) >= (int)sizeof p->tmp) {
        fprintf(stderr, "psxgte scene: %s: path too long\n", p->final);
        return -1;
    }
    FILE *f = platform_create_temp(p->tmp);
    if (!f) {
        fprintf(stderr, "psxgte scene: %s: cannot create: %s\n", p->final, strerror(errno));
        return -1;
    }
    p->made = 1;
    int bad = fwrite(data, 1, len, f) != len;
    bad |= fclose(f) != 0;
    if (bad) {
        fprintf(stderr, "psxgte scene: %s: write failed\n", p->final);
        return -1;
    }
    return 0;
}

static void discard(pending *p)
{
    if (p->made)
        remove(p->tmp);
    p->made = 0;
}

/* "N:D" with 1..0xFFFF each. */
static int parse_aspect(const char *text, unsigned out[2])
{
    const char *colon = strchr(text, ':');
    if (!colon || (size_t)(colon - text) >= 16)
        return -1;
    char n[16];
    memcpy(n, text, (size_t)(colon - text));
    n[colon - text] = '\0';
    uint64_t terms[2];
    /* reducing only makes the terms smaller: psxgte_set_aspect_ratio takes these */
    if (util_parse_number(n, 10, 1, 0xFFFFu, &terms[0]) != UTIL_NUMBER_OK ||
        util_parse_number(colon + 1, 10, 1, 0xFFFFu, &terms[1]) != UTIL_NUMBER_OK)
        return -1;
    out[0] = (unsigned)terms[0];
    out[1] = (unsigned)terms[1];
    return 0;
}

enum { SCENE_TRACE, SCENE_IMAGE, SCENE_ASPECT };
static const opt_spec scene_options[] = {
    [SCENE_TRACE] = {"--trace", NULL, "a file name", 0},
    [SCENE_IMAGE] = {"--image", NULL, "a file name", 0},
    [SCENE_ASPECT] = {"--aspect", NULL, "a ratio N:D", 0},
    {NULL, NULL, NULL, 0},
};
static const opt_command scene_command = {"scene", scene_options, 1, 1, scene_usage};

static int run_scene(const opt_parsed *opts)
{
    const char *path = opts->args[0], *file = util_input_name(path);
    const char *trace_path = opt_value(opts, SCENE_TRACE);
    const char *image_path = opt_value(opts, SCENE_IMAGE);
    const char *aspect = opt_value(opts, SCENE_ASPECT);
    if (!trace_path && !image_path) {
        scene_usage(stderr);
        return EXIT_BAD_INPUT;
    }

    unsigned ratio[2] = {0, 0};
    if (aspect && parse_aspect(aspect, ratio)) {
        fprintf(stderr, "psxgte scene: --aspect takes N:D with 1..65535 each (e.g. 16:9), not '%s'\n",
                aspect);
        return EXIT_BAD_INPUT;
    }
    if (aspect && trace_path) {
        fprintf(stderr, "psxgte scene: --aspect cannot be combined with --trace: a trace replays "
                        "at the hardware's 4:3\n");
        return EXIT_BAD_INPUT;
    }

    scene sc;
    char err[SCENE_ERR];
    if (scene_load(path, &sc, err, sizeof err)) {
        fprintf(stderr, "%s\n", err);
        return EXIT_BAD_INPUT;
    }
    sc.aspect[0] = ratio[0];
    sc.aspect[1] = ratio[1];
    textbuf trace = {0};
    raster_tri *tris = NULL;
    size_t ntris = 0;
    uint8_t *fb = NULL, *png = NULL;
    size_t pnglen = 0;
    int rc = EXIT_BAD_INPUT;
    scene_stats st;
    if (scene_run(&sc, &trace, &tris, &ntris, &st)) {
        fprintf(stderr, "psxgte scene: out of memory\n");
        goto done;
    }
    if (st.not_built) { /* the picture and trace would lack their results */
        fprintf(stderr, "psxgte scene: %s: %zu commands are not in this build; nothing written\n",
                file, st.not_built);
        goto done;
    }
    if (image_path) {
        fb = malloc((size_t)sc.width * sc.height * 3);
        if (!fb) {
            fprintf(stderr, "psxgte scene: out of memory\n");
            goto done;
        }
        raster_clear(fb, sc.width, sc.height, sc.background);
        raster_draw(fb, sc.width, sc.height, tris, ntris);
        if (png_encode_rgb(fb, sc.width, sc.height, &png, &pnglen)) {
            fprintf(stderr, "psxgte scene: out of memory\n");
            goto done;
        }
    }
    pending pt = {trace_path, "", 0}, pi = {image_path, "", 0};
    int bad = (trace_path && stage(&pt, trace.p, trace.len)) ||
              (image_path && stage(&pi, png, pnglen));
    if (!bad && ((trace_path && platform_replace(pt.tmp, pt.final)) ||
                 (image_path && platform_replace(pi.tmp, pi.final)))) {
        fprintf(stderr, "psxgte scene: cannot rename output into place: %s\n", strerror(errno));
        bad = 1;
    }
    if (bad) {
        discard(&pt);
        discard(&pi);
        goto done;
    }
    if (st.behind_eye) /* the picture lacks them: say so where warnings go */
        fprintf(stderr, "psxgte scene: %s: %zu triangles at or behind the eye, not drawn\n",
                file, st.behind_eye);
    printf("%s: %zu triangles: %zu drawn, %zu back faces, %zu at or behind the eye; "
           "%zu GTE commands, %zu register moves\n",
           file, st.triangles, st.drawn, st.back_faces, st.behind_eye, st.commands,
           st.statements - st.commands);
    rc = EXIT_PASS;
done:
    free(png);
    free(fb);
    free(tris);
    textbuf_free(&trace);
    scene_free(&sc);
    return rc;
}

int cmd_scene(int argc, char **argv)
{
    return opt_run(&scene_command, argc, argv, run_scene);
}
