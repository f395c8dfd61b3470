/*
 * Lit scenes (docs/scene-format.md): the scene file and its mesh, and the
 * GTE program that lights and projects it while logging a trace.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_SCENE_H
#define PSXGTE_TOOLS_SCENE_H

#include <stddef.h>
#include <stdint.h>

#include "raster.h"

enum { SCENE_MAX_LIGHTS = 3, SCENE_MAX_COLOURS = 16 };
enum { SCENE_MAX_VERTICES = 65536, SCENE_MAX_TRIANGLES = 65536 };
enum { SCENE_ERR = 512 };

typedef enum scene_material {
    MATERIAL_DEPTH_CUE = 0,   /* NCDS / NCDT */
    MATERIAL_COLOUR_ONLY = 1, /* NCCS / NCCT */
    MATERIAL_PRECOMPUTED = 2  /* MVMVA (LLM x N), L^n, then CC / CDP */
} scene_material;

/* A triangle corner: a position index and a normal index (-1: none). */
typedef struct mesh_corner {
    int32_t pos, nrm;
} mesh_corner;

typedef struct mesh {
    double (*pos)[3];
    size_t npos, cappos;
    double (*nrm)[3];     /* unit vectors */
    size_t nnrm, capnrm;
    mesh_corner (*tri)[3]; /* front face: counter-clockwise about its normal */
    double (*face)[3];     /* geometric unit normal of each triangle, or 0 */
    size_t ntri, captri;
} mesh;

typedef struct scene {
    unsigned width, height;
    int32_t screen_x, screen_y; /* OFX, OFY in whole pixels */
    int32_t h;
    mesh m;
    double scale;
    long scale_line;       /* line to blame for vertices out of range */
    double rotate[3];      /* degrees about x, y, z */
    int32_t translate[3];
    int nlights;
    double light_dir[SCENE_MAX_LIGHTS][3]; /* unit, towards the light */
    double light_col[SCENE_MAX_LIGHTS][3];
    double back[3];
    int far[3];
    int fog;
    int32_t fog_near, fog_far;
    int ncolours;
    uint8_t colours[SCENE_MAX_COLOURS][3];
    int colour_per_vertex;
    scene_material material;
    int exponent;
    int gouraud;
    uint8_t background[3];
    char name[64];         /* file name without directories, for the trace */
} scene;

/* Growable text buffer for the trace. */
typedef struct textbuf {
    char *p;
    size_t len, cap;
    int failed;            /* out of memory: text lost */
} textbuf;

void textbuf_printf(textbuf *b, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;
void textbuf_free(textbuf *b);

/* Parse a scene file (and the OBJ file it names). On error returns -1 with
 * "FILE:LINE: what is wrong" in err. scene_free releases a parsed scene. */
int scene_load(const char *path, scene *sc, char *err, size_t errlen);
/* The same for a scene already in memory (text[len] must be NUL; text is
 * modified); path names it in messages and anchors a relative OBJ path. */
int scene_parse(const char *path, char *text, size_t len, scene *sc, char *err, size_t errlen);
void scene_free(scene *sc);

/* Mesh builders (scene_mesh.c). Each returns 0, or -1 with err set
 * (as "FILE:LINE: ..." using file and line for generator errors). */
int mesh_cube(mesh *m, double half);
int mesh_sphere(mesh *m, double radius, int segments, int rings);
int mesh_torus(mesh *m, double major, double minor, int segments, int sides);
int mesh_load_obj(mesh *m, const char *path, char *err, size_t errlen);
/* The same for OBJ text in memory (text[len] must be NUL; text is modified). */
int mesh_parse_obj(mesh *m, const char *path, char *text, size_t len, char *err, size_t errlen);
/* Compute the geometric normal of every triangle (zero if degenerate). */
void mesh_face_normals(mesh *m);
void mesh_free(mesh *m);

/* sin and cos of an angle in degrees, computed by this program (range
 * reduction in degrees and a fixed series) so results do not depend on the
 * C library. */
void scene_sincos_deg(double deg, double *s, double *c);

/* Round half away from zero to an integer (the conversion every float scene
 * value goes through). */
int64_t scene_round(double x);

/* DQA and DQB for fog from near to far (SZ units) at projection distance h:
 * returns 0, or -1 when DQA does not fit in 16 bits. */
int scene_depth_cue(int32_t h, int32_t near_z, int32_t far_z, int32_t *dqa, int32_t *dqb);

/* Token and number parsing shared by the scene and OBJ readers. */
enum { SCENE_MAX_TOKENS = 16 };
/* Split line (modified in place) at spaces and tabs, dropping a '#'
 * comment; returns the token count, or SCENE_MAX_TOKENS + 1 if more. */
int scene_tokens(char *line, char *tok[SCENE_MAX_TOKENS]);
/* A finite decimal number (digits, sign, '.', exponent); 1 on success. */
int scene_parse_double(const char *tok, double *out);
/* A decimal integer in [min, max]; 1 on success. */
int scene_parse_int(const char *tok, long min, long max, long *out);

/* Run the scene's GTE program through the library, logging every register
 * move and command into trace, and collect the visible triangles for the
 * rasteriser (malloc'd into *tris, count *ntris), with counts in *stats.
 * Returns 0, or -1 when out of memory. */
typedef struct scene_stats {
    size_t triangles, back_faces, behind_eye, drawn, commands, statements;
} scene_stats;
int scene_run(const scene *sc, textbuf *trace, raster_tri **tris, size_t *ntris,
              scene_stats *stats);

#endif
