/*
 * Savestate round trip as an emulator does it: save the GTE into the
 * emulator's own state buffer, keep running, restore, and get the same
 * results again; a damaged blob is refused and the GTE left as it was.
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <string.h>

#include <psxgte.h>

static void scene(psxgte_state *gte)
{
    psxgte_reset(gte);
    psxgte_ctc2(gte, 0, 0x00000FA0u); /* a slightly scaled rotation */
    psxgte_ctc2(gte, 2, 0x00000F00u);
    psxgte_ctc2(gte, 4, 0x00001000u);
    psxgte_ctc2(gte, 7, 2000);
    psxgte_ctc2(gte, 24, 160u << 16);
    psxgte_ctc2(gte, 25, 120u << 16);
    psxgte_ctc2(gte, 26, 300);
    psxgte_ctc2(gte, 27, (uint32_t)-0x1000); /* DQA */
    psxgte_ctc2(gte, 28, 0x01400000u);       /* DQB */
    for (unsigned k = 0; k < 3; k++) {
        psxgte_mtc2(gte, 2 * k, (uint32_t)((int)k * 37 - 40) << 16 | (uint16_t)(k * 91 + 7));
        psxgte_mtc2(gte, 2 * k + 1, 100 * k);
    }
}

/* Frame work after the save point: project, then read what a game reads. */
static void frame(psxgte_state *gte, uint32_t out[4])
{
    psxgte_execute(gte, PSXGTE_CMD(PSXGTE_OP_RTPT, 1, 0, 0, 0, 0));
    psxgte_execute(gte, PSXGTE_CMD(PSXGTE_OP_NCLIP, 0, 0, 0, 0, 0));
    out[0] = psxgte_mfc2(gte, 24);
    psxgte_execute(gte, PSXGTE_CMD(PSXGTE_OP_AVSZ3, 0, 0, 0, 0, 0));
    out[1] = psxgte_mfc2(gte, 7);
    out[2] = psxgte_mfc2(gte, 14);
    out[3] = psxgte_cfc2(gte, 31);
}

int main(void)
{
    psxgte_state gte;
    uint8_t blob[PSXGTE_SAVESTATE_SIZE];
    uint32_t first[4], second[4];

    scene(&gte);
    if (psxgte_save(&gte, blob, sizeof blob) != PSXGTE_SAVESTATE_SIZE)
        return 1;
    frame(&gte, first);

    /* Later: the user loads the savestate into the running emulator. */
    if (psxgte_load(&gte, blob, sizeof blob) != PSXGTE_LOAD_OK)
        return 1;
    frame(&gte, second);
    printf("after save:    MAC0 %08x OTZ %08x SXY2 %08x FLAG %08x\n", (unsigned)first[0],
           (unsigned)first[1], (unsigned)first[2], (unsigned)first[3]);
    printf("after restore: MAC0 %08x OTZ %08x SXY2 %08x FLAG %08x\n", (unsigned)second[0],
           (unsigned)second[1], (unsigned)second[2], (unsigned)second[3]);
    if (memcmp(first, second, sizeof first))
        return 1;

    /* A damaged file: one bit flipped. */
    psxgte_state before = gte;
    blob[100] ^= 0x10;
    int rc = psxgte_load(&gte, blob, sizeof blob);
    printf("damaged blob: psxgte_load returned %d (PSXGTE_LOAD_BAD_CHECKSUM is %d)\n", rc,
           PSXGTE_LOAD_BAD_CHECKSUM);
    if (rc != PSXGTE_LOAD_BAD_CHECKSUM || memcmp(&before, &gte, sizeof gte))
        return 1;
    puts("savestate example: ok");
    return 0;
}
