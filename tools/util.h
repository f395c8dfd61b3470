/*
 * Small helpers shared by the command-line tools: number parsing, file
 * reading, register and FLAG naming.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_UTIL_H
#define PSXGTE_TOOLS_UTIL_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

enum { UTIL_HEX_OK = 0, UTIL_HEX_BAD = 1, UTIL_HEX_OVERLONG = 2 };

/* Hex digits only (no 0x), 1..8 of them. */
int util_parse_hex32(const char *s, size_t len, uint32_t *out);
/* Decimal digits only, value <= max; returns 1 on success. */
int util_parse_dec(const char *s, size_t len, unsigned long max, unsigned long *out);
char *util_strndup(const char *s, size_t len);
/* Whole file into a malloc'd buffer (NUL-terminated, len excludes it). */
int util_read_file(const char *path, char **buf, size_t *len, char *err, size_t errlen);
/* Names of the FLAG bits set in mask, space separated, into out. */
void util_flag_names(uint32_t mask, char *out, size_t outlen);
/* Print one register mismatch line, FLAG decoded by bit name. */
void util_print_mismatch(FILE *f, unsigned reg, uint32_t expected, uint32_t actual);
/* Opcode from a mnemonic ("NCDS") or a number ("0x13", "19"); -1 if neither. */
int util_parse_opcode(const char *s);

#endif
