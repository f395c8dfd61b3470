/*
 * Reference GTE (tests only): a plain register file and one entry point.
 * reg[] holds the registers in the library's stored form, so a library
 * state's reg[] can be copied in and compared word for word.
 * SPDX-License-Identifier: MIT
 */
#ifndef REF_GTE_H
#define REF_GTE_H

#include <stdint.h>

typedef struct ref_state {
    uint32_t reg[64];
    int32_t precise[3][3]; /* MAC1..3 behind RGB0..2 at every colour push */
} ref_state;

/* Execute a command word with FLAG and the precise FIFO. */
void ref_execute(ref_state *s, uint32_t command);

#endif
