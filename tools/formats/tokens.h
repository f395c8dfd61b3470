/*
 * Token and number rules shared by the scene and OBJ readers
 * (docs/scene-format.md).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_TOKENS_H
#define PSXGTE_TOOLS_TOKENS_H

enum { SCENE_MAX_TOKENS = 16 };
/* Split line (modified in place) at spaces and tabs, dropping a '#'
 * comment; returns the token count, or SCENE_MAX_TOKENS + 1 if more. */
int scene_tokens(char *line, char *tok[SCENE_MAX_TOKENS]);
/* A finite decimal number (digits, sign, '.', exponent); 1 on success. */
int scene_parse_double(const char *tok, double *out);
/* A decimal integer in [min, max]; 1 on success. */
int scene_parse_int(const char *tok, long min, long max, long *out);

#endif
