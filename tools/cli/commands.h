/*
 * Subcommands of the psxgte command-line tool, one source file each.
 * Exit codes shared by all: 0 success, 1 a check failed, 2 unusable input
 * or usage error.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_COMMANDS_H
#define PSXGTE_TOOLS_COMMANDS_H

enum { EXIT_PASS = 0, EXIT_MISMATCH = 1, EXIT_BAD_INPUT = 2 };

/* main's argv[0]: where the program is when the system cannot say
 * (platform_executable_path). */
extern const char *cli_program;

int cmd_check(int argc, char **argv);
/* trace commands (docs/trace-format.md) */
int cmd_replay(int argc, char **argv);
int cmd_run(int argc, char **argv);
int cmd_needs(int argc, char **argv);
int cmd_import(int argc, char **argv);
/* lit scenes (docs/scene-format.md) */
int cmd_scene(int argc, char **argv);
/* error against run time (docs/tiers.md) */
int cmd_report(int argc, char **argv);
/* speed (docs/performance.md) */
int cmd_bench(int argc, char **argv);

#endif
