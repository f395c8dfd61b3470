/*
 * The three-channel lane helpers of the single-command fast bodies, picked
 * once for the target: one vector holds R, G, B (or X, Y, Z) in lanes 0..2.
 * PSXGTE_I_LANES is 1 when a helper set exists, and fast_colour.h and
 * fast_geometry.h then use the lane forms of their bodies.
 *
 *   x86/sse2_lanes.h   SSE2 (every x86-64; 32-bit x86 with SSE2), detected
 *                      the GCC/clang way (__SSE2__) and the MSVC way
 *                      (_M_X64, or _M_IX86_FP >= 2)
 *   arm/               the place for an AArch64 NEON helper set with the
 *                      same roles (see the list at the top of sse2_lanes.h)
 *
 * PSXGTE_NO_SIMD selects the portable bodies everywhere.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_LANES_H
#define PSXGTE_LANES_H

#if !defined(PSXGTE_NO_SIMD) &&                                               \
    (defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2))
#  define PSXGTE_I_LANES 1
#  include "x86/sse2_lanes.h"
#else
#  define PSXGTE_I_LANES 0
#endif

#endif
