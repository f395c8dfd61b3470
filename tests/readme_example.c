/* The README's API example, compiled and checked. */
#include <stdio.h>

#include "psxgte.h"

int main(void)
{
    uint32_t gpr[32] = {0};
    uint32_t instr = 0x48000000u | 2u << 16 | 22u << 11; /* mfc2 $v0, RGB2 */

    psxgte_state gte;                   /* yours: stack, heap or inside your CPU struct */
    psxgte_reset(&gte);                 /* power-on state */

    psxgte_ctc2(&gte, 8, 0x00001000);   /* light matrix L11 = 1.0 (cnt8 = L11L12) */
    psxgte_ctc2(&gte, 16, 0x00001000);  /* light colour LR1 = 1.0 (cnt16 = LR1LR2) */
    psxgte_ctc2(&gte, 21, 0x00000FF0);  /* far colour: red 0xFF */
    psxgte_mtc2(&gte, 0, 0x00001000);   /* normal V0 = (1.0, 0, 0) */
    psxgte_mtc2(&gte, 1, 0);
    psxgte_mtc2(&gte, 6, 0x30808080);   /* material colour + GPU code */
    psxgte_mtc2(&gte, 8, 0x00000800);   /* IR0: halfway to the far colour */

    int cycles = psxgte_execute(&gte, 0x0E80413);  /* NCDS sf=1 lm=1: 19 cycles */
    uint32_t rgb = psxgte_mfc2(&gte, 22);          /* RGB2 = 0x300000BF */
    uint32_t flag = psxgte_cfc2(&gte, 31);         /* FLAG = 0 */

    /* An interpreter can hand over whole COP2 instruction words instead: */
    psxgte_cop2(&gte, instr, &gpr[(instr >> 16) & 31]);

    if (cycles != 19 || rgb != 0x300000BFu || flag != 0 || gpr[2] != rgb) {
        printf("README example: cycles=%d rgb=%08x flag=%08x gpr=%08x\n", cycles, rgb, flag,
               gpr[2]);
        return 1;
    }
    return 0;
}
