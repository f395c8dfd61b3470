/*
 * Smallest useful psxgte program: project one vertex with RTPS and check
 * the screen position, then round-trip the state through a savestate.
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <string.h>

#include <psxgte.h>

int main(void)
{
    psxgte_state gte;
    psxgte_reset(&gte);
    /* Identity rotation (1.0 = 0x1000), the vertex 1000 units ahead. */
    psxgte_ctc2(&gte, 0, 0x00001000u); /* RT11 = 1.0, RT12 = 0 */
    psxgte_ctc2(&gte, 2, 0x00001000u); /* RT22 = 1.0 */
    psxgte_ctc2(&gte, 4, 0x00001000u); /* RT33 = 1.0 */
    psxgte_ctc2(&gte, 7, 1000);        /* TRZ */
    psxgte_ctc2(&gte, 24, 160u << 16); /* OFX: screen centre x, 16.16 */
    psxgte_ctc2(&gte, 25, 120u << 16); /* OFY */
    psxgte_ctc2(&gte, 26, 500);        /* H: projection plane distance */
    psxgte_mtc2(&gte, 0, (uint32_t)(50 << 16) | 100u); /* VX0 = 100, VY0 = 50 */
    psxgte_mtc2(&gte, 1, 0);                           /* VZ0 = 0 */
    int cycles = psxgte_execute(&gte, PSXGTE_CMD(PSXGTE_OP_RTPS, 1, 0, 0, 0, 0));

    /* x = 160 + 100 * 500 / 1000 = 210, y = 120 + 50 * 500 / 1000 = 145. */
    uint32_t sxy = psxgte_mfc2(&gte, 14);
    int sx = (int16_t)(sxy & 0xFFFF), sy = (int16_t)(sxy >> 16);
    printf("psxgte %s: RTPS (%d cycles) -> SX2 %d SY2 %d SZ3 %u\n", psxgte_version(), cycles,
           sx, sy, (unsigned)psxgte_mfc2(&gte, 19));
    if (sx != 210 || sy != 145 || psxgte_mfc2(&gte, 19) != 1000 || cycles != 15)
        return 1;

    uint8_t blob[PSXGTE_SAVESTATE_SIZE];
    psxgte_state copy;
    psxgte_reset(&copy);
    if (psxgte_save(&gte, blob, sizeof blob) != sizeof blob ||
        psxgte_load(&copy, blob, sizeof blob) != PSXGTE_LOAD_OK)
        return 1;
    for (unsigned r = 0; r < PSXGTE_NUM_REGS; r++)
        if (psxgte_read(&copy, r) != psxgte_read(&gte, r))
            return 1;
    return 0;
}
