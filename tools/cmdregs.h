/*
 * Which registers each GTE command reads and writes (GTE.md section 6 and
 * 7 as a table), for 'psxgte needs'.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_TOOLS_CMDREGS_H
#define PSXGTE_TOOLS_CMDREGS_H

#include <stdint.h>

/* Bit r set = register r (0..63). Depends on the fields only for MVMVA. */
uint64_t cmdregs_reads(uint32_t command);
uint64_t cmdregs_writes(uint32_t command);
/* 1 if the command's result depends on sf and lm (not NCLIP/AVSZ3/AVSZ4
 * nor the opcodes without a command). */
int cmdregs_uses_sf_lm(uint32_t command);

#endif
