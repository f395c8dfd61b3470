// The public header is usable from C++: extern "C" linkage and no C-only constructs.
#include "psxgte.h"

#include <cstdio>

int main()
{
    psxgte_state s;
    psxgte_reset(&s);
    psxgte_write(&s, PSXGTE_IR1, 0x1000);
    psxgte_write(&s, PSXGTE_IR0, 0x0800);
    int cycles = psxgte_execute(&s, PSXGTE_CMD(PSXGTE_OP_GPF, 1, 0, 0, 0, 0));
    // GPF sf=1: MAC1 = 0x1000 * 0x800 >> 12 = 0x800
    if (cycles != 5 || psxgte_read(&s, PSXGTE_MAC1) != 0x800u) {
        std::printf("C++ call gave cycles=%d MAC1=%x\n", cycles, psxgte_read(&s, PSXGTE_MAC1));
        return 1;
    }
    return 0;
}
