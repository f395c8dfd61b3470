/*
 * Whether this build uses the NEON code of src/arm/: PSXGTE_I_NEON is 1 on
 * little-endian ARM with NEON (AArch64, where it is baseline, or ARMv7
 * compiled with -mfpu=neon) under GCC or clang, unless PSXGTE_NO_SIMD.
 * The choice is made at compile time: there is no NEON-less AArch64, and
 * an ARMv7 build without -mfpu=neon keeps the portable code.
 * Little-endian because the s16 loads of neon_vec3.h read the low half of a
 * register word at its address, and VSET1B orders bytes as lanes.
 * SPDX-License-Identifier: MIT
 */
#ifndef PSXGTE_ARM_NEON_TARGET_H
#define PSXGTE_ARM_NEON_TARGET_H

#if !defined(PSXGTE_NO_SIMD) && defined(__GNUC__) && defined(__ARM_NEON) && \
    defined(__BYTE_ORDER__) && __BYTE_ORDER__ == __ORDER_LITTLE_ENDIAN__
#  define PSXGTE_I_NEON 1
#else
#  define PSXGTE_I_NEON 0
#endif

#endif
