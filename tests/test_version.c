/*
 * The run-time version, the header macros and the CMake project version
 * (passed in as PSXGTE_EXPECTED_VERSION) agree.
 * SPDX-License-Identifier: MIT
 */
#include "test_util.h"

int main(void)
{
    char built[32];
    snprintf(built, sizeof built, "%d.%d.%d", PSXGTE_VERSION_MAJOR, PSXGTE_VERSION_MINOR,
             PSXGTE_VERSION_PATCH);
    CHECK(strcmp(psxgte_version(), PSXGTE_EXPECTED_VERSION) == 0, "library %s, project %s",
          psxgte_version(), PSXGTE_EXPECTED_VERSION);
    CHECK(strcmp(PSXGTE_VERSION_STRING, PSXGTE_EXPECTED_VERSION) == 0, "header string %s",
          PSXGTE_VERSION_STRING);
    CHECK(strcmp(built, PSXGTE_EXPECTED_VERSION) == 0, "header numbers %s", built);
    CHECK_EQ(psxgte_version_number(), PSXGTE_VERSION_NUMBER);
    CHECK_EQ(psxgte_version_number(),
             PSXGTE_VERSION_MAJOR * 10000 + PSXGTE_VERSION_MINOR * 100 + PSXGTE_VERSION_PATCH);
    return test_summary();
}
