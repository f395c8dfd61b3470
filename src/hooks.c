/*
 * Registration of the precision hooks; absent unless hooks are compiled in.
 * SPDX-License-Identifier: MIT
 */
#include "psxgte.h"

#if defined(PSXGTE_ENABLE_HOOKS) && PSXGTE_ENABLE_HOOKS
void psxgte_set_hooks(psxgte_state *s, psxgte_sxy_hook sxy, psxgte_colour_hook colour,
                      void *user)
{
    s->hooks.sxy = sxy;
    s->hooks.colour = colour;
    s->hooks.user = user;
}
#else
/* ISO C wants at least one declaration in a translation unit. */
typedef int psxgte_no_hooks;
#endif
