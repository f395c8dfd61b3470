/*
 * Picks the three-channel lane blocks (one vector holds R, G, B or the
 * three rows) that the fast bodies of lighting.c and geometry.c are
 * written in: simd_sse2.h on x86 with SSE2, arm/neon_vec3.h on
 * little-endian ARM with NEON (AArch64, or ARMv7 built with -mfpu=neon).
 * Both provide the same functions and the types vreg (32-bit lanes) and
 * vpack (the s16 form). PSXGTE_I_VEC3 is 1 when one of them is in use;
 * PSXGTE_NO_SIMD, or any other target, leaves it 0 (the portable bodies).
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_SIMD_VEC3_H
#define PSXGTE_SIMD_VEC3_H

#include "arm/neon_target.h"

#if !defined(PSXGTE_NO_SIMD) && defined(__SSE2__)
#  include "simd_sse2.h"
#  define PSXGTE_I_VEC3 1
#elif PSXGTE_I_NEON
#  include "arm/neon_vec3.h"
#  define PSXGTE_I_VEC3 1
#else
#  define PSXGTE_I_VEC3 0
#endif

#endif
