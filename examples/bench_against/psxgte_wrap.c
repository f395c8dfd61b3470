/* psxgte itself behind the psxgte bench --against interface (docs/api.md). */
#include "psxgte.h"
#include "psxgte_bench_api.h"

static psxgte_state gte;
void psxgte_bench_reset(void) { psxgte_reset(&gte); }
void psxgte_bench_write(unsigned reg, uint32_t value) { psxgte_write(&gte, reg, value); }
uint32_t psxgte_bench_read(unsigned reg) { return psxgte_read(&gte, reg); }
void psxgte_bench_execute(uint32_t command) { psxgte_execute(&gte, command); }
uint32_t *psxgte_bench_regs(void) { return gte.reg; }
