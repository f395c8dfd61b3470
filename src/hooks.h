/*
 * Precision hook call sites. Both expand to nothing unless the library is
 * built with hooks enabled (PSXGTE_ENABLE_HOOKS=1), so the default build has
 * no trace of them.
 *   PSXGTE_HOOK_SXY(s, x, y): the full sums behind SX2/SY2 of one vertex
 *     (int64_t, 16 fraction bits: SX2 = clamp(x >> 16)).
 *   PSXGTE_HOOK_COLOUR(s, r, g, b): MAC1..3 (int32_t) of one colour push,
 *     the colour in 1/16 units before the >> 4 and the clamp.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_HOOKS_H
#define PSXGTE_HOOKS_H

#if defined(PSXGTE_ENABLE_HOOKS) && PSXGTE_ENABLE_HOOKS
#define PSXGTE_HOOK_SXY(s, x, y)                                              \
    do {                                                                      \
        if ((s)->hooks.sxy)                                                   \
            (s)->hooks.sxy((s)->hooks.user, (s), (x), (y));                   \
    } while (0)
#define PSXGTE_HOOK_COLOUR(s, r, g, b)                                        \
    do {                                                                      \
        if ((s)->hooks.colour)                                                \
            (s)->hooks.colour((s)->hooks.user, (s), (r), (g), (b));           \
    } while (0)
#else
#define PSXGTE_HOOK_SXY(s, x, y) ((void)0)
#define PSXGTE_HOOK_COLOUR(s, r, g, b) ((void)0)
#endif

#endif
