/*
 * Batch path: the commands decoded once, then per element the input
 * writes, the commands and the output reads, in single-call order.
 * SPDX-License-Identifier: MIT
 */
#include "internal.h"

void psxgte_run_batch(psxgte_state *s, const psxgte_batch *b, size_t n, const uint32_t *in,
                      uint32_t *out)
{
    psxgte_tier tier = psxgte_get_tier(s);
    psxgte_decoded d1 = psxgte_decode(b->command, tier);
    psxgte_decoded d2 = psxgte_decode(b->command2, tier);
    for (size_t e = 0; e < n; e++) {
        for (unsigned i = 0; i < b->n_in; i++)
            psxgte_write(s, b->in_regs[i], *in++);
        psxgte_run_decoded(s, &d1);
        if (b->has_command2)
            psxgte_run_decoded(s, &d2);
        for (unsigned i = 0; i < b->n_out; i++)
            *out++ = psxgte_read(s, b->out_regs[i]);
    }
}
