/*
 * Run-time version of the linked library.
 * SPDX-License-Identifier: MIT
 */
#include "psxgte.h"

const char *psxgte_version(void)
{
    return PSXGTE_VERSION_STRING;
}

unsigned psxgte_version_number(void)
{
    return PSXGTE_VERSION_NUMBER;
}
