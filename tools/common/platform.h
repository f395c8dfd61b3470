/*
 * The few calls the command-line tool needs that differ between POSIX and
 * Windows (MinGW, MSVC), kept in one place.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_PLATFORM_H
#define PSXGTE_TOOLS_PLATFORM_H

#include <stddef.h>
#include <stdint.h>
#include <stdio.h>

/* printf-style checking of the tool's own formatters: MinGW's plain
 * "printf" archetype is Microsoft's, which does not know %zu. */
#if defined(__MINGW32__)
#  define PLATFORM_PRINTF(fmt, args) __attribute__((format(__MINGW_PRINTF_FORMAT, fmt, args)))
#elif defined(__GNUC__)
#  define PLATFORM_PRINTF(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#  define PLATFORM_PRINTF(fmt, args)
#endif

/* A monotonic clock in nanoseconds (only differences mean anything). */
uint64_t platform_now_ns(void);

/* Create directory path with the default permissions: 0, or -1 with errno
 * (EEXIST when it is already there). */
int platform_mkdir(const char *path);

/* Create and open a new file from tmpl, whose name ends in "XXXXXX" (replaced
 * in place), for binary writing, with the permissions a plain fopen would
 * give. NULL with errno set on failure (no file is left behind). */
FILE *platform_create_temp(char *tmpl);

/* Rename from to to, replacing to if it exists (as POSIX rename does):
 * 0, or -1 with errno set. */
int platform_replace(const char *from, const char *to);

/* Standard output without newline translation, for byte streams. */
void platform_binary_stdout(void);
/* Standard input likewise: the readers see the bytes of the file. */
void platform_binary_stdin(void);

/* 1 if path names an existing directory, else 0. */
int platform_is_directory(const char *path);

/* The directory of the running program, with a separator at its end
 * (installed data is found from there): from the system, else from argv0
 * when that names a directory. 0 with the directory in buf, or -1. */
int platform_executable_dir(char *buf, size_t n, const char *argv0);

#endif
