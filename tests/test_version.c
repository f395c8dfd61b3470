/*
 * The run-time version, the header macros and the CMake project version
 * (passed in as PSXGTE_EXPECTED_VERSION) agree.
 * SPDX-License-Identifier: MIT
 */
#include <stdio.h>
#include <string.h>

#include "psxgte.h"

int main(void)
{
    char built[32];
    snprintf(built, sizeof built, "%d.%d.%d", PSXGTE_VERSION_MAJOR, PSXGTE_VERSION_MINOR,
             PSXGTE_VERSION_PATCH);
    int ok = strcmp(psxgte_version(), PSXGTE_EXPECTED_VERSION) == 0 &&
             strcmp(PSXGTE_VERSION_STRING, PSXGTE_EXPECTED_VERSION) == 0 &&
             strcmp(built, PSXGTE_EXPECTED_VERSION) == 0 &&
             psxgte_version_number() == PSXGTE_VERSION_NUMBER &&
             psxgte_version_number() ==
                 (unsigned)(PSXGTE_VERSION_MAJOR * 10000 + PSXGTE_VERSION_MINOR * 100 +
                            PSXGTE_VERSION_PATCH);
    printf("library %s (%u), header %s, project %s\n", psxgte_version(),
           psxgte_version_number(), PSXGTE_VERSION_STRING, PSXGTE_EXPECTED_VERSION);
    return ok ? 0 : 1;
}
