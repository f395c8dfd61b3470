/*
 * The smallest program that uses the GTE: reset, one command, one read.
 * `psxgte report` links it against every size configuration and gives
 * its linked size beside the library's. The command word comes from the
 * command line, so the linker must keep every command the build has.
 * SPDX-License-Identifier: MIT
 */
#include <stdlib.h>

#include <psxgte.h>

int main(int argc, char **argv)
{
    psxgte_state gte;
    psxgte_reset(&gte);
    uint32_t word = argc > 1 ? (uint32_t)strtoul(argv[1], NULL, 0) : 0x0180001u; /* RTPS */
    int cycles = psxgte_execute(&gte, word);
    return (int)((psxgte_mfc2(&gte, 14) + (uint32_t)cycles) & 0x7Fu);
}
