/* A DOS program reading the BIOS data area: dfbgi has no peek, and says so. */
#include <graphics.h>
#include <dos.h>

int main(void)
{
    int shift = peek(0x40, 0x17);
    outportb(0x61, shift);
    return shift;
}
