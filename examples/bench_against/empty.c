/* A GTE that does nothing: psxgte bench --against measures its harness
 * with this and subtracts it from both sides. */
#include "psxgte_bench_api.h"

static uint32_t regs[64];
void psxgte_bench_reset(void) {}
void psxgte_bench_write(unsigned reg, uint32_t value) { (void)reg; (void)value; }
uint32_t psxgte_bench_read(unsigned reg) { (void)reg; return 0; }
void psxgte_bench_execute(uint32_t command) { (void)command; }
uint32_t *psxgte_bench_regs(void) { return regs; }
