/*
 * Register liveness of every command word (docs/gte-spec.md sections 6 and 7), for
 * recompilers: which registers can influence a result, which can change.
 * The masks come from the reads and writes columns of src/commands.tbl
 * (commands_gen.c). A FIFO push reads the entries it shifts down, so a
 * single-vertex projection reads SZ1..3 and SXY1..2 but the three-vertex
 * one (three pushes) only SZ3.
 * SPDX-License-Identifier: MIT
 */
#include "internal.h"

void psxgte_command_regs(uint32_t command, uint64_t *reads, uint64_t *writes)
{
    const psxgte_i_liveness *l = &psxgte_i_live[command & 0x3Fu];
    if (reads)
        *reads = l->reads | (l->fields ? psxgte_i_field_reads[(command >> 13) & 63u] : 0u);
    if (writes)
        *writes = l->writes;
}
