/* The public header compiles on its own as strict C99. */
#include "psxgte.h"

int header_c99_uses(void);
int header_c99_uses(void)
{
    psxgte_state s;
    psxgte_reset(&s);
    return psxgte_execute(&s, PSXGTE_CMD(PSXGTE_OP_NCDS, 1, 0, 0, 0, 1));
}
