/*
 * The three-channel lane helpers of the single-command fast bodies, picked
 * once for the target: one vector holds R, G, B (or X, Y, Z) in lanes 0..2.
 * PSXGTE_I_LANES is 1 when a helper set exists, and fast_colour.h and
 * fast_geometry.h then use the lane forms of their bodies.
 *
 *   x86/sse2_lanes.h   SSE2 (every x86-64; 32-bit x86 with SSE2), detected
 *                      the GCC/clang way (__SSE2__) and the MSVC way
 *                      (_M_X64, or _M_IX86_FP >= 2)
 *   arm/neon_vec3.h    NEON on little-endian ARM (AArch64, where it is
 *                      baseline; ARMv7 built with -mfpu=neon): the same
 *                      functions, chosen at compile time (arm/neon_target.h)
 *
 * Both define the lane types the bodies name: vreg (32-bit lanes) and vpack
 * (the packed s16 form).
 *
 * PSXGTE_NO_SIMD selects the portable bodies everywhere.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_LANES_H
#define PSXGTE_LANES_H

#include "arm/neon_target.h"

#if !defined(PSXGTE_NO_SIMD) &&                                               \
    (defined(__SSE2__) || defined(_M_X64) || (defined(_M_IX86_FP) && _M_IX86_FP >= 2))
#  define PSXGTE_I_LANES 1
#  include "x86/sse2_lanes.h"
#elif PSXGTE_I_NEON
#  define PSXGTE_I_LANES 1
#  include "arm/neon_vec3.h"
#else
#  define PSXGTE_I_LANES 0
#endif

#endif
